#pragma once
// The plane-to-image homography from point correspondences (cv::findHomography with method
// 0, all points): H with dst ~ H src, by the normalised DLT (Hartley 1997: points centred and
// scaled to mean distance √2, H the null vector of the 2N × 9 system) refined by
// Levenberg–Marquardt on the transfer error |dst - H(src)|² (10 iterations), H(2,2) = 1.

#include <span>

#include "vc/math/mat.hpp"
#include "vc/math/vec.hpp"

namespace vc::calib {

// At least 4 correspondences, finite, not all on a line; otherwise InvalidArgument.
math::Mat3d find_homography(std::span<const math::Vec2d> src, std::span<const math::Vec2d> dst);

}  // namespace vc::calib
