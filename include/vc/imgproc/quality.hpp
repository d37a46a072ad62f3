#pragma once
// Image quality measures between two images of the same shape and type (all channels):
//   mse  = mean of (a - b)² over every element;
//   psnr = 10 · log10(peak² / mse) dB, peak = the type's full scale (255 for u8, 1 for f32);
//          +infinity when the images are equal;
//   ssim = the mean SSIM of Wang, Bovik, Sheikh & Simoncelli, "Image quality assessment: from
//          error visibility to structural similarity", IEEE TIP 13(4), 2004: local statistics
//          under an 11 × 11 Gaussian window (σ = 1.5), C1 = (0.01·L)², C2 = (0.03·L)², L = peak,
//          averaged over the positions where the window lies inside the image ("valid", as the
//          authors' reference code) and over channels. Images smaller than 11 × 11: the whole
//          image is used with Reflect101 borders.

#include "vc/core/image.hpp"

namespace vc::imgproc {

template <PixelType T>
double mse(ImageView<const T> a, ImageView<const T> b);
template <PixelType T>
double psnr(ImageView<const T> a, ImageView<const T> b);
template <PixelType T>
double ssim(ImageView<const T> a, ImageView<const T> b);

}  // namespace vc::imgproc
