// SIMD RGBA u8 compositing (composite_kernels.hpp).
// Premultiplied: the channels widened to 16-bit lanes, each pixel's alpha copied to its four
// lanes by a byte shuffle, the factor made from it with two masks (f = (α & keep) ^ flip gives
// 0, 255, α or 255 − α = α ^ 255), and x·f/255 rounded as (t + (t >> 8)) >> 8 with
// t = x·f + 128, which equals round(x·f / 255) for every pair of bytes. Operators whose
// factors are constant (clear, src, dst, plus) are a masked saturating byte add.
// Straight: one pixel per 128-bit block of float lanes, its alpha broadcast within the
// block, the reference's operations in the reference's order (no FMA: -ffp-contract=off),
// rounded to nearest even as saturate<u8> rounds.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "composite_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "composite_kernels.hpp"

HWY_BEFORE_NAMESPACE();
namespace vc::imgproc::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// x·f / 255 to nearest, one byte product per 16-bit lane.
template <class D, class V>
HWY_INLINE V MulDiv255(D d, V x, V f) {
  const V t = hn::Add(hn::Mul(x, f), hn::Set(d, 128));
  return hn::ShiftRight<8>(hn::Add(t, hn::ShiftRight<8>(t)));
}

void CompositePremultipliedU8(const u8* a, const u8* b, u8* dst, Index n, Factors f) {
  Index x = 0;
#if HWY_TARGET != HWY_SCALAR
  const auto keep = [](int q) { return uint8_t(q != 0 ? 255 : 0); };
  const auto flip = [](int p) { return uint8_t(p != 0 ? 255 : 0); };
  if (f.qa == 0 && f.qb == 0) {
    // Constant factors 0 or 1: d = sat(a & ma + b & mb), whole vectors of bytes.
    const hn::ScalableTag<uint8_t> d8;
    const Index nb = Index(hn::Lanes(d8));
    if (f.pa != 0 && f.pb != 0) {  // plus: no masks
      for (; 4 * x + 2 * nb <= 4 * n; x += nb / 2) {
        const auto s0 = hn::SaturatedAdd(hn::LoadU(d8, a + 4 * x), hn::LoadU(d8, b + 4 * x));
        const auto s1 =
            hn::SaturatedAdd(hn::LoadU(d8, a + 4 * x + nb), hn::LoadU(d8, b + 4 * x + nb));
        hn::StoreU(s0, d8, dst + 4 * x);
        hn::StoreU(s1, d8, dst + 4 * x + nb);
      }
    }
    const auto ma = hn::Set(d8, flip(f.pa)), mb = hn::Set(d8, flip(f.pb));
    for (; 4 * x + nb <= 4 * n; x += nb / 4) {
      const auto va = hn::And(hn::LoadU(d8, a + 4 * x), ma);
      const auto vb = hn::And(hn::LoadU(d8, b + 4 * x), mb);
      hn::StoreU(hn::SaturatedAdd(va, vb), d8, dst + 4 * x);
    }
  } else {
    const hn::ScalableTag<uint16_t> d16;
    const hn::Rebind<uint8_t, decltype(d16)> d8;
    const hn::Rebind<int16_t, decltype(d16)> di16;
    const hn::Repartition<uint8_t, decltype(d16)> dbytes;
    const Index step = Index(hn::Lanes(d16)) / 4;  // pixels per vector
    // Within each 128-bit block, lane 4k + c takes alpha lane 4k + 3 (bytes 6, 7; 14, 15).
    alignas(16) static constexpr uint8_t kAlpha[16] = {6,  7,  6,  7,  6,  7,  6,  7,
                                                       14, 15, 14, 15, 14, 15, 14, 15};
    const auto shuffle = hn::LoadDup128(dbytes, kAlpha);
    const auto keep_a = hn::Set(d16, keep(f.qa)), flip_a = hn::Set(d16, flip(f.pa));
    const auto keep_b = hn::Set(d16, keep(f.qb)), flip_b = hn::Set(d16, flip(f.pb));
    const auto full = hn::Set(d16, 255);
    const auto splat = [&](auto v) {
      return hn::BitCast(d16, hn::TableLookupBytes(hn::BitCast(dbytes, v), shuffle));
    };
    for (; step > 0 && x + step <= n; x += step) {
      const auto va = hn::PromoteTo(d16, hn::LoadU(d8, a + 4 * x));
      const auto vb = hn::PromoteTo(d16, hn::LoadU(d8, b + 4 * x));
      const auto f_a = hn::Xor(hn::And(splat(vb), keep_a), flip_a);
      const auto f_b = hn::Xor(hn::And(splat(va), keep_b), flip_b);
      const auto sum = hn::Min(hn::Add(MulDiv255(d16, va, f_a), MulDiv255(d16, vb, f_b)), full);
      hn::StoreU(hn::DemoteTo(d8, hn::BitCast(di16, sum)), d8, dst + 4 * x);
    }
  }
#endif
  premultiplied_reference<u8>(a + 4 * x, b + 4 * x, dst + 4 * x, n - x, f);
}

void CompositeStraightU8(const u8* a, const u8* b, u8* dst, Index n, Factors f, bool over_black) {
  Index x = 0;
#if HWY_TARGET != HWY_SCALAR
  const hn::ScalableTag<float> df;
  const hn::Rebind<int32_t, decltype(df)> di;
  const hn::Rebind<uint8_t, decltype(df)> d8;
  const Index step = Index(hn::Lanes(df)) / 4;  // pixels per vector: one per 128-bit block
  const auto inv = hn::Set(df, 1.f / 255.f), M = hn::Set(df, 255.f), one = hn::Set(df, 1.f);
  const auto pa = hn::Set(df, float(f.pa)), qa = hn::Set(df, float(f.qa));
  const auto pb = hn::Set(df, float(f.pb)), qb = hn::Set(df, float(f.qb));
  // Lane 3 of each block is alpha.
  const auto lane = hn::Iota(di, 0);
  const auto is_alpha = hn::RebindMask(df, hn::Eq(hn::And(lane, hn::Set(di, 3)), hn::Set(di, 3)));
  for (; step > 0 && x + step <= n; x += step) {
    const auto ca = hn::ConvertTo(df, hn::PromoteTo(di, hn::LoadU(d8, a + 4 * x)));
    const auto cb = hn::ConvertTo(df, hn::PromoteTo(di, hn::LoadU(d8, b + 4 * x)));
    const auto aa = hn::Mul(hn::Broadcast<3>(ca), inv);
    const auto ab = hn::Mul(hn::Broadcast<3>(cb), inv);
    const auto wa = hn::Mul(aa, hn::Add(pa, hn::Mul(qa, ab)));
    const auto wb = hn::Mul(ab, hn::Add(pb, hn::Mul(qb, aa)));
    const auto ar = hn::Min(one, hn::Add(wa, wb));
    const auto scale =
        over_black ? one : hn::IfThenElseZero(hn::Gt(ar, hn::Zero(df)), hn::Div(one, ar));
    const auto p = hn::Min(M, hn::Add(hn::Mul(ca, wa), hn::Mul(cb, wb)));
    const auto v = hn::IfThenElse(is_alpha, hn::Mul(ar, M), hn::Min(M, hn::Mul(p, scale)));
    hn::StoreU(hn::DemoteTo(d8, hn::NearestInt(v)), d8, dst + 4 * x);
  }
#endif
  straight_reference<u8>(a + 4 * x, b + 4 * x, dst + 4 * x, n - x, f, over_black);
}

}  // namespace vc::imgproc::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::imgproc::detail {
HWY_EXPORT(CompositePremultipliedU8);
HWY_EXPORT(CompositeStraightU8);
void composite_premultiplied_u8(const u8* a, const u8* b, u8* d, Index n, Factors f) {
  HWY_DYNAMIC_DISPATCH(CompositePremultipliedU8)(a, b, d, n, f);
}
void composite_straight_u8(const u8* a, const u8* b, u8* d, Index n, Factors f, bool over_black) {
  HWY_DYNAMIC_DISPATCH(CompositeStraightU8)(a, b, d, n, f, over_black);
}
}  // namespace vc::imgproc::detail
#endif
