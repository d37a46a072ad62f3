#pragma once
// Projection of 3D points through a posed camera with lens distortion (cv::projectPoints):
//   X_c = R(rvec) X + t;  (x, y) = (X_c/Z_c, Y_c/Z_c)  (Z_c = 0 is taken as 1, as OpenCV);
//   (x'', y'') = distort_normalised(d, (x, y));   (u, v) = to_pixel(K, (x'', y''))
// with the derivatives of every pixel coordinate with respect to every parameter, which the
// solvers (solve_pnp, calibrate_camera) are built on.

#include <span>
#include <vector>

#include "vc/calib/dense_matrix.hpp"
#include "vc/calib/distortion.hpp"
#include "vc/calib/intrinsics.hpp"
#include "vc/calib/pose.hpp"
#include "vc/math/vec.hpp"

namespace vc::calib {

// d(u_i, v_i)/d(parameter): row 2i is u of point i, row 2i + 1 its v.
struct ProjectionJacobian {
  DenseMatrix rvec;        // 2N × 3
  DenseMatrix tvec;        // 2N × 3
  DenseMatrix focal;       // 2N × 2: fx, fy
  DenseMatrix principal;   // 2N × 2: cx, cy
  DenseMatrix distortion;  // 2N × d.count() (no distortion: 2N × 5, k1..k3 at 0, as OpenCV)
  DenseMatrix skew;        // 2N × 1
  DenseMatrix object;      // 2N × 3N: d(u_i, v_i)/dX_j (zero unless i = j)

  // cv::projectPoints' single jacobian: 2N × (10 + count) with columns rvec, tvec, fx fy,
  // cx cy, distortion.
  DenseMatrix opencv_layout() const;
};

std::vector<math::Vec2d> project_points(std::span<const math::Vec3d> object, const Pose& pose,
                                        const Intrinsics& k, const Distortion& d,
                                        ProjectionJacobian* jacobian = nullptr);

}  // namespace vc::calib
