#pragma once
// One point through the camera with its derivatives: the kernel of project_points and of the
// calibration solver (which needs the derivatives of every point but not DenseMatrix
// per view).

#include <cmath>

#include "vc/calib/dense_matrix.hpp"
#include "vc/calib/distortion.hpp"
#include "vc/calib/intrinsics.hpp"
#include "vc/calib/rodrigues.hpp"

namespace vc::calib::detail {

// Derivatives of (u, v) for one point.
struct PointDerivatives {
  double dp[2][3];   // d(u, v)/d(X_c, Y_c, Z_c), the camera-frame point
  double dk[2][12];  // d(u, v)/d(distortion coefficient)
  double df[2][2];   // d(u, v)/d(fx, fy)
  double dskew[2];   // d(u, v)/d skew
};

// rot row-major 3×3. Returns (u, v); with der, fills it. Follows cv::projectPoints' formulas
// (z = 0 taken as 1).
inline void project_one(const double rot[9], const double t[3], const double X[3],
                        const Intrinsics& k, const Distortion& d, double uv[2],
                        PointDerivatives* der, double pc_out[3] = nullptr) {
  const double Xc = rot[0] * X[0] + rot[1] * X[1] + rot[2] * X[2] + t[0];
  const double Yc = rot[3] * X[0] + rot[4] * X[1] + rot[5] * X[2] + t[1];
  const double Zc = rot[6] * X[0] + rot[7] * X[1] + rot[8] * X[2] + t[2];
  if (pc_out) {
    pc_out[0] = Xc;
    pc_out[1] = Yc;
    pc_out[2] = Zc;
  }
  const double z = Zc != 0 ? 1. / Zc : 1;
  const double x = Xc * z, y = Yc * z;
  const double r2 = x * x + y * y, r4 = r2 * r2, r6 = r4 * r2;
  const double a1 = 2 * x * y, a2 = r2 + 2 * x * x, a3 = r2 + 2 * y * y;
  const double cdist = 1 + d[0] * r2 + d[1] * r4 + d[4] * r6;
  const double icdist2 = 1. / (1 + d[5] * r2 + d[6] * r4 + d[7] * r6);
  const double xd = x * cdist * icdist2 + d[2] * a1 + d[3] * a2 + d[8] * r2 + d[9] * r4;
  const double yd = y * cdist * icdist2 + d[2] * a3 + d[3] * a1 + d[10] * r2 + d[11] * r4;
  uv[0] = xd * k.fx + k.skew * yd + k.cx;
  uv[1] = yd * k.fy + k.cy;
  if (!der) return;
  // d(xd, yd)/d(x, y).
  const double dcdist_dr2 = d[0] + 2 * d[1] * r2 + 3 * d[4] * r4;
  const double dicdist2_dr2 = -icdist2 * icdist2 * (d[5] + 2 * d[6] * r2 + 3 * d[7] * r4);
  const double radial = cdist * icdist2;
  const double dradial_dr2 = dcdist_dr2 * icdist2 + cdist * dicdist2_dr2;
  const double dxd_dr2 = x * dradial_dr2 + d[3] + d[8] + 2 * d[9] * r2;
  const double dyd_dr2 = y * dradial_dr2 + d[2] + d[10] + 2 * d[11] * r2;
  const double dxd_dx = radial + dxd_dr2 * 2 * x + d[2] * 2 * y + d[3] * 4 * x;
  const double dxd_dy = dxd_dr2 * 2 * y + d[2] * 2 * x;
  const double dyd_dx = dyd_dr2 * 2 * x + d[3] * 2 * y;
  const double dyd_dy = radial + dyd_dr2 * 2 * y + d[2] * 4 * y + d[3] * 2 * x;
  // d(u, v)/d(xd, yd) = [fx skew; 0 fy].
  const double du_dx = k.fx * dxd_dx + k.skew * dyd_dx, du_dy = k.fx * dxd_dy + k.skew * dyd_dy;
  const double dv_dx = k.fy * dyd_dx, dv_dy = k.fy * dyd_dy;
  // d(x, y)/d(Xc, Yc, Zc) = [z 0 -x z; 0 z -y z].
  der->dp[0][0] = du_dx * z;
  der->dp[0][1] = du_dy * z;
  der->dp[0][2] = -(du_dx * x + du_dy * y) * z;
  der->dp[1][0] = dv_dx * z;
  der->dp[1][1] = dv_dy * z;
  der->dp[1][2] = -(dv_dx * x + dv_dy * y) * z;
  // d(xd, yd)/d(coefficient), then through [fx skew; 0 fy].
  const double gx[12] = {x * icdist2 * r2,
                         x * icdist2 * r4,
                         a1,
                         a2,
                         x * icdist2 * r6,
                         -x * cdist * icdist2 * icdist2 * r2,
                         -x * cdist * icdist2 * icdist2 * r4,
                         -x * cdist * icdist2 * icdist2 * r6,
                         r2,
                         r4,
                         0,
                         0};
  const double gy[12] = {y * icdist2 * r2,
                         y * icdist2 * r4,
                         a3,
                         a1,
                         y * icdist2 * r6,
                         -y * cdist * icdist2 * icdist2 * r2,
                         -y * cdist * icdist2 * icdist2 * r4,
                         -y * cdist * icdist2 * icdist2 * r6,
                         0,
                         0,
                         r2,
                         r4};
  for (int i = 0; i < 12; ++i) {
    der->dk[0][i] = k.fx * gx[i] + k.skew * gy[i];
    der->dk[1][i] = k.fy * gy[i];
  }
  der->df[0][0] = xd;
  der->df[0][1] = 0;
  der->df[1][0] = 0;
  der->df[1][1] = yd;
  der->dskew[0] = yd;
  der->dskew[1] = 0;
}

// A pose as project_one takes it: R row-major, t, and dR/dr (3 × 9) when derivatives are
// wanted.
struct PoseRotation {
  double rot[9];
  double t[3];
  DenseMatrix drdr;
};
inline PoseRotation pose_rotation(const double rvec[3], const double tvec[3], bool derivatives) {
  PoseRotation p;
  const math::Mat3d rm =
      rodrigues(math::Vec3d(rvec[0], rvec[1], rvec[2]), derivatives ? &p.drdr : nullptr);
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) p.rot[a * 3 + b] = rm(a, b);
    p.t[a] = tvec[a];
  }
  return p;
}

// d(u, v)/d(rvec, tvec) of object point X: d/dt = d/dX_c, d/dr_c = d/dX_c · (dR/dr_c) X.
inline void pose_derivatives(const PointDerivatives& der, const PoseRotation& p, const double X[3],
                             double out[2][6]) {
  for (int a = 0; a < 2; ++a)
    for (int c = 0; c < 3; ++c) {
      double dr = 0;
      for (int m = 0; m < 3; ++m)
        dr += der.dp[a][m] *
              (p.drdr(c, m * 3) * X[0] + p.drdr(c, m * 3 + 1) * X[1] + p.drdr(c, m * 3 + 2) * X[2]);
      out[a][c] = dr;
      out[a][3 + c] = der.dp[a][c];
    }
}

}  // namespace vc::calib::detail
