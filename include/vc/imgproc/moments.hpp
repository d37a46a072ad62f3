#pragma once
// Image moments, as cv::moments and cv::HuMoments, and the shape measures the course derives
// from them.
//
//   spatial     m_ab  = Σ_x Σ_y x^a y^b I(x, y)                    (a + b <= 3)
//   central     μ_ab  = Σ_x Σ_y (x - x̄)^a (y - ȳ)^b I(x, y),   x̄ = m10 / m00, ȳ = m01 / m00
//   normalised  η_ab  = μ_ab / m00^(1 + (a + b) / 2)                (a + b >= 2)
// Pixel (x, y) is the point (x, y) (OpenCV's convention; no half-pixel offset). Integer images
// are summed exactly (128-bit integers, then one rounding to double), so the moments do not
// depend on the order of the sums; the central moments come from the spatial ones by OpenCV's
// formulas. f32 images are summed in double, row by row.
// Hu (1962): the seven invariants of the normalised moments (cv::HuMoments' formulas).

#include <array>
#include <vector>

#include "vc/core/image.hpp"

namespace vc::imgproc {

struct Moments {
  double m00 = 0, m10 = 0, m01 = 0, m20 = 0, m11 = 0, m02 = 0, m30 = 0, m21 = 0, m12 = 0, m03 = 0;
  double mu20 = 0, mu11 = 0, mu02 = 0, mu30 = 0, mu21 = 0, mu12 = 0, mu03 = 0;
  double nu20 = 0, nu11 = 0, nu02 = 0, nu30 = 0, nu21 = 0, nu12 = 0, nu03 = 0;
  // The centroid (x̄, ȳ); (0, 0) when m00 is 0.
  double cx() const { return m00 != 0 ? m10 / m00 : 0; }
  double cy() const { return m00 != 0 ? m01 / m00 : 0; }
};

// Moments of one channel of src (u8, u16, s16, f32). With binary, every non-zero pixel counts
// as 1 (cv::moments(src, true)).
template <PixelType T>
Moments moments(ImageView<const T> src, bool binary = false);

// The spatial moments given, the central and normalised ones filled in (OpenCV's completion).
Moments complete_moments(double m00, double m10, double m01, double m20, double m11, double m02,
                         double m30, double m21, double m12, double m03);

// The moments of each label's pixels (as moments of the label's binary mask), for labels
// 0..count-1 of a label image; labels outside that range are ignored.
std::vector<Moments> label_moments(ImageView<const s32> labels, Index count);

// Hu's seven invariants h1..h7 (translation, scale and rotation invariant; h7 changes sign
// under reflection).
std::array<double, 7> hu_moments(const Moments& m);

// The orientation of the principal axis, ½·atan2(2μ11, μ20 − μ02), in radians in (−π/2, π/2],
// measured from the x axis towards +y (clockwise on the screen, where y points down).
double orientation(const Moments& m);

// The eccentricity of the ellipse with the same second moments: √(1 − λ2/λ1), λ1 >= λ2 the
// eigenvalues of [μ20 μ11; μ11 μ02] (0 for a disc, → 1 for a line; as
// skimage.measure.regionprops' eccentricity). 0 when the moments are all zero.
double eccentricity(const Moments& m);

}  // namespace vc::imgproc
