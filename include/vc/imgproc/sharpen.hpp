#pragma once
// Unsharp masking: dst = saturate(src + amount · (src - G_σ ∗ src)), the Gaussian computed in
// f32 (gaussian.hpp, Reflect101). amount ≥ 0 (0 copies), sigma > 0. Any pixel type.
// Source: Gonzalez & Woods, "Digital Image Processing", 3.6.3 (unsharp masking and highboost).

#include "vc/core/image.hpp"

namespace vc::imgproc {

template <PixelType T>
Image<T> unsharp_mask(ImageView<const T> src, double amount, double sigma);

}  // namespace vc::imgproc
