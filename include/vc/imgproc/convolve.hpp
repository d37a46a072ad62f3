#pragma once
// 2D linear filtering with any kernel: correlation and convolution, named right.
//
//   correlate: dst(x, y) = saturate<D>( scale · Σ_j Σ_i k(i, j) · src(x + i - ax, y + j - ay) +
//   delta ) convolve:  the same with the kernel rotated by 180° (flipped(k)), i.e.
//              dst(x, y) = Σ_j Σ_i k(i, j) · src(x - i + ax', y - j + ay')
//
// OpenCV's filter2D is a correlation (its documentation says so; most software calls it
// "convolution"): correlate() equals cv::filter2D with the same kernel, anchor and border.
// For symmetric kernels (Gaussian, box) both are the same.
//
// Sums are computed in f32 from the source converted to f32 (the wider type), then scaled,
// offset, rounded to nearest-even and saturated to D. Two ways to normalise a mask:
//   * normalised(k) divides the weights first (what OpenCV's blur-style kernels do);
//   * options.scale = 1 / kernel_sum(k) keeps the integer weights exact and divides the output
//     once: fewer roundings for integer kernels (CLI --normalise does this).
// Pixels outside the image come from `border` (border_value for Constant). Each channel is
// filtered on its own. dst may be src (a copy is taken).
//
// Method::Auto picks: a rank-one kernel (separate_kernel) goes through the separable engine;
// a large kernel (≥ kFftMinTaps weights) through the FFT (fft.hpp); otherwise the direct sum.
// The three agree within float rounding (tests hold them together).

#include "vc/core/border.hpp"
#include "vc/core/image.hpp"
#include "vc/imgproc/kernel.hpp"

namespace vc::imgproc {

enum class FilterMethod { Auto, Direct, Separable, Fft };

struct FilterOptions {
  Border border = Border::Reflect101;
  double border_value = 0;
  double scale = 1;
  double delta = 0;
  FilterMethod method = FilterMethod::Auto;
};

// Kernels with at least this many weights use the FFT when not separable (Auto).
inline constexpr Index kFftMinTaps = 17 * 17;

template <PixelType S, PixelType D>
void correlate(ImageView<const S> src, ImageView<D> dst, const Kernel& k,
               const FilterOptions& options = {});
template <PixelType S, PixelType D>
void convolve(ImageView<const S> src, ImageView<D> dst, const Kernel& k,
              const FilterOptions& options = {});

template <PixelType D, PixelType S>
Image<D> correlate(ImageView<const S> src, const Kernel& k, const FilterOptions& options = {}) {
  Image<D> out(src.width(), src.height(), src.channels());
  correlate<S, D>(src, out.view(), k, options);
  return out;
}
template <PixelType D, PixelType S>
Image<D> convolve(ImageView<const S> src, const Kernel& k, const FilterOptions& options = {}) {
  Image<D> out(src.width(), src.height(), src.channels());
  convolve<S, D>(src, out.view(), k, options);
  return out;
}

// The scalar reference of the direct path: the double sum above, one pixel at a time, in f32.
template <PixelType S, PixelType D>
void correlate_reference(ImageView<const S> src, ImageView<D> dst, const Kernel& k,
                         const FilterOptions& options = {});

}  // namespace vc::imgproc
