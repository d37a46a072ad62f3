// SIMD row kernels of the point operations and fixed thresholds (point_kernels.hpp),
// compiled for every Highway target and chosen at run time. Each loop handles whole
// vectors and finishes the row with the scalar formula, so no load or store passes the
// end of the row. Results are those of the scalar references, bit for bit.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "point_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "point_kernels.hpp"

HWY_BEFORE_NAMESPACE();
namespace vc::imgproc::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// d[i] = one(i) for i in [0, n), by whole vectors vec(i) (elements i .. i + lanes - 1) and
// one(i) for the rest. stream: the vectors go out by streaming stores, which need an
// aligned address, so the elements before the first vector-aligned one are done by one().
template <class D, class T, class VecFn, class OneFn>
HWY_INLINE void WriteRow(D dt, T* d, Index n, bool stream, const VecFn& vec, const OneFn& one) {
  const Index lanes = Index(hn::Lanes(dt));
  Index i = 0;
  const auto addr = reinterpret_cast<std::uintptr_t>(d);
  if (stream && addr % sizeof(T) == 0) {
    const std::uintptr_t bytes = std::uintptr_t(lanes) * sizeof(T);
    const Index head = std::min(n, Index((bytes - addr % bytes) % bytes / sizeof(T)));
    for (; i < head; ++i) d[i] = one(i);
    for (; i + lanes <= n; i += lanes) hn::Stream(vec(i), dt, d + i);
  }
  for (; i + lanes <= n; i += lanes) hn::StoreU(vec(i), dt, d + i);
  for (; i < n; ++i) d[i] = one(i);
}

template <class T>
void NegateRow(const T* s, T* d, Index n, T full, bool stream) {
  const hn::ScalableTag<T> dt;
  const auto vfull = hn::Set(dt, full);
  WriteRow(
      dt, d, n, stream, [&](Index i) { return hn::Sub(vfull, hn::LoadU(dt, s + i)); },
      [&](Index i) { return T(full - s[i]); });
}
void NegateU8(const u8* s, u8* d, Index n, bool stream) {
  NegateRow<u8>(s, d, n, 255, stream);
}
void NegateU16(const u16* s, u16* d, Index n, bool stream) {
  NegateRow<u16>(s, d, n, 65535, stream);
}

// Four float vectors per u8 vector: the u8 lanes are promoted a quarter at a time.
void ScaleAddU8(const u8* s, u8* d, Index n, float gain, float bias) {
  const hn::ScalableTag<float> df;
  const hn::Rebind<int32_t, decltype(df)> di;
  const hn::Rebind<uint8_t, decltype(df)> du8;
  const Index lanes = Index(hn::Lanes(df));
  const auto vg = hn::Set(df, gain);
  const auto vb = hn::Set(df, bias);
  const auto lo = hn::Zero(df);
  const auto hi = hn::Set(df, 255.f);
  // When every gain·v + bias (v in 0..255) is within ±2^30, NearestInt is exact without the
  // clamp and DemoteTo's saturation is the clamp (the bounds are integers, so clamping before
  // or after rounding agrees): two instructions fewer per vector.
  const bool small = std::fabs(gain) * 255.f + std::fabs(bias) < 1073741824.f;
  auto one = [&](Index i) {
    auto v = hn::ConvertTo(df, hn::PromoteTo(di, hn::LoadU(du8, s + i)));
    v = hn::Add(hn::Mul(v, vg), vb);  // unfused, as the scalar formula
    if (!small) v = hn::Min(hn::Max(v, lo), hi);
    hn::StoreU(hn::DemoteTo(du8, hn::NearestInt(v)), du8, d + i);
  };
  Index i = 0;
  for (; i + 4 * lanes <= n; i += 4 * lanes) {
    one(i);
    one(i + lanes);
    one(i + 2 * lanes);
    one(i + 3 * lanes);
  }
  for (; i + lanes <= n; i += lanes) one(i);
  for (; i < n; ++i) d[i] = scale_add_u8_value(s[i], gain, bias);
}

template <class T>
T threshold_value(T v, T t, T mx, int mode) {
  const bool above = v > t;
  switch (mode) {
    case 0:
      return above ? mx : T(0);
    case 1:
      return above ? T(0) : mx;
    case 2:
      return above ? T(std::max<T>(t, T(0))) : v;
    case 3:
      return above ? v : T(0);
    default:
      return above ? T(0) : v;
  }
}

template <int kMode, class T>
void ThresholdLoop(const T* s, T* d, Index n, T t, T mx, bool stream) {
  const hn::ScalableTag<T> dt;
  const auto vt = hn::Set(dt, t);
  const auto vm = hn::Set(dt, mx);
  const auto vtrunc = hn::Set(dt, std::max<T>(t, T(0)));
  const auto vec = [&](Index i) {
    const auto v = hn::LoadU(dt, s + i);
    const auto above = hn::Gt(v, vt);
    if constexpr (kMode == 0)
      return hn::IfThenElseZero(above, vm);
    else if constexpr (kMode == 1)
      return hn::IfThenZeroElse(above, vm);
    else if constexpr (kMode == 2)
      return hn::IfThenElse(above, vtrunc, v);
    else if constexpr (kMode == 3)
      return hn::IfThenElseZero(above, v);
    else
      return hn::IfThenZeroElse(above, v);
  };
  WriteRow(dt, d, n, stream, vec, [&](Index i) { return threshold_value<T>(s[i], t, mx, kMode); });
}

template <class T>
void ThresholdRow(const T* s, T* d, Index n, T t, T mx, int mode, bool stream) {
  switch (mode) {
    case 0:
      return ThresholdLoop<0>(s, d, n, t, mx, stream);
    case 1:
      return ThresholdLoop<1>(s, d, n, t, mx, stream);
    case 2:
      return ThresholdLoop<2>(s, d, n, t, mx, stream);
    case 3:
      return ThresholdLoop<3>(s, d, n, t, mx, stream);
    default:
      return ThresholdLoop<4>(s, d, n, t, mx, stream);
  }
}
void ThresholdU8(const u8* s, u8* d, Index n, u8 t, u8 mx, int mode, bool stream) {
  ThresholdRow<u8>(s, d, n, t, mx, mode, stream);
}
void ThresholdU16(const u16* s, u16* d, Index n, u16 t, u16 mx, int mode, bool stream) {
  ThresholdRow<u16>(s, d, n, t, mx, mode, stream);
}
void ThresholdF32(const f32* s, f32* d, Index n, f32 t, f32 mx, int mode, bool stream) {
  ThresholdRow<f32>(s, d, n, t, mx, mode, stream);
}

// s - m > -delta in 16-bit lanes (the difference needs 9 bits); delta is clamped to
// ±256 first, which leaves every compare of a 9-bit difference unchanged.
void AdaptiveCompareU8(const u8* s, const u8* m, u8* d, Index n, int delta, bool binary, u8 on) {
  const hn::ScalableTag<int16_t> di;
  const hn::Rebind<uint8_t, decltype(di)> d8;
  const Index lanes = Index(hn::Lanes(di));
  const auto limit = hn::Set(di, int16_t(-std::clamp(delta, -256, 256)));
  const auto von = hn::Set(di, int16_t(on));
  Index i = 0;
  for (; i + lanes <= n; i += lanes) {
    const auto diff = hn::Sub(
        hn::BitCast(di, hn::PromoteTo(hn::RebindToUnsigned<decltype(di)>(), hn::LoadU(d8, s + i))),
        hn::BitCast(di, hn::PromoteTo(hn::RebindToUnsigned<decltype(di)>(), hn::LoadU(d8, m + i))));
    const auto above = hn::Gt(diff, limit);
    const auto r = binary ? hn::IfThenElseZero(above, von) : hn::IfThenZeroElse(above, von);
    hn::StoreU(hn::DemoteTo(d8, r), d8, d + i);
  }
  for (; i < n; ++i) d[i] = adaptive_compare_u8_value(s[i], m[i], delta, binary, on);
}

// Blocks of three vectors (3 × lanes elements, a multiple of 1..4 since lanes is a multiple
// of 4 on every SIMD target): element k of a block is channel k mod ch, as in the row. The
// vector minima and maxima run over all rows and are folded into channels once.
template <class T>
void MinMaxRows(const T* s, Index stride_bytes, Index rows, Index n, int ch, T* lo, T* hi) {
  auto row = [&](Index y) {
    return reinterpret_cast<const T*>(reinterpret_cast<const char*>(s) + y * stride_bytes);
  };
  Index vectors_end = 0;  // where each row's whole vectors end
#if HWY_TARGET != HWY_SCALAR
  const hn::ScalableTag<T> dt;
  const Index lanes = Index(hn::Lanes(dt));
  const Index blocks_end = n / (3 * lanes) * (3 * lanes);
  vectors_end = n / lanes * lanes;
  if (vectors_end > 0) {
    auto l0 = hn::Set(dt, hwy::LimitsMax<T>()), l1 = l0, l2 = l0;
    auto h0 = hn::Zero(dt), h1 = h0, h2 = h0;
    for (Index y = 0; y < rows; ++y) {
      const T* r = row(y);
      for (Index i = 0; i < blocks_end; i += 3 * lanes) {
        const auto a = hn::LoadU(dt, r + i), b = hn::LoadU(dt, r + i + lanes),
                   c = hn::LoadU(dt, r + i + 2 * lanes);
        l0 = hn::Min(l0, a), l1 = hn::Min(l1, b), l2 = hn::Min(l2, c);
        h0 = hn::Max(h0, a), h1 = hn::Max(h1, b), h2 = hn::Max(h2, c);
      }
      // Up to two more vectors: the first and second of a block.
      if (blocks_end < vectors_end) {
        const auto a = hn::LoadU(dt, r + blocks_end);
        l0 = hn::Min(l0, a), h0 = hn::Max(h0, a);
      }
      if (blocks_end + lanes < vectors_end) {
        const auto b = hn::LoadU(dt, r + blocks_end + lanes);
        l1 = hn::Min(l1, b), h1 = hn::Max(h1, b);
      }
    }
    HWY_ALIGN T l[3 * HWY_MAX_BYTES / sizeof(T)], h[3 * HWY_MAX_BYTES / sizeof(T)];
    hn::Store(l0, dt, l), hn::Store(l1, dt, l + lanes), hn::Store(l2, dt, l + 2 * lanes);
    hn::Store(h0, dt, h), hn::Store(h1, dt, h + lanes), hn::Store(h2, dt, h + 2 * lanes);
    for (Index k = 0; k < 3 * lanes; ++k) {
      const Index c = k % ch;
      lo[c] = std::min(lo[c], l[k]);
      hi[c] = std::max(hi[c], h[k]);
    }
  }
#endif
  // The rest of each row.
  const int c0 = int(vectors_end % ch);
  for (Index y = 0; y < rows; ++y) {
    const T* r = row(y);
    int c = c0;
    for (Index i = vectors_end; i < n; ++i) {
      lo[c] = std::min(lo[c], r[i]);
      hi[c] = std::max(hi[c], r[i]);
      if (++c == ch) c = 0;
    }
  }
}
void MinMaxU8(const u8* s, Index stride_bytes, Index rows, Index n, int ch, u8* lo, u8* hi) {
  MinMaxRows<u8>(s, stride_bytes, rows, n, ch, lo, hi);
}
void MinMaxU16(const u16* s, Index stride_bytes, Index rows, Index n, int ch, u16* lo, u16* hi) {
  MinMaxRows<u16>(s, stride_bytes, rows, n, ch, lo, hi);
}

}  // namespace vc::imgproc::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::imgproc::detail {
HWY_EXPORT(NegateU8);
HWY_EXPORT(NegateU16);
HWY_EXPORT(ScaleAddU8);
HWY_EXPORT(ThresholdU8);
HWY_EXPORT(ThresholdU16);
HWY_EXPORT(ThresholdF32);
HWY_EXPORT(AdaptiveCompareU8);
HWY_EXPORT(MinMaxU8);
HWY_EXPORT(MinMaxU16);

u8 scale_add_u8_value(u8 v, float gain, float bias) {
  float t = float(v) * gain;
  t = t + bias;
  t = std::min(std::max(t, 0.f), 255.f);
  return u8(std::nearbyint(t));  // the default rounding mode: to nearest, ties to even
}

void negate_u8_row(const u8* s, u8* d, Index n, bool stream) {
  HWY_DYNAMIC_DISPATCH(NegateU8)(s, d, n, stream);
}
void negate_u16_row(const u16* s, u16* d, Index n, bool stream) {
  HWY_DYNAMIC_DISPATCH(NegateU16)(s, d, n, stream);
}
void scale_add_u8_row(const u8* s, u8* d, Index n, float gain, float bias) {
  HWY_DYNAMIC_DISPATCH(ScaleAddU8)(s, d, n, gain, bias);
}
void threshold_u8_row(const u8* s, u8* d, Index n, u8 t, u8 mx, int mode, bool stream) {
  HWY_DYNAMIC_DISPATCH(ThresholdU8)(s, d, n, t, mx, mode, stream);
}
void threshold_u16_row(const u16* s, u16* d, Index n, u16 t, u16 mx, int mode, bool stream) {
  HWY_DYNAMIC_DISPATCH(ThresholdU16)(s, d, n, t, mx, mode, stream);
}
void threshold_f32_row(const f32* s, f32* d, Index n, f32 t, f32 mx, int mode, bool stream) {
  HWY_DYNAMIC_DISPATCH(ThresholdF32)(s, d, n, t, mx, mode, stream);
}
void min_max_rows(const u8* s, Index stride_bytes, Index rows, Index n, int ch, u8* lo, u8* hi) {
  HWY_DYNAMIC_DISPATCH(MinMaxU8)(s, stride_bytes, rows, n, ch, lo, hi);
}
void min_max_rows(const u16* s, Index stride_bytes, Index rows, Index n, int ch, u16* lo, u16* hi) {
  HWY_DYNAMIC_DISPATCH(MinMaxU16)(s, stride_bytes, rows, n, ch, lo, hi);
}
void adaptive_compare_u8_row(const u8* s, const u8* m, u8* d, Index n, int delta, bool binary,
                             u8 on) {
  HWY_DYNAMIC_DISPATCH(AdaptiveCompareU8)(s, m, d, n, delta, binary, on);
}
}  // namespace vc::imgproc::detail
#endif
