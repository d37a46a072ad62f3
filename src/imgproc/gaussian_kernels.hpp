#pragma once
// Fixed-point Gaussian row/column kernels (Q8 weights) for u8: scalar references and SIMD
// (gaussian_hwy.cpp). Integer arithmetic, so both give the same bytes by construction.
#include "vc/core/pixel.hpp"

namespace vc::imgproc::detail {

// out[i] = Σ_t q[t] · pad[i + t·step]   (≤ 256 · 255, fits u16); pad u16 or u8.
template <class P>
inline void q8_row_reference(const P* pad, u16* out, Index n, Index step, const u16* q,
                             Index taps) {
  for (Index i = 0; i < n; ++i) {
    unsigned acc = 0;
    for (Index t = 0; t < taps; ++t) acc += unsigned(q[t]) * pad[i + t * step];
    out[i] = u16(acc);
  }
}
// out[i] = (Σ_t q[t] · rows[t][i] + 2^15) >> 16
inline void q8_col_reference(const u16* const* rows, u8* out, Index n, const u16* q, Index taps) {
  for (Index i = 0; i < n; ++i) {
    std::uint32_t acc = 0;
    for (Index t = 0; t < taps; ++t) acc += std::uint32_t(q[t]) * rows[t][i];
    out[i] = u8((acc + (1u << 15)) >> 16);
  }
}

// The column pass in 16-bit lanes, for kernels whose Q8 weights share 2^s (s = sx + sy ≥ 8,
// ≤ 15; the binomial 3 × 3 and 5 × 5 have s = 12 and 8): with q' = q >> sy and rows filtered by
// qx >> sx, Σ q·v = 2^s · T where T = Σ q'[t] · rows[t][i] ≤ 255 · 2^(16−s) fits u16, and
//   out[i] = (2^s · T + 2^15) >> 16 = (T + 2^(shift−1)) >> shift,   shift = 16 − s,
// exactly q8_col_reference's result on the unscaled rows and weights.
inline void q8_col16_reference(const u16* const* rows, u8* out, Index n, const u16* q, Index taps,
                               int shift) {
  for (Index i = 0; i < n; ++i) {
    unsigned acc = 0;
    for (Index t = 0; t < taps; ++t) acc += unsigned(q[t]) * rows[t][i];
    out[i] = u8((acc + (1u << (shift - 1))) >> shift);
  }
}

// q8_row_reference on a u8 padded row (the same sums; the row is widened as it is read).
void q8_row_u8_simd(const u8* pad, u16* out, Index n, Index step, const u16* q, Index taps);
void q8_col16_simd(const u16* const* rows, u8* out, Index n, const u16* q, Index taps, int shift);
void q8_col_simd(const u16* const* rows, u8* out, Index n, const u16* q, Index taps);

}  // namespace vc::imgproc::detail
