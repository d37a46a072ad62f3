// OpenCV's integer circle (drawing_kernels.hpp). Its incremental loop walks the octant from
// (r, 0) while x >= y and, for each y, keeps x = floor(sqrt(r^2 - y^2)): the largest circle of
// pixels inside the true one. Here each image row is computed from that closed form, so the
// work is the visible rows however large the circle.
#include <algorithm>
#include <cmath>

#include "drawing_kernels.hpp"

namespace vc::raster::detail {
namespace {

// floor(sqrt(v)) for 0 <= v < 2^62, exact.
Index isqrt(Index v) {
  Index s = Index(std::sqrt(double(v)));
  while (s > 0 && s * s > v) --s;
  while ((s + 1) * (s + 1) <= v) ++s;
  return s;
}

}  // namespace

template <PixelType T>
void integer_circle(const Canvas<T>& canvas, Point c, Index r, bool fill) {
  if (!fill && r <= 2 * (canvas.width() + canvas.height())) {
    // A circle of about the image's size: OpenCV's incremental loop over the octant, each point
    // mirrored eight ways (cheaper than a square root per row).
    Index err = 0, dx = r, dy = 0, plus = 1, minus = 2 * r - 1;
    while (dx >= dy) {
      canvas.set(c.x - dx, c.y - dy), canvas.set(c.x + dx, c.y - dy);
      canvas.set(c.x - dx, c.y + dy), canvas.set(c.x + dx, c.y + dy);
      canvas.set(c.x - dy, c.y - dx), canvas.set(c.x + dy, c.y - dx);
      canvas.set(c.x - dy, c.y + dx), canvas.set(c.x + dy, c.y + dx);
      ++dy;
      err += plus;
      plus += 2;
      if (err > 0) err -= minus, --dx, minus -= 2;
    }
    return;
  }
  const Index r2 = r * r;
  const Index y0 = std::max(c.y - r, Index(0)), y1 = std::min(c.y + r, canvas.height() - 1);
  if (c.x - r >= canvas.width() || c.x + r < 0) return;
  for (Index y = y0; y <= y1; ++y) {
    const Index t = std::abs(y - c.y);
    const Index f = isqrt(r2 - t * t);  // the octant's x for y = t
    if (fill) {
      canvas.hline(y, c.x - f, c.x + f);
      continue;
    }
    // Row t holds the octant point (f, t) when t <= f, and the mirrored points (s, t) of the
    // octant points (t, s), which are the s <= t with floor(sqrt(r^2 - s^2)) = t.
    if (t <= f) canvas.set(c.x - f, y), canvas.set(c.x + f, y);
    const Index below = r2 - (t + 1) * (t + 1);
    const Index s_lo = below < 0 ? 0 : isqrt(below) + 1;
    const Index s_hi = std::min(f, t);
    if (s_lo <= s_hi) {
      canvas.hline(y, c.x + s_lo, c.x + s_hi);
      canvas.hline(y, c.x - s_hi, c.x - s_lo);
    }
  }
}

#define VC_INSTANTIATE(T) template void integer_circle<T>(const Canvas<T>&, Point, Index, bool);
VC_RASTER_FOR_EACH_TYPE(VC_INSTANTIATE)
#undef VC_INSTANTIATE

}  // namespace vc::raster::detail
