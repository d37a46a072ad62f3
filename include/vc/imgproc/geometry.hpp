#pragma once
// Geometric transforms built on the warps (warp.hpp): flips, and the forward matrices of
// translation, rotation about a point, shear and scale, with convenience functions that
// apply them by reverse mapping. Matrices map source pixel coordinates (x right, y down,
// origin at the centre of the top-left pixel) to destination coordinates.

#include "vc/core/image.hpp"
#include "vc/imgproc/warp.hpp"
#include "vc/math/mat.hpp"

namespace vc::imgproc {

// Horizontal mirrors left and right (x -> w-1-x), Vertical top and bottom, Both is a 180°
// rotation (cv::flip with 1, 0, -1).
enum class FlipMode { Horizontal, Vertical, Both };
template <class T>
void flip(ImageView<const T> src, ImageView<T> dst, FlipMode mode);
template <class T>
Image<T> flip(ImageView<const T> src, FlipMode mode);
namespace detail {
// The scalar reference of flip: dst(x, y) = src(w-1-x or x, h-1-y or y), one element at a time.
template <class T>
void flip_reference(ImageView<const T> src, ImageView<T> dst, FlipMode mode);
}  // namespace detail

// [1 0 dx; 0 1 dy; 0 0 1].
math::Mat3d translation_matrix(double dx, double dy);
// Rotation by angle_deg counter-clockwise as seen on screen (y down), about (cx, cy), with
// uniform scale: cv::getRotationMatrix2D's matrix.
math::Mat3d rotation_matrix(double cx, double cy, double angle_deg, double scale = 1.0);
// [1 kx 0; ky 1 0; 0 0 1]: x' = x + kx y, y' = ky x + y.
math::Mat3d shear_matrix(double kx, double ky);
// [sx 0 0; 0 sy 0; 0 0 1].
math::Mat3d scale_matrix(double sx, double sy);

// Rotates about `center` (default: the image centre ((w-1)/2, (h-1)/2)). With expand the
// output grows to hold the whole rotated image (and the rotation is about its centre).
struct RotateOptions {
  double cx = NAN, cy = NAN;
  bool expand = false;
  WarpOptions warp{};
};
template <class T>
Image<T> rotate(ImageView<const T> src, double angle_deg, const RotateOptions& options = {});
// Shears by kx, ky (finite, |kx ky| != 1) into an output just large enough for the result.
template <class T>
Image<T> shear(ImageView<const T> src, double kx, double ky, const WarpOptions& options = {});
// Moves the picture by (dx, dy) pixels inside a frame of the source's size.
template <class T>
Image<T> translate(ImageView<const T> src, double dx, double dy, const WarpOptions& options = {});

}  // namespace vc::imgproc
