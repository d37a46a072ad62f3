// Area, length, bounding box and moments of a contour (contour_measures.hpp).
#include "vc/imgproc/contour_measures.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>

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

}  // namespace vc::imgproc
