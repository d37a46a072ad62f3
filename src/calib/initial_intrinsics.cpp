// The closed-form starts of a calibration (initial_intrinsics.hpp).
#include "initial_intrinsics.hpp"

#include <cmath>

#include "linalg.hpp"
#include "vc/core/error.hpp"

namespace vc::calib::detail {

std::optional<Intrinsics> zhang_intrinsics(std::span<const math::Mat3d> hs, Size2 size) {
  const Index n = Index(hs.size());
  if (n < 3) return std::nullopt;
  // Pixels -> about ±1 around the centre: N = [s 0 -s cx; 0 s -s cy; 0 0 1].
  const double cx = double(size.width - 1) * 0.5, cy = double(size.height - 1) * 0.5;
  const double s = 2.0 / double(size.width + size.height);
  const math::Mat3d norm = math::Mat3d::from_rows(math::Vec3d(s, 0, -s * cx),
                                                  math::Vec3d(0, s, -s * cy), math::Vec3d(0, 0, 1));
  // b = (B11, B22, B13, B23, B33) with B12 = 0; hᵢᵀ B hⱼ = v(i, j) · b.
  DenseMatrix v(2 * n, 5);
  for (Index k = 0; k < n; ++k) {
    math::Mat3d h = norm * hs[std::size_t(k)];
    double f = 0;
    for (int i = 0; i < 9; ++i) f += h.data()[i] * h.data()[i];
    h = h / std::sqrt(f);
    auto row = [&](int i, int j, double* out) {
      const math::Vec3d a = h.col(i), b = h.col(j);
      out[0] = a.x * b.x;
      out[1] = a.y * b.y;
      out[2] = a.z * b.x + a.x * b.z;
      out[3] = a.z * b.y + a.y * b.z;
      out[4] = a.z * b.z;
    };
    double r12[5], r11[5], r22[5];
    row(0, 1, r12);
    row(0, 0, r11);
    row(1, 1, r22);
    for (int c = 0; c < 5; ++c) {
      v(2 * k, c) = r12[c];
      v(2 * k + 1, c) = r11[c] - r22[c];
    }
  }
  const Svd d = svd(v);
  // A one-dimensional null space, or the views leave B undetermined.
  if (!(d.s[3] > 1e-6 * d.s[0])) return std::nullopt;
  const double b11 = d.v(0, 4), b22 = d.v(1, 4), b13 = d.v(2, 4), b23 = d.v(3, 4), b33 = d.v(4, 4);
  const double lambda = b33 - b13 * b13 / b11 - b23 * b23 / b22;
  const double fx2 = lambda / b11, fy2 = lambda / b22;
  if (!(fx2 > 0) || !(fy2 > 0)) return std::nullopt;
  // K' = N K: back to pixels.
  Intrinsics k{std::sqrt(fx2) / s, std::sqrt(fy2) / s, -b13 / b11 / s + cx, -b23 / b22 / s + cy, 0};
  const bool inside =
      k.cx > 0 && k.cx < double(size.width) && k.cy > 0 && k.cy < double(size.height);
  if (!std::isfinite(k.fx) || !std::isfinite(k.fy) || !inside) return std::nullopt;
  return k;
}

Intrinsics centred_intrinsics(std::span<const math::Mat3d> hs, Size2 size, const char* op) {
  const Index n = Index(hs.size());
  const double cx = double(size.width - 1) * 0.5, cy = double(size.height - 1) * 0.5;
  // With the principal point removed, H's columns are (r_x fx, r_y fy, r_z) up to scale for
  // the plane's two axes r1, r2. r1 ⟂ r2 and (r1 + r2) ⟂ (r1 - r2) (|r1| = |r2|) give, for
  // a = (1/fx², 1/fy²): a1 h0 v0 + a2 h1 v1 = -h2 v2, each pair's columns normalised.
  DenseMatrix a(2 * n, 2);
  std::vector<double> b(std::size_t(2 * n));
  for (Index k = 0; k < n; ++k) {
    const math::Mat3d& h0 = hs[std::size_t(k)];
    const math::Mat3d t = math::Mat3d::from_rows(math::Vec3d(1, 0, -cx), math::Vec3d(0, 1, -cy),
                                                 math::Vec3d(0, 0, 1));
    const math::Mat3d h = t * h0;
    const math::Vec3d c1 = h.col(0), c2 = h.col(1);
    auto unit = [](math::Vec3d x) { return x / std::sqrt(x.x * x.x + x.y * x.y + x.z * x.z); };
    const math::Vec3d p = unit(c1), q = unit(c2);
    const math::Vec3d d1 = unit((c1 + c2) * 0.5), d2 = unit((c1 - c2) * 0.5);
    a(2 * k, 0) = p.x * q.x;
    a(2 * k, 1) = p.y * q.y;
    b[std::size_t(2 * k)] = -p.z * q.z;
    a(2 * k + 1, 0) = d1.x * d2.x;
    a(2 * k + 1, 1) = d1.y * d2.y;
    b[std::size_t(2 * k + 1)] = -d1.z * d2.z;
  }
  const std::vector<double> f = least_squares(a, b);
  const Intrinsics k{std::sqrt(std::abs(1 / f[0])), std::sqrt(std::abs(1 / f[1])), cx, cy, 0};
  // A focal length beyond 1000 image sizes is no camera: the views were all (nearly)
  // parallel to the image plane, which leaves the focal length undetermined.
  const double limit = 1000.0 * double(size.width + size.height);
  check_arg(std::isfinite(k.fx) && std::isfinite(k.fy) && k.fx < limit && k.fy < limit, op,
            "object", "the views do not determine the focal length (boards parallel to the image)");
  return k;
}

}  // namespace vc::calib::detail
