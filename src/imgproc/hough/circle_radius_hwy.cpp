// SIMD kernel of the circles' radius histogram (circle_radius_kernels.hpp), compiled for every
// Highway target and chosen at run time: the distances, their roots and bins a vector at a time
// in OpenCV's float arithmetic (separate multiply and add, IEEE division and square root,
// rounding to nearest even by adding and subtracting 1.5 * 2^23, exact below 2^22, which every
// target does alike), then the counts one by one.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "hough/circle_radius_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>
#include <cmath>

#include "hough/circle_radius_kernels.hpp"

HWY_BEFORE_NAMESPACE();
namespace vc::imgproc::hough::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void RadiusHistogram(const float* xs, const float* ys, Index n, float cx, float cy, float lo,
                     float hi, float min_r, float dp, int nbins, std::int32_t* hist) {
  const hn::ScalableTag<float> df;
  const hn::RebindToSigned<decltype(df)> di;
  const Index lanes = Index(hn::Lanes(df));
  const auto vcx = hn::Set(df, cx), vcy = hn::Set(df, cy), vlo = hn::Set(df, lo),
             vhi = hn::Set(df, hi), vmin = hn::Set(df, min_r), vdp = hn::Set(df, dp),
             vten = hn::Set(df, 10.f), vtop = hn::Set(df, float(nbins)),
             vbottom = hn::Set(df, -1.f), magic = hn::Set(df, 12582912.0f);
  const auto bmax = hn::Set(di, nbins - 1), bout = hn::Set(di, nbins), zero = hn::Zero(di);
  HWY_ALIGN std::int32_t idx[hn::MaxLanes(di)];
  Index i = 0;
  for (; i + lanes <= n; i += lanes) {
    const auto dx = hn::Sub(vcx, hn::LoadU(df, xs + i)), dy = hn::Sub(vcy, hn::LoadU(df, ys + i));
    const auto r2 = hn::Add(hn::Mul(dx, dx), hn::Mul(dy, dy));
    const auto in = hn::And(hn::Le(vlo, r2), hn::Le(r2, vhi));
    if (hn::AllFalse(df, in)) continue;
    // Bins outside [0, nbins) are clamped anyway; capping first keeps the rounding exact.
    const auto t =
        hn::Min(hn::Max(hn::Mul(hn::Div(hn::Sub(hn::Sqrt(r2), vmin), vdp), vten), vbottom), vtop);
    const auto b =
        hn::Min(hn::Max(hn::ConvertTo(di, hn::Sub(hn::Add(t, magic), magic)), zero), bmax);
    hn::Store(hn::IfThenElse(hn::RebindMask(di, in), b, bout), di, idx);
    for (Index k = 0; k < lanes; ++k) ++hist[idx[k]];
  }
  for (; i < n; ++i) {  // the same arithmetic, one point at a time
    const float dx = cx - xs[i], dy = cy - ys[i];
    const float r2 = dx * dx + dy * dy;
    if (!(lo <= r2 && r2 <= hi)) continue;
    const float t = std::min(std::max((std::sqrt(r2) - min_r) / dp * 10.f, -1.f), float(nbins));
    ++hist[std::min(std::max(int((t + 12582912.0f) - 12582912.0f), 0), nbins - 1)];
  }
}

}  // namespace vc::imgproc::hough::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::imgproc::hough {
HWY_EXPORT(RadiusHistogram);

void radius_histogram(const float* xs, const float* ys, Index n, float cx, float cy, float lo,
                      float hi, float min_r, float dp, int nbins, std::int32_t* hist) {
  HWY_DYNAMIC_DISPATCH(RadiusHistogram)(xs, ys, n, cx, cy, lo, hi, min_r, dp, nbins, hist);
}
}  // namespace vc::imgproc::hough
#endif
