#pragma once
// SIMD kernel of the circles' radius histogram (circle_radius_hwy.cpp, chosen at run time).
// Private to vc::imgproc; the scalar reference is hough_circles_reference (estimate_radius).
#include <cstdint>

#include "vc/core/pixel.hpp"

namespace vc::imgproc::hough {

// For each point (xs[i], ys[i]), i < n, whose squared distance r2 = dx * dx + dy * dy to
// (cx, cy) (floats, no fused multiply-add) is in [lo, hi]: one count in
// hist[clamp(cvRound((sqrt(r2) - min_r) / dp * 10), 0, nbins - 1)]. Points out of the range
// count in hist[nbins], which the caller ignores (hist holds nbins + 1 ints). nbins < 2^22.
void radius_histogram(const float* xs, const float* ys, Index n, float cx, float cy, float lo,
                      float hi, float min_r, float dp, int nbins, std::int32_t* hist);

}  // namespace vc::imgproc::hough
