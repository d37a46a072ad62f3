#pragma once
// Turning a decoded image upright by its EXIF/TIFF orientation (see orientation.cpp).

#include "vc/core/any_image.hpp"

namespace vc::io::detail {

// Orientation 1..8 as TIFF 6.0 tag 274 defines it; 1 (or any other value) returns the image.
AnyImage orient_upright(AnyImage image, int orientation);

}  // namespace vc::io::detail
