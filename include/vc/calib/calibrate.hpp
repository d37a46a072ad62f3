#pragma once
// Camera calibration from views of a planar target (cv::calibrateCamera,
// cv::calibrateCameraExtended): the intrinsics, the distortion and every view's pose that
// minimise the reprojection error of the target's points.
//
// Method: the intrinsics start from Zhang's closed form (Zhang 2000: each view's homography
// gives two linear constraints on B = K⁻ᵀ K⁻¹; zero skew is a third row) — or, with the
// principal point fixed or fewer than 3 views, from the principal point at the image centre
// and the focal lengths from the homographies' vanishing points (OpenCV's
// initIntrinsicParams2D) —, the distortion from zero, each pose from solve_pnp; then
// Levenberg–Marquardt over all of them together, the free parameters chosen by the options.

#include <array>
#include <span>
#include <vector>

#include "vc/calib/distortion.hpp"
#include "vc/calib/intrinsics.hpp"
#include "vc/calib/pose.hpp"
#include "vc/core/image.hpp"

namespace vc::calib {

struct CalibrateOptions {
  // Start from `guess` (and its distortion) instead of the closed form; needed when the
  // target is not planar (z = 0).
  bool use_intrinsic_guess = false;
  Intrinsics guess;
  Distortion guess_distortion;
  // OpenCV's flags of the same names (CALIB_FIX_PRINCIPAL_POINT, ...). fix_aspect_ratio keeps
  // fx / fy as it starts (1 without a guess); fix_k[i] keeps k(i+1) at its start (0 without a
  // guess). The model: 5 coefficients k1 k2 p1 p2 k3; rational_model adds k4 k5 k6;
  // thin_prism_model adds s1..s4 (12 in all).
  bool fix_principal_point = false;
  bool fix_aspect_ratio = false;
  bool fix_focal_length = false;
  bool zero_tangent_dist = false;
  std::array<bool, 6> fix_k{};
  bool rational_model = false;
  bool thin_prism_model = false;
  // OpenCV's default: 30 iterations or a relative step below DBL_EPSILON.
  TermCriteria criteria{30, 2.220446049250313e-16};
};

struct Calibration {
  Intrinsics camera;
  Distortion distortion;  // 5, 8 or 12 coefficients by the model
  std::vector<Pose> poses;
  double rms = 0;                   // sqrt(sum of squared pixel errors / number of points)
  std::vector<double> view_errors;  // the same per view
  // Standard deviations as calibrateCameraExtended: intrinsics in OpenCV's order fx fy cx cy
  // k1 k2 p1 p2 k3 k4 k5 k6 s1 s2 s3 s4 (0 for a fixed parameter), then each view's rvec and
  // tvec; sigma² = error / (points - free parameters), OpenCV's convention.
  std::array<double, 16> std_intrinsics{};
  std::vector<std::array<double, 6>> std_extrinsics;
  int iterations = 0;
};

// object[v], image[v]: view v's target points and where they were seen (at least 4 each,
// the same counts). Throws InvalidArgument for mismatched or too few points, non-finite
// input, a non-planar target without a guess, and views that constrain no camera (all
// boards parallel to the image, collinear points).
Calibration calibrate_camera(std::span<const std::vector<math::Vec3d>> object,
                             std::span<const std::vector<math::Vec2d>> image, Size2 image_size,
                             const CalibrateOptions& options = {});

}  // namespace vc::calib
