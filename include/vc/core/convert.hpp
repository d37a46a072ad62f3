#pragma once
// Element-type conversion with scale and offset:
//     dst(x, y, c) = saturate<D>(src(x, y, c) * scale + offset)
// computed in float (as OpenCV's convertTo), rounded to nearest with ties to even, clamped to
// D's range; NaN becomes 0 in integer types. Sizes and channel counts must match; src and dst
// may be the same memory only when S and D are the same type.
//
// u8 -> f32 and f32 -> u8 have SIMD kernels (Highway dynamic dispatch, convert_hwy.cpp) that
// give the same bytes as the scalar reference convert_reference(). s32 (label images)
// converts exactly between integer types at scale 1 and offset 0; with a scale or offset, or
// to f32, it goes through float and is exact only for |values| <= 2^24.

#include "vc/core/image.hpp"

namespace vc {

template <PixelType S, PixelType D>
void convert(ImageView<const S> src, ImageView<D> dst, float scale = 1.f, float offset = 0.f);

template <PixelType D, PixelType S>
Image<D> convert_to(ImageView<const S> src, float scale = 1.f, float offset = 0.f) {
  Image<D> out(src.width(), src.height(), src.channels());
  convert<S, D>(src, out.view(), scale, offset);
  return out;
}

// The scalar reference, always compiled: what the SIMD paths are tested against.
template <PixelType S, PixelType D>
void convert_reference(ImageView<const S> src, ImageView<D> dst, float scale = 1.f,
                       float offset = 0.f);

// Sets every element of channel c to value[c] (value has at least channels() entries).
template <PixelType T>
void fill(ImageView<T> dst, const double* value);
template <PixelType T>
void fill(ImageView<T> dst, double value);

// Copies pixels; sizes and channels must match (the views may not overlap).
template <PixelType T>
void copy(ImageView<const T> src, ImageView<T> dst);

// The name of the SIMD target chosen at run time for this machine (e.g. "AVX2").
const char* simd_target_name();

}  // namespace vc
