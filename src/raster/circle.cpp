// Midpoint circle (Pitteway 1967, Bresenham 1977), see circle.hpp.
#include "vc/raster/circle.hpp"

#include <algorithm>
#include <string>

#include "vc/core/error.hpp"

namespace vc::raster {
namespace {

void check_circle(const char* op, Point c, Index r) {
  detail::check_point(op, "centre", c);
  check_arg(r >= 0 && r <= kMaxCoord, op, "r", "must be in 0..2^29");
}

// half_width[dy] for dy = 0..r: the largest |dx| of the outline on row centre.y +- dy.
std::vector<Index> half_widths(Index r) {
  std::vector<Index> hw(std::size_t(r + 1), 0);
  // First octant from the top: (x, y) with 0 <= x <= y, starting at (0, r).
  Index x = 0, y = r;
  Index d = 1 - r;  // f(1, r - 1/2) - 1/4: the midpoint test in integers
  while (x <= y) {
    // (x, y) and its mirror (y, x): rows y and x get half-widths x and y.
    hw[std::size_t(y)] = std::max(hw[std::size_t(y)], x);
    hw[std::size_t(x)] = std::max(hw[std::size_t(x)], y);
    if (d < 0) {
      d += 2 * x + 3;
    } else {
      d += 2 * (x - y) + 5;
      --y;
    }
    ++x;
  }
  return hw;
}

}  // namespace

std::vector<Point> circle_outline(Point centre, Index r) {
  check_circle("circle_outline", centre, r);
  if (8 * r + 1 > kMaxShapePixels)
    throw Error(ErrorCode::LimitExceeded, "circle_outline", "r",
                "circle of radius " + std::to_string(r) + " exceeds the pixel limit");
  std::vector<Point> pts;
  Index x = 0, y = r, d = 1 - r;
  while (x <= y) {
    const Index px[8] = {x, -x, x, -x, y, -y, y, -y};
    const Index py[8] = {y, y, -y, -y, x, x, -x, -x};
    for (int i = 0; i < 8; ++i) pts.push_back({centre.x + px[i], centre.y + py[i]});
    if (d < 0) {
      d += 2 * x + 3;
    } else {
      d += 2 * (x - y) + 5;
      --y;
    }
    ++x;
  }
  std::sort(pts.begin(), pts.end(),
            [](Point a, Point b) { return a.y != b.y ? a.y < b.y : a.x < b.x; });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  return pts;
}

std::vector<Span> circle_spans(Point centre, Index r) {
  check_circle("circle_spans", centre, r);
  if (2 * r + 1 > kMaxShapePixels)
    throw Error(ErrorCode::LimitExceeded, "circle_spans", "r",
                "circle of radius " + std::to_string(r) + " exceeds the row limit");
  const std::vector<Index> hw = half_widths(r);
  std::vector<Span> spans;
  spans.reserve(std::size_t(2 * r + 1));
  for (Index dy = -r; dy <= r; ++dy) {
    const Index w = hw[std::size_t(std::abs(dy))];
    spans.push_back({centre.y + dy, centre.x - w, centre.x + w + 1});
  }
  return spans;
}

}  // namespace vc::raster
