#pragma once
// A camera pose and its estimation from 3D-2D correspondences (cv::solvePnP).
//
// The pose maps object coordinates X to camera coordinates X_c = R(rvec) X + tvec (OpenCV's
// convention: the camera looks down +Z, x right, y down in the image), rvec a Rodrigues vector.

#include <span>

#include "vc/calib/distortion.hpp"
#include "vc/calib/intrinsics.hpp"
#include "vc/math/vec.hpp"

namespace vc::calib {

struct Pose {
  math::Vec3d rvec{0, 0, 0};
  math::Vec3d tvec{0, 0, 0};
};

struct SolvePnpOptions {
  // Start from `guess` instead of the closed-form initialisation.
  bool use_extrinsic_guess = false;
  Pose guess;
  // Levenberg–Marquardt refinement: OpenCV's 20 iterations or a relative step below FLT_EPSILON.
  TermCriteria criteria{20, 1.1920928955078125e-07};
};

// cv::solvePnP with SOLVEPNP_ITERATIVE: the pose minimising the reprojection error of the
// object points onto the observed pixels, through K and the distortion.
// Initialisation: the observed pixels are undistorted to normalised coordinates; if the object
// points lie in a plane (the smallest eigenvalue of their scatter below 1e-3 of the middle
// one) the pose comes from the homography of that plane (at least 4 points), otherwise from
// the DLT of the 3×4 projection (at least 6 points). Then Levenberg–Marquardt over the six
// pose parameters in pixels. Throws InvalidArgument for too few points, mismatched counts,
// non-finite input, or a degenerate configuration (collinear points).
Pose solve_pnp(std::span<const math::Vec3d> object, std::span<const math::Vec2d> pixels,
               const Intrinsics& k, const Distortion& d, const SolvePnpOptions& options = {});

}  // namespace vc::calib
