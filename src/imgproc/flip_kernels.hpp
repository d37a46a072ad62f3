#pragma once
// The mirror row kernel of flip (flip_hwy.cpp, Highway dynamic dispatch). Private to
// vc::imgproc.
#include "vc/core/pixel.hpp"

namespace vc::imgproc::detail {

// Pixel x of d = pixel w - 1 - x of s, for w pixels of pixel_bytes bytes each (any size;
// SIMD for 1, 2, 3, 4, 6, 8 and 12, a byte copy per pixel otherwise). s and d must not
// overlap.
void mirror_row(const void* s, void* d, Index w, int pixel_bytes);

}  // namespace vc::imgproc::detail
