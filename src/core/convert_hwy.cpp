// SIMD row kernels for u8 <-> f32 conversion, compiled for every Highway target and chosen
// at run time (HWY_DYNAMIC_DISPATCH). Same results as the scalar reference in convert.cpp:
// the multiply-add is done unfused in float (MulAdd would fuse and round once, which the
// reference does not), and rounding is to nearest-even as NearestInt does.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "convert_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "convert_kernels.hpp"
#include "vc/core/saturate.hpp"

HWY_BEFORE_NAMESPACE();
namespace vc::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void ConvertU8F32(const u8* HWY_RESTRICT src, f32* HWY_RESTRICT dst, Index n, float scale,
                  float offset) {
  const hn::ScalableTag<float> df;
  const hn::Rebind<int32_t, decltype(df)> di;
  const hn::Rebind<uint8_t, decltype(df)> du8;
  const Index lanes = Index(hn::Lanes(df));
  const auto vs = hn::Set(df, scale);
  const auto vo = hn::Set(df, offset);
  Index i = 0;
  for (; i + lanes <= n; i += lanes) {
    const auto v = hn::ConvertTo(df, hn::PromoteTo(di, hn::LoadU(du8, src + i)));
    hn::StoreU(hn::Add(hn::Mul(v, vs), vo), df, dst + i);
  }
  for (; i < n; ++i) dst[i] = float(src[i]) * scale + offset;
}

void ConvertF32U8(const f32* HWY_RESTRICT src, u8* HWY_RESTRICT dst, Index n, float scale,
                  float offset) {
  const hn::ScalableTag<float> df;
  const hn::Rebind<uint8_t, decltype(df)> du8;
  const Index lanes = Index(hn::Lanes(df));
  const auto vs = hn::Set(df, scale);
  const auto vo = hn::Set(df, offset);
  const auto lo = hn::Zero(df);
  const auto hi = hn::Set(df, 255.f);
  Index i = 0;
  for (; i + lanes <= n; i += lanes) {
    auto v = hn::Add(hn::Mul(hn::LoadU(df, src + i), vs), vo);
    // Clamp before rounding so that huge values cannot overflow int32; NaN compares false
    // in both Max and Min orderings used here and is zeroed explicitly.
    const auto is_nan = hn::Ne(v, v);
    v = hn::Min(hn::Max(v, lo), hi);
    v = hn::IfThenZeroElse(is_nan, v);
    hn::StoreU(hn::DemoteTo(du8, hn::NearestInt(v)), du8, dst + i);
  }
  for (; i < n; ++i) dst[i] = saturate<u8>(src[i] * scale + offset);
}

}  // namespace vc::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc {
namespace detail {
HWY_EXPORT(ConvertU8F32);
HWY_EXPORT(ConvertF32U8);

void convert_u8_f32_row(const u8* src, f32* dst, Index n, float scale, float offset) {
  HWY_DYNAMIC_DISPATCH(ConvertU8F32)(src, dst, n, scale, offset);
}
void convert_f32_u8_row(const f32* src, u8* dst, Index n, float scale, float offset) {
  HWY_DYNAMIC_DISPATCH(ConvertF32U8)(src, dst, n, scale, offset);
}
}  // namespace detail

const char* simd_target_name() {
  // The best compiled target this CPU supports: the lowest set bit (Highway orders targets
  // from best to worst by increasing bit value).
  const int64_t targets = hwy::SupportedTargets() & HWY_TARGETS;
  if (targets == 0) return "none";
  return hwy::TargetName(targets & -targets);
}
}  // namespace vc
#endif
