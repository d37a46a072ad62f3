// project_points with its Jacobians (cv::projectPoints).
#include "vc/calib/project.hpp"

#include <cmath>

#include "projection_kernel.hpp"
#include "vc/calib/rodrigues.hpp"
#include "vc/core/error.hpp"

namespace vc::calib {

DenseMatrix ProjectionJacobian::opencv_layout() const {
  const Index rows = rvec.rows(), nd = distortion.cols();
  DenseMatrix j(rows, 10 + nd);
  for (Index r = 0; r < rows; ++r) {
    for (int c = 0; c < 3; ++c) {
      j(r, c) = rvec(r, c);
      j(r, 3 + c) = tvec(r, c);
    }
    for (int c = 0; c < 2; ++c) {
      j(r, 6 + c) = focal(r, c);
      j(r, 8 + c) = principal(r, c);
    }
    for (Index c = 0; c < nd; ++c) j(r, 10 + c) = distortion(r, c);
  }
  return j;
}

std::vector<math::Vec2d> project_points(std::span<const math::Vec3d> object, const Pose& pose,
                                        const Intrinsics& k, const Distortion& d,
                                        ProjectionJacobian* jac) {
  constexpr const char* op = "project_points";
  check_intrinsics(k, op);
  check_arg(std::isfinite(pose.tvec.x) && std::isfinite(pose.tvec.y) && std::isfinite(pose.tvec.z),
            op, "tvec", "must be finite");
  const Index n = Index(object.size());
  DenseMatrix drdr;
  const math::Mat3d rm = rodrigues(pose.rvec, jac ? &drdr : nullptr);
  double rot[9];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rot[r * 3 + c] = rm(r, c);
  const double t[3] = {pose.tvec.x, pose.tvec.y, pose.tvec.z};
  if (jac) {
    check_arg(n <= (Index(1) << 13), op, "object",
              "at most 8192 points when the Jacobians are wanted (the object block is 2N × 3N)");
    jac->rvec = DenseMatrix(2 * n, 3);
    jac->tvec = DenseMatrix(2 * n, 3);
    jac->focal = DenseMatrix(2 * n, 2);
    jac->principal = DenseMatrix(2 * n, 2);
    jac->distortion = DenseMatrix(2 * n, d.count() == 0 ? 5 : d.count());
    jac->skew = DenseMatrix(2 * n, 1);
    jac->object = DenseMatrix(2 * n, 3 * n);
  }
  std::vector<math::Vec2d> out(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i) {
    const auto& p = object[std::size_t(i)];
    check_arg(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z), op, "object",
              "has a non-finite point");
    const double X[3] = {p.x, p.y, p.z};
    double uv[2];
    detail::PointDerivatives der;
    detail::project_one(rot, t, X, k, d, uv, jac ? &der : nullptr);
    out[std::size_t(i)] = {uv[0], uv[1]};
    if (!jac) continue;
    for (int a = 0; a < 2; ++a) {
      const Index row = 2 * i + a;
      for (int c = 0; c < 3; ++c) {
        // d/dt = d/dX_c; d/dr_c = d/dX_c · (dR/dr_c) X; d/dX_obj = d/dX_c · R.
        jac->tvec(row, c) = der.dp[a][c];
        double dr = 0, dobj = 0;
        for (int q = 0; q < 3; ++q) {
          const double dxq =
              drdr(c, q * 3 + 0) * X[0] + drdr(c, q * 3 + 1) * X[1] + drdr(c, q * 3 + 2) * X[2];
          dr += der.dp[a][q] * dxq;
          dobj += der.dp[a][q] * rot[q * 3 + c];
        }
        jac->rvec(row, c) = dr;
        jac->object(row, 3 * i + c) = dobj;
      }
      jac->focal(row, 0) = der.df[a][0];
      jac->focal(row, 1) = der.df[a][1];
      jac->principal(row, a) = 1;
      for (Index c = 0; c < jac->distortion.cols(); ++c) jac->distortion(row, c) = der.dk[a][c];
      jac->skew(row, 0) = der.dskew[a];
    }
  }
  return out;
}

}  // namespace vc::calib
