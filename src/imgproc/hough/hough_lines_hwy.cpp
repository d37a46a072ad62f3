// SIMD kernels of the standard line transform (hough_lines_kernels.hpp), compiled for every
// Highway target and chosen at run time.
//
// Voting: the distance bins of a vector of points for one angle, x * c + y * s in float (two
// products, one sum: no fused multiply-add, as OpenCV's scalar loop), rounded to nearest even
// by adding and subtracting 1.5 * 2^23 (exact for |v| < 2^22; line_grid keeps numrho below
// 2^22), which every target does alike; then the votes one by one. Blocks of kVoteBlock points
// keep the bins in L1 between the two steps.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "hough/hough_lines_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>

#include "hough/hough_lines_kernels.hpp"

HWY_BEFORE_NAMESPACE();
namespace vc::imgproc::hough::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void VoteAngleRows(const float* xs, const float* ys, Index count, const float* cos_irho,
                   const float* sin_irho, int n0, int n1, int offset, int last, std::int32_t* acc,
                   Index stride, std::int32_t* scratch) {
  const hn::ScalableTag<float> df;
  const hn::RebindToSigned<decltype(df)> di;
  const Index lanes = Index(hn::Lanes(df));
  const auto magic = hn::Set(df, 12582912.0f);  // 1.5 * 2^23
  const auto vlo = hn::Zero(di), vhi = hn::Set(di, last), voff = hn::Set(di, offset);
  for (Index b0 = 0; b0 < count; b0 += kVoteBlock) {
    const Index m = std::min(kVoteBlock, count - b0);
    const float* bx = xs + b0;
    const float* by = ys + b0;
    for (int n = n0; n < n1; ++n) {
      const auto c = hn::Set(df, cos_irho[n]), s = hn::Set(df, sin_irho[n]);
      Index i = 0;
      for (; i + lanes <= m; i += lanes) {
        const auto v =
            hn::Add(hn::Mul(hn::LoadU(df, bx + i), c), hn::Mul(hn::LoadU(df, by + i), s));
        const auto r = hn::ConvertTo(di, hn::Sub(hn::Add(v, magic), magic));
        hn::StoreU(hn::Min(hn::Max(hn::Add(r, voff), vlo), vhi), di, scratch + i);
      }
      for (; i < m; ++i) {  // the same arithmetic, one point at a time
        const float v = bx[i] * cos_irho[n] + by[i] * sin_irho[n];
        const int r = int((v + 12582912.0f) - 12582912.0f) + offset;
        scratch[i] = std::min(std::max(r, 0), last);
      }
      std::int32_t* row = acc + (n + 1) * stride;
      for (Index j = 0; j < m; ++j) ++row[scratch[j]];
    }
  }
}

void LocalMaximaRows(const std::int32_t* acc, Index stride, Index r0, Index r1, int threshold,
                     std::vector<std::int32_t>& out) {
  const hn::ScalableTag<std::int32_t> d;
  const Index lanes = Index(hn::Lanes(d));
  const auto thr = hn::Set(d, threshold);
  const Index end = stride - 1;  // columns 1 .. stride - 2
  for (Index y = r0; y < r1; ++y) {
    const std::int32_t* row = acc + y * stride;
    Index x = 1;
    for (; x + lanes <= end; x += lanes) {
      const auto a = hn::LoadU(d, row + x);
      auto m = hn::Gt(a, thr);
      if (hn::AllFalse(d, m)) continue;
      m = hn::And(m, hn::Gt(a, hn::LoadU(d, row + x - 1)));
      m = hn::And(m, hn::Not(hn::Lt(a, hn::LoadU(d, row + x + 1))));
      m = hn::And(m, hn::Gt(a, hn::LoadU(d, row + x - stride)));
      m = hn::And(m, hn::Not(hn::Lt(a, hn::LoadU(d, row + x + stride))));
      if (hn::AllFalse(d, m)) continue;
      for (Index k = 0; k < lanes; ++k) {
        const std::int32_t* p = row + x + k;
        if (p[0] > threshold && p[0] > p[-1] && p[0] >= p[1] && p[0] > p[-stride] &&
            p[0] >= p[stride])
          out.push_back(std::int32_t(y * stride + x + k));
      }
    }
    for (; x < end; ++x) {
      const std::int32_t* p = row + x;
      if (p[0] > threshold && p[0] > p[-1] && p[0] >= p[1] && p[0] > p[-stride] &&
          p[0] >= p[stride])
        out.push_back(std::int32_t(y * stride + x));
    }
  }
}

void PointBinsRow(const float* cos_irho, const float* sin_irho, int numangle, float x, float y,
                  int offset, int numrho, std::int32_t* idx) {
  const hn::ScalableTag<float> df;
  const hn::RebindToSigned<decltype(df)> di;
  const int lanes = int(hn::Lanes(df));
  const auto magic = hn::Set(df, 12582912.0f);
  const auto vx = hn::Set(df, x), vy = hn::Set(df, y);
  const auto voff = hn::Set(di, offset), vlo = hn::Zero(di), vhi = hn::Set(di, numrho - 1);
  const auto vrow = hn::Set(di, numrho), vstep = hn::Set(di, numrho * lanes);
  auto base = hn::Mul(hn::Iota(di, 0), vrow);
  int n = 0;
  for (; n + lanes <= numangle; n += lanes, base = hn::Add(base, vstep)) {
    const auto v =
        hn::Add(hn::Mul(vx, hn::LoadU(df, cos_irho + n)), hn::Mul(vy, hn::LoadU(df, sin_irho + n)));
    const auto r = hn::Add(hn::ConvertTo(di, hn::Sub(hn::Add(v, magic), magic)), voff);
    hn::StoreU(hn::Add(base, hn::Min(hn::Max(r, vlo), vhi)), di, idx + n);
  }
  for (; n < numangle; ++n) {
    const float v = x * cos_irho[n] + y * sin_irho[n];
    const int r = int((v + 12582912.0f) - 12582912.0f) + offset;
    idx[n] = n * numrho + std::min(std::max(r, 0), numrho - 1);
  }
}

}  // namespace vc::imgproc::hough::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::imgproc::hough {
HWY_EXPORT(VoteAngleRows);
HWY_EXPORT(LocalMaximaRows);
HWY_EXPORT(PointBinsRow);

void vote_angle_rows(const float* xs, const float* ys, Index count, const float* cos_irho,
                     const float* sin_irho, int n0, int n1, int offset, int last, std::int32_t* acc,
                     Index stride, std::int32_t* scratch) {
  HWY_DYNAMIC_DISPATCH(VoteAngleRows)
  (xs, ys, count, cos_irho, sin_irho, n0, n1, offset, last, acc, stride, scratch);
}
void local_maxima_rows(const std::int32_t* acc, Index stride, Index r0, Index r1, int threshold,
                       std::vector<std::int32_t>& out) {
  HWY_DYNAMIC_DISPATCH(LocalMaximaRows)(acc, stride, r0, r1, threshold, out);
}
void point_bins_row(const float* cos_irho, const float* sin_irho, int numangle, float x, float y,
                    int offset, int numrho, std::int32_t* idx) {
  HWY_DYNAMIC_DISPATCH(PointBinsRow)(cos_irho, sin_irho, numangle, x, y, offset, numrho, idx);
}
}  // namespace vc::imgproc::hough
#endif
