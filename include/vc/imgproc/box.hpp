#pragma once
// Box filter: the sum (or mean) of the ksize_x × ksize_y window anchored at its centre
// (ksize / 2), as OpenCV's boxFilter / blur:
//     dst(x, y) = saturate<D>( scale · Σ_{j<kh} Σ_{i<kw} src(x + i - kw/2, y + j - kh/2) )
// with scale = 1 / (kw · kh) when normalise, else 1. Constant time per pixel whatever the size:
// a running sum along each row, then a running sum of those down the columns (integer sums for
// integer types, double for f32, so the running sums are exact / do not drift).
// Results are rounded to nearest-even from double. Any Border mode (Constant means
// border_value). Sizes ≥ 1 (even sizes allowed, anchor at ksize / 2). dst may be src.
// Source: McDonnell, "Box-filtering techniques", CGIP 17 (1981).

#include "vc/core/border.hpp"
#include "vc/core/image.hpp"

namespace vc::imgproc {

template <PixelType S, PixelType D>
void box_filter(ImageView<const S> src, ImageView<D> dst, Index ksize_x, Index ksize_y,
                bool normalise = true, Border border = Border::Reflect101, double border_value = 0);

template <PixelType D, PixelType S>
Image<D> box_filter(ImageView<const S> src, Index ksize_x, Index ksize_y, bool normalise = true,
                    Border border = Border::Reflect101) {
  Image<D> out(src.width(), src.height(), src.channels());
  box_filter<S, D>(src, out.view(), ksize_x, ksize_y, normalise, border);
  return out;
}

// The mean over a k × k window (cv::blur), same type in and out.
template <PixelType T>
Image<T> box_blur(ImageView<const T> src, Index ksize, Border border = Border::Reflect101) {
  return box_filter<T, T>(src, ksize, ksize, true, border);
}

// The direct reference: every window summed from scratch (O(kw·kh) per pixel).
template <PixelType S, PixelType D>
void box_filter_reference(ImageView<const S> src, ImageView<D> dst, Index ksize_x, Index ksize_y,
                          bool normalise = true, Border border = Border::Reflect101,
                          double border_value = 0);

}  // namespace vc::imgproc
