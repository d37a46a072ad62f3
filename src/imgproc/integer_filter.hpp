#pragma once
// Exact correlation of u8 images with small integer kernels (Sobel and Scharr derivatives, the
// Laplacian): sums in 16-bit integer lanes, which is exact and bit-identical to the f32 engines
// whenever no partial sum can leave the s16 range. Used by sobel() and laplacian(); private.
#include "vc/core/border.hpp"
#include "vc/core/image.hpp"
#include "vc/imgproc/kernel.hpp"

namespace vc::imgproc::detail {

// True when k qualifies for the integer path: at most 5 × 5, centred anchor, integer weights
// with Σ|w| · 255 ≤ 32767 (so every partial sum fits s16).
bool is_small_integer_kernel(const Kernel& k);

// dst(x, y) = saturate<D>(Σ_{i,j} k(i, j) · src(x + i - kw/2, y + j - kh/2)), D = s16 or u8;
// Constant border means 0. Requires is_small_integer_kernel(k), equal shapes, dst not src.
// Rows are split into fixed bands (same bytes at any thread count).
template <PixelType D>
void correlate_small_integer(ImageView<const u8> src, ImageView<D> dst, const Kernel& k,
                             Border border);

// One output row (integer_filter_hwy.cpp): rows[j] is the padded source row j (k.height rows,
// each starting kw/2 pixels left of column 0); taps lists (row, element offset, weight) of the
// nonzero weights; out[i] = saturate(Σ w · rows[row][i + offset]) for i in [0, n).
struct IntTap {
  int row;
  int offset;
  int weight;
};
void int_filter_row_simd(const u8* const* rows, s16* out, Index n, const IntTap* taps, int ntaps);
void int_filter_row_simd(const u8* const* rows, u8* out, Index n, const IntTap* taps, int ntaps);

}  // namespace vc::imgproc::detail
