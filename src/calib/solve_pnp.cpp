// solve_pnp: homography or DLT start, then Levenberg–Marquardt (pose.hpp).
#include <cmath>

#include "levenberg_marquardt.hpp"
#include "linalg.hpp"
#include "projection_kernel.hpp"
#include "vc/calib/homography.hpp"
#include "vc/calib/pose.hpp"
#include "vc/calib/rodrigues.hpp"
#include "vc/core/error.hpp"

namespace vc::calib {

namespace {

math::Mat3d rows3(const DenseMatrix& m) {
  math::Mat3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m(i, j);
  return r;
}

// The rotation nearest to m (U Vᵀ) and |m|_F.
math::Mat3d nearest_rotation(const math::Mat3d& m) {
  DenseMatrix a(3, 3);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a(i, j) = m(i, j);
  const detail::Svd d = detail::svd(a);
  math::Mat3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double v = 0;
      for (int k = 0; k < 3; ++k) v += d.u(i, k) * d.v(j, k);
      r(i, j) = v;
    }
  return r;
}

double frobenius(const math::Mat3d& m) {
  double s = 0;
  for (int i = 0; i < 9; ++i) s += m.data()[i] * m.data()[i];
  return std::sqrt(s);
}

// Plane: object points rotated into z = 0 of their own plane, then the homography to the
// normalised image points, decomposed as [r1 r2 t] (Zhang 2000, §3.1).
Pose planar_start(std::span<const math::Vec3d> obj, std::span<const math::Vec2d> norm,
                  const math::Vec3d& mean, const DenseMatrix& v) {
  math::Mat3d rt = rows3(v);  // rows: the scatter's principal axes, the plane normal last
  if (v(0, 2) * v(0, 2) + v(1, 2) * v(1, 2) < 1e-10) rt = math::Mat3d::identity();
  if (math::determinant(rt) < 0) rt = rt * -1.0;
  const math::Vec3d tt = -(rt * mean);
  std::vector<math::Vec2d> xy(obj.size());
  for (std::size_t i = 0; i < obj.size(); ++i) {
    const math::Vec3d q = rt * obj[i] + tt;
    xy[i] = {q.x, q.y};
  }
  const math::Mat3d h = find_homography(xy, norm);
  const double h1 = std::sqrt(h(0, 0) * h(0, 0) + h(1, 0) * h(1, 0) + h(2, 0) * h(2, 0));
  const double h2 = std::sqrt(h(0, 1) * h(0, 1) + h(1, 1) * h(1, 1) + h(2, 1) * h(2, 1));
  const math::Vec3d c1 = math::Vec3d(h(0, 0), h(1, 0), h(2, 0)) / std::max(h1, 1e-300);
  const math::Vec3d c2 = math::Vec3d(h(0, 1), h(1, 1), h(2, 1)) / std::max(h2, 1e-300);
  math::Vec3d t = math::Vec3d(h(0, 2), h(1, 2), h(2, 2)) * (2 / std::max(h1 + h2, 1e-300));
  const math::Vec3d c3 = math::cross(c1, c2);
  const math::Mat3d r0 = math::Mat3d(c1, c2, c3);   // columns
  const math::Mat3d rr = rodrigues(rodrigues(r0));  // the nearest rotation
  t = rr * tt + t;
  return {rodrigues(rr * rt), t};
}

// General position: the DLT of the 3×4 projection [R t] on normalised points.
Pose dlt_start(std::span<const math::Vec3d> obj, std::span<const math::Vec2d> norm) {
  const Index n = Index(obj.size());
  DenseMatrix l(2 * n, 12);
  for (Index i = 0; i < n; ++i) {
    const auto& m = obj[std::size_t(i)];
    const double x = -norm[std::size_t(i)].x, y = -norm[std::size_t(i)].y;
    const double r0[12] = {m.x, m.y, m.z, 1, 0, 0, 0, 0, x * m.x, x * m.y, x * m.z, x};
    const double r1[12] = {0, 0, 0, 0, m.x, m.y, m.z, 1, y * m.x, y * m.y, y * m.z, y};
    for (int c = 0; c < 12; ++c) {
      l(2 * i, c) = r0[c];
      l(2 * i + 1, c) = r1[c];
    }
  }
  const std::vector<double> p = detail::null_vector(l);
  math::Mat3d m;
  math::Vec3d t;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m(r, c) = p[std::size_t(r * 4 + c)];
    t[r] = p[std::size_t(r * 4 + 3)];
  }
  if (math::determinant(m) < 0) {
    m = m * -1.0;
    t = -t;
  }
  const double sc = frobenius(m);
  check_arg(sc > 1e-300, "solve_pnp", "object", "the points are degenerate");
  const math::Mat3d r = nearest_rotation(m);
  return {rodrigues(r), t * (frobenius(r) / sc)};
}

}  // namespace

Pose solve_pnp(std::span<const math::Vec3d> object, std::span<const math::Vec2d> pixels,
               const Intrinsics& k, const Distortion& d, const SolvePnpOptions& o) {
  constexpr const char* op = "solve_pnp";
  check_intrinsics(k, op);
  check_arg(object.size() == pixels.size(), op, "pixels", "must have as many points as object");
  check_arg(object.size() >= 4, op, "object", "needs at least 4 points");
  const Index n = Index(object.size());
  math::Vec3d mean{0, 0, 0};
  for (std::size_t i = 0; i < object.size(); ++i) {
    const auto& p = object[i];
    check_arg(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z), op, "object",
              "has a non-finite point");
    check_arg(std::isfinite(pixels[i].x) && std::isfinite(pixels[i].y), op, "pixels",
              "has a non-finite point");
    mean = mean + p;
  }
  mean = mean / double(n);
  Pose pose = o.guess;
  if (!o.use_extrinsic_guess) {
    const std::vector<math::Vec2d> norm = undistort_points(pixels, k, d);
    DenseMatrix c(n, 3);
    for (Index i = 0; i < n; ++i) {
      const math::Vec3d q = object[std::size_t(i)] - mean;
      c(i, 0) = q.x;
      c(i, 1) = q.y;
      c(i, 2) = q.z;
    }
    const detail::Svd sv = detail::svd(c);  // singular values of the centred points
    check_arg(sv.s[1] > 1e-12 * std::max(sv.s[0], 1e-300), op, "object",
              "the points are collinear: the pose is not determined");
    DenseMatrix vt(3, 3);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) vt(i, j) = sv.v(j, i);
    // Eigenvalues of the scatter are the squared singular values.
    const bool planar = sv.s[2] * sv.s[2] < 1e-3 * sv.s[1] * sv.s[1];
    if (planar) {
      pose = planar_start(object, norm, mean, vt);
    } else {
      check_arg(n >= 6, op, "object", "needs at least 6 points when they are not in a plane");
      pose = dlt_start(object, norm);
    }
  }
  std::vector<double> params = {pose.rvec.x, pose.rvec.y, pose.rvec.z,
                                pose.tvec.x, pose.tvec.y, pose.tvec.z};
  detail::DenseLmProblem problem(
      [&](std::span<const double> q, std::vector<double>& r, DenseMatrix* jac) {
        const detail::PoseRotation pr = detail::pose_rotation(q.data(), q.data() + 3, jac);
        r.assign(std::size_t(2 * n), 0.0);
        if (jac) *jac = DenseMatrix(2 * n, 6);
        for (Index i = 0; i < n; ++i) {
          const auto& p = object[std::size_t(i)];
          const double X[3] = {p.x, p.y, p.z};
          double uv[2];
          detail::PointDerivatives der;
          detail::project_one(pr.rot, pr.t, X, k, d, uv, jac ? &der : nullptr);
          r[std::size_t(2 * i)] = uv[0] - pixels[std::size_t(i)].x;
          r[std::size_t(2 * i + 1)] = uv[1] - pixels[std::size_t(i)].y;
          if (!jac) continue;
          double dpose[2][6];
          detail::pose_derivatives(der, pr, X, dpose);
          for (int a = 0; a < 2; ++a)
            for (int c = 0; c < 6; ++c) (*jac)(2 * i + a, c) = dpose[a][c];
        }
      });
  detail::levenberg_marquardt(problem, params, {}, o.criteria);
  for (double v : params)
    check_arg(std::isfinite(v), op, "object", "the solution is not finite (degenerate input)");
  return {{params[0], params[1], params[2]}, {params[3], params[4], params[5]}};
}

}  // namespace vc::calib
