// Derivative filters composed from the separable engine and correlate(); magnitude, direction.
#include "vc/imgproc/gradient.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "integer_filter.hpp"
#include "vc/core/convert.hpp"
#include "vc/core/parallel.hpp"
#include "vc/core/saturate.hpp"
#include "vc/imgproc/convolve.hpp"
#include "vc/imgproc/gaussian.hpp"
#include "vc/imgproc/kernel.hpp"
#include "vc/imgproc/separable.hpp"

namespace vc::imgproc {

namespace {

// The exact 16-bit integer path (integer_filter.hpp) for u8 → s16/u8 with unit scale and no
// delta, the common case (Canny's Sobel among them); false when it does not apply.
template <PixelType S, PixelType D>
bool try_integer_path(ImageView<const S> src, ImageView<D> dst, const Kernel& k,
                      const DerivOptions& o) {
  if constexpr (std::is_same_v<S, u8> && (std::is_same_v<D, s16> || std::is_same_v<D, u8>)) {
    if (o.scale != 1 || o.delta != 0 || src.empty() ||
        static_cast<const void*>(src.data()) == static_cast<const void*>(dst.data()) ||
        !detail::is_small_integer_kernel(k))
      return false;
    detail::correlate_small_integer<D>(src, dst, k, o.border);
    return true;
  } else {
    return false;
  }
}

}  // namespace

template <PixelType S, PixelType D>
void sobel(ImageView<const S> src, ImageView<D> dst, int dx, int dy, int ksize,
           const DerivOptions& o) {
  const char* op = ksize == -1 ? "scharr" : "sobel";
  check_same_shape(op, src, dst);
  check_arg(std::isfinite(o.scale) && std::isfinite(o.delta), op, "scale", "must be finite");
  check_arg(dx >= 0 && dy >= 0 && dx + dy > 0, op, "dx, dy", "must be >= 0 with dx + dy > 0");
  if (ksize == -1) {
    check_arg(dx + dy == 1, op, "dx, dy", "Scharr needs dx + dy == 1");
  } else {
    check_arg(ksize == 1 || ksize == 3 || ksize == 5 || ksize == 7, op, "ksize",
              "must be 1, 3, 5 or 7");
    check_arg(dx < std::max(ksize, 3) && dy < std::max(ksize, 3), op, "dx, dy",
              "derivative order must be smaller than ksize");
  }
  SeparableKernel k = derivative_kernels(dx, dy, ksize);
  if (src.width() == dst.width() && src.height() == dst.height() &&
      try_integer_path(src, dst, outer_kernel(k.x, k.y), o))
    return;
  // As OpenCV: the scale goes on the smoothing kernel (dx == 0: the row kernel smooths).
  if (o.scale != 1) {
    auto& s = dx == 0 ? k.x : k.y;
    for (float& v : s) v = float(v * o.scale);
  }
  SeparableOptions so;
  so.border = o.border;
  so.delta = o.delta;
  separable_filter<S, D>(src, dst, k.x, k.y, so);
}

template <PixelType S, PixelType D>
void laplacian(ImageView<const S> src, ImageView<D> dst, int ksize, const DerivOptions& o) {
  const char* op = "laplacian";
  check_same_shape(op, src, dst);
  check_arg(ksize == 1 || ksize == 3 || ksize == 5 || ksize == 7, op, "ksize",
            "must be 1, 3, 5 or 7");
  if (ksize <= 3) {
    Kernel k = ksize == 1 ? Kernel(3, 3, {0, 1, 0, 1, -4, 1, 0, 1, 0})
                          : Kernel(3, 3, {2, 0, 2, 0, -8, 0, 2, 0, 2});
    if (try_integer_path(src, dst, k, o)) return;
    for (float& v : k.values) v = float(v * o.scale);
    FilterOptions fo;
    fo.border = o.border;
    fo.delta = o.delta;
    fo.method = FilterMethod::Direct;
    correlate<S, D>(src, dst, k, fo);
    return;
  }
  const SeparableKernel kd = derivative_kernels(2, 0, ksize);  // kd.x: d², kd.y: smoothing
  if (ksize == 5) {  // d²/dx² + d²/dy² as one integer 5×5 kernel (exact: integer sums)
    Kernel k = outer_kernel(kd.x, kd.y);
    const Kernel ky = outer_kernel(kd.y, kd.x);
    for (std::size_t i = 0; i < k.values.size(); ++i) k.values[i] += ky.values[i];
    if (try_integer_path(src, dst, k, o)) return;
  }
  SeparableOptions so;
  so.border = o.border;
  Image<f32> d2x = separable_filter<f32, S>(src, kd.x, kd.y, so);
  Image<f32> d2y = separable_filter<f32, S>(src, kd.y, kd.x, so);
  const Index n = src.row_elements();
  const float scale = float(o.scale), delta = float(o.delta);
  parallel_rows(src.height(), n, [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y)
      for (Index i = 0; i < n; ++i)
        dst.row(y)[i] = saturate<D>((d2x.row(y)[i] + d2y.row(y)[i]) * scale + delta);
  });
}

static void check_one_direction(int dx, int dy, const char* op) {
  check_arg((dx == 1 && dy == 0) || (dx == 0 && dy == 1), op, "dx, dy", "must be (1, 0) or (0, 1)");
}

template <PixelType D, PixelType S>
Image<D> roberts(ImageView<const S> src, int dx, int dy, const DerivOptions& o) {
  check_one_direction(dx, dy, "roberts");
  Kernel k = dx == 1 ? Kernel(2, 2, {1, 0, 0, -1}) : Kernel(2, 2, {0, 1, -1, 0});
  k.anchor_x = 0;
  k.anchor_y = 0;
  FilterOptions fo{o.border, 0, o.scale, o.delta, FilterMethod::Direct};
  return correlate<D, S>(src, k, fo);
}

template <PixelType D, PixelType S>
Image<D> prewitt(ImageView<const S> src, int dx, int dy, const DerivOptions& o) {
  check_one_direction(dx, dy, "prewitt");
  std::vector<float> d = {-1, 0, 1}, s = {1, 1, 1};
  for (float& v : s) v = float(v * o.scale);
  SeparableOptions so;
  so.border = o.border;
  so.delta = o.delta;
  return dx == 1 ? separable_filter<D, S>(src, d, s, so) : separable_filter<D, S>(src, s, d, so);
}

template <PixelType S>
Image<f32> laplacian_of_gaussian(ImageView<const S> src, double sigma, int ksize, Border border) {
  check_arg(sigma > 0 && std::isfinite(sigma), "laplacian_of_gaussian", "sigma", "must be > 0");
  Image<f32> f = vc::convert_to<f32, S>(src);
  Image<f32> g(f.width(), f.height(), f.channels());
  gaussian_blur<f32>(f.view(), g.view(), GaussianParams{sigma, 0, 0, 0, border});
  DerivOptions o;
  o.border = border;
  return laplacian<f32, f32>(g.view(), ksize, o);
}

template <PixelType S>
Image<f32> difference_of_gaussians(ImageView<const S> src, double sigma1, double sigma2,
                                   Border border) {
  const char* op = "difference_of_gaussians";
  check_arg(sigma1 > 0 && std::isfinite(sigma1), op, "sigma1", "must be > 0");
  check_arg(sigma2 > 0 && std::isfinite(sigma2), op, "sigma2", "must be > 0");
  Image<f32> f = vc::convert_to<f32, S>(src);
  Image<f32> a = gaussian_blur<f32>(f.view(), sigma1, 0, border);
  Image<f32> b = gaussian_blur<f32>(f.view(), sigma2, 0, border);
  for (Index y = 0; y < a.height(); ++y)
    for (Index i = 0; i < a.row_elements(); ++i) a.row(y)[i] -= b.row(y)[i];
  return a;
}

template <PixelType T>
Image<f32> gradient_magnitude(ImageView<const T> gx, ImageView<const T> gy, GradientNorm norm) {
  check_same_shape("gradient_magnitude", gx, gy);
  Image<f32> m(gx.width(), gx.height(), gx.channels());
  const Index n = gx.row_elements();
  parallel_rows(gx.height(), n, [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y)
      for (Index i = 0; i < n; ++i) {
        const float a = float(gx.row(y)[i]), b = float(gy.row(y)[i]);
        m.row(y)[i] =
            norm == GradientNorm::L1 ? std::abs(a) + std::abs(b) : std::sqrt(a * a + b * b);
      }
  });
  return m;
}

template <PixelType T>
Image<f32> gradient_direction(ImageView<const T> gx, ImageView<const T> gy) {
  check_same_shape("gradient_direction", gx, gy);
  Image<f32> d(gx.width(), gx.height(), gx.channels());
  for (Index y = 0; y < gx.height(); ++y)
    for (Index i = 0; i < gx.row_elements(); ++i) {
      double a = std::atan2(double(gy.row(y)[i]), double(gx.row(y)[i]));
      if (a < 0) a += 2 * std::numbers::pi;
      d.row(y)[i] = float(a);
    }
  return d;
}

#define VC_GRAD(S, D)                                                                              \
  template void sobel<S, D>(ImageView<const S>, ImageView<D>, int, int, int, const DerivOptions&); \
  template void laplacian<S, D>(ImageView<const S>, ImageView<D>, int, const DerivOptions&);       \
  template Image<D> roberts<D, S>(ImageView<const S>, int, int, const DerivOptions&);              \
  template Image<D> prewitt<D, S>(ImageView<const S>, int, int, const DerivOptions&);
#define VC_GRAD_FROM(S)                                                                            \
  VC_GRAD(S, u8)                                                                                   \
  VC_GRAD(S, u16)                                                                                  \
  VC_GRAD(S, s16) VC_GRAD(S, f32) template Image<f32> laplacian_of_gaussian<S>(                    \
      ImageView<const S>, double, int, Border);                                                    \
  template Image<f32> difference_of_gaussians<S>(ImageView<const S>, double, double, Border);      \
  template Image<f32> gradient_magnitude<S>(ImageView<const S>, ImageView<const S>, GradientNorm); \
  template Image<f32> gradient_direction<S>(ImageView<const S>, ImageView<const S>);
VC_GRAD_FROM(u8)
VC_GRAD_FROM(u16)
VC_GRAD_FROM(s16)
VC_GRAD_FROM(f32)

}  // namespace vc::imgproc
