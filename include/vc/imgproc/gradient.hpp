#pragma once
// Image gradients and second derivatives, as OpenCV defines them (correlations, default border
// Reflect101, results of type D saturated after scale · sum + delta):
//   sobel(dx, dy, ksize)  separable derivative kernels of derivative_kernels(): ksize 1, 3, 5, 7
//                         (ksize 1: 3×1 or 1×3, no smoothing) — cv::Sobel.
//   scharr(dx, dy)        3×3 Scharr (dx + dy = 1): [-1 0 1] × [3 10 3] — cv::Scharr.
//   laplacian(ksize)      ∂²/∂x² + ∂²/∂y²: ksize 1 is [0 1 0; 1 -4 1; 0 1 0], ksize 3 is
//                         [2 0 2; 0 -8 0; 2 0 2], larger the sum of two Sobel second derivatives
//                         (computed in f32) — cv::Laplacian.
//   roberts               2×2 cross differences, anchor top-left: gx = I(x,y) - I(x+1,y+1),
//                         gy = I(x+1,y) - I(x,y+1) (Roberts 1963).
//   prewitt(dx, dy)       [-1 0 1] × [1 1 1] (Prewitt 1970).
//   laplacian_of_gaussian Gaussian blur (σ) then the Laplacian, in f32 (Marr & Hildreth 1980).
//   difference_of_gaussians  G_σ1 ∗ I − G_σ2 ∗ I in f32.
// Magnitude and direction of a gradient (gx, gy): L1 |gx| + |gy|, L2 sqrt(gx² + gy²), and
// atan2(gy, gx) in radians in [0, 2π) as cv::phase. The classic course "find all edges":
// edge_map(), in edges.hpp.

#include "vc/core/border.hpp"
#include "vc/core/image.hpp"

namespace vc::imgproc {

struct DerivOptions {
  double scale = 1;
  double delta = 0;
  Border border = Border::Reflect101;
};

template <PixelType S, PixelType D>
void sobel(ImageView<const S> src, ImageView<D> dst, int dx, int dy, int ksize = 3,
           const DerivOptions& options = {});
template <PixelType D, PixelType S>
Image<D> sobel(ImageView<const S> src, int dx, int dy, int ksize = 3,
               const DerivOptions& options = {}) {
  Image<D> out(src.width(), src.height(), src.channels());
  sobel<S, D>(src, out.view(), dx, dy, ksize, options);
  return out;
}

template <PixelType D, PixelType S>
Image<D> scharr(ImageView<const S> src, int dx, int dy, const DerivOptions& options = {}) {
  return sobel<D, S>(src, dx, dy, -1, options);
}

template <PixelType S, PixelType D>
void laplacian(ImageView<const S> src, ImageView<D> dst, int ksize = 1,
               const DerivOptions& options = {});
template <PixelType D, PixelType S>
Image<D> laplacian(ImageView<const S> src, int ksize = 1, const DerivOptions& options = {}) {
  Image<D> out(src.width(), src.height(), src.channels());
  laplacian<S, D>(src, out.view(), ksize, options);
  return out;
}

// dx = 1: the x derivative, dy = 1: the y derivative (exactly one of them).
template <PixelType D, PixelType S>
Image<D> roberts(ImageView<const S> src, int dx, int dy, const DerivOptions& options = {});
template <PixelType D, PixelType S>
Image<D> prewitt(ImageView<const S> src, int dx, int dy, const DerivOptions& options = {});

template <PixelType S>
Image<f32> laplacian_of_gaussian(ImageView<const S> src, double sigma, int ksize = 3,
                                 Border border = Border::Reflect101);
template <PixelType S>
Image<f32> difference_of_gaussians(ImageView<const S> src, double sigma1, double sigma2,
                                   Border border = Border::Reflect101);

enum class GradientNorm { L1, L2 };

// Per element: L1 |gx| + |gy| or L2 sqrt(gx² + gy²) (in f32). gx and gy of the same shape.
template <PixelType T>
Image<f32> gradient_magnitude(ImageView<const T> gx, ImageView<const T> gy,
                              GradientNorm norm = GradientNorm::L2);
// atan2(gy, gx) in radians, in [0, 2π); 0 where both are 0.
template <PixelType T>
Image<f32> gradient_direction(ImageView<const T> gx, ImageView<const T> gy);

}  // namespace vc::imgproc
