#pragma once
// Kernels of the bilateral filter's fast paths (bilateral_hwy.cpp), grey and RGB. Same float
// operations in the same order as the reference (bilateral.cpp), unfused, so equal bytes.
#include "vc/core/pixel.hpp"

namespace vc::imgproc::detail {

// The per-tap row kernel. centre[c] points at pixel 0 of the output row in bordered plane c
// (channels = 1 or 3 planes of one layout, so one element offset per tap serves all); tap k
// is the pixel at offsets[k] from the centre, with spatial weight space_w[k]. For x in [0, n):
//   Δ_k = Σ_c |p_kc − p_c|,  w_k = space_w[k] · colour_w[Δ_k],
//   out[C·x + c] = saturate<u8>( (Σ_k p_kc · w_k) / (Σ_k w_k) ), the sums taken in tap order;
// out is interleaved.
void bilateral_row_simd(const u8* const* centre, int channels, u8* out, Index n,
                        const Index* offsets, const float* space_w, int ntaps,
                        const float* colour_w);

// One or three channels, a block of `rows` rows × n pixels, computing each pair's weight once:
// the weight of the pair (p, p + o) is the same float for pixel p's tap o and pixel p + o's
// tap −o (equal spatial weights, equal Δ). The taps must be point-symmetric in order (tap
// ntaps−1−k is −tap k, the centre in the middle), as the disc in row-major order is. Each
// row's weights for its forward taps (those after the centre) are computed for pixels
// [−r, n + r) and kept for r + 1 rows in `work` (bilateral_block_work_floats floats); then each
// output sums all its taps in tap order, reading the backward weights from the rows above —
// the same floats in the same order as the reference. centre[c] points at the block's pixel
// (0, 0) in bordered plane c (channels = 1 or 3 planes of one layout, at least 2r columns and
// r rows of border on every side); out is interleaved. ntaps ≤ kBilateralBlockMaxTaps.
inline constexpr int kBilateralBlockMaxTaps = 1024;
Index bilateral_block_work_floats(Index n, int radius, int ntaps);
void bilateral_block_simd(const u8* const* centre, int channels, Index stride, u8* out,
                          Index out_stride, Index n, Index rows, int radius, const Index* dx,
                          const Index* dy, const float* space_w, int ntaps, const float* colour_w,
                          float* work);

}  // namespace vc::imgproc::detail
