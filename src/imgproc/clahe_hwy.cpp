// SIMD blend row of CLAHE (clahe_kernels.hpp), compiled for every Highway target and chosen
// at run time: two 32-bit gathers of table pairs per vector, the blend in float lanes in the
// scalar loop's order. Same results as the scalar loop, bit for bit.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "clahe_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>

#include "clahe_kernels.hpp"

HWY_BEFORE_NAMESPACE();
namespace vc::imgproc::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

inline u8 BlendValue(uint32_t p1, uint32_t p2, float xa, float ya) {
  const float xa1 = 1.0f - xa, ya1 = 1.0f - ya;
  float v = (float(p1 & 0xFFFF) * xa1 + float(p1 >> 16) * xa) * ya1 +
            (float(p2 & 0xFFFF) * xa1 + float(p2 >> 16) * xa) * ya;
  v = std::min(std::max(v, 0.f), 255.f);
  return u8((v + 0x1.8p23f) - 0x1.8p23f);  // ties to even, as nearbyint
}

void ClaheBlendU8(const u8* s, const uint32_t* pairs1, const uint32_t* pairs2, const int32_t* pidx,
                  const float* xa, float ya, Index n, u8* d) {
  Index x = 0;
#if HWY_TARGET != HWY_SCALAR
  const hn::ScalableTag<int32_t> di;
  const hn::Rebind<float, decltype(di)> df;
  const hn::Rebind<uint8_t, decltype(di)> d8;
  const Index lanes = Index(hn::Lanes(di));
  const auto* t1 = reinterpret_cast<const int32_t*>(pairs1);
  const auto* t2 = reinterpret_cast<const int32_t*>(pairs2);
  const auto lo16 = hn::Set(di, 0xFFFF);
  const auto one = hn::Set(df, 1.0f), vya = hn::Set(df, ya), vya1 = hn::Sub(one, vya);
  const auto zero = hn::Zero(df), top = hn::Set(df, 255.f);
  for (; x + lanes <= n; x += lanes) {
    const auto idx = hn::Add(hn::LoadU(di, pidx + x), hn::PromoteTo(di, hn::LoadU(d8, s + x)));
    const auto g1 = hn::GatherIndex(di, t1, idx), g2 = hn::GatherIndex(di, t2, idx);
    const auto vxa = hn::LoadU(df, xa + x), vxa1 = hn::Sub(one, vxa);
    // Entries are below 2^24: the shifts and conversions are exact.
    auto f = [&](auto v) { return hn::ConvertTo(df, v); };
    const auto up =
        hn::Add(hn::Mul(f(hn::And(g1, lo16)), vxa1), hn::Mul(f(hn::ShiftRight<16>(g1)), vxa));
    const auto dn =
        hn::Add(hn::Mul(f(hn::And(g2, lo16)), vxa1), hn::Mul(f(hn::ShiftRight<16>(g2)), vxa));
    auto v = hn::Add(hn::Mul(up, vya1), hn::Mul(dn, vya));
    v = hn::Min(hn::Max(v, zero), top);
    hn::StoreU(hn::DemoteTo(d8, hn::NearestInt(v)), d8, d + x);
  }
#endif
  for (; x < n; ++x) {
    const int32_t i = pidx[x] + s[x];
    d[x] = BlendValue(pairs1[i], pairs2[i], xa[x], ya);
  }
}

}  // namespace vc::imgproc::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::imgproc::detail {
HWY_EXPORT(ClaheBlendU8);
void clahe_blend_u8_row(const u8* s, const uint32_t* pairs1, const uint32_t* pairs2,
                        const int32_t* pidx, const float* xa, float ya, Index n, u8* d) {
  HWY_DYNAMIC_DISPATCH(ClaheBlendU8)(s, pairs1, pairs2, pidx, xa, ya, n, d);
}
}  // namespace vc::imgproc::detail
#endif
