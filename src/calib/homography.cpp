// find_homography: normalised DLT + Levenberg–Marquardt (homography.hpp).
#include "vc/calib/homography.hpp"

#include <cmath>

#include "levenberg_marquardt.hpp"
#include "linalg.hpp"
#include "vc/core/error.hpp"

namespace vc::calib {

namespace {
// The similarity that centres pts and scales their mean distance to √2.
math::Mat3d normaliser(std::span<const math::Vec2d> pts) {
  double mx = 0, my = 0;
  for (const auto& p : pts) {
    mx += p.x;
    my += p.y;
  }
  mx /= double(pts.size());
  my /= double(pts.size());
  double md = 0;
  for (const auto& p : pts) md += std::hypot(p.x - mx, p.y - my);
  md /= double(pts.size());
  const double s = md > 0 ? std::sqrt(2.0) / md : 1;
  return math::Mat3d::from_rows(math::Vec3d(s, 0, -s * mx), math::Vec3d(0, s, -s * my),
                                math::Vec3d(0, 0, 1));
}
}  // namespace

math::Mat3d find_homography(std::span<const math::Vec2d> src, std::span<const math::Vec2d> dst) {
  constexpr const char* op = "find_homography";
  check_arg(src.size() == dst.size(), op, "dst", "must have as many points as src");
  check_arg(src.size() >= 4, op, "src", "needs at least 4 correspondences");
  for (std::size_t i = 0; i < src.size(); ++i)
    check_arg(std::isfinite(src[i].x) && std::isfinite(src[i].y) && std::isfinite(dst[i].x) &&
                  std::isfinite(dst[i].y),
              op, "src", "has a non-finite point");
  const Index n = Index(src.size());
  const math::Mat3d ts = normaliser(src), td = normaliser(dst);
  DenseMatrix a(2 * n, 9);
  for (Index i = 0; i < n; ++i) {
    const math::Vec3d s = ts * math::Vec3d(src[std::size_t(i)].x, src[std::size_t(i)].y, 1);
    const math::Vec3d d = td * math::Vec3d(dst[std::size_t(i)].x, dst[std::size_t(i)].y, 1);
    // d × (H s) = 0: two independent rows.
    const double r0[9] = {s.x, s.y, 1, 0, 0, 0, -d.x * s.x, -d.x * s.y, -d.x};
    const double r1[9] = {0, 0, 0, s.x, s.y, 1, -d.y * s.x, -d.y * s.y, -d.y};
    for (int c = 0; c < 9; ++c) {
      a(2 * i, c) = r0[c];
      a(2 * i + 1, c) = r1[c];
    }
  }
  const detail::Svd sv = detail::svd(a);
  // Rank below 8: all points on a line (or coincident), no unique plane map.
  check_arg(sv.s[7] > 1e-9 * sv.s[0], op, "src", "the points are degenerate (collinear)");
  math::Mat3d hn;
  for (int i = 0; i < 9; ++i) hn(i / 3, i % 3) = sv.v(i, 8);
  math::Mat3d h = math::inverse(td) * hn * ts;
  check_arg(std::abs(h(2, 2)) > 1e-300, op, "src", "the homography maps the origin to infinity");
  h = h / h(2, 2);
  // Refine the 8 free entries on the transfer error.
  std::vector<double> p(8);
  for (int i = 0; i < 8; ++i) p[std::size_t(i)] = h(i / 3, i % 3);
  detail::DenseLmProblem problem(
      [&](std::span<const double> q, std::vector<double>& r, DenseMatrix* jac) {
        r.assign(std::size_t(2 * n), 0.0);
        if (jac) *jac = DenseMatrix(2 * n, 8);
        for (Index i = 0; i < n; ++i) {
          const double x = src[std::size_t(i)].x, y = src[std::size_t(i)].y;
          const double ww = q[6] * x + q[7] * y + 1;
          const double iw = std::abs(ww) > 1e-300 ? 1 / ww : 0;
          const double u = (q[0] * x + q[1] * y + q[2]) * iw;
          const double v = (q[3] * x + q[4] * y + q[5]) * iw;
          r[std::size_t(2 * i)] = u - dst[std::size_t(i)].x;
          r[std::size_t(2 * i + 1)] = v - dst[std::size_t(i)].y;
          if (!jac) continue;
          const double ju[8] = {x * iw, y * iw, iw, 0, 0, 0, -x * u * iw, -y * u * iw};
          const double jv[8] = {0, 0, 0, x * iw, y * iw, iw, -x * v * iw, -y * v * iw};
          for (int c = 0; c < 8; ++c) {
            (*jac)(2 * i, c) = ju[c];
            (*jac)(2 * i + 1, c) = jv[c];
          }
        }
      });
  detail::levenberg_marquardt(problem, p, {}, TermCriteria{10, 1e-15});
  for (int i = 0; i < 8; ++i) h(i / 3, i % 3) = p[std::size_t(i)];
  h(2, 2) = 1;
  return h;
}

}  // namespace vc::calib
