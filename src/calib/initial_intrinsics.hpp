#pragma once
// The closed-form start of a calibration: K from the views' plane-to-image homographies.

#include <optional>
#include <span>

#include "vc/calib/intrinsics.hpp"
#include "vc/core/image.hpp"
#include "vc/math/mat.hpp"

namespace vc::calib::detail {

// Zhang 2000 §3.1 with zero skew: B = K⁻ᵀ K⁻¹ from h1ᵀ B h2 = 0, h1ᵀ B h1 = h2ᵀ B h2 for
// every view and B12 = 0, in image coordinates normalised to about ±1 for conditioning.
// nullopt when the views do not determine it (fewer than 3, or B not that of a camera).
std::optional<Intrinsics> zhang_intrinsics(std::span<const math::Mat3d> homographies,
                                           Size2 image_size);

// OpenCV's initIntrinsicParams2D: the principal point at the image centre ((w-1)/2,
// (h-1)/2), 1/fx² and 1/fy² by least squares from the orthogonality of each view's two plane
// axes and of their diagonals. Throws InvalidArgument (naming `op`) when the views do not
// determine the focal lengths (every board parallel to the image plane).
Intrinsics centred_intrinsics(std::span<const math::Mat3d> homographies, Size2 image_size,
                              const char* op);

}  // namespace vc::calib::detail
