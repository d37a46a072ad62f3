#pragma once
// The Rodrigues rotation formula (cv::Rodrigues): a rotation vector r (axis r/|r|, angle |r|
// radians, right-handed) and its 3×3 rotation matrix
//   R = cos θ I + (1 - cos θ) u uᵀ + sin θ [u]×,    θ = |r|, u = r / θ
// with the derivatives of one with respect to the other in OpenCV's layouts.

#include "vc/calib/dense_matrix.hpp"
#include "vc/math/mat.hpp"
#include "vc/math/vec.hpp"

namespace vc::calib {

// r -> R. With jacobian, *jacobian becomes 3 × 9: row i holds dR/dr_i, R's elements row by row
// (cv::Rodrigues' 3×9 output). θ below DBL_EPSILON gives the identity. r finite.
math::Mat3d rodrigues(const math::Vec3d& r, DenseMatrix* jacobian = nullptr);

// R -> r, |r| in [0, π]. R is first replaced by the nearest rotation (U Vᵀ of its SVD), as
// OpenCV does. With jacobian, *jacobian becomes 9 × 3: row k holds dr/dR_k, R's elements row by
// row (cv::Rodrigues' 9×3 output); it is 0 at θ = π (where r is not differentiable) and at
// θ = 0 the derivative of the skew part. Below 1e-5 rad r is w / 2, w = (R21 - R12, R02 - R20,
// R10 - R01), where OpenCV returns 0. Entries of R must be finite and within ±100 (as
// OpenCV's check); otherwise InvalidArgument.
math::Vec3d rodrigues(const math::Mat3d& rotation, DenseMatrix* jacobian = nullptr);

}  // namespace vc::calib
