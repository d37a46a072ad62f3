// Element-wise min / max of rows (morph_rows.hpp), one Highway kernel per type and operation.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "morphology/morph_rows_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>
#include <cstdint>
#include <type_traits>

#include "morphology/morph_rows.hpp"

HWY_BEFORE_NAMESPACE();
namespace vc::imgproc::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <class T, bool kMax>
HWY_INLINE void Extreme2(const T* a, const T* b, T* out, Index n) {
  const hn::ScalableTag<T> d;
  const Index L = Index(hn::Lanes(d));
  Index i = 0;
  for (; i + L <= n; i += L) {
    const auto va = hn::LoadU(d, a + i), vb = hn::LoadU(d, b + i);
    hn::StoreU(kMax ? hn::Max(va, vb) : hn::Min(va, vb), d, out + i);
  }
  for (; i < n; ++i) out[i] = kMax ? std::max(a[i], b[i]) : std::min(a[i], b[i]);
}

template <class T, bool kMax>
HWY_INLINE void Extreme3(const T* a, const T* b, const T* c, T* out, Index n) {
  const hn::ScalableTag<T> d;
  const Index L = Index(hn::Lanes(d));
  Index i = 0;
  for (; i + L <= n; i += L) {
    const auto va = hn::LoadU(d, a + i), vb = hn::LoadU(d, b + i), vc = hn::LoadU(d, c + i);
    hn::StoreU(kMax ? hn::Max(hn::Max(va, vb), vc) : hn::Min(hn::Min(va, vb), vc), d, out + i);
  }
  for (; i < n; ++i)
    out[i] = kMax ? std::max(std::max(a[i], b[i]), c[i]) : std::min(std::min(a[i], b[i]), c[i]);
}

// Two output rows of a 3 × 3 window from four padded source rows: the middle two rows' extreme
// is shared (o0 from p0..p2, o1 from p1..p3, each over the offsets 0, step, 2·step).
// With stream, outputs whose rows are vector-aligned are written with non-temporal stores
// (large images: the output is not read again soon, and the stores skip reading its lines).
template <class T, bool kMax>
HWY_INLINE void Extreme3x3Pair(const T* p0, const T* p1, const T* p2, const T* p3, T* o0, T* o1,
                               Index n, Index step, bool stream) {
  const hn::ScalableTag<T> d;
  const Index L = Index(hn::Lanes(d));
  auto ext = [](auto a, auto b) { return kMax ? hn::Max(a, b) : hn::Min(a, b); };
  auto sext = [](T a, T b) { return kMax ? std::max(a, b) : std::min(a, b); };
  const std::uintptr_t align = std::uintptr_t(L) * sizeof(T) - 1;
  stream = stream && !(reinterpret_cast<std::uintptr_t>(o0) & align) &&
           !(reinterpret_cast<std::uintptr_t>(o1) & align);
  Index i = 0;
  for (; i + L <= n; i += L) {
    auto m = ext(hn::LoadU(d, p1 + i), hn::LoadU(d, p2 + i));
    auto a0 = ext(m, hn::LoadU(d, p0 + i)), a1 = ext(m, hn::LoadU(d, p3 + i));
    for (Index o = step; o <= 2 * step; o += step) {
      m = ext(hn::LoadU(d, p1 + i + o), hn::LoadU(d, p2 + i + o));
      a0 = ext(a0, ext(m, hn::LoadU(d, p0 + i + o)));
      a1 = ext(a1, ext(m, hn::LoadU(d, p3 + i + o)));
    }
    if (stream) {
      hn::Stream(a0, d, o0 + i);
      hn::Stream(a1, d, o1 + i);
    } else {
      hn::StoreU(a0, d, o0 + i);
      hn::StoreU(a1, d, o1 + i);
    }
  }
  for (; i < n; ++i) {
    T a0 = p0[i], a1 = p3[i];
    for (Index o = 0; o <= 2 * step; o += step) {
      const T m = sext(p1[i + o], p2[i + o]);
      a0 = sext(a0, sext(m, p0[i + o]));
      a1 = sext(a1, sext(m, p3[i + o]));
    }
    o0[i] = a0;
    o1[i] = a1;
  }
}

#define VC_MORPH_KERNELS(T, N)                                                             \
  void Min2##N(const T* a, const T* b, T* o, Index n) {                                    \
    Extreme2<T, false>(a, b, o, n);                                                        \
  }                                                                                        \
  void Max2##N(const T* a, const T* b, T* o, Index n) {                                    \
    Extreme2<T, true>(a, b, o, n);                                                         \
  }                                                                                        \
  void Min3##N(const T* a, const T* b, const T* c, T* o, Index n) {                        \
    Extreme3<T, false>(a, b, c, o, n);                                                     \
  }                                                                                        \
  void Max3##N(const T* a, const T* b, const T* c, T* o, Index n) {                        \
    Extreme3<T, true>(a, b, c, o, n);                                                      \
  }                                                                                        \
  void Min33##N(const T* p0, const T* p1, const T* p2, const T* p3, T* o0, T* o1, Index n, \
                Index s, bool st) {                                                        \
    Extreme3x3Pair<T, false>(p0, p1, p2, p3, o0, o1, n, s, st);                            \
  }                                                                                        \
  void Max33##N(const T* p0, const T* p1, const T* p2, const T* p3, T* o0, T* o1, Index n, \
                Index s, bool st) {                                                        \
    Extreme3x3Pair<T, true>(p0, p1, p2, p3, o0, o1, n, s, st);                             \
  }
VC_MORPH_KERNELS(std::uint8_t, U8)
VC_MORPH_KERNELS(std::uint16_t, U16)
VC_MORPH_KERNELS(std::int16_t, S16)
VC_MORPH_KERNELS(float, F32)
#undef VC_MORPH_KERNELS

}  // namespace vc::imgproc::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::imgproc::detail {

HWY_EXPORT(Min33U8);
HWY_EXPORT(Max33U8);
HWY_EXPORT(Min33U16);
HWY_EXPORT(Max33U16);
HWY_EXPORT(Min33S16);
HWY_EXPORT(Max33S16);
HWY_EXPORT(Min33F32);
HWY_EXPORT(Max33F32);
HWY_EXPORT(Min2U8);
HWY_EXPORT(Max2U8);
HWY_EXPORT(Min3U8);
HWY_EXPORT(Max3U8);
HWY_EXPORT(Min2U16);
HWY_EXPORT(Max2U16);
HWY_EXPORT(Min3U16);
HWY_EXPORT(Max3U16);
HWY_EXPORT(Min2S16);
HWY_EXPORT(Max2S16);
HWY_EXPORT(Min3S16);
HWY_EXPORT(Max3S16);
HWY_EXPORT(Min2F32);
HWY_EXPORT(Max2F32);
HWY_EXPORT(Min3F32);
HWY_EXPORT(Max3F32);

#define VC_PICK(op, use_max)                                                                  \
  if constexpr (std::is_same_v<T, u8>)                                                        \
    return use_max ? HWY_DYNAMIC_DISPATCH(Max##op##U8) : HWY_DYNAMIC_DISPATCH(Min##op##U8);   \
  else if constexpr (std::is_same_v<T, u16>)                                                  \
    return use_max ? HWY_DYNAMIC_DISPATCH(Max##op##U16) : HWY_DYNAMIC_DISPATCH(Min##op##U16); \
  else if constexpr (std::is_same_v<T, s16>)                                                  \
    return use_max ? HWY_DYNAMIC_DISPATCH(Max##op##S16) : HWY_DYNAMIC_DISPATCH(Min##op##S16); \
  else                                                                                        \
    return use_max ? HWY_DYNAMIC_DISPATCH(Max##op##F32) : HWY_DYNAMIC_DISPATCH(Min##op##F32);

namespace {
template <class T>
auto pick2(bool use_max) {
  VC_PICK(2, use_max)
}
template <class T>
auto pick3(bool use_max) {
  VC_PICK(3, use_max)
}
template <class T>
auto pick33(bool use_max) {
  VC_PICK(33, use_max)
}
}  // namespace
#undef VC_PICK

template <PixelType T>
void row_extreme2(bool use_max, const T* a, const T* b, T* out, Index n) {
  pick2<T>(use_max)(a, b, out, n);
}
template <PixelType T>
void row_extreme3(bool use_max, const T* a, const T* b, const T* c, T* out, Index n) {
  pick3<T>(use_max)(a, b, c, out, n);
}
template <PixelType T>
void rows_extreme3x3_pair(bool use_max, const T* p0, const T* p1, const T* p2, const T* p3, T* o0,
                          T* o1, Index n, Index step, bool stream) {
  pick33<T>(use_max)(p0, p1, p2, p3, o0, o1, n, step, stream);
}
template <PixelType T>
void row_extreme2_reference(bool use_max, const T* a, const T* b, T* out, Index n) {
  for (Index i = 0; i < n; ++i) out[i] = use_max ? std::max(a[i], b[i]) : std::min(a[i], b[i]);
}

#define VC_MORPH_ROWS(T)                                                                      \
  template void row_extreme2<T>(bool, const T*, const T*, T*, Index);                         \
  template void row_extreme3<T>(bool, const T*, const T*, const T*, T*, Index);               \
  template void row_extreme2_reference<T>(bool, const T*, const T*, T*, Index);               \
  template void rows_extreme3x3_pair<T>(bool, const T*, const T*, const T*, const T*, T*, T*, \
                                        Index, Index, bool);
VC_MORPH_ROWS(u8)
VC_MORPH_ROWS(u16)
VC_MORPH_ROWS(s16)
VC_MORPH_ROWS(f32)
#undef VC_MORPH_ROWS

}  // namespace vc::imgproc::detail
#endif
