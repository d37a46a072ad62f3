// Ellipses and arcs as polygons (cv::ellipse2Poly, EllipseEx), see drawing.hpp. The vertices use
// OpenCV's table of sines at whole degrees, stored as floats rounded to 7 decimals, so the
// polygons are OpenCV's to the last bit.
#include <array>
#include <climits>
#include <cmath>
#include <numbers>

#include "drawing_kernels.hpp"
#include "vc/core/error.hpp"

namespace vc::raster {
namespace {

// sin(d degrees) for d = 0..450 (cos(d) is entry 450 - d), as OpenCV keeps them.
const std::array<float, 451>& sine_table() {
  static const std::array<float, 451> table = [] {
    std::array<float, 451> t{};
    for (int d = 0; d <= 450; ++d)
      t[std::size_t(d)] = float(std::round(std::sin(d * std::numbers::pi / 180) * 1e7) / 1e7);
    return t;
  }();
  return table;
}

// OpenCV's normalisation of the whole-degree angles: rotation in [0, 360], arc bounds ordered
// and moved by whole turns so that end is in [0, 360] (start may then be negative), at most
// one turn.
void normalise(int& angle, int& start, int& end) {
  // OpenCV adds or subtracts whole turns until 0 <= angle <= 360 (so 720 becomes 360).
  if (angle < 0) angle = (angle % 360 + 360) % 360;
  if (angle > 360) angle = (angle - 1) % 360 + 1;
  if (start > end) std::swap(start, end);
  if (start < 0) {
    const int turns = (-start + 359) / 360;
    start += 360 * turns, end += 360 * turns;
  }
  if (end > 360) {
    const int turns = (end - 360 + 359) / 360;
    start -= 360 * turns, end -= 360 * turns;
  }
  if (end - start > 360) start = 0, end = 360;
}

void check_angles(const char* op, int angle, int start, int end) {
  const int limit = 1 << 24;
  check_arg(std::abs(angle) <= limit && std::abs(start) <= limit && std::abs(end) <= limit, op,
            "angles", "must be within +-2^24 degrees");
}

}  // namespace

std::vector<PointF> ellipse_poly(PointF centre, PointF axes, int angle_deg, int start_deg,
                                 int end_deg, int delta_deg) {
  check_arg(std::isfinite(centre.x) && std::isfinite(centre.y) && std::isfinite(axes.x) &&
                std::isfinite(axes.y),
            "ellipse_poly", "centre/axes", "must be finite");
  check_arg(delta_deg > 0 && delta_deg <= 180, "ellipse_poly", "delta", "must be in 1..180");
  check_angles("ellipse_poly", angle_deg, start_deg, end_deg);
  normalise(angle_deg, start_deg, end_deg);
  const std::array<float, 451>& sine = sine_table();
  const float cos_a = sine[std::size_t(450 - angle_deg)], sin_a = sine[std::size_t(angle_deg)];
  std::vector<PointF> pts;
  for (int i = start_deg; i < end_deg + delta_deg; i += delta_deg) {
    int a = std::min(i, end_deg);
    if (a < 0) a += 360;
    const double x = axes.x * sine[std::size_t(450 - a)], y = axes.y * sine[std::size_t(a)];
    pts.push_back({centre.x + x * cos_a - y * sin_a, centre.y + x * sin_a + y * cos_a});
  }
  if (pts.size() == 1) pts.assign(2, centre);
  return pts;
}

std::vector<Point> ellipse_poly(Point centre, Size2 axes, int angle_deg, int start_deg, int end_deg,
                                int delta_deg) {
  detail::check_point("ellipse_poly", "centre", centre);
  check_arg(
      axes.width >= 0 && axes.height >= 0 && axes.width <= kMaxCoord && axes.height <= kMaxCoord,
      "ellipse_poly", "axes", "must be in 0..2^29");
  const auto f = ellipse_poly(PointF{double(centre.x), double(centre.y)},
                              PointF{double(axes.width), double(axes.height)}, angle_deg, start_deg,
                              end_deg, delta_deg);
  std::vector<Point> pts;
  for (const PointF& p : f) {
    const Point q{detail::round_even(p.x), detail::round_even(p.y)};
    if (pts.empty() || q != pts.back()) pts.push_back(q);
  }
  if (pts.size() == 1) pts.assign(2, centre);
  return pts;
}

namespace detail {

template <PixelType T>
void ellipse_fx(const Canvas<T>& canvas, Point c, Size2 axes, int angle, int start, int end,
                int thickness, LineType type) {
  axes = {std::abs(axes.width), std::abs(axes.height)};
  // The step: 90 degrees below 3 pixels, 30 below 10, 18 below 15, else 5.
  const Index size = (std::max(axes.width, axes.height) + kHalf) >> kShift;
  const int delta = size < 3 ? 90 : size < 10 ? 30 : size < 15 ? 18 : 5;
  const auto f =
      ellipse_poly(PointF{double(c.x), double(c.y)},
                   PointF{double(axes.width), double(axes.height)}, angle, start, end, delta);
  std::vector<Point> v;
  for (const PointF& p : f) {
    // Rounded in two parts, as OpenCV does (the whole pixels, then the rest), which keeps
    // the fraction exact for large coordinates.
    Point q{round_even(p.x / double(kOne)) << kShift, round_even(p.y / double(kOne)) << kShift};
    q.x += round_even(p.x - double(q.x));
    q.y += round_even(p.y - double(q.y));
    if (v.empty() || q != v.back()) v.push_back(q);
  }
  if (v.size() == 1) v.assign(2, c);
  if (thickness >= 0) {
    poly_line(canvas, v, false, thickness, type, kShift);
  } else if (end - start >= 360) {
    fill_convex(canvas, v, type, kShift);
  } else {
    v.push_back(c);  // the sector
    std::vector<PolyEdge> edges;
    collect_edges(canvas, v, type, kShift, {0, 0}, edges);
    fill_edges(canvas, edges, FillRule::EvenOdd);
  }
}

#define VC_INSTANTIATE(T) \
  template void ellipse_fx<T>(const Canvas<T>&, Point, Size2, int, int, int, int, LineType);
VC_RASTER_FOR_EACH_TYPE(VC_INSTANTIATE)
#undef VC_INSTANTIATE

}  // namespace detail
}  // namespace vc::raster
