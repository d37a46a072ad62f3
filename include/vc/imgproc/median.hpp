#pragma once
// Median filter: dst(x, y, c) = the median of the ksize × ksize window of channel c centred on
// (x, y), as cv::medianBlur — including its border: Replicate (edge pixels repeated).
// ksize odd ≥ 1 (1 copies). Paths:
//   * ksize 3 and 5, any type: SIMD selection networks (Paeth's forgetful selection with
//     min/max on whole vectors of pixels), tested against the scalar reference (nth_element);
//   * ksize ≥ 7, u8: the constant-time histogram median (Perreault & Hébert, "Median filtering
//     in constant time", IEEE TIP 16(9), 2007): per-column histograms slide down, the window
//     histogram slides right; cost per pixel independent of the radius;
//   * ksize ≥ 7, other types: the reference (sorting each window).
// f32 with NaN: order unspecified. dst may be src (a copy is taken).

#include "vc/core/image.hpp"

namespace vc::imgproc {

template <PixelType T>
void median_blur(ImageView<const T> src, ImageView<T> dst, int ksize);

template <PixelType T>
Image<T> median_blur(ImageView<const T> src, int ksize) {
  Image<T> out(src.width(), src.height(), src.channels());
  median_blur<T>(src, out.view(), ksize);
  return out;
}

// The scalar reference: each window copied and std::nth_element.
template <PixelType T>
void median_blur_reference(ImageView<const T> src, ImageView<T> dst, int ksize);

}  // namespace vc::imgproc
