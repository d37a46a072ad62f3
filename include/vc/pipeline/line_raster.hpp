#pragma once
// Line rasterisation.
//
// * bresenham_line: Bresenham 1965, integer only. The gradient decides which axis steps: the
//   major axis advances one pixel per step and an error term decides when the minor axis moves.
//   Both end pixels are drawn.
// * dda_line: the course's floating-point version (y = y0 + m (x - x0), round; x and y swapped
//   when |m| > 1), kept as the reference Bresenham is tested against. m (x - x0) is computed
//   as dy (x - x0) / dx, which is exact at the halfway points, where accumulating y += m would
//   drift; ties round up (towards +y) in both, so the two agree pixel for pixel.
// * gl_line_columns: GL's diamond-exit rule for a line of width 1 (OpenGL 4.5 §14.5.1) in the
//   form used by hardware: for an x-major line the fragments are the columns whose centre
//   x_c + 1/2 lies in [x_start, x_end) — the end point's diamond is not exited, so it is not
//   drawn, and line strips draw each shared vertex once — at row floor(y(x_c + 1/2)). Wide
//   lines (width w) draw w pixels per column centred on that row (§14.5.2.1, non-antialiased).
//   Known deviation from the exact diamond test: where an x-major segment of a strip meets a
//   y-major one, the joint pixel can be produced by both segments.

#include <cmath>
#include <cstdlib>

namespace vc::pipeline {

template <class Plot>
void bresenham_line(int x0, int y0, int x1, int y1, Plot&& plot) {
  const int dx = std::abs(x1 - x0), dy = std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  if (dx >= dy) {
    // err = 2 (dy (x - x0) - dx (y - y0)) - dx, kept in integers; step y when it turns >= 0.
    int err = 2 * dy - dx;
    int y = y0;
    for (int x = x0, i = 0; i <= dx; ++i, x += sx) {
      plot(x, y);
      if (err > 0 || (err == 0 && sy > 0)) {
        y += sy;
        err -= 2 * dx;
      }
      err += 2 * dy;
    }
  } else {
    int err = 2 * dx - dy;
    int x = x0;
    for (int y = y0, i = 0; i <= dy; ++i, y += sy) {
      plot(x, y);
      if (err > 0 || (err == 0 && sx > 0)) {
        x += sx;
        err -= 2 * dy;
      }
      err += 2 * dx;
    }
  }
}

// The reference: y = y0 + m (x - x0), rounded half up (floor(y + 1/2)).
template <class Plot>
void dda_line(int x0, int y0, int x1, int y1, Plot&& plot) {
  const int dx = x1 - x0, dy = y1 - y0;
  if (dx == 0 && dy == 0) {
    plot(x0, y0);
    return;
  }
  if (std::abs(dx) >= std::abs(dy)) {
    const int sx = dx > 0 ? 1 : -1;
    for (int i = 0; i <= std::abs(dx); ++i) {
      const int x = x0 + i * sx;
      const double y = double(y0) + double(dy) * double(x - x0) / double(dx);
      plot(x, int(std::floor(y + 0.5)));
    }
  } else {
    const int sy = dy > 0 ? 1 : -1;
    for (int i = 0; i <= std::abs(dy); ++i) {
      const int y = y0 + i * sy;
      const double x = double(x0) + double(dx) * double(y - y0) / double(dy);
      plot(int(std::floor(x + 0.5)), y);
    }
  }
}

// GL diamond-exit fragments of the segment (xa, ya) -> (xb, yb) in window coordinates, limited
// to columns/rows in [lo_major, hi_major] of the major axis. plot(x, y, t) gets each pixel and
// the screen-space parameter t in [0, 1] of its centre's projection onto the segment.
template <class Plot>
void gl_line(float xa, float ya, float xb, float yb, int width, int lo_x, int hi_x, int lo_y,
             int hi_y, Plot&& plot) {
  const float dx = xb - xa, dy = yb - ya;
  const bool x_major = std::fabs(dx) >= std::fabs(dy);
  const float a0 = x_major ? xa : ya, a1 = x_major ? xb : yb;  // major axis
  const float b0 = x_major ? ya : xa, db = x_major ? dy : dx;  // minor axis
  const float da = a1 - a0;
  if (da == 0.f) return;  // zero length: no fragments (GL)
  const int lo = x_major ? lo_x : lo_y, hi = x_major ? hi_x : hi_y;
  // Centres c + 1/2 in [a0, a1) going up, in (a1, a0] going down.
  int first, last;
  if (da > 0) {
    first = int(std::ceil(a0 - 0.5f));
    last = int(std::ceil(a1 - 0.5f)) - 1;
  } else {
    first = int(std::floor(a1 - 0.5f)) + 1;
    last = int(std::floor(a0 - 0.5f));
  }
  if (first < lo) first = lo;
  if (last > hi) last = hi;
  const int below = (width - 1) / 2;  // pixels on the low side of the centre row
  for (int c = first; c <= last; ++c) {
    const float t = (float(c) + 0.5f - a0) / da;
    const float b = b0 + t * db;
    const int r0 = int(std::floor(b)) - below;
    for (int r = r0; r < r0 + width; ++r) {
      if (x_major) {
        if (r >= lo_y && r <= hi_y) plot(c, r, t);
      } else {
        if (r >= lo_x && r <= hi_x) plot(r, c, t);
      }
    }
  }
}

}  // namespace vc::pipeline
