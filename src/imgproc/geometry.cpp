// Flips, transform matrices and the rotate/shear/translate conveniences (geometry.hpp).
#include "vc/imgproc/geometry.hpp"

#include <algorithm>
#include <cmath>

#include "checks.hpp"
#include "flip_kernels.hpp"
#include "vc/core/parallel.hpp"

namespace vc::imgproc {

template <class T>
void flip(ImageView<const T> src, ImageView<T> dst, FlipMode mode) {
  detail::check_not_empty("flip", src);
  check_same_shape("flip", src, dst);
  check_arg(src.data() != dst.data(), "flip", "dst", "must not be the source (not in place)");
  const int ch = src.channels();
  const Index w = src.width(), h = src.height();
  const bool mirror = mode != FlipMode::Vertical, upside = mode != FlipMode::Horizontal;
  parallel_rows(h, w * ch, [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y) {
      const T* s = src.row(upside ? h - 1 - y : y);
      T* d = dst.row(y);
      if (!mirror) {
        std::copy_n(s, w * ch, d);
        continue;
      }
      detail::mirror_row(s, d, w, ch * int(sizeof(T)));
    }
  });
}

template <class T>
void detail::flip_reference(ImageView<const T> src, ImageView<T> dst, FlipMode mode) {
  check_same_shape("flip", src, dst);
  const Index w = src.width(), h = src.height();
  const bool mirror = mode != FlipMode::Vertical, upside = mode != FlipMode::Horizontal;
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w; ++x)
      for (int c = 0; c < src.channels(); ++c)
        dst.at(x, y, c) = src.at(mirror ? w - 1 - x : x, upside ? h - 1 - y : y, c);
}
template <class T>
Image<T> flip(ImageView<const T> src, FlipMode mode) {
  Image<T> out(src.width(), src.height(), src.channels());
  flip<T>(src, out.view(), mode);
  return out;
}

namespace {
math::Mat3d affine(double a, double b, double c, double d, double e, double f) {
  math::Mat3d m = math::Mat3d::identity();
  m(0, 0) = a, m(0, 1) = b, m(0, 2) = c;
  m(1, 0) = d, m(1, 1) = e, m(1, 2) = f;
  return m;
}
void check_finite_all(std::string_view op, std::initializer_list<double> v) {
  for (double x : v) detail::check_finite(op, "parameter", x);
}
}  // namespace

math::Mat3d translation_matrix(double dx, double dy) {
  return affine(1, 0, dx, 0, 1, dy);
}
math::Mat3d shear_matrix(double kx, double ky) {
  return affine(1, kx, 0, ky, 1, 0);
}
math::Mat3d scale_matrix(double sx, double sy) {
  return affine(sx, 0, 0, 0, sy, 0);
}
math::Mat3d rotation_matrix(double cx, double cy, double angle_deg, double scale) {
  const double t = angle_deg * M_PI / 180.0;
  const double a = scale * std::cos(t), b = scale * std::sin(t);
  return affine(a, b, (1 - a) * cx - b * cy, -b, a, b * cx + (1 - a) * cy);
}

template <class T>
Image<T> rotate(ImageView<const T> src, double angle_deg, const RotateOptions& o) {
  detail::check_not_empty("rotate", src);
  detail::check_finite("rotate", "angle", angle_deg);
  const double w = double(src.width()), h = double(src.height());
  const double cx = std::isnan(o.cx) ? (w - 1) / 2 : o.cx;
  const double cy = std::isnan(o.cy) ? (h - 1) / 2 : o.cy;
  detail::check_finite("rotate", "center", cx);
  detail::check_finite("rotate", "center", cy);
  WarpOptions wo = o.warp;
  math::Mat3d m = rotation_matrix(cx, cy, angle_deg);
  if (o.expand) {
    // The bounding box of the rotated pixel centres, one pixel wider, centred.
    const double t = angle_deg * M_PI / 180.0;
    const double c = std::fabs(std::cos(t)), s = std::fabs(std::sin(t));
    const Index nw = Index(std::ceil(w * c + h * s - 1e-9));
    const Index nh = Index(std::ceil(w * s + h * c - 1e-9));
    check_arg(nw <= (Index(1) << 16) && nh <= (Index(1) << 16), "rotate", "size",
              "expanded output is too large");
    m = rotation_matrix((w - 1) / 2, (h - 1) / 2, angle_deg);
    m(0, 2) += (double(nw) - w) / 2;
    m(1, 2) += (double(nh) - h) / 2;
    wo.size = {nw, nh};
  }
  return warp_affine<T>(src, m, wo);
}

template <class T>
Image<T> shear(ImageView<const T> src, double kx, double ky, const WarpOptions& o) {
  detail::check_not_empty("shear", src);
  check_finite_all("shear", {kx, ky});
  check_arg(std::fabs(kx * ky - 1) > 1e-12, "shear", "kx", "kx × ky = 1 is singular");
  check_arg(std::fabs(kx) <= 16 && std::fabs(ky) <= 16, "shear", "kx", "must be in [-16, 16]");
  const double w = double(src.width() - 1), h = double(src.height() - 1);
  // Corners of the sheared image, to size and place the output.
  const double xs[4] = {0, w, kx * h, w + kx * h}, ys[4] = {0, ky * w, h, ky * w + h};
  const double x0 = *std::min_element(xs, xs + 4), x1 = *std::max_element(xs, xs + 4);
  const double y0 = *std::min_element(ys, ys + 4), y1 = *std::max_element(ys, ys + 4);
  math::Mat3d m = shear_matrix(kx, ky);
  m(0, 2) = -x0, m(1, 2) = -y0;
  WarpOptions wo = o;
  wo.size = {Index(std::ceil(x1 - x0)) + 1, Index(std::ceil(y1 - y0)) + 1};
  return warp_affine<T>(src, m, wo);
}

template <class T>
Image<T> translate(ImageView<const T> src, double dx, double dy, const WarpOptions& o) {
  check_finite_all("translate", {dx, dy});
  WarpOptions wo = o;
  wo.size = src.size();
  return warp_affine<T>(src, translation_matrix(dx, dy), wo);
}

#define VC_INSTANTIATE_GEOM(T)                                                         \
  template void flip<T>(ImageView<const T>, ImageView<T>, FlipMode);                   \
  template Image<T> flip<T>(ImageView<const T>, FlipMode);                             \
  template void detail::flip_reference<T>(ImageView<const T>, ImageView<T>, FlipMode); \
  template Image<T> rotate<T>(ImageView<const T>, double, const RotateOptions&);       \
  template Image<T> shear<T>(ImageView<const T>, double, double, const WarpOptions&);  \
  template Image<T> translate<T>(ImageView<const T>, double, double, const WarpOptions&);
VC_INSTANTIATE_GEOM(u8)
VC_INSTANTIATE_GEOM(u16)
VC_INSTANTIATE_GEOM(f32)

}  // namespace vc::imgproc
