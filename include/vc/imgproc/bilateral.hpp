#pragma once
// Bilateral filter (Tomasi & Manduchi, "Bilateral filtering for gray and color images",
// ICCV 1998), as cv::bilateralFilter:
//   dst(p) = Σ_q w(p, q) · src(q) / Σ_q w(p, q),
//   w(p, q) = exp(-|p - q|² / (2 σ_space²)) · exp(-Δ² / (2 σ_colour²))
// over the disc |p - q| ≤ radius, radius = diameter / 2 (or round(1.5 σ_space) when
// diameter ≤ 0). Δ is |src(p) - src(q)| for one channel and the L1 distance
// Σ_c |src_c(p) - src_c(q)| for three (as OpenCV). Weights and sums in f32, result rounded to
// nearest. u8, 1 or 3 channels. Border Reflect101 (default) or any other mode. σ ≤ 0 means 1
// (as OpenCV). dst must not be src.

#include "vc/core/border.hpp"
#include "vc/core/image.hpp"

namespace vc::imgproc {

Image<u8> bilateral_filter(ImageView<const u8> src, int diameter, double sigma_colour,
                           double sigma_space, Border border = Border::Reflect101);

// The per-pixel scalar reference (same tables and summation order). bilateral_filter runs a
// SIMD kernel over bordered planes for 1 and 3 channels (with a Constant border, on the
// interior, where no tap falls outside, and this reference's sum on the frame of width r) and
// gives the same bytes as this reference; tests hold it to that.
Image<u8> bilateral_filter_reference(ImageView<const u8> src, int diameter, double sigma_colour,
                                     double sigma_space, Border border = Border::Reflect101);

}  // namespace vc::imgproc
