#pragma once
// Drawing as OpenCV's imgproc drawing functions (cv::line, circle, ellipse, rectangle,
// polylines, fillPoly, fillConvexPoly, drawMarker, arrowedLine, ellipse2Poly), on images of
// any element type (u8, u16, s16, f32) and 1-4 channels.
//
// The pixels are OpenCV 4.6's, byte for byte, for 4- and 8-connected lines of any thickness,
// circles, ellipses and arcs, rectangles, polylines and filled polygons, including OpenCV's
// `shift` (coordinates with `shift` fractional bits) and its clipping; anti-aliased edges
// (LineType::AntiAliased) agree within one level on u8 images. The algorithms are OpenCV's
// (Bresenham lines from the left endpoint, a 16.16 fixed-point DDA for sub-pixel lines, thick
// lines as filled quadrilaterals with round caps, ellipses as polygons at 5-90 degree steps,
// scanline fills in 16.16 fixed point); see docs/raster.md. Two extensions: anti-aliasing works
// on every element type and channel count (OpenCV draws LINE_8 instead outside u8 with 1, 3 or 4
// channels), and fill_poly also takes the non-zero winding rule (OpenCV's fillPoly is even-odd).
//
// Colours are one value per channel in the image's own scale, saturated to the element type.
// Every shape is clipped to the image; coordinates up to +-2^29 (kMaxCoord) are accepted and
// never overflow, and the work is bounded by the image size for lines and polygons.

#include <span>
#include <vector>

#include "vc/core/image.hpp"
#include "vc/raster/draw.hpp"
#include "vc/raster/geometry.hpp"

namespace vc::raster {

enum class LineType {
  Four,         // 4-connected Bresenham (cv::LINE_4)
  Eight,        // 8-connected Bresenham (cv::LINE_8)
  AntiAliased,  // Gaussian-filtered line (cv::LINE_AA)
};

// A negative thickness fills the closed shapes (rectangle, circle, ellipse), as cv::FILLED.
inline constexpr int kFilled = -1;
// The largest thickness, as OpenCV's.
inline constexpr int kMaxThickness = 32767;
// Coordinates may carry up to this many fractional bits (`shift`).
inline constexpr int kMaxShift = 16;

// How lines are drawn: thickness in pixels (1..kMaxThickness, or kFilled where a shape can be
// filled), the line type, and the number of fractional bits of the coordinates (0..16): a
// point (x, y) with shift s stands for (x / 2^s, y / 2^s).
struct Stroke {
  int thickness = 1;
  LineType type = LineType::Eight;
  int shift = 0;
};

// The segment a-b (cv::line). Thickness 1 is the 4- or 8-connected Bresenham line (the
// sub-pixel DDA when shift > 0); thicker lines are filled quadrilaterals with round ends.
template <PixelType T>
void line(ImageView<T> image, Point a, Point b, const Colour& colour, const Stroke& stroke = {});

// The segment a-b with two strokes at b of length tip_length * |b - a|, 45 degrees either side
// (cv::arrowedLine).
template <PixelType T>
void arrowed_line(ImageView<T> image, Point a, Point b, const Colour& colour,
                  const Stroke& stroke = {}, double tip_length = 0.1);

// The rectangle with opposite corners a and b, both included (cv::rectangle); kFilled fills it.
template <PixelType T>
void rectangle(ImageView<T> image, Point a, Point b, const Colour& colour,
               const Stroke& stroke = {});
// The rectangle of pixels r.x .. r.x + r.width - 1 (likewise y); nothing when r is empty.
template <PixelType T>
void rectangle(ImageView<T> image, Rect r, const Colour& colour, const Stroke& stroke = {});

// The circle of radius r >= 0 (cv::circle). With thickness 1, LineType::Eight and shift 0 it
// is OpenCV's integer circle (in the first octant y = floor(sqrt(r^2 - x^2))), filled: the
// pixels with x^2 + y^2 <= r^2; otherwise the ellipse below with both axes r.
template <PixelType T>
void circle(ImageView<T> image, Point centre, Index r, const Colour& colour,
            const Stroke& stroke = {});

// The elliptic arc (cv::ellipse): half-axes `axes` (>= 0), the ellipse rotated by angle_deg
// (clockwise on screen, y down), from start_deg to end_deg measured from the rotated x axis.
// Angles are rounded to whole degrees, as OpenCV's. The arc is the polygon of ellipse_poly with
// a step of 5 to 90 degrees chosen by the size; kFilled fills the sector (the whole ellipse when
// the arc spans 360 degrees).
template <PixelType T>
void ellipse(ImageView<T> image, Point centre, Size2 axes, double angle_deg, double start_deg,
             double end_deg, const Colour& colour, const Stroke& stroke = {});

// The vertices of the elliptic arc at every delta_deg degrees from start to end, the end
// included (cv::ellipse2Poly). The integer form rounds each vertex (half to even, as cvRound)
// and drops repeats; a degenerate arc comes back as two copies of the centre.
std::vector<PointF> ellipse_poly(PointF centre, PointF axes, int angle_deg, int start_deg,
                                 int end_deg, int delta_deg);
std::vector<Point> ellipse_poly(Point centre, Size2 axes, int angle_deg, int start_deg, int end_deg,
                                int delta_deg);

// Lines through consecutive points of each contour, joining the last to the first when closed
// (cv::polylines). Thickness 0 is allowed and draws as 1.
template <PixelType T>
void polylines(ImageView<T> image, std::span<const std::vector<Point>> contours, bool closed,
               const Colour& colour, const Stroke& stroke = {});

// The contours filled (cv::fillPoly): a pixel row is filled between pairs of edge crossings in
// 16.16 fixed point (from ceil of the left crossing to floor of the right one), by the fill rule
// (OpenCV's is EvenOdd), and the edges are drawn as lines of the given type. `offset` is added
// to every point (in the points' own units).
template <PixelType T>
void fill_poly(ImageView<T> image, std::span<const std::vector<Point>> contours,
               const Colour& colour, FillRule rule = FillRule::EvenOdd,
               LineType type = LineType::Eight, int shift = 0, Point offset = {});

// A convex polygon filled (cv::fillConvexPoly): faster than fill_poly, and right for any
// polygon that each row crosses at most twice (monotone in y).
template <PixelType T>
void fill_convex_poly(ImageView<T> image, std::span<const Point> points, const Colour& colour,
                      LineType type = LineType::Eight, int shift = 0);

enum class Marker { Cross, TiltedCross, Star, Diamond, Square, TriangleUp, TriangleDown };

// A marker of `size` pixels (its lines reach size / 2, integer division, from the position)
// made of lines (cv::drawMarker).
template <PixelType T>
void draw_marker(ImageView<T> image, Point position, const Colour& colour,
                 Marker marker = Marker::Cross, int size = 20, int thickness = 1,
                 LineType type = LineType::Eight);

// The integer clip of cv::clipLine: the part of a-b inside the pixels 0..width-1, 0..height-1,
// with intersections rounded toward zero by integer division. Returns false when nothing is
// inside (a and b are then unspecified).
bool clip_line(Size2 size, Point& a, Point& b);

}  // namespace vc::raster
