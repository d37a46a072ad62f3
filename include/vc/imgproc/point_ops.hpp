#pragma once
// Point operations I'(x, y) = F(I(x, y)), applied to every channel alike (Gonzalez & Woods,
// "Digital Image Processing", ch. 3.2). M is the type's full scale: 255 (u8), 65535 (u16),
// 1 (f32). Results are rounded to nearest (ties to even) and clipped to [0, M]: a contrast
// gain never wraps round into black spots. f32 results are clipped to [0, 1] as well.
//
// Every function has an overload writing into dst (same size and channels as src; dst may be
// src itself: in place) and one returning a new image. u8 and u16 run through a look-up table
// built once per call (lut.hpp); f32 evaluates F per pixel. Rows are split over threads.

#include <functional>

#include "vc/core/image.hpp"
#include "vc/core/parallel.hpp"

namespace vc::imgproc {

// I' = M - I.
template <class T>
void negate(ImageView<const T> src, ImageView<T> dst);
template <class T>
Image<T> negate(ImageView<const T> src);

// I' = clip(I + b); b in the units of T (e.g. -255..255 for u8), finite.
template <class T>
void brightness(ImageView<const T> src, ImageView<T> dst, double b);
template <class T>
Image<T> brightness(ImageView<const T> src, double b);

// I' = clip(gain × I + bias); gain >= 0, bias in the units of T, both finite.
template <class T>
void contrast(ImageView<const T> src, ImageView<T> dst, double gain, double bias = 0);
template <class T>
Image<T> contrast(ImageView<const T> src, double gain, double bias = 0);

// I' = M × (I / M)^gamma; gamma > 0 and finite (gamma < 1 brightens the shadows).
template <class T>
void gamma(ImageView<const T> src, ImageView<T> dst, double gamma);
template <class T>
Image<T> gamma(ImageView<const T> src, double gamma);

// Solarisation (Sabattier effect): I' = I > t ? M - I : I; t in [0, M].
template <class T>
void solarise(ImageView<const T> src, ImageView<T> dst, double threshold);
template <class T>
Image<T> solarise(ImageView<const T> src, double threshold);

// Linear stretch of each channel: I' = clip((I - lo) × M / (hi - lo)). With percentile p in
// [0, 50): lo and hi are the p-th and (100 - p)-th percentiles of the channel (the smallest
// value v with at least p % of the pixels <= v), so outliers do not set the range; p = 0 is
// the min–max stretch. A constant channel is left unchanged. Returns nothing useful for f32
// beyond the same definition (percentiles from the sorted values).
template <class T>
void stretch(ImageView<const T> src, ImageView<T> dst, double percentile = 0);
template <class T>
Image<T> stretch(ImageView<const T> src, double percentile = 0);

// Quantisation to `levels` evenly spaced grey levels (2..M+1 for integer types):
// I' = round(floor(I × levels / (M + 1)) × M / (levels - 1)); for f32 with M + 1 read as 1.
template <class T>
void quantise(ImageView<const T> src, ImageView<T> dst, int levels);
template <class T>
Image<T> quantise(ImageView<const T> src, int levels);

// Any per-element function: dst(x, y, c) = f(src(x, y, c)). f must be safe to call from
// several threads at once. Sizes and channels must match; in place is allowed.
template <class T, class F>
void map_pixels(ImageView<const T> src, ImageView<T> dst, const F& f) {
  check_same_shape("map_pixels", src, dst);
  const Index n = src.row_elements();
  parallel_rows(src.height(), n, [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y) {
      const T* s = src.row(y);
      T* d = dst.row(y);
      for (Index i = 0; i < n; ++i) d[i] = f(s[i]);
    }
  });
}

namespace detail {
// The scalar reference of a point operation F (values in double): dst = clip(round(F(src))).
template <class T>
void point_reference(ImageView<const T> src, ImageView<T> dst,
                     const std::function<double(double)>& f);
}  // namespace detail

}  // namespace vc::imgproc
