// Liang–Barsky line clipping (Liang and Barsky 1984), see line_clip.hpp.
#include "vc/core/error.hpp"
#include "vc/raster/line_clip.hpp"

namespace vc::raster {

std::optional<Segment> clip_line_liang_barsky(PointF a, PointF b, const ClipWindow& w) {
  check_arg(std::isfinite(w.xmin) && std::isfinite(w.xmax) && std::isfinite(w.ymin) &&
                std::isfinite(w.ymax) && w.xmin <= w.xmax && w.ymin <= w.ymax,
            "clip_line_liang_barsky", "window",
            "must be finite with xmin <= xmax and ymin <= ymax");
  check_arg(std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(b.x) && std::isfinite(b.y),
            "clip_line_liang_barsky", "a-b", "coordinates must be finite");
  const double dx = b.x - a.x, dy = b.y - a.y;
  // Edge k keeps the points with p[k] * t <= q[k].
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - w.xmin, w.xmax - a.x, a.y - w.ymin, w.ymax - a.y};
  double t0 = 0, t1 = 1;
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return std::nullopt;  // parallel to the edge and outside it
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0) {  // entering
      if (t > t1) return std::nullopt;
      if (t > t0) t0 = t;
    } else {  // leaving
      if (t < t0) return std::nullopt;
      if (t < t1) t1 = t;
    }
  }
  Segment s{a, b};
  if (t0 > 0) s.a = {a.x + t0 * dx, a.y + t0 * dy};
  if (t1 < 1) s.b = {a.x + t1 * dx, a.y + t1 * dy};
  return s;
}

}  // namespace vc::raster
