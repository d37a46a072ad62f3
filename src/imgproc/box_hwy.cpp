// SIMD row kernels of the u8 box filter (see box_kernels.hpp): u16 column sums updated a
// whole vector at a time, then kw shifted loads summed in i32 and a fixed-point division.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "box_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>

#include "box_kernels.hpp"

HWY_BEFORE_NAMESPACE();
namespace vc::imgproc::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void BoxColUpdate(std::uint16_t* HWY_RESTRICT col, const u8* HWY_RESTRICT add,
                  const u8* HWY_RESTRICT sub, Index n) {
  const hn::ScalableTag<std::uint16_t> d16;
  const hn::Rebind<std::uint8_t, decltype(d16)> d8;
  const Index L = Index(hn::Lanes(d16));
  Index i = 0;
  if (sub) {
    // Wrapping u16 arithmetic: the true column sum is in [0, 65535], so the result is exact.
    for (; i + L <= n; i += L) {
      const auto a = hn::PromoteTo(d16, hn::LoadU(d8, add + i));
      const auto s = hn::PromoteTo(d16, hn::LoadU(d8, sub + i));
      hn::StoreU(hn::Sub(hn::Add(hn::LoadU(d16, col + i), a), s), d16, col + i);
    }
    for (; i < n; ++i) col[i] = std::uint16_t(col[i] + add[i] - sub[i]);
  } else {
    for (; i + L <= n; i += L) {
      const auto a = hn::PromoteTo(d16, hn::LoadU(d8, add + i));
      hn::StoreU(hn::Add(hn::LoadU(d16, col + i), a), d16, col + i);
    }
    for (; i < n; ++i) col[i] = std::uint16_t(col[i] + add[i]);
  }
}

void BoxRowU8(const std::uint16_t* HWY_RESTRICT col, u8* HWY_RESTRICT out, Index n, Index step,
              Index kw, std::uint32_t mul, std::uint32_t bias, int shift) {
  const hn::ScalableTag<std::int32_t> d32;
  const hn::Rebind<std::uint16_t, decltype(d32)> d16;
  const hn::Rebind<std::uint8_t, decltype(d32)> d8;
  const Index L = Index(hn::Lanes(d32));
  const auto vmul = hn::Set(d32, std::int32_t(mul));
  const auto vbias = hn::Set(d32, std::int32_t(bias));
  Index i = 0;
  for (; i + L <= n; i += L) {
    auto s = hn::PromoteTo(d32, hn::LoadU(d16, col + i));
    for (Index t = 1; t < kw; ++t)
      s = hn::Add(s, hn::PromoteTo(d32, hn::LoadU(d16, col + i + t * step)));
    const auto q = hn::ShiftRightSame(hn::Add(hn::Mul(s, vmul), vbias), shift);
    hn::StoreU(hn::DemoteTo(d8, q), d8, out + i);  // saturating: > 255 -> 255
  }
  for (; i < n; ++i) {
    std::uint32_t s = 0;
    for (Index t = 0; t < kw; ++t) s += col[i + t * step];
    out[i] = u8(std::min<std::uint32_t>(255, (s * mul + bias) >> shift));
  }
}

}  // namespace vc::imgproc::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::imgproc::detail {
HWY_EXPORT(BoxColUpdate);
HWY_EXPORT(BoxRowU8);
void box_col_update_simd(std::uint16_t* col, const u8* add, const u8* sub, Index n) {
  HWY_DYNAMIC_DISPATCH(BoxColUpdate)(col, add, sub, n);
}
void box_row_u8_simd(const std::uint16_t* col, u8* out, Index n, Index step, Index kw,
                     std::uint32_t mul, std::uint32_t bias, int shift) {
  HWY_DYNAMIC_DISPATCH(BoxRowU8)(col, out, n, step, kw, mul, bias, shift);
}
}  // namespace vc::imgproc::detail
#endif
