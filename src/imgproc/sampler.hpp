#pragma once
// The reverse-mapping sampler shared by warp_affine, warp_perspective and remap: for each
// destination pixel of a row, the source position in fixed point — integer part (xy) and
// fraction index alpha = fy × 32 + fx in 1/32 pixel — is turned into an interpolated value.
// As OpenCV's remap: u8 uses 15-bit integer weight tables, u16 and f32 float tables.
#include <array>

#include "vc/core/border.hpp"
#include "vc/core/image.hpp"
#include "vc/imgproc/interpolation.hpp"

namespace vc::imgproc::detail {

struct SampleParams {
  Interpolation interp = Interpolation::Linear;
  Border border = Border::Constant;
  std::array<double, 4> value{};  // the Constant border's value per channel
};

// Samples n destination pixels into dst (n × channels elements). For Nearest xy holds the
// source pixel and alpha is unused.
template <class T>
void sample_row(ImageView<const T> src, T* dst, const int* xy, const int* alpha, Index n,
                const SampleParams& p);

}  // namespace vc::imgproc::detail
