#pragma once
// Row kernels of match_template (scalar references and SIMD in template_match_hwy.cpp):
// for n output positions x, with rows[j] the image row y + j starting at column 0,
//   ccorr: out[x] = Σ_j Σ_i t[j·tw + i] · rows[j][x + i]
//   sad:   out[x] = Σ_j Σ_i |t[j·tw + i] - rows[j][x + i]|
// u8: exact in int32 (the caller keeps tw·th·255² < 2^31); f32: float sums, j then i order.
#include <cstdint>
#include <cstdlib>

#include "vc/core/pixel.hpp"

namespace vc::imgproc::detail {

template <class T, class A>
inline void ccorr_rows_reference(const T* const* rows, const T* t, Index tw, Index th, Index n,
                                 A* out) {
  for (Index x = 0; x < n; ++x) out[x] = 0;
  for (Index j = 0; j < th; ++j)
    for (Index i = 0; i < tw; ++i) {
      const A w = A(t[j * tw + i]);
      const T* r = rows[j] + i;
      for (Index x = 0; x < n; ++x) out[x] = out[x] + w * A(r[x]);
    }
}

template <class T, class A>
inline void sad_rows_reference(const T* const* rows, const T* t, Index tw, Index th, Index n,
                               A* out) {
  for (Index x = 0; x < n; ++x) out[x] = 0;
  for (Index j = 0; j < th; ++j)
    for (Index i = 0; i < tw; ++i) {
      const A w = A(t[j * tw + i]);
      const T* r = rows[j] + i;
      for (Index x = 0; x < n; ++x) out[x] = out[x] + std::abs(A(r[x]) - w);
    }
}

void ccorr_rows_simd(const u8* const* rows, const u8* t, Index tw, Index th, Index n,
                     std::int32_t* out);
// The u8 ccorr with two template columns per multiply (16-bit pairs multiplied and added into
// 32 bits, exact): prows[j] is image row y + j as pixel pairs, prows[j][2x] = I(x),
// prows[j][2x + 1] = I(x + 1) (0 past the row's end); tpairs[j·npairs + p] packs template
// weights 2p (low 16 bits) and 2p + 1 (high 16 bits, 0 past tw). out[x] as ccorr_rows.
void ccorr_pairs_simd(const std::int16_t* const* prows, const std::int32_t* tpairs, Index npairs,
                      Index th, Index n, std::int32_t* out);
void ccorr_rows_simd(const f32* const* rows, const f32* t, Index tw, Index th, Index n, f32* out);
void sad_rows_simd(const u8* const* rows, const u8* t, Index tw, Index th, Index n,
                   std::int32_t* out);
void sad_rows_simd(const f32* const* rows, const f32* t, Index tw, Index th, Index n, f32* out);

}  // namespace vc::imgproc::detail
