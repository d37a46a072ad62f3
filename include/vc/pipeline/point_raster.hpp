#pragma once
// Point rasterisation, non-antialiased GL points (OpenGL 2.1 §3.4): size s = max(1, round(size))
// pixels square. For odd s the square is centred on the pixel containing the point, for even s
// on the pixel corner nearest to it; both cases are
//   first column = floor(x - s/2 + 1/2),  last = first + s - 1   (rows likewise).

#include <cmath>

#include "vc/pipeline/detail/frame.hpp"

namespace vc::pipeline {

inline int point_pixels(float size) {
  const int s = int(std::lround(size));
  return s < 1 ? 1 : s;
}

// The pixel square of a point at window (x, y) with size `size` (unclamped).
inline detail::PixelRect point_square(float x, float y, float size) {
  const int s = point_pixels(size);
  const float h = 0.5f * float(s);
  detail::PixelRect r;
  r.x0 = int(std::floor(x - h + 0.5f));
  r.y0 = int(std::floor(y - h + 0.5f));
  r.x1 = r.x0 + s - 1;
  r.y1 = r.y0 + s - 1;
  return r;
}

}  // namespace vc::pipeline
