// Xiaolin Wu's anti-aliased line (Wu 1991), see line.hpp.
#include <cmath>
#include <string>
#include <utility>

#include "vc/core/error.hpp"
#include "vc/raster/line.hpp"

namespace vc::raster {

std::vector<AaSample> wu_line(PointF a, PointF b) {
  detail::check_point("wu_line", "a", a);
  detail::check_point("wu_line", "b", b);
  const bool steep = std::abs(b.y - a.y) > std::abs(b.x - a.x);
  // Work in a frame where x is the long axis and runs left to right.
  if (steep) std::swap(a.x, a.y), std::swap(b.x, b.y);
  if (b.x < a.x) std::swap(a, b);
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double gradient = dx == 0 ? 0.0 : dy / dx;

  const Index x_first = Index(std::floor(a.x + 0.5));
  const Index x_last = Index(std::floor(b.x + 0.5));
  if (x_last - x_first + 1 > kMaxShapePixels / 2)
    throw Error(ErrorCode::LimitExceeded, "wu_line", "a-b",
                "line of " + std::to_string(x_last - x_first + 1) + " columns exceeds the limit");

  std::vector<AaSample> out;
  out.reserve(std::size_t(2 * (x_last - x_first + 1)));
  auto plot = [&](Index x, Index y, double c) {
    if (c <= 0) return;
    out.push_back(steep ? AaSample{y, x, c} : AaSample{x, y, c});
  };
  // Column x holds the pixels floor(y) and floor(y) + 1 of the exact line's y there, weighted
  // by the distance of the line from each; `along` is how much of the column the segment spans.
  auto column = [&](Index x, double along) {
    const double y = a.y + gradient * (double(x) - a.x);
    const double y0 = std::floor(y), f = y - y0;
    plot(x, Index(y0), (1 - f) * along);
    plot(x, Index(y0) + 1, f * along);
  };
  if (x_first == x_last) {  // the whole segment lies within one column
    column(x_first, b.x - a.x);
    return out;
  }
  // End columns: the part of the pixel [x - 0.5, x + 0.5] that the segment covers.
  column(x_first, double(x_first) + 0.5 - a.x);
  for (Index x = x_first + 1; x < x_last; ++x) column(x, 1.0);
  column(x_last, b.x - (double(x_last) - 0.5));
  return out;
}

}  // namespace vc::raster
