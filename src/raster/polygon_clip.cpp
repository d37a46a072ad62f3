// Sutherland–Hodgman polygon clipping (Sutherland and Hodgman 1974), see polygon_clip.hpp.
#include "vc/raster/polygon_clip.hpp"

#include <cmath>

#include "vc/core/error.hpp"

namespace vc::raster {

double signed_area(std::span<const PointF> polygon) {
  const std::size_t n = polygon.size();
  double twice = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const PointF& p = polygon[i];
    const PointF& q = polygon[(i + 1) % n];
    twice += p.x * q.y - q.x * p.y;
  }
  return 0.5 * twice;
}

static void check_finite(const char* op, const char* arg, std::span<const PointF> pts) {
  for (const PointF& p : pts)
    check_arg(std::isfinite(p.x) && std::isfinite(p.y), op, arg, "coordinates must be finite");
}

// One pass: keep what is on the inside of the directed line e0 -> e1, where inside means
// side * cross(e1 - e0, p - e0) >= 0.
static std::vector<PointF> clip_against_edge(const std::vector<PointF>& in, PointF e0, PointF e1,
                                             double side) {
  std::vector<PointF> out;
  const std::size_t n = in.size();
  if (n == 0) return out;
  out.reserve(n + 2);
  const double ex = e1.x - e0.x, ey = e1.y - e0.y;
  auto dist = [&](PointF p) { return side * (ex * (p.y - e0.y) - ey * (p.x - e0.x)); };
  PointF prev = in[n - 1];
  double d_prev = dist(prev);
  for (std::size_t i = 0; i < n; ++i) {
    const PointF cur = in[i];
    const double d_cur = dist(cur);
    if ((d_cur >= 0) != (d_prev >= 0)) {  // the edge prev -> cur crosses the clip line
      const double t = d_prev / (d_prev - d_cur);
      out.push_back({prev.x + t * (cur.x - prev.x), prev.y + t * (cur.y - prev.y)});
    }
    if (d_cur >= 0) out.push_back(cur);
    prev = cur;
    d_prev = d_cur;
  }
  return out;
}

std::vector<PointF> clip_polygon_convex(std::span<const PointF> subject,
                                        std::span<const PointF> clip) {
  check_finite("clip_polygon_convex", "subject", subject);
  check_finite("clip_polygon_convex", "clip", clip);
  check_arg(clip.size() >= 3, "clip_polygon_convex", "clip", "needs at least 3 vertices");
  const double area = signed_area(clip);
  check_arg(area != 0, "clip_polygon_convex", "clip", "has zero area");
  const double side = area > 0 ? 1.0 : -1.0;
  std::vector<PointF> poly(subject.begin(), subject.end());
  for (std::size_t i = 0; i < clip.size() && !poly.empty(); ++i)
    poly = clip_against_edge(poly, clip[i], clip[(i + 1) % clip.size()], side);
  if (poly.size() < 3) poly.clear();
  return poly;
}

std::vector<PointF> clip_polygon(std::span<const PointF> subject, const ClipWindow& w) {
  check_arg(std::isfinite(w.xmin) && std::isfinite(w.xmax) && std::isfinite(w.ymin) &&
                std::isfinite(w.ymax) && w.xmin <= w.xmax && w.ymin <= w.ymax,
            "clip_polygon", "window", "must be finite with xmin <= xmax and ymin <= ymax");
  check_finite("clip_polygon", "subject", subject);
  // Axis-aligned edges: the inside test and intersection are exact along the edge's axis.
  std::vector<PointF> poly(subject.begin(), subject.end());
  auto pass = [&](auto inside, auto intersect) {
    std::vector<PointF> out;
    const std::size_t n = poly.size();
    if (n == 0) return;
    PointF prev = poly[n - 1];
    for (std::size_t i = 0; i < n; ++i) {
      const PointF cur = poly[i];
      if (inside(cur) != inside(prev)) out.push_back(intersect(prev, cur));
      if (inside(cur)) out.push_back(cur);
      prev = cur;
    }
    poly = std::move(out);
  };
  auto at_x = [](PointF p, PointF q, double x) {
    return PointF{x, p.y + (q.y - p.y) * (x - p.x) / (q.x - p.x)};
  };
  auto at_y = [](PointF p, PointF q, double y) {
    return PointF{p.x + (q.x - p.x) * (y - p.y) / (q.y - p.y), y};
  };
  pass([&](PointF p) { return p.x >= w.xmin; },
       [&](PointF p, PointF q) { return at_x(p, q, w.xmin); });
  pass([&](PointF p) { return p.x <= w.xmax; },
       [&](PointF p, PointF q) { return at_x(p, q, w.xmax); });
  pass([&](PointF p) { return p.y >= w.ymin; },
       [&](PointF p, PointF q) { return at_y(p, q, w.ymin); });
  pass([&](PointF p) { return p.y <= w.ymax; },
       [&](PointF p, PointF q) { return at_y(p, q, w.ymax); });
  if (poly.size() < 3) poly.clear();
  return poly;
}

}  // namespace vc::raster
