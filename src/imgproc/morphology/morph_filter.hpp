#pragma once
// The flat morphology engine: one erosion or dilation of src into dst with the border already
// resolved to a mode and a constant (morphology.cpp validates, picks the constant, iterates).
#include "vc/core/border.hpp"
#include "vc/core/image.hpp"
#include "vc/imgproc/structuring_element.hpp"

namespace vc::imgproc::detail {

// dst(x, y) = ext over (i, j) with se(i, j) != 0 of src(x + i − ax, y + j − ay), ext = max when
// use_max; outside the image the pixel of `mode`, or `constant` for Border::Constant. src and
// dst distinct, same shape; se has a non-zero value.
template <PixelType T>
void morph_filter(ImageView<const T> src, ImageView<T> dst, const StructuringElement& se,
                  bool use_max, Border mode, T constant);

}  // namespace vc::imgproc::detail
