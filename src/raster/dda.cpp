// The floating-point DDA line of the course: the reference for Bresenham (line.hpp).
#include <cmath>
#include <cstdlib>
#include <string>

#include "vc/core/error.hpp"
#include "vc/raster/line.hpp"

namespace vc::raster {

std::vector<Point> dda_line(Point a, Point b) {
  detail::check_point("dda_line", "a", a);
  detail::check_point("dda_line", "b", b);
  const Index dx = b.x - a.x, dy = b.y - a.y;
  const Index steps = std::max(std::abs(dx), std::abs(dy));
  if (steps + 1 > kMaxShapePixels)
    throw Error(ErrorCode::LimitExceeded, "dda_line", "a-b",
                "line of " + std::to_string(steps + 1) + " pixels exceeds the limit");
  std::vector<Point> points;
  points.reserve(std::size_t(steps + 1));
  if (steps == 0) return {a};
  // One axis steps by exactly +-1, the other by the slope m, |m| <= 1.
  const double x_inc = double(dx) / double(steps), y_inc = double(dy) / double(steps);
  double x = double(a.x), y = double(a.y);
  for (Index k = 0; k <= steps; ++k) {
    points.push_back({Index(std::lround(x)), Index(std::lround(y))});
    x += x_inc;
    y += y_inc;
  }
  return points;
}

}  // namespace vc::raster
