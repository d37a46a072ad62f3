#pragma once
// The state of Bresenham's line in a form that can start at any step k, so drawing can jump
// straight to the part of a long line that is inside the image. Private to vc::raster.
#include <cstdlib>
#include <utility>

#include "vc/raster/geometry.hpp"

namespace vc::raster::detail {

struct BresenhamSetup {
  Point start;            // the left endpoint (the lower one for vertical lines)
  Index major = 0;        // steps along the long axis
  Index minor = 0;        // extent along the short axis
  Point major_step;       // one step along the long axis
  Point minor_step;       // one step along the short axis
  bool reversed = false;  // start is b, not a
};

inline BresenhamSetup bresenham_setup(Point a, Point b) {
  BresenhamSetup s;
  // Trace from the left endpoint so that ties resolve the same way for a-b and b-a.
  s.reversed = b.x < a.x || (b.x == a.x && b.y < a.y);
  if (s.reversed) std::swap(a, b);
  const Index dx = b.x - a.x;  // >= 0
  const Index dy = std::abs(b.y - a.y);
  const Index sy = b.y < a.y ? -1 : 1;
  s.start = a;
  if (dy > dx) {
    s.major = dy, s.minor = dx, s.major_step = {0, sy}, s.minor_step = {1, 0};
  } else {
    s.major = dx, s.minor = dy, s.major_step = {1, 0}, s.minor_step = {0, sy};
  }
  return s;
}

// Calls fn(Point) for steps k0..k1 (inclusive, 0 <= k0 <= k1 <= major), in that order.
// Step k is at minor offset j_k = ceil((2 minor k - major) / (2 major)): the exact offset
// minor k / major rounded to nearest with ties down. The decision variable
// D = 2 minor (k + 1) - major (2 j_k + 1) is positive exactly when step k + 1 moves j.
template <class F>
void bresenham_steps(const BresenhamSetup& s, Index k0, Index k1, F&& fn) {
  const Index two_major = 2 * s.major, two_minor = 2 * s.minor;
  Index j = 0;
  if (s.major > 0 && k0 > 0) {
    const Index num = two_minor * k0 - s.major;  // > -major... may be negative only if k0 = 0
    j = num <= 0 ? 0 : (num + two_major - 1) / two_major;
  }
  Index d = two_minor * (k0 + 1) - s.major * (2 * j + 1);
  Point p{s.start.x + k0 * s.major_step.x + j * s.minor_step.x,
          s.start.y + k0 * s.major_step.y + j * s.minor_step.y};
  for (Index k = k0;; ++k) {
    fn(p);
    if (k == k1) break;
    if (d > 0) {
      p.x += s.minor_step.x, p.y += s.minor_step.y;
      d -= two_major;
    }
    d += two_minor;
    p.x += s.major_step.x, p.y += s.major_step.y;
  }
}

// The 4-connected line (cv::LINE_4): major + minor + 1 pixels from s.start, each step moving
// along one axis only. With e the error of the current pixel scaled by 2 major (e = 0 at the
// start), a step moves along the short axis when e < 0 (the exact line is then more than half
// a pixel ahead on it), adding 2 major, and otherwise along the long axis, subtracting 2 minor.
template <class F>
void bresenham4_steps(const BresenhamSetup& s, F&& fn) {
  Index e = 0;
  Point p = s.start;
  for (Index k = s.major + s.minor;; --k) {
    fn(p);
    if (k == 0) break;
    if (e < 0) {
      p.x += s.minor_step.x, p.y += s.minor_step.y;
      e += 2 * s.major;
    } else {
      p.x += s.major_step.x, p.y += s.major_step.y;
      e -= 2 * s.minor;
    }
  }
}

}  // namespace vc::raster::detail
