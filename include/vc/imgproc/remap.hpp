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

namespace detail {
// The scalar reference of remap: positions by the scalar formula and every pixel through
// the generic sampler; the SIMD bilinear u8 path is tested against it bit for bit.
template <class T>
void remap_reference(ImageView<const T> src, ImageView<T> dst, ImageView<const f32> map_x,
                     ImageView<const f32> map_y, const RemapOptions& options = {});
}  // namespace detail

}  // namespace vc::imgproc
