// SIMD bilateral filter row (grey, see bilateral_kernels.hpp): a vector of pixels at a time,
// the taps in the reference's order; the colour weight is gathered from the 256-entry table.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "bilateral_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <cstdlib>

#include "bilateral_kernels.hpp"
#include "vc/core/saturate.hpp"

HWY_BEFORE_NAMESPACE();
namespace vc::imgproc::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void BilateralRowGrey(const u8* HWY_RESTRICT centre, u8* HWY_RESTRICT out, Index n,
                      const Index* HWY_RESTRICT offsets, const float* HWY_RESTRICT space_w,
                      int ntaps, const float* HWY_RESTRICT colour_w) {
  const hn::ScalableTag<float> df;
  const hn::Rebind<std::int32_t, decltype(df)> di;
  const hn::Rebind<std::uint8_t, decltype(df)> d8;
  const Index L = Index(hn::Lanes(df));
  Index x = 0;
  for (; x + L <= n; x += L) {
    const auto p = hn::PromoteTo(di, hn::LoadU(d8, centre + x));
    auto sum = hn::Zero(df), wsum = hn::Zero(df);
    for (int k = 0; k < ntaps; ++k) {
      const auto q = hn::PromoteTo(di, hn::LoadU(d8, centre + x + offsets[k]));
      const auto cw = hn::GatherIndex(df, colour_w, hn::Abs(hn::Sub(q, p)));
      const auto w = hn::Mul(hn::Set(df, space_w[k]), cw);
      sum = hn::Add(sum, hn::Mul(hn::ConvertTo(df, q), w));
      wsum = hn::Add(wsum, w);
    }
    // sum / wsum is a weighted mean of values in [0, 255]: no clamping needed before rounding.
    hn::StoreU(hn::DemoteTo(d8, hn::NearestInt(hn::Div(sum, wsum))), d8, out + x);
  }
  for (; x < n; ++x) {
    const int p = centre[x];
    float sum = 0, wsum = 0;
    for (int k = 0; k < ntaps; ++k) {
      const int q = centre[x + offsets[k]];
      const float w = space_w[k] * colour_w[std::abs(q - p)];
      sum += float(q) * w;
      wsum += w;
    }
    out[x] = saturate<u8>(sum / wsum);
  }
}

}  // namespace vc::imgproc::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::imgproc::detail {
HWY_EXPORT(BilateralRowGrey);
void bilateral_row_grey_simd(const u8* centre, u8* out, Index n, const Index* offsets,
                             const float* space_w, int ntaps, const float* colour_w) {
  HWY_DYNAMIC_DISPATCH(BilateralRowGrey)(centre, out, n, offsets, space_w, ntaps, colour_w);
}
}  // namespace vc::imgproc::detail
#endif
