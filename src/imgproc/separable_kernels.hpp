#pragma once
// Row and column kernels of the separable engine: the scalar references (inline, they read like
// the sums they compute) and the Highway SIMD versions (separable_hwy.cpp). The SIMD versions
// do the same float operations in the same order (multiply, then add: no fused multiply-add),
// so they give the same bits.

#include <cmath>

#include "vc/core/pixel.hpp"
#include "vc/core/saturate.hpp"

namespace vc::imgproc::detail {

// out[i] = Σ_t k[t] · pad[i + t · step], t = 0..taps-1, accumulated from t = 0 up.
inline void fir_row_reference(const float* pad, float* out, Index n, Index step, const float* k,
                              Index taps) {
  for (Index i = 0; i < n; ++i) out[i] = k[0] * pad[i];
  for (Index t = 1; t < taps; ++t)
    for (Index i = 0; i < n; ++i) out[i] = out[i] + k[t] * pad[i + t * step];
}

// out[i] = saturate<D>(Σ_t k[t] · rows[t][i] + delta).
template <class D>
inline void fir_col_reference(const float* const* rows, D* out, Index n, const float* k, Index taps,
                              float delta) {
  for (Index i = 0; i < n; ++i) {
    float acc = k[0] * rows[0][i];
    for (Index t = 1; t < taps; ++t) acc = acc + k[t] * rows[t][i];
    out[i] = saturate<D>(acc + delta);
  }
}

// acc[i] = acc[i] + Σ_t k[t] · pad[i + t · step], taps added one by one from t = 0 (the direct
// 2D filter: one call per kernel row).
inline void fir_row_acc_reference(const float* pad, float* acc, Index n, Index step, const float* k,
                                  Index taps) {
  for (Index t = 0; t < taps; ++t)
    for (Index i = 0; i < n; ++i) acc[i] = acc[i] + k[t] * pad[i + t * step];
}

void fir_row_acc_simd(const float* pad, float* acc, Index n, Index step, const float* k,
                      Index taps);
void fir_row_simd(const float* pad, float* out, Index n, Index step, const float* k, Index taps);
void fir_col_simd(const float* const* rows, u8* out, Index n, const float* k, Index taps,
                  float delta);
void fir_col_simd(const float* const* rows, s16* out, Index n, const float* k, Index taps,
                  float delta);
void fir_col_simd(const float* const* rows, u16* out, Index n, const float* k, Index taps,
                  float delta);
void fir_col_simd(const float* const* rows, f32* out, Index n, const float* k, Index taps,
                  float delta);
// The direct 2D filter in one pass (kernels up to 7 × 7): rows[j] is padded row j,
// out[i] = saturate<D>(scale · acc + delta), acc = 0 + k[0]·rows[0][i] + k[1]·rows[0][i + step]
// + … (kernel rows outer, taps inner, one tap at a time: the reference's order).
void fir2d_simd(const float* const* rows, u8* out, Index n, Index step, const float* k, Index kw,
                Index kh, float scale, float delta);
void fir2d_simd(const float* const* rows, s16* out, Index n, Index step, const float* k, Index kw,
                Index kh, float scale, float delta);
void fir2d_simd(const float* const* rows, u16* out, Index n, Index step, const float* k, Index kw,
                Index kh, float scale, float delta);
void fir2d_simd(const float* const* rows, f32* out, Index n, Index step, const float* k, Index kw,
                Index kh, float scale, float delta);
// u8 -> f32 element conversion.
void u8_to_f32_simd(const u8* src, float* dst, Index n);

}  // namespace vc::imgproc::detail
