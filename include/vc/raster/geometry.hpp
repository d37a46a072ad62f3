#pragma once
// The small geometric vocabulary of vc::raster: integer and real points, a clip window, row
// spans and fill rules.
//
// Coordinates are in pixels with the origin at the top-left and y pointing down. Pixel (x, y)
// is the unit square centred on the integer point (x, y), as in OpenCV's drawing functions
// (the graphics pipeline, which follows OpenGL, puts centres at half-integers instead).

#include <cmath>
#include <limits>

#include "vc/core/pixel.hpp"

namespace vc::raster {

struct Point {
  Index x = 0;
  Index y = 0;
  friend bool operator==(const Point&, const Point&) = default;
  friend auto operator<=>(const Point&, const Point&) = default;
};

struct PointF {
  double x = 0;
  double y = 0;
  friend bool operator==(const PointF&, const PointF&) = default;
};

struct Segment {
  PointF a;
  PointF b;
};

// A closed, axis-aligned clip window xmin <= x <= xmax, ymin <= y <= ymax.
struct ClipWindow {
  double xmin = 0, ymin = 0, xmax = 0, ymax = 0;
};

// Pixels x0 <= x < x1 of row y.
struct Span {
  Index y = 0;
  Index x0 = 0;
  Index x1 = 0;
  friend bool operator==(const Span&, const Span&) = default;
};

// Which points a closed contour (or several) encloses: EvenOdd counts boundary crossings of a
// ray (inside when odd), NonZero sums their directions, the winding number (inside when not 0).
enum class FillRule { EvenOdd, NonZero };

// Integer coordinates are limited to |c| <= kMaxCoord so that the integer line and circle
// algorithms cannot overflow 64-bit arithmetic (they form products of two coordinates).
inline constexpr Index kMaxCoord = Index(1) << 29;
// Functions that return every pixel of a shape refuse shapes with more pixels than this.
inline constexpr Index kMaxShapePixels = Index(1) << 24;

namespace detail {
void check_point(const char* op, const char* arg, Point p);
void check_point(const char* op, const char* arg, PointF p);
}  // namespace detail

}  // namespace vc::raster
