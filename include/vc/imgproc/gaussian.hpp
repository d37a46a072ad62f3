#pragma once
// Gaussian blur, separable: the 1D Gaussian along x, then along y (separable engine).
//     G_σ(t) = exp(-t² / (2σ²)) / Σ,  t = i - ksize/2
// Kernel size from sigma as OpenCV derives it (gaussian_ksize: round(σ·(u8 ? 3 : 4)·2+1) | 1)
// when ksize is 0; sigma from ksize (0.3·((ksize-1)·0.5-1)+0.8, with OpenCV's fixed tables for
// ksize ≤ 9) when sigma is 0 and ksize is given. sigma_y / ksize_y 0 mean "as x".
//
// u8 images take OpenCV 4's fixed-point path bit-exactly: Q8 weights (gaussian_kernel_q8),
// the row pass in 16-bit integers, the column pass in 32-bit, rounded half up from Q16:
//     dst = (Σ_j qy[j] · Σ_i qx[i] · src + 2^15) >> 16
// so results equal cv::GaussianBlur on u8 (no IPP in Debian's build). Other types use f32
// weights (as OpenCV's sepFilter2D path; equal within float rounding).
// Border: any Border mode (default Reflect101, OpenCV's default; Constant means 0). dst may be src.
// Source: the separable Gaussian as in Gonzalez & Woods, "Digital Image Processing", 3.5.

#include "vc/core/border.hpp"
#include "vc/core/image.hpp"

namespace vc::imgproc {

struct GaussianParams {
  double sigma_x = 0;
  int ksize_x = 0;     // odd ≥ 1, or 0: from sigma_x
  double sigma_y = 0;  // 0: sigma_x
  int ksize_y = 0;     // 0: ksize_x (or from sigma_y when ksize_x was derived)
  Border border = Border::Reflect101;
};

template <PixelType T>
void gaussian_blur(ImageView<const T> src, ImageView<T> dst, const GaussianParams& params);

template <PixelType T>
Image<T> gaussian_blur(ImageView<const T> src, double sigma, int ksize = 0,
                       Border border = Border::Reflect101) {
  Image<T> out(src.width(), src.height(), src.channels());
  gaussian_blur<T>(src, out.view(), GaussianParams{sigma, ksize, 0, 0, border});
  return out;
}

// The scalar reference of the u8 fixed-point path (what its SIMD kernel is tested against).
void gaussian_blur_u8_reference(ImageView<const u8> src, ImageView<u8> dst,
                                const GaussianParams& params);

}  // namespace vc::imgproc
