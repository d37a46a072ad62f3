#pragma once
// Row kernel of the bilinear u8 affine warp with a SIMD path (warp_hwy.cpp). Private to
// vc::imgproc.
#include <cstdint>

#include "vc/core/pixel.hpp"

namespace vc::imgproc::detail {

// One destination row of warp_affine's bilinear u8 case, n pixels of ch channels (1..4).
// Source position of pixel x in 1/32 pixel: X = (X0 + adelta[x]) >> shift, likewise Y
// (int32 wrapping addition, arithmetic shift, as warp.cpp). For every x it writes
// xy[2x] = clamp_s16(X >> 5), xy[2x + 1] = clamp_s16(Y >> 5) and alpha[x] = (Y & 31)·32 + (X & 31),
// the sampler's inputs. Where the 2 × 2 neighbourhood lies well inside the image it also
// writes dst, the sampler's exact integer result: with fx = X & 31, fy = Y & 31,
//   top = p00 (32 - fx) + p01 fx, bottom = p10 (32 - fx) + p11 fx,
//   d = (top (32 - fy) + bottom fy + 512) >> 10
// (the 15-bit weights w_ij (32 - f)·f·32 are exact and sum to 2^15). With border (the
// Constant border's ch bytes, else nullptr) a vector of pixels whose neighbourhoods all miss
// the image is that value. The other pixels are left to the caller's sampler: returned as
// the number of runs, runs[2 r] .. runs[2 r + 1] (at most n / 2 + 1 runs). src points at row
// 0; |stride| and h·|stride| below 2^31.
Index warp_affine_linear_u8_row(const u8* src, Index stride, Index w, Index h, int ch, int X0,
                                int Y0, int shift, const int* adelta, const int* bdelta, Index n,
                                const u8* border, u8* dst, int* xy, int* alpha, Index* runs);

}  // namespace vc::imgproc::detail
