#pragma once
// Resize to any size, by reverse mapping with separable kernels (cv::resize's arithmetic):
//   Nearest   src(floor(x × sw/dw), floor(y × sh/dh))
//   Linear, Cubic, Lanczos4: source position (x + 0.5) × sw/dw - 0.5 (pixel centres
//             aligned), edge pixels replicated. u8 uses 11-bit fixed-point weights, a
//             horizontal pass into integers, then a vertical pass rounded from 22 bits.
//             A linear resize to exactly half each way is the 2 × 2 average (as OpenCV).
//   Area      shrinking: the exact average over each destination pixel's footprint (integer
//             factors: block sums rounded; otherwise fractional-coverage weights in float);
//             enlarging: bilinear with weights that keep pixel blocks flat away from edges.
// u8, u16, f32; 1–4 channels. dst's size is the target; not in place.

#include "vc/core/image.hpp"
#include "vc/imgproc/interpolation.hpp"

namespace vc::imgproc {

template <class T>
void resize(ImageView<const T> src, ImageView<T> dst, Interpolation interp = Interpolation::Linear);
// size.width, size.height in 1..65536.
template <class T>
Image<T> resize(ImageView<const T> src, Size2 size, Interpolation interp = Interpolation::Linear);

namespace detail {
// The scalar reference of resize: the same arithmetic with the separable passes written as
// their definitions (no SIMD, no unrolling) on the calling thread; the fast paths are
// tested against it bit for bit.
template <class T>
void resize_reference(ImageView<const T> src, ImageView<T> dst,
                      Interpolation interp = Interpolation::Linear);
}  // namespace detail

}  // namespace vc::imgproc
