#pragma once
// Histogram equalisation (Gonzalez & Woods 3.3.1): each channel through the table
//     lut[v] = round(cdf'(v) × M / (N - h[v_min])),  cdf'(v) = sum of h[v_min+1 .. v],
// v_min the smallest value present, N the pixel count — exactly cv::equalizeHist for u8
// (whose product is done in float: count × (255.f / (N - h[v_min])), rounded to nearest even).
// A constant channel is left unchanged. u8 and u16, 1–4 channels (each channel on its own);
// in place allowed.

#include "vc/core/image.hpp"

namespace vc::imgproc {

template <class T>
void equalize_hist(ImageView<const T> src, ImageView<T> dst);
template <class T>
Image<T> equalize_hist(ImageView<const T> src);

}  // namespace vc::imgproc
