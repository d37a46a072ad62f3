#pragma once
// Affine and perspective warps by reverse mapping: every destination pixel (x, y) is
// sampled from the source at M^-1 (x, y, 1), so rotations and shears leave no holes.
// M is the forward map (source -> destination), as cv::warpAffine and cv::warpPerspective
// take it; with WarpOptions::inverse_map it is the destination -> source map instead.
//
// Arithmetic (as OpenCV, so that the results are equal): the inverse is taken in double;
// affine source positions are accumulated in 10-bit fixed point along each row and rounded
// to 1/32 pixel; perspective positions are computed in double per pixel (in blocks of 64
// columns from the block's first column, as OpenCV) and rounded to 1/32 pixel. Samples are
// interpolated by the tables of interpolation.hpp. Positions whose taps fall outside the
// source take `border` (Constant: `border_value`).
//
// u8, u16, f32; 1–4 channels. dst has options.size (default: the source size) and src's
// channels; not in place.

#include <array>

#include "vc/core/border.hpp"
#include "vc/core/image.hpp"
#include "vc/imgproc/interpolation.hpp"
#include "vc/math/mat.hpp"

namespace vc::imgproc {

struct WarpOptions {
  Interpolation interp = Interpolation::Linear;  // Nearest, Linear, Cubic, Lanczos4
  Border border = Border::Constant;
  std::array<double, 4> border_value{};  // per channel, for Border::Constant
  Size2 size{};                          // output size; {0, 0}: the source's
  bool inverse_map = false;              // m maps destination -> source
};

// m: only the top two rows (a b c / d e f) are used. Throws when m is singular or not finite.
template <class T>
void warp_affine(ImageView<const T> src, ImageView<T> dst, const math::Mat3d& m,
                 const WarpOptions& options = {});
template <class T>
Image<T> warp_affine(ImageView<const T> src, const math::Mat3d& m, const WarpOptions& options = {});

// m: a 3 × 3 homography. Throws when m is singular or not finite.
template <class T>
void warp_perspective(ImageView<const T> src, ImageView<T> dst, const math::Mat3d& m,
                      const WarpOptions& options = {});
template <class T>
Image<T> warp_perspective(ImageView<const T> src, const math::Mat3d& m,
                          const WarpOptions& options = {});

namespace detail {
// The scalar reference of warp_affine: positions by the plain loop and every pixel through
// the generic sampler; the SIMD bilinear u8 path is tested against it bit for bit.
template <class T>
void warp_affine_reference(ImageView<const T> src, ImageView<T> dst, const math::Mat3d& m,
                           const WarpOptions& options = {});
// The scalar reference of warp_perspective: every pixel's position by the scalar formula
// and every pixel through the generic sampler; the SIMD bilinear u8 path is tested against
// it bit for bit.
template <class T>
void warp_perspective_reference(ImageView<const T> src, ImageView<T> dst, const math::Mat3d& m,
                                const WarpOptions& options = {});
}  // namespace detail

}  // namespace vc::imgproc
