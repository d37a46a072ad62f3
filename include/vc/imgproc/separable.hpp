#pragma once
// Separable linear filtering (a row pass, then a column pass), as OpenCV's sepFilter2D:
//     dst(x, y) = saturate<D>( Σ_j ky[j] · Σ_i kx[i] · src(x + i - ax, y + j - ay) + delta )
// This is a correlation (no kernel flip), like sepFilter2D. Pixels outside the image come from
// `border` (border_value for Border::Constant). The row pass is computed in f32 from the source
// converted to f32, the column pass in f32, then rounded to nearest-even and saturated to D.
// Each channel is filtered on its own. dst may be src (a copy of the source is then taken).
// Anchors -1 mean the centre (size / 2).
//
// Difference from OpenCV to know: for u8 -> u8 with symmetric smoothing kernels OpenCV
// quantises the kernels to 8 fraction bits and works in integers; here the weights stay f32,
// so results can differ by 1 where OpenCV's quantised weights round the other way.
// (gaussian_blur reproduces OpenCV's fixed-point Gaussian bit-exactly; see gaussian.hpp.)

#include <span>

#include "vc/core/border.hpp"
#include "vc/core/image.hpp"

namespace vc::imgproc {

struct SeparableOptions {
  Border border = Border::Reflect101;
  double border_value = 0;  // for Border::Constant
  double delta = 0;         // added to every result before rounding
  Index anchor_x = -1;      // -1: kx.size() / 2
  Index anchor_y = -1;      // -1: ky.size() / 2
};

template <PixelType S, PixelType D>
void separable_filter(ImageView<const S> src, ImageView<D> dst, std::span<const float> kx,
                      std::span<const float> ky, const SeparableOptions& options = {});

template <PixelType D, PixelType S>
Image<D> separable_filter(ImageView<const S> src, std::span<const float> kx,
                          std::span<const float> ky, const SeparableOptions& options = {}) {
  Image<D> out(src.width(), src.height(), src.channels());
  separable_filter<S, D>(src, out.view(), kx, ky, options);
  return out;
}

// The scalar reference of separable_filter (same results, always compiled and tested).
template <PixelType S, PixelType D>
void separable_filter_reference(ImageView<const S> src, ImageView<D> dst, std::span<const float> kx,
                                std::span<const float> ky, const SeparableOptions& options = {});

}  // namespace vc::imgproc
