// SIMD row kernel of the small integer correlation (integer_filter.hpp): u8 loads widened to
// i16, one multiply and add per nonzero weight, whole vectors of pixels at a time.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "integer_filter_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>

#include "integer_filter.hpp"

HWY_BEFORE_NAMESPACE();
namespace vc::imgproc::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <class D>
HWY_INLINE void IntFilterTail(const u8* const* rows, D* HWY_RESTRICT out, Index i, Index n,
                              const IntTap* taps, int ntaps) {
  for (; i < n; ++i) {
    int acc = 0;
    for (int t = 0; t < ntaps; ++t) acc += taps[t].weight * rows[taps[t].row][i + taps[t].offset];
    if constexpr (std::is_same_v<D, s16>)
      out[i] = s16(acc);
    else
      out[i] = u8(std::clamp(acc, 0, 255));
  }
}

template <class D, class V16, class D16>
HWY_INLINE void IntFilterStore(D16 d16, V16 acc, D* HWY_RESTRICT out) {
  if constexpr (std::is_same_v<D, s16>) {
    hn::StoreU(acc, d16, out);
  } else {
    const hn::Rebind<std::uint8_t, D16> d8;
    hn::StoreU(hn::DemoteTo(d8, acc), d8, out);
  }
}

// A fixed number of taps (the 3 × 3 derivatives and Laplacians have 4 to 9): the tap pointers
// and weights are hoisted out of the pixel loop and the tap loop unrolls, so a tap costs one
// widening load and one multiply-add. No partial sum leaves s16 (checked by the caller), so
// wrapping ops are exact and the order does not matter.
template <int NT, class D>
void IntFilterRowFixed(const u8* const* rows, D* HWY_RESTRICT out, Index n, const IntTap* taps) {
  const hn::ScalableTag<std::int16_t> d16;
  const hn::Rebind<std::uint8_t, decltype(d16)> d8;
  const Index L = Index(hn::Lanes(d16));
  const u8* src[NT];
  using V = hn::Vec<decltype(d16)>;
  V wt[NT];
  for (int t = 0; t < NT; ++t) {
    src[t] = rows[taps[t].row] + taps[t].offset;
    wt[t] = hn::Set(d16, std::int16_t(taps[t].weight));
  }
  Index i = 0;
  for (; i + L <= n; i += L) {
    auto acc = hn::Mul(hn::PromoteTo(d16, hn::LoadU(d8, src[0] + i)), wt[0]);
    for (int t = 1; t < NT; ++t)
      acc = hn::Add(acc, hn::Mul(hn::PromoteTo(d16, hn::LoadU(d8, src[t] + i)), wt[t]));
    IntFilterStore<D>(d16, acc, out + i);
  }
  IntFilterTail(rows, out, i, n, taps, NT);
}

template <class D>
void IntFilterRow(const u8* const* rows, D* HWY_RESTRICT out, Index n, const IntTap* taps,
                  int ntaps) {
  switch (ntaps) {
    case 1:
      return IntFilterRowFixed<1>(rows, out, n, taps);
    case 2:
      return IntFilterRowFixed<2>(rows, out, n, taps);
    case 3:
      return IntFilterRowFixed<3>(rows, out, n, taps);
    case 4:
      return IntFilterRowFixed<4>(rows, out, n, taps);
    case 5:
      return IntFilterRowFixed<5>(rows, out, n, taps);
    case 6:
      return IntFilterRowFixed<6>(rows, out, n, taps);
    case 7:
      return IntFilterRowFixed<7>(rows, out, n, taps);
    case 8:
      return IntFilterRowFixed<8>(rows, out, n, taps);
    case 9:
      return IntFilterRowFixed<9>(rows, out, n, taps);
    default:
      break;
  }
  const hn::ScalableTag<std::int16_t> d16;
  const hn::Rebind<std::uint8_t, decltype(d16)> d8;
  const Index L = Index(hn::Lanes(d16));
  Index i = 0;
  for (; i + L <= n; i += L) {
    auto acc = hn::Zero(d16);
    for (int t = 0; t < ntaps; ++t) {
      const auto v = hn::PromoteTo(d16, hn::LoadU(d8, rows[taps[t].row] + i + taps[t].offset));
      acc = hn::Add(acc, hn::Mul(v, hn::Set(d16, std::int16_t(taps[t].weight))));
    }
    IntFilterStore<D>(d16, acc, out + i);
  }
  IntFilterTail(rows, out, i, n, taps, ntaps);
}

void IntFilterRowS16(const u8* const* r, s16* o, Index n, const IntTap* t, int nt) {
  IntFilterRow(r, o, n, t, nt);
}
void IntFilterRowU8(const u8* const* r, u8* o, Index n, const IntTap* t, int nt) {
  IntFilterRow(r, o, n, t, nt);
}

}  // namespace vc::imgproc::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::imgproc::detail {
HWY_EXPORT(IntFilterRowS16);
HWY_EXPORT(IntFilterRowU8);
void int_filter_row_simd(const u8* const* r, s16* o, Index n, const IntTap* t, int nt) {
  HWY_DYNAMIC_DISPATCH(IntFilterRowS16)(r, o, n, t, nt);
}
void int_filter_row_simd(const u8* const* r, u8* o, Index n, const IntTap* t, int nt) {
  HWY_DYNAMIC_DISPATCH(IntFilterRowU8)(r, o, n, t, nt);
}
}  // namespace vc::imgproc::detail
#endif
