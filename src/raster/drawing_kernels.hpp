#pragma once
// The shape algorithms behind drawing.hpp, each on a Canvas<T>. Coordinates named *_fx are
// 16.16 fixed point (kOne = 1 pixel); the others are whole pixels. The entry points in
// drawing.cpp validate and convert; these never validate. Private to vc::raster.
#include <span>
#include <vector>

#include "canvas.hpp"
#include "vc/raster/drawing.hpp"

namespace vc::raster::detail {

inline constexpr int kShift = 16;
inline constexpr Index kOne = Index(1) << kShift;
inline constexpr Index kHalf = kOne >> 1;

// 128-bit products for the clipping of fixed-point coordinates up to 2^45.
__extension__ using Wide = __int128;

// cv::clipLine on any size in any unit (clip_line_integer.cpp).
bool clip_segment(Index width, Index height, Point& a, Point& b);

// A one-pixel line between whole-pixel points, 4- or 8-connected, traced from the left
// endpoint after clip_segment (OpenCV's Line).
template <PixelType T>
void thin_line(const Canvas<T>& canvas, Point a, Point b, LineType type);

// A one-pixel 8-connected line between 16.16 points: a DDA along the long axis that rounds the
// short axis (OpenCV's Line2, for shift > 0).
template <PixelType T>
void fixed_line(const Canvas<T>& canvas, Point a_fx, Point b_fx);

// The anti-aliased line between 16.16 points: along the long axis, three pixels across weighted
// by a Gaussian of their distance from the line, corrected for the slope and the end points
// (OpenCV's LineAA).
template <PixelType T>
void aa_line(const Canvas<T>& canvas, Point a_fx, Point b_fx);

// A line of any thickness between points with `shift` fractional bits. caps: bit 0 draws a round
// cap at a, bit 1 at b (OpenCV's ThickLine).
template <PixelType T>
void thick_line(const Canvas<T>& canvas, Point a, Point b, int thickness, LineType type, int caps,
                int shift);

// Consecutive points joined by thick_line, each joint capped once (OpenCV's PolyLine).
template <PixelType T>
void poly_line(const Canvas<T>& canvas, std::span<const Point> points, bool closed, int thickness,
               LineType type, int shift);

// A polygon that each row crosses at most twice, filled, edges drawn (OpenCV's FillConvexPoly).
template <PixelType T>
void fill_convex(const Canvas<T>& canvas, std::span<const Point> points, LineType type, int shift);

// An edge of a filled polygon: rows y0 <= y < y1, x (16.16) at row y0, dx per row.
struct PolyEdge {
  Index y0 = 0, y1 = 0;
  Index x = 0, dx = 0;
  int dir = 0;  // +1 when the contour runs down (y increasing) along it
};

// Draws a contour's edges as lines and appends its non-horizontal edges (OpenCV's
// CollectPolyEdges). offset is in the points' units.
template <PixelType T>
void collect_edges(const Canvas<T>& canvas, std::span<const Point> points, LineType type, int shift,
                   Point offset, std::vector<PolyEdge>& edges);

// Fills the rows between crossings of the edges by the rule (OpenCV's FillEdgeCollection).
template <PixelType T>
void fill_edges(const Canvas<T>& canvas, std::vector<PolyEdge>& edges, FillRule rule);

// OpenCV's integer circle, outline or filled disc (its Circle).
template <PixelType T>
void integer_circle(const Canvas<T>& canvas, Point centre, Index r, bool fill);

// An elliptic arc in 16.16, outlined with thickness >= 0 or filled with a negative thickness
// (OpenCV's EllipseEx).
template <PixelType T>
void ellipse_fx(const Canvas<T>& canvas, Point centre_fx, Size2 axes_fx, int angle_deg,
                int start_deg, int end_deg, int thickness, LineType type);

// Round half to even, as cvRound.
inline Index round_even(double v) {
  return Index(std::nearbyint(v));
}

}  // namespace vc::raster::detail

// Instantiates a kernel template for the four element types.
#define VC_RASTER_FOR_EACH_TYPE(X) X(u8) X(u16) X(s16) X(f32)
