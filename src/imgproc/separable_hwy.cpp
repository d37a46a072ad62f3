// SIMD row and column passes of the separable engine (Highway dynamic dispatch). Same float
// operations in the same order as fir_row_reference / fir_col_reference.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "separable_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <limits>
#include <type_traits>

#include "separable_kernels.hpp"

HWY_BEFORE_NAMESPACE();
namespace vc::imgproc::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void FirRow(const float* HWY_RESTRICT pad, float* HWY_RESTRICT out, Index n, Index step,
            const float* k, Index taps) {
  const hn::ScalableTag<float> df;
  const Index L = Index(hn::Lanes(df));
  Index i = 0;
  // Two vectors at a time: independent accumulators hide the add latency.
  for (; i + 2 * L <= n; i += 2 * L) {
    auto k0 = hn::Set(df, k[0]);
    auto a0 = hn::Mul(k0, hn::LoadU(df, pad + i));
    auto a1 = hn::Mul(k0, hn::LoadU(df, pad + i + L));
    for (Index t = 1; t < taps; ++t) {
      const auto kt = hn::Set(df, k[t]);
      const float* p = pad + i + t * step;
      a0 = hn::Add(a0, hn::Mul(kt, hn::LoadU(df, p)));
      a1 = hn::Add(a1, hn::Mul(kt, hn::LoadU(df, p + L)));
    }
    hn::StoreU(a0, df, out + i);
    hn::StoreU(a1, df, out + i + L);
  }
  for (; i < n; ++i) {
    float acc = k[0] * pad[i];
    for (Index t = 1; t < taps; ++t) acc = acc + k[t] * pad[i + t * step];
    out[i] = acc;
  }
}

void FirRowAcc(const float* HWY_RESTRICT pad, float* HWY_RESTRICT acc, Index n, Index step,
               const float* k, Index taps) {
  const hn::ScalableTag<float> df;
  const Index L = Index(hn::Lanes(df));
  Index i = 0;
  for (; i + 2 * L <= n; i += 2 * L) {
    auto a0 = hn::LoadU(df, acc + i);
    auto a1 = hn::LoadU(df, acc + i + L);
    for (Index t = 0; t < taps; ++t) {
      const auto kt = hn::Set(df, k[t]);
      const float* p = pad + i + t * step;
      a0 = hn::Add(a0, hn::Mul(kt, hn::LoadU(df, p)));
      a1 = hn::Add(a1, hn::Mul(kt, hn::LoadU(df, p + L)));
    }
    hn::StoreU(a0, df, acc + i);
    hn::StoreU(a1, df, acc + i + L);
  }
  for (; i < n; ++i) {
    float a = acc[i];
    for (Index t = 0; t < taps; ++t) a = a + k[t] * pad[i + t * step];
    acc[i] = a;
  }
}

template <class DF>
HWY_INLINE hn::Vec<DF> ColSum(DF df, const float* const* rows, Index i, const float* k, Index taps,
                              float delta) {
  auto acc = hn::Mul(hn::Set(df, k[0]), hn::LoadU(df, rows[0] + i));
  for (Index t = 1; t < taps; ++t)
    acc = hn::Add(acc, hn::Mul(hn::Set(df, k[t]), hn::LoadU(df, rows[t] + i)));
  return hn::Add(acc, hn::Set(df, delta));
}

// Clamp to [lo, hi] (NaN -> 0, as saturate<>) and round to nearest-even int32.
template <class DF>
HWY_INLINE hn::Vec<hn::Rebind<int32_t, DF>> ToInt(DF df, hn::Vec<DF> v, float lo, float hi) {
  const auto is_nan = hn::Ne(v, v);
  v = hn::Min(hn::Max(v, hn::Set(df, lo)), hn::Set(df, hi));
  v = hn::IfThenZeroElse(is_nan, v);
  return hn::NearestInt(v);
}

template <class T>
void FirColInt(const float* const* rows, T* HWY_RESTRICT out, Index n, const float* k, Index taps,
               float delta, float lo, float hi) {
  const hn::ScalableTag<float> df;
  const hn::Rebind<T, decltype(df)> dt;
  const Index L = Index(hn::Lanes(df));
  Index i = 0;
  for (; i + L <= n; i += L)
    hn::StoreU(hn::DemoteTo(dt, ToInt(df, ColSum(df, rows, i, k, taps, delta), lo, hi)), dt,
               out + i);
  for (; i < n; ++i) {
    float acc = k[0] * rows[0][i];
    for (Index t = 1; t < taps; ++t) acc = acc + k[t] * rows[t][i];
    out[i] = saturate<T>(acc + delta);
  }
}

// The direct 2D filter fused: acc = Σ_j Σ_t k[j·kw + t] · rows[j][i + t·step] added one tap
// at a time from 0 (rows outer, taps inner, as the reference), then scale · acc + delta.
template <class DF>
HWY_INLINE hn::Vec<DF> Sum2D(DF df, const float* const* rows, Index i, Index step, const float* k,
                             Index kw, Index kh, float scale, float delta) {
  auto acc = hn::Zero(df);
  for (Index j = 0; j < kh; ++j)
    for (Index t = 0; t < kw; ++t)
      acc =
          hn::Add(acc, hn::Mul(hn::Set(df, k[j * kw + t]), hn::LoadU(df, rows[j] + i + t * step)));
  return hn::Add(hn::Mul(hn::Set(df, scale), acc), hn::Set(df, delta));
}

// Square K × K (3, 5, 7) with the weights broadcast once per row and the taps unrolled
// (same order as Sum2D).
template <int K, class DF>
HWY_INLINE hn::Vec<DF> SumK(DF df, const float* const* rows, Index i, Index step,
                            const hn::Vec<DF>* w, float scale, float delta) {
  auto acc = hn::Zero(df);
  for (int j = 0; j < K; ++j)
    for (int t = 0; t < K; ++t)
      acc = hn::Add(acc, hn::Mul(w[j * K + t], hn::LoadU(df, rows[j] + i + t * step)));
  return hn::Add(hn::Mul(hn::Set(df, scale), acc), hn::Set(df, delta));
}

template <int K, class T, class DF, class DT>
HWY_INLINE Index Fir2DK(DF df, DT dt, const float* const* rows, T* HWY_RESTRICT out, Index n,
                        Index step, const float* k, float scale, float delta) {
  const Index L = Index(hn::Lanes(df));
  hn::Vec<DF> w[K * K];
  for (int t = 0; t < K * K; ++t) w[t] = hn::Set(df, k[t]);
  Index i = 0;
  for (; i + L <= n; i += L) {
    const auto v = SumK<K>(df, rows, i, step, w, scale, delta);
    if constexpr (std::is_same_v<T, float>) {
      hn::StoreU(v, df, out + i);
    } else {
      const float lo = float(std::numeric_limits<T>::lowest());
      const float hi = float(std::numeric_limits<T>::max());
      hn::StoreU(hn::DemoteTo(dt, ToInt(df, v, lo, hi)), dt, out + i);
    }
  }
  return i;
}

template <class T>
void Fir2D(const float* const* rows, T* HWY_RESTRICT out, Index n, Index step, const float* k,
           Index kw, Index kh, float scale, float delta) {
  const hn::ScalableTag<float> df;
  const hn::Rebind<T, decltype(df)> dt;
  const Index L = Index(hn::Lanes(df));
  Index i = 0;
  if (kw == kh && kw == 3) i = Fir2DK<3>(df, dt, rows, out, n, step, k, scale, delta);
  if (kw == kh && kw == 5) i = Fir2DK<5>(df, dt, rows, out, n, step, k, scale, delta);
  if (kw == kh && kw == 7) i = Fir2DK<7>(df, dt, rows, out, n, step, k, scale, delta);
  for (; i + L <= n; i += L) {
    const auto v = Sum2D(df, rows, i, step, k, kw, kh, scale, delta);
    if constexpr (std::is_same_v<T, float>) {
      hn::StoreU(v, df, out + i);
    } else {
      const float lo = float(std::numeric_limits<T>::lowest());
      const float hi = float(std::numeric_limits<T>::max());
      hn::StoreU(hn::DemoteTo(dt, ToInt(df, v, lo, hi)), dt, out + i);
    }
  }
  for (; i < n; ++i) {
    float acc = 0;
    for (Index j = 0; j < kh; ++j)
      for (Index t = 0; t < kw; ++t) acc = acc + k[j * kw + t] * rows[j][i + t * step];
    out[i] = saturate<T>(scale * acc + delta);
  }
}

void Fir2DU8(const float* const* r, u8* o, Index n, Index s, const float* k, Index kw, Index kh,
             float sc, float d) {
  Fir2D<uint8_t>(r, o, n, s, k, kw, kh, sc, d);
}
void Fir2DS16(const float* const* r, s16* o, Index n, Index s, const float* k, Index kw, Index kh,
              float sc, float d) {
  Fir2D<int16_t>(r, o, n, s, k, kw, kh, sc, d);
}
void Fir2DU16(const float* const* r, u16* o, Index n, Index s, const float* k, Index kw, Index kh,
              float sc, float d) {
  Fir2D<uint16_t>(r, o, n, s, k, kw, kh, sc, d);
}
void Fir2DF32(const float* const* r, f32* o, Index n, Index s, const float* k, Index kw, Index kh,
              float sc, float d) {
  Fir2D<float>(r, o, n, s, k, kw, kh, sc, d);
}

void FirColU8(const float* const* rows, u8* out, Index n, const float* k, Index taps, float delta) {
  FirColInt<uint8_t>(rows, out, n, k, taps, delta, 0.f, 255.f);
}
void FirColS16(const float* const* rows, s16* out, Index n, const float* k, Index taps,
               float delta) {
  FirColInt<int16_t>(rows, out, n, k, taps, delta, -32768.f, 32767.f);
}
void FirColU16(const float* const* rows, u16* out, Index n, const float* k, Index taps,
               float delta) {
  FirColInt<uint16_t>(rows, out, n, k, taps, delta, 0.f, 65535.f);
}
void FirColF32(const float* const* rows, f32* HWY_RESTRICT out, Index n, const float* k, Index taps,
               float delta) {
  const hn::ScalableTag<float> df;
  const Index L = Index(hn::Lanes(df));
  Index i = 0;
  for (; i + L <= n; i += L) hn::StoreU(ColSum(df, rows, i, k, taps, delta), df, out + i);
  for (; i < n; ++i) {
    float acc = k[0] * rows[0][i];
    for (Index t = 1; t < taps; ++t) acc = acc + k[t] * rows[t][i];
    out[i] = acc + delta;
  }
}

void U8ToF32(const u8* HWY_RESTRICT src, float* HWY_RESTRICT dst, Index n) {
  const hn::ScalableTag<float> df;
  const hn::Rebind<int32_t, decltype(df)> di;
  const hn::Rebind<uint8_t, decltype(df)> du8;
  const Index L = Index(hn::Lanes(df));
  Index i = 0;
  for (; i + L <= n; i += L)
    hn::StoreU(hn::ConvertTo(df, hn::PromoteTo(di, hn::LoadU(du8, src + i))), df, dst + i);
  for (; i < n; ++i) dst[i] = float(src[i]);
}

}  // namespace vc::imgproc::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::imgproc::detail {
HWY_EXPORT(FirRow);
HWY_EXPORT(FirRowAcc);
HWY_EXPORT(FirColU8);
HWY_EXPORT(FirColS16);
HWY_EXPORT(FirColU16);
HWY_EXPORT(FirColF32);
HWY_EXPORT(U8ToF32);

void fir_row_simd(const float* pad, float* out, Index n, Index step, const float* k, Index taps) {
  HWY_DYNAMIC_DISPATCH(FirRow)(pad, out, n, step, k, taps);
}
void fir_row_acc_simd(const float* pad, float* acc, Index n, Index step, const float* k,
                      Index taps) {
  HWY_DYNAMIC_DISPATCH(FirRowAcc)(pad, acc, n, step, k, taps);
}
void fir_col_simd(const float* const* rows, u8* out, Index n, const float* k, Index taps,
                  float delta) {
  HWY_DYNAMIC_DISPATCH(FirColU8)(rows, out, n, k, taps, delta);
}
void fir_col_simd(const float* const* rows, s16* out, Index n, const float* k, Index taps,
                  float delta) {
  HWY_DYNAMIC_DISPATCH(FirColS16)(rows, out, n, k, taps, delta);
}
void fir_col_simd(const float* const* rows, u16* out, Index n, const float* k, Index taps,
                  float delta) {
  HWY_DYNAMIC_DISPATCH(FirColU16)(rows, out, n, k, taps, delta);
}
void fir_col_simd(const float* const* rows, f32* out, Index n, const float* k, Index taps,
                  float delta) {
  HWY_DYNAMIC_DISPATCH(FirColF32)(rows, out, n, k, taps, delta);
}
HWY_EXPORT(Fir2DU8);
HWY_EXPORT(Fir2DS16);
HWY_EXPORT(Fir2DU16);
HWY_EXPORT(Fir2DF32);
void fir2d_simd(const float* const* r, u8* o, Index n, Index s, const float* k, Index kw, Index kh,
                float sc, float d) {
  HWY_DYNAMIC_DISPATCH(Fir2DU8)(r, o, n, s, k, kw, kh, sc, d);
}
void fir2d_simd(const float* const* r, s16* o, Index n, Index s, const float* k, Index kw, Index kh,
                float sc, float d) {
  HWY_DYNAMIC_DISPATCH(Fir2DS16)(r, o, n, s, k, kw, kh, sc, d);
}
void fir2d_simd(const float* const* r, u16* o, Index n, Index s, const float* k, Index kw, Index kh,
                float sc, float d) {
  HWY_DYNAMIC_DISPATCH(Fir2DU16)(r, o, n, s, k, kw, kh, sc, d);
}
void fir2d_simd(const float* const* r, f32* o, Index n, Index s, const float* k, Index kw, Index kh,
                float sc, float d) {
  HWY_DYNAMIC_DISPATCH(Fir2DF32)(r, o, n, s, k, kw, kh, sc, d);
}
void u8_to_f32_simd(const u8* src, float* dst, Index n) {
  HWY_DYNAMIC_DISPATCH(U8ToF32)(src, dst, n);
}
}  // namespace vc::imgproc::detail
#endif
