// Unsharp mask from gaussian_blur in f32.
#include "vc/imgproc/sharpen.hpp"

#include <cmath>

#include "vc/core/convert.hpp"
#include "vc/core/parallel.hpp"
#include "vc/core/saturate.hpp"
#include "vc/imgproc/gaussian.hpp"

namespace vc::imgproc {

template <PixelType T>
Image<T> unsharp_mask(ImageView<const T> src, double amount, double sigma) {
  const char* op = "unsharp_mask";
  check_arg(std::isfinite(amount) && amount >= 0, op, "amount", "must be >= 0");
  check_arg(std::isfinite(sigma) && sigma > 0, op, "sigma", "must be > 0");
  Image<f32> f = convert_to<f32, T>(src);
  Image<f32> b = gaussian_blur<f32>(f.view(), sigma);
  Image<T> out(src.width(), src.height(), src.channels());
  const float a = float(amount);
  parallel_rows(src.height(), src.row_elements(), [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y)
      for (Index i = 0; i < src.row_elements(); ++i) {
        const float s = f.row(y)[i];
        out.row(y)[i] = saturate<T>(s + a * (s - b.row(y)[i]));
      }
  });
  return out;
}

template Image<u8> unsharp_mask<u8>(ImageView<const u8>, double, double);
template Image<u16> unsharp_mask<u16>(ImageView<const u16>, double, double);
template Image<s16> unsharp_mask<s16>(ImageView<const s16>, double, double);
template Image<f32> unsharp_mask<f32>(ImageView<const f32>, double, double);

}  // namespace vc::imgproc
