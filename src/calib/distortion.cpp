// Brown–Conrady distortion and its iterative inverse (cv::undistortPoints).
#include "vc/calib/distortion.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "vc/core/error.hpp"

namespace vc::calib {

Distortion::Distortion(std::span<const double> c, const char* op) {
  const auto n = c.size();
  if (n == 14)
    throw Error(ErrorCode::Unsupported, op, "distortion",
                "14 coefficients (the tilted-sensor model) are not supported");
  check_arg(n == 0 || n == 4 || n == 5 || n == 8 || n == 12, op, "distortion",
            "must have 4, 5, 8 or 12 coefficients, got " + std::to_string(n));
  for (std::size_t i = 0; i < n; ++i) {
    check_arg(std::isfinite(c[i]), op, "distortion", "has a non-finite coefficient");
    c_[i] = c[i];
  }
  count_ = int(n);
}

void Distortion::resize(int n) {
  check_arg(n == 0 || n == 4 || n == 5 || n == 8 || n == 12, "Distortion::resize", "n",
            "must be 0, 4, 5, 8 or 12");
  for (int i = n; i < kMaxCoefficients; ++i) c_[std::size_t(i)] = 0;
  count_ = n;
}

bool Distortion::is_zero() const {
  for (double v : c_)
    if (v != 0) return false;
  return true;
}

math::Vec2d distort_normalised(const Distortion& d, math::Vec2d p) {
  const double x = p.x, y = p.y;
  const double r2 = x * x + y * y, r4 = r2 * r2, r6 = r4 * r2;
  const double a1 = 2 * x * y, a2 = r2 + 2 * x * x, a3 = r2 + 2 * y * y;
  const double cdist = 1 + d[0] * r2 + d[1] * r4 + d[4] * r6;
  const double icdist2 = 1. / (1 + d[5] * r2 + d[6] * r4 + d[7] * r6);
  return {x * cdist * icdist2 + d[2] * a1 + d[3] * a2 + d[8] * r2 + d[9] * r4,
          y * cdist * icdist2 + d[2] * a3 + d[3] * a1 + d[10] * r2 + d[11] * r4};
}

std::vector<math::Vec2d> distort_points(std::span<const math::Vec2d> pixels, const Intrinsics& k,
                                        const Distortion& d) {
  check_intrinsics(k, "distort_points");
  std::vector<math::Vec2d> out;
  out.reserve(pixels.size());
  for (const auto& p : pixels)
    out.push_back(to_pixel(k, distort_normalised(d, to_normalised(k, p))));
  return out;
}

std::vector<math::Vec2d> undistort_points(std::span<const math::Vec2d> pixels, const Intrinsics& k,
                                          const Distortion& d, const UndistortPointsOptions& o) {
  constexpr const char* op = "undistort_points";
  check_intrinsics(k, op);
  const TermCriteria& tc = o.criteria;
  check_arg(tc.max_count || tc.epsilon, op, "criteria", "needs a count, an epsilon or both");
  check_arg(!tc.max_count || *tc.max_count >= 0, op, "criteria", "max_count must be >= 0");
  check_arg(!tc.epsilon || *tc.epsilon >= 0, op, "criteria", "epsilon must be >= 0");
  // The final map: rows of P·R (or R alone) applied to the homogeneous normalised point.
  math::Mat3d rr = o.r ? *o.r : math::Mat3d::identity();
  if (o.p) rr = *o.p * rr;
  std::vector<math::Vec2d> out;
  out.reserve(pixels.size());
  for (const auto& px : pixels) {
    const math::Vec2d n0 = to_normalised(k, px);
    double x = n0.x, y = n0.y;
    if (!d.is_zero()) {
      const double x0 = x, y0 = y;
      double error = std::numeric_limits<double>::max();
      for (int j = 0;; ++j) {
        if (tc.max_count && j >= *tc.max_count) break;
        if (tc.epsilon && error < *tc.epsilon) break;
        const double r2 = x * x + y * y;
        const double icdist = (1 + ((d[7] * r2 + d[6]) * r2 + d[5]) * r2) /
                              (1 + ((d[4] * r2 + d[1]) * r2 + d[0]) * r2);
        const double dx = 2 * d[2] * x * y + d[3] * (r2 + 2 * x * x) + d[8] * r2 + d[9] * r2 * r2;
        const double dy = d[2] * (r2 + 2 * y * y) + 2 * d[3] * x * y + d[10] * r2 + d[11] * r2 * r2;
        x = (x0 - dx) * icdist;
        y = (y0 - dy) * icdist;
        if (tc.epsilon) {
          const math::Vec2d back = to_pixel(k, distort_normalised(d, {x, y}));
          error = std::hypot(back.x - px.x, back.y - px.y);
        }
      }
    }
    const double xx = rr(0, 0) * x + rr(0, 1) * y + rr(0, 2);
    const double yy = rr(1, 0) * x + rr(1, 1) * y + rr(1, 2);
    const double ww = 1. / (rr(2, 0) * x + rr(2, 1) * y + rr(2, 2));
    out.push_back({xx * ww, yy * ww});
  }
  return out;
}

}  // namespace vc::calib
