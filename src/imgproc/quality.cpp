// MSE, PSNR and SSIM (Wang et al. 2004) using the separable engine for the local statistics.
#include "vc/imgproc/quality.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "vc/imgproc/kernel.hpp"
#include "vc/imgproc/separable.hpp"

namespace vc::imgproc {

template <PixelType T>
double mse(ImageView<const T> a, ImageView<const T> b) {
  check_same_shape("mse", a, b);
  check_arg(!a.empty(), "mse", "a", "must not be empty");
  double s = 0;
  for (Index y = 0; y < a.height(); ++y)
    for (Index i = 0; i < a.row_elements(); ++i) {
      const double d = double(a.row(y)[i]) - double(b.row(y)[i]);
      s += d * d;
    }
  return s / double(a.row_elements() * a.height());
}

template <PixelType T>
double psnr(ImageView<const T> a, ImageView<const T> b) {
  const double m = mse<T>(a, b);
  if (m == 0) return std::numeric_limits<double>::infinity();
  const double peak = full_scale<T>();
  return 10 * std::log10(peak * peak / m);
}

template <PixelType T>
double ssim(ImageView<const T> a, ImageView<const T> b) {
  check_same_shape("ssim", a, b);
  check_arg(!a.empty(), "ssim", "a", "must not be empty");
  const Index w = a.width(), h = a.height();
  const int ch = a.channels();
  const double L = full_scale<T>();
  const double c1 = (0.01 * L) * (0.01 * L), c2 = (0.03 * L) * (0.03 * L);
  std::vector<float> g;
  for (double v : gaussian_kernel(11, 1.5)) g.push_back(float(v));
  // Planes in f32: a, b, a², b², ab; each blurred by the window.
  auto make = [&](auto f) {
    Image<f32> p(w, h, ch);
    for (Index y = 0; y < h; ++y)
      for (Index i = 0; i < w * ch; ++i) p.row(y)[i] = f(double(a.row(y)[i]), double(b.row(y)[i]));
    return separable_filter<f32, f32>(p.view(), g, g);
  };
  Image<f32> ma = make([](double x, double) { return float(x); });
  Image<f32> mb = make([](double, double y) { return float(y); });
  Image<f32> saa = make([](double x, double) { return float(x * x); });
  Image<f32> sbb = make([](double, double y) { return float(y * y); });
  Image<f32> sab = make([](double x, double y) { return float(x * y); });
  const bool valid = w >= 11 && h >= 11;
  const Index x0 = valid ? 5 : 0, x1 = valid ? w - 5 : w, y0 = valid ? 5 : 0,
              y1 = valid ? h - 5 : h;
  double total = 0;
  for (Index y = y0; y < y1; ++y)
    for (Index x = x0; x < x1; ++x)
      for (int c = 0; c < ch; ++c) {
        const double mx = ma.at(x, y, c), my = mb.at(x, y, c);
        const double vx = saa.at(x, y, c) - mx * mx, vy = sbb.at(x, y, c) - my * my;
        const double cxy = sab.at(x, y, c) - mx * my;
        total +=
            ((2 * mx * my + c1) * (2 * cxy + c2)) / ((mx * mx + my * my + c1) * (vx + vy + c2));
      }
  return total / double((x1 - x0) * (y1 - y0) * ch);
}

#define VC_QUALITY(T)                                              \
  template double mse<T>(ImageView<const T>, ImageView<const T>);  \
  template double psnr<T>(ImageView<const T>, ImageView<const T>); \
  template double ssim<T>(ImageView<const T>, ImageView<const T>);
VC_QUALITY(u8)
VC_QUALITY(u16)
VC_QUALITY(s16)
VC_QUALITY(f32)

}  // namespace vc::imgproc
