#include "vc/pipeline/triangle_setup.hpp"

#include <algorithm>
#include <cmath>

namespace vc::pipeline {

using detail::kSubPixel;

std::int64_t fixed_area2(const WindowVertex& v0, const WindowVertex& v1, const WindowVertex& v2) {
  const std::int64_t X[3] = {to_fixed(v0.x), to_fixed(v1.x), to_fixed(v2.x)};
  const std::int64_t Y[3] = {to_fixed(v0.y), to_fixed(v1.y), to_fixed(v2.y)};
  return fixed_area2(X, Y);
}

namespace {
// The smallest pixel index whose centre (p + 1/2 in fixed point) is >= f, and the largest
// whose centre is <= f.
inline std::int64_t first_centre_at_or_after(std::int64_t f) {
  const std::int64_t n = f - kSubPixel / 2;
  return n >= 0 ? (n + kSubPixel - 1) / kSubPixel : -((-n) / kSubPixel);
}
inline std::int64_t last_centre_at_or_before(std::int64_t f) {
  const std::int64_t n = f - kSubPixel / 2;
  return n >= 0 ? n / kSubPixel : -((-n + kSubPixel - 1) / kSubPixel);
}
}  // namespace

bool setup_triangle(const WindowVertex v[3], float z_offset, const detail::PixelRect& clip,
                    detail::TriangleSetup& t) {
  std::int64_t X[3], Y[3];
  for (int i = 0; i < 3; ++i) {
    X[i] = to_fixed(v[i].x);
    Y[i] = to_fixed(v[i].y);
  }
  return setup_triangle(v, X, Y, z_offset, clip, t);
}

bool setup_triangle(const WindowVertex v[3], const std::int64_t X[3], const std::int64_t Y[3],
                    float z_offset, const detail::PixelRect& clip, detail::TriangleSetup& t) {
  // Edge i runs from vertex i+1 to vertex i+2 (opposite vertex i).
  for (int i = 0; i < 3; ++i) {
    const int a = (i + 1) % 3, b = (i + 2) % 3;
    const std::int64_t dx = X[b] - X[a], dy = Y[b] - Y[a];
    // E(P) = dx (P.y - a.y) - dy (P.x - a.x)
    t.a[i] = std::int32_t(-dy);
    t.b[i] = std::int32_t(dx);
    t.c[i] = dy * X[a] - dx * Y[a];
    // Counter-clockwise in y-up space: a left edge runs downwards (dy < 0), a bottom edge
    // runs to the right (dy == 0, dx > 0).
    const bool owned = dy < 0 || (dy == 0 && dx > 0);
    t.bias[i] = owned ? 0 : 1;
  }
  // E_0 at vertex 0 is twice the area (so is E_i at vertex i).
  const std::int64_t sum = t.a[0] * X[0] + t.b[0] * Y[0] + t.c[0];
  if (sum <= 0) return false;
  const std::int64_t xmin = std::min({X[0], X[1], X[2]}), xmax = std::max({X[0], X[1], X[2]});
  const std::int64_t ymin = std::min({Y[0], Y[1], Y[2]}), ymax = std::max({Y[0], Y[1], Y[2]});
  t.box.x0 = int(std::max<std::int64_t>(clip.x0, first_centre_at_or_after(xmin)));
  t.box.x1 = int(std::min<std::int64_t>(clip.x1, last_centre_at_or_before(xmax)));
  t.box.y0 = int(std::max<std::int64_t>(clip.y0, first_centre_at_or_after(ymin)));
  t.box.y1 = int(std::min<std::int64_t>(clip.y1, last_centre_at_or_before(ymax)));
  if (t.box.empty()) return false;
  // The int32 bound of rasterise.hpp (TileRasteriser::edges_fit_int32). W and H are below 2^25
  // (guard band and framebuffer side), so the products fit in int64.
  const std::int64_t bw = xmax - xmin, bh = ymax - ymin;
  t.small = 2 * bw * bh + 512 * (bw + bh) < (std::int64_t(1) << 30);
  t.inv_area = float(1.0 / double(sum));
  t.z0 = v[0].z + z_offset;
  t.dz1 = (v[1].z + z_offset) - t.z0;
  t.dz2 = (v[2].z + z_offset) - t.z0;
  for (int i = 0; i < 3; ++i) t.iw[i] = v[i].iw;
  return true;
}

float polygon_offset(const WindowVertex v[3], float factor, float units) {
  const double x1 = v[1].x - v[0].x, y1 = v[1].y - v[0].y, z1 = v[1].z - v[0].z;
  const double x2 = v[2].x - v[0].x, y2 = v[2].y - v[0].y, z2 = v[2].z - v[0].z;
  const double area = x1 * y2 - x2 * y1;
  double slope = 0.0;
  if (area != 0.0) {
    const double dzdx = (z1 * y2 - z2 * y1) / area;
    const double dzdy = (x1 * z2 - x2 * z1) / area;
    slope = std::max(std::fabs(dzdx), std::fabs(dzdy));
  }
  const float zmax = std::max({std::fabs(v[0].z), std::fabs(v[1].z), std::fabs(v[2].z)});
  int e = 0;
  std::frexp(zmax, &e);  // zmax = m 2^e, m in [0.5, 1): the exponent of the leading bit is e-1
  const double r = zmax > 0.f ? std::ldexp(1.0, e - 1 - 23) : std::ldexp(1.0, -126 - 23);
  return float(factor * slope + units * r);
}

}  // namespace vc::pipeline
