#pragma once
// Remap with a map: dst(x, y) = src(map_x(x, y), map_y(x, y)), interpolated (cv::remap with
// two f32 maps). Map positions are rounded to 1/32 pixel (nearest: to the pixel) as
// OpenCV's remap does, then sampled as warp.hpp describes. Positions whose taps leave the
// source take the border. dst has the maps' size and src's channels; not in place.

#include <array>

#include "vc/core/border.hpp"
#include "vc/core/image.hpp"
#include "vc/imgproc/interpolation.hpp"

namespace vc::imgproc {

struct RemapOptions {
  Interpolation interp = Interpolation::Linear;  // Nearest, Linear, Cubic, Lanczos4
  Border border = Border::Constant;
  std::array<double, 4> border_value{};
};

template <class T>
void remap(ImageView<const T> src, ImageView<T> dst, ImageView<const f32> map_x,
           ImageView<const f32> map_y, const RemapOptions& options = {});
template <class T>
Image<T> remap(ImageView<const T> src, ImageView<const f32> map_x, ImageView<const f32> map_y,
               const RemapOptions& options = {});

// Remap with OpenCV's fixed-point maps (CV_16SC2 + CV_16UC1, as cv::convertMaps and
// cv::initUndistortRectifyMap make them): map_xy (2 channels) holds the integer source
// position (x, y) and map_frac the fraction index fy · 32 + fx in 1/32 pixel (only its low
// 10 bits count). Nearest rounds the position with the fraction, as OpenCV; map_frac may be
// empty for Nearest, and the integer positions are then taken as they are. Gives cv::remap's
// pixels with these maps.
template <class T>
void remap(ImageView<const T> src, ImageView<T> dst, ImageView<const s16> map_xy,
           ImageView<const u16> map_frac, const RemapOptions& options = {});
template <class T>
Image<T> remap(ImageView<const T> src, ImageView<const s16> map_xy, ImageView<const u16> map_frac,
               const RemapOptions& options = {});

namespace detail {
// The scalar reference of remap: positions by the scalar formula and every pixel through
// the generic sampler; the SIMD bilinear u8 path is tested against it bit for bit.
template <class T>
void remap_reference(ImageView<const T> src, ImageView<T> dst, ImageView<const f32> map_x,
                     ImageView<const f32> map_y, const RemapOptions& options = {});
}  // namespace detail

}  // namespace vc::imgproc
