#pragma once
// Row kernels of the bilinear u8 warps and remap with a SIMD path (warp_hwy.cpp), and the
// scalar position formulas they share with warp.cpp and remap.cpp. Private to vc::imgproc.
//
// Each kernel computes, for n destination pixels, the source position in 1/32 pixel (X, Y).
// Where a vector of pixels has its 2 × 2 neighbourhoods well inside the image it writes
// dst, the sampler's exact integer result: with
// fx = X & 31, fy = Y & 31,
//   top = p00 (32 - fx) + p01 fx, bottom = p10 (32 - fx) + p11 fx,
//   d = (top (32 - fy) + bottom fy + 512) >> 10
// (the 15-bit weights w_ij (32 - f)·f·32 are exact and sum to 2^15). With a Constant border
// a vector whose neighbourhoods all miss the image is the border value. The other pixels
// are left to the caller's sampler: returned as the number of runs, runs[2 r] ..
// runs[2 r + 1] (at most n / 2 + 1 runs), with the sampler's inputs written for the pixels
// of the runs only: xy[2x] = clamp_s16(X >> 5), xy[2x + 1] = clamp_s16(Y >> 5),
// alpha[x] = (Y & 31)·32 + (X & 31).
#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>

#include "vc/core/border.hpp"
#include "vc/core/image.hpp"
#include "vc/core/pixel.hpp"
#include "vc/core/saturate.hpp"

namespace vc::imgproc::detail {

// The source as the kernels read it: data points at row 0; |stride| and h·|stride| below
// 2^31 (the gathers take 32-bit offsets). border: the Constant border's ch bytes, or
// nullptr for the other borders.
struct LinearU8Source {
  const u8* data;
  Index stride, w, h;
  int ch;  // 1..4
  const u8* border;
};

// The kernels' view of src, with the Constant border's bytes (nullptr for other borders);
// whether their 32-bit gather offsets reach every byte of src (and n columns fit an int).
inline LinearU8Source linear_source(ImageView<const u8> src, Border border, const u8* value) {
  return {src.row(0),   src.stride_bytes(), src.width(),
          src.height(), src.channels(),     border == Border::Constant ? value : nullptr};
}
inline bool gathers_fit(Index stride_bytes, Index h, Index n) {
  const double span = double(stride_bytes < 0 ? -stride_bytes : stride_bytes) * double(h + 1);
  return span < double(INT_MAX) && n <= INT_MAX / 2;
}
// The Constant border's value per channel as bytes.
inline std::array<u8, 4> border_bytes(const std::array<double, 4>& value) {
  return {saturate<u8>(value[0]), saturate<u8>(value[1]), saturate<u8>(value[2]),
          saturate<u8>(value[3])};
}

// Where a kernel writes n pixels: dst (n × ch bytes), xy (2n), alpha (n), runs.
struct LinearU8Out {
  u8* dst;
  int* xy;
  int* alpha;
  Index* runs;
};

// warp_affine: X = (X0 + adelta[x]) >> shift, likewise Y (int32 wrapping addition,
// arithmetic shift, as warp.cpp).
Index warp_affine_linear_u8_row(const LinearU8Source& src, int X0, int Y0, int shift,
                                const int* adelta, const int* bdelta, Index n,
                                const LinearU8Out& out);

// One block of warp_perspective's columns (OpenCV computes positions from each block's
// first column): that column's homogeneous source position and the inverse matrix's first
// column (m0, m3, m6), the step per destination column.
struct PerspectiveBlock {
  double X0, Y0, W0, m0, m3, m6;
};

// cvRound of a double with saturation to int; NaN gives 0.
inline int round_to_int(double v) {
  if (!(v == v)) return 0;
  if (v >= double(INT_MAX)) return INT_MAX;
  if (v <= double(INT_MIN)) return INT_MIN;
  return int(std::nearbyint(v));
}

// The source position of column x1 of a perspective block, times `scale` (1 for nearest,
// 32 for the 1/32-pixel positions), in double and rounded as OpenCV's warpPerspective.
inline void perspective_position(const PerspectiveBlock& b, Index x1, double scale, int& X,
                                 int& Y) {
  double W = b.W0 + b.m6 * double(x1);
  W = W != 0 ? scale / W : 0;
  X = round_to_int(std::clamp((b.X0 + b.m0 * double(x1)) * W, double(INT_MIN), double(INT_MAX)));
  Y = round_to_int(std::clamp((b.Y0 + b.m3 * double(x1)) * W, double(INT_MIN), double(INT_MAX)));
}

// warp_perspective: n columns of one block, positions by perspective_position (scale 32).
Index warp_perspective_linear_u8_row(const LinearU8Source& src, const PerspectiveBlock& block,
                                     Index n, const LinearU8Out& out);

// cvRound of a float with saturation, as cv::remap rounds map * 32.
inline int remap_round(float v) {
  if (!(v == v)) return INT_MIN;  // x86's cvtss2si answer for NaN, which OpenCV inherits
  if (v >= 2147483520.f) return INT_MAX;
  if (v <= -2147483648.f) return INT_MIN;
  return int(std::nearbyint(v));
}

// remap: X = remap_round(map_x[x] · 32), likewise Y.
Index remap_linear_u8_row(const LinearU8Source& src, const f32* map_x, const f32* map_y, Index n,
                          const LinearU8Out& out);

}  // namespace vc::imgproc::detail
