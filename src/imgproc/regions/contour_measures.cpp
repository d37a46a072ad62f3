// Area, length, bounding box and moments of a contour (contour_measures.hpp).
#include "vc/imgproc/contour_measures.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>

namespace vc::imgproc {

double contour_area(std::span<const raster::Point> contour, bool oriented) {
  if (contour.empty()) return 0;
  // OpenCV converts integer vertices to float first (exact below 2^24).
  auto fx = [](const raster::Point& p) { return double(float(p.x)); };
  auto fy = [](const raster::Point& p) { return double(float(p.y)); };
  double a = 0;
  const raster::Point* prev = &contour.back();
  for (const raster::Point& p : contour) {
    a += fx(*prev) * fy(p) - fy(*prev) * fx(p);
    prev = &p;
  }
  a *= 0.5;
  return oriented ? a : std::fabs(a);
}

double arc_length(std::span<const raster::Point> curve, bool closed) {
  if (curve.size() <= 1) return 0;
  double length = 0;
  const raster::Point& start = closed ? curve.back() : curve.front();
  float px = float(start.x), py = float(start.y);
  for (const raster::Point& p : curve) {
    const float x = float(p.x), y = float(p.y), dx = x - px, dy = y - py;
    length += double(std::sqrt(dx * dx + dy * dy));
    px = x;
    py = y;
  }
  return length;
}

Rect bounding_rect(std::span<const raster::Point> points) {
  if (points.empty()) return {};
  Index x0 = points[0].x, x1 = x0, y0 = points[0].y, y1 = y0;
  for (const raster::Point& p : points) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

// Green's theorem over each edge (x0, y0) → (x1, y1), with d = x0 y1 − x1 y0:
//   m00 = ½ Σ d,  m10 = ⅙ Σ d (x0 + x1),  m20 = 1/12 Σ d (x0² + x0 x1 + x1²),
//   m11 = 1/24 Σ d (2 x0 y0 + x0 y1 + x1 y0 + 2 x1 y1),  m30 = 1/20 Σ d (x0 + x1)(x0² + x1²),
//   m21 = 1/60 Σ d (x0² (3 y0 + y1) + 2 x0 x1 (y0 + y1) + x1² (y0 + 3 y1)),
// and the same with x and y exchanged.
Moments contour_moments(std::span<const raster::Point> contour) {
  if (contour.empty()) return {};
  double a00 = 0, a10 = 0, a01 = 0, a20 = 0, a11 = 0, a02 = 0, a30 = 0, a21 = 0, a12 = 0, a03 = 0;
  double x0 = double(contour.back().x), y0 = double(contour.back().y);
  for (const raster::Point& p : contour) {
    const double x1 = double(p.x), y1 = double(p.y);
    const double d = x0 * y1 - x1 * y0, sx = x0 + x1, sy = y0 + y1;
    a00 += d;
    a10 += d * sx;
    a01 += d * sy;
    a20 += d * (x0 * sx + x1 * x1);
    a11 += d * (x0 * (sy + y0) + x1 * (sy + y1));
    a02 += d * (y0 * sy + y1 * y1);
    a30 += d * sx * (x0 * x0 + x1 * x1);
    a03 += d * sy * (y0 * y0 + y1 * y1);
    a21 += d * (x0 * x0 * (3 * y0 + y1) + 2 * x1 * x0 * sy + x1 * x1 * (y0 + 3 * y1));
    a12 += d * (y0 * y0 * (3 * x0 + x1) + 2 * y1 * y0 * sx + y1 * y1 * (x0 + 3 * x1));
    x0 = x1;
    y0 = y1;
  }
  if (std::fabs(a00) <= FLT_EPSILON) return {};
  const double s = a00 > 0 ? 1 : -1;
  return complete_moments(s * a00 / 2, s * a10 / 6, s * a01 / 6, s * a20 / 12, s * a11 / 24,
                          s * a02 / 12, s * a30 / 20, s * a21 / 60, s * a12 / 60, s * a03 / 20);
}

// A crossing is counted for each edge that straddles the horizontal through pt (one end at or
// below it, the other above, y down) and is not wholly to its left, when pt is to the edge's
// right as it runs upwards; a zero cross product, or pt on a horizontal edge or a vertex, is on
// the boundary. Integer points use exact 64-bit cross products (OpenCV's integer branch).
double point_polygon_test(std::span<const raster::Point> contour, raster::PointF pt,
                          bool measure_dist) {
  if (contour.empty()) return measure_dist ? -DBL_MAX : -1;
  const float px = float(pt.x), py = float(pt.y);
  int crossings = 0;
  if (!measure_dist) {
    const Index ix = Index(std::lrint(px)), iy = Index(std::lrint(py));
    if (double(ix) == double(px) && double(iy) == double(py)) {
      raster::Point v = contour.back();
      for (const raster::Point& next : contour) {
        const raster::Point v0 = v;
        v = next;
        if ((v0.y <= iy && v.y <= iy) || (v0.y > iy && v.y > iy) || (v0.x < ix && v.x < ix)) {
          if (iy == v.y && (ix == v.x || (iy == v0.y && ((v0.x <= ix && ix <= v.x) ||
                                                         (v.x <= ix && ix <= v0.x)))))
            return 0;
          continue;
        }
        std::int64_t cross =
            std::int64_t(iy - v0.y) * (v.x - v0.x) - std::int64_t(ix - v0.x) * (v.y - v0.y);
        if (cross == 0) return 0;
        if (v.y < v0.y) cross = -cross;
        crossings += cross > 0;
      }
      return crossings % 2 == 0 ? -1 : 1;
    }
  }
  float vx = float(contour.back().x), vy = float(contour.back().y);
  double min_num = FLT_MAX, min_den = 1;
  for (const raster::Point& next : contour) {
    const float v0x = vx, v0y = vy;
    vx = float(next.x);
    vy = float(next.y);
    const bool skip = (v0y <= py && vy <= py) || (v0y > py && vy > py) || (v0x < px && vx < px);
    if (!measure_dist) {
      if (skip) {
        if (py == vy &&
            (px == vx || (py == v0y && ((v0x <= px && px <= vx) || (vx <= px && px <= v0x)))))
          return 0;
        continue;
      }
      double cross = double(py - v0y) * (vx - v0x) - double(px - v0x) * (vy - v0y);
      if (cross == 0) return 0;
      if (vy < v0y) cross = -cross;
      crossings += cross > 0;
      continue;
    }
    // The squared distance to the edge as a fraction num / den: to an end when pt projects
    // outside the edge, else the cross product squared over the edge's squared length.
    const double dx = vx - v0x, dy = vy - v0y, dx1 = px - v0x, dy1 = py - v0y, dx2 = px - vx,
                 dy2 = py - vy;
    double num, den = 1;
    if (dx1 * dx + dy1 * dy <= 0) {
      num = dx1 * dx1 + dy1 * dy1;
    } else if (dx2 * dx + dy2 * dy >= 0) {
      num = dx2 * dx2 + dy2 * dy2;
    } else {
      num = dy1 * dx - dx1 * dy;
      num *= num;
      den = dx * dx + dy * dy;
    }
    if (num * min_den < min_num * den) {
      min_num = num;
      min_den = den;
      if (min_num == 0) break;
    }
    if (skip) continue;
    double cross = dy1 * dx - dx1 * dy;
    if (dy < 0) cross = -cross;
    crossings += cross > 0;
  }
  if (!measure_dist) return crossings % 2 == 0 ? -1 : 1;
  const double d = std::sqrt(min_num / min_den);
  return crossings % 2 == 0 ? -d : d;
}

}  // namespace vc::imgproc
