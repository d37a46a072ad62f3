#pragma once
// Pixel classification into a binary image by a box in colour space, as cv::inRange:
//     dst(x, y) = 255 if lower[c] <= src(x, y, c) <= upper[c] for every channel c, else 0.
// For integer pixel types the bounds are first rounded to integers (to nearest, ties to even,
// as OpenCV's saturate_cast<int>), so in_range(v, 10.5, 20.5) keeps 10..20; for f32 they are
// converted to float. An empty box (lower > upper after rounding) gives an all-zero image.

#include <span>

#include "vc/core/image.hpp"

namespace vc::imgproc {

// lower and upper hold one bound per channel, or one bound for every channel; finite (f32
// also takes ±infinity). src: u8, u16, s16 or f32, 1–4 channels; dst: u8, one channel, the
// size of src. Not in place (dst has one channel).
template <PixelType T>
void in_range(ImageView<const T> src, ImageView<u8> dst, std::span<const double> lower,
              std::span<const double> upper);
template <PixelType T>
Image<u8> in_range(ImageView<const T> src, std::span<const double> lower,
                   std::span<const double> upper);
// One pair of bounds for every channel.
template <PixelType T>
Image<u8> in_range(ImageView<const T> src, double lower, double upper) {
  return in_range<T>(src, std::span<const double>(&lower, 1), std::span<const double>(&upper, 1));
}

}  // namespace vc::imgproc
