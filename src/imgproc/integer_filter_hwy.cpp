// SIMD row kernel of the small integer correlation (integer_filter.hpp): u8 loads widened to
// i16, one multiply-add per nonzero weight, whole vectors of pixels at a time.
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
void IntFilterRow(const u8* const* rows, D* HWY_RESTRICT out, Index n, const IntTap* taps,
                  int ntaps) {
  const hn::ScalableTag<std::int16_t> d16;
  const hn::Rebind<std::uint8_t, decltype(d16)> d8;
  const Index L = Index(hn::Lanes(d16));
  Index i = 0;
  for (; i + L <= n; i += L) {
    auto acc = hn::Zero(d16);
    for (int t = 0; t < ntaps; ++t) {
      const auto v = hn::PromoteTo(d16, hn::LoadU(d8, rows[taps[t].row] + i + taps[t].offset));
      const int w = taps[t].weight;
      // No partial sum leaves s16 (checked by the caller), so wrapping ops are exact.
      if (w == 1)
        acc = hn::Add(acc, v);
      else if (w == -1)
        acc = hn::Sub(acc, v);
      else if (w == 2)
        acc = hn::Add(acc, hn::Add(v, v));
      else if (w == -2)
        acc = hn::Sub(acc, hn::Add(v, v));
      else
        acc = hn::Add(acc, hn::Mul(v, hn::Set(d16, std::int16_t(w))));
    }
    if constexpr (std::is_same_v<D, s16>)
      hn::StoreU(acc, d16, out + i);
    else
      hn::StoreU(hn::DemoteTo(d8, acc), d8, out + i);
  }
  for (; i < n; ++i) {
    int acc = 0;
    for (int t = 0; t < ntaps; ++t) acc += taps[t].weight * rows[taps[t].row][i + taps[t].offset];
    if constexpr (std::is_same_v<D, s16>)
      out[i] = s16(acc);
    else
      out[i] = u8(std::clamp(acc, 0, 255));
  }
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
