#pragma once
// Row kernel of the grey bilateral filter's fast path (bilateral_hwy.cpp). Same float
// operations in the same order as the reference (bilateral.cpp), unfused, so equal bytes.
#include "vc/core/pixel.hpp"

namespace vc::imgproc::detail {

// centre points at pixel 0 of the output row inside a bordered copy of the image; tap k is
// the pixel at element offset offsets[k] from the centre, with spatial weight space_w[k].
// For x in [0, n):  w_k = space_w[k] · colour_w[|p_k - p|],
//   out[x] = saturate<u8>( (Σ_k p_k · w_k) / (Σ_k w_k) ), the sums taken in tap order.
void bilateral_row_grey_simd(const u8* centre, u8* out, Index n, const Index* offsets,
                             const float* space_w, int ntaps, const float* colour_w);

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

// Three channels from three bordered planes (same layout, so one offset per tap serves all
// three): centre[c] points at pixel 0 of the row in plane c; out is interleaved RGB.
// For x in [0, n):  Δ_k = Σ_c |p_kc - p_c|,  w_k = space_w[k] · colour_w[Δ_k],
//   out[3x + c] = saturate<u8>( (Σ_k p_kc · w_k) / (Σ_k w_k) ), the sums taken in tap order.
void bilateral_row_rgb_simd(const u8* const* centre, u8* out, Index n, const Index* offsets,
                            const float* space_w, int ntaps, const float* colour_w);

}  // namespace vc::imgproc::detail
