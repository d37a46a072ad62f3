// Bresenham's integer line (Bresenham 1965), see line.hpp.
#include <algorithm>
#include <string>

#include "bresenham_stepper.hpp"
#include "vc/core/error.hpp"
#include "vc/raster/line.hpp"

namespace vc::raster {

std::vector<Point> bresenham_line(Point a, Point b) {
  detail::check_point("bresenham_line", "a", a);
  detail::check_point("bresenham_line", "b", b);
  const auto s = detail::bresenham_setup(a, b);
  if (s.major + 1 > kMaxShapePixels)
    throw Error(ErrorCode::LimitExceeded, "bresenham_line", "a-b",
                "line of " + std::to_string(s.major + 1) + " pixels exceeds the limit");
  std::vector<Point> points;
  points.reserve(std::size_t(s.major + 1));
  detail::bresenham_steps(s, 0, s.major, [&](Point p) { points.push_back(p); });
  if (s.reversed) std::reverse(points.begin(), points.end());
  return points;
}

}  // namespace vc::raster
