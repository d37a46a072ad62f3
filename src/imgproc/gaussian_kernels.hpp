#pragma once
// Fixed-point Gaussian row/column kernels (Q8 weights) for u8: scalar references and SIMD
// (gaussian_hwy.cpp). Integer arithmetic, so both give the same bytes by construction.
#include "vc/core/pixel.hpp"

namespace vc::imgproc::detail {

// out[i] = Σ_t q[t] · pad[i + t·step]   (≤ 256 · 255, fits u16)
inline void q8_row_reference(const u16* pad, u16* out, Index n, Index step, const u16* q,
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

void q8_row_simd(const u16* pad, u16* out, Index n, Index step, const u16* q, Index taps);
void q8_col_simd(const u16* const* rows, u8* out, Index n, const u16* q, Index taps);

}  // namespace vc::imgproc::detail
