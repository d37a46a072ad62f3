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

// Three channels from three bordered planes (same layout, so one offset per tap serves all
// three): centre[c] points at pixel 0 of the row in plane c; out is interleaved RGB.
// For x in [0, n):  Δ_k = Σ_c |p_kc - p_c|,  w_k = space_w[k] · colour_w[Δ_k],
//   out[3x + c] = saturate<u8>( (Σ_k p_kc · w_k) / (Σ_k w_k) ), the sums taken in tap order.
void bilateral_row_rgb_simd(const u8* const* centre, u8* out, Index n, const Index* offsets,
                            const float* space_w, int ntaps, const float* colour_w);

}  // namespace vc::imgproc::detail
