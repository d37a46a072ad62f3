// The OpenCV-style drawing functions (drawing.hpp): validation, then the kernels of
// drawing_kernels.hpp.
#include "vc/raster/drawing.hpp"

#include <cmath>
#include <numbers>

#include "drawing_kernels.hpp"
#include "vc/core/error.hpp"

namespace vc::raster {
namespace {

void check_stroke(const char* op, const Stroke& s, int min_thickness) {
  check_arg(s.thickness >= min_thickness && s.thickness <= kMaxThickness, op, "thickness",
            min_thickness > 0 ? "must be in 1..32767"
                              : (min_thickness == 0 ? "must be in 0..32767"
                                                    : "must be at most 32767 (negative fills)"));
  check_arg(s.shift >= 0 && s.shift <= kMaxShift, op, "shift", "must be in 0..16");
}

void check_shift(const char* op, int shift) {
  check_arg(shift >= 0 && shift <= kMaxShift, op, "shift", "must be in 0..16");
}

void check_points(const char* op, const char* arg, std::span<const Point> pts, Point offset = {}) {
  for (const Point& p : pts) detail::check_point(op, arg, Point{p.x + offset.x, p.y + offset.y});
}

}  // namespace

template <PixelType T>
void line(ImageView<T> image, Point a, Point b, const Colour& colour, const Stroke& stroke) {
  check_stroke("line", stroke, 1);
  detail::check_point("line", "a", a);
  detail::check_point("line", "b", b);
  if (image.empty()) return;
  detail::thick_line(detail::Canvas<T>(image, colour), a, b, stroke.thickness, stroke.type, 3,
                     stroke.shift);
}

template <PixelType T>
void arrowed_line(ImageView<T> image, Point a, Point b, const Colour& colour, const Stroke& stroke,
                  double tip_length) {
  check_arg(std::isfinite(tip_length) && std::abs(tip_length) <= 1e6, "arrowed_line", "tip_length",
            "must be finite and at most 1e6");
  line(image, a, b, colour, stroke);
  const double tip = std::hypot(double(a.x - b.x), double(a.y - b.y)) * tip_length;
  const double angle = std::atan2(double(a.y - b.y), double(a.x - b.x));
  for (const double side : {std::numbers::pi / 4, -std::numbers::pi / 4}) {
    Point p{detail::round_even(double(b.x) + tip * std::cos(angle + side)),
            detail::round_even(double(b.y) + tip * std::sin(angle + side))};
    p = {std::clamp(p.x, -kMaxCoord, kMaxCoord), std::clamp(p.y, -kMaxCoord, kMaxCoord)};
    line(image, p, b, colour, stroke);
  }
}

template <PixelType T>
void rectangle(ImageView<T> image, Point a, Point b, const Colour& colour, const Stroke& stroke) {
  check_stroke("rectangle", stroke, INT32_MIN);
  detail::check_point("rectangle", "a", a);
  detail::check_point("rectangle", "b", b);
  if (image.empty()) return;
  const Point quad[4] = {a, {b.x, a.y}, b, {a.x, b.y}};
  const detail::Canvas<T> canvas(image, colour);
  if (stroke.thickness >= 0)
    detail::poly_line(canvas, std::span<const Point>(quad, 4), true, stroke.thickness, stroke.type,
                      stroke.shift);
  else
    detail::fill_convex(canvas, std::span<const Point>(quad, 4), stroke.type, stroke.shift);
}

template <PixelType T>
void rectangle(ImageView<T> image, Rect r, const Colour& colour, const Stroke& stroke) {
  check_shift("rectangle", stroke.shift);
  if (r.width <= 0 || r.height <= 0) return;
  const Index one = Index(1) << stroke.shift;
  rectangle(image, Point{r.x, r.y}, Point{r.x + r.width - one, r.y + r.height - one}, colour,
            stroke);
}

template <PixelType T>
void circle(ImageView<T> image, Point centre, Index r, const Colour& colour, const Stroke& stroke) {
  check_stroke("circle", stroke, INT32_MIN);
  detail::check_point("circle", "centre", centre);
  check_arg(r >= 0 && r <= kMaxCoord, "circle", "r", "must be in 0..2^29");
  if (image.empty()) return;
  const detail::Canvas<T> canvas(image, colour);
  if (stroke.thickness > 1 || stroke.type != LineType::Eight || stroke.shift > 0) {
    const int up = detail::kShift - stroke.shift;
    detail::ellipse_fx(canvas, {centre.x << up, centre.y << up}, {r << up, r << up}, 0, 0, 360,
                       stroke.thickness, stroke.type);
  } else {
    detail::integer_circle(canvas, centre, r, stroke.thickness < 0);
  }
}

template <PixelType T>
void ellipse(ImageView<T> image, Point centre, Size2 axes, double angle_deg, double start_deg,
             double end_deg, const Colour& colour, const Stroke& stroke) {
  check_stroke("ellipse", stroke, INT32_MIN);
  detail::check_point("ellipse", "centre", centre);
  check_arg(
      axes.width >= 0 && axes.height >= 0 && axes.width <= kMaxCoord && axes.height <= kMaxCoord,
      "ellipse", "axes", "must be in 0..2^29");
  for (const double a : {angle_deg, start_deg, end_deg})
    check_arg(std::isfinite(a) && std::abs(a) <= double(1 << 24), "ellipse", "angles",
              "must be finite and within +-2^24 degrees");
  if (image.empty()) return;
  const int up = detail::kShift - stroke.shift;
  detail::ellipse_fx(detail::Canvas<T>(image, colour), {centre.x << up, centre.y << up},
                     {axes.width << up, axes.height << up}, int(detail::round_even(angle_deg)),
                     int(detail::round_even(start_deg)), int(detail::round_even(end_deg)),
                     stroke.thickness, stroke.type);
}

template <PixelType T>
void polylines(ImageView<T> image, std::span<const std::vector<Point>> contours, bool closed,
               const Colour& colour, const Stroke& stroke) {
  check_stroke("polylines", stroke, 0);
  for (const auto& c : contours) check_points("polylines", "contours", c);
  if (image.empty()) return;
  const detail::Canvas<T> canvas(image, colour);
  for (const auto& c : contours)
    detail::poly_line(canvas, c, closed, stroke.thickness, stroke.type, stroke.shift);
}

template <PixelType T>
void fill_poly(ImageView<T> image, std::span<const std::vector<Point>> contours,
               const Colour& colour, FillRule rule, LineType type, int shift, Point offset) {
  check_shift("fill_poly", shift);
  detail::check_point("fill_poly", "offset", offset);
  for (const auto& c : contours) check_points("fill_poly", "contours", c, offset);
  if (image.empty()) return;
  const detail::Canvas<T> canvas(image, colour);
  std::vector<detail::PolyEdge> edges;
  for (const auto& c : contours) detail::collect_edges(canvas, c, type, shift, offset, edges);
  detail::fill_edges(canvas, edges, rule);
}

template <PixelType T>
void fill_convex_poly(ImageView<T> image, std::span<const Point> points, const Colour& colour,
                      LineType type, int shift) {
  check_shift("fill_convex_poly", shift);
  check_points("fill_convex_poly", "points", points);
  if (image.empty()) return;
  detail::fill_convex(detail::Canvas<T>(image, colour), points, type, shift);
}

template <PixelType T>
void draw_marker(ImageView<T> image, Point p, const Colour& colour, Marker marker, int size,
                 int thickness, LineType type) {
  check_arg(size >= 0 && size <= (1 << 24), "draw_marker", "size", "must be in 0..2^24");
  detail::check_point("draw_marker", "position", p);
  const Index h = size / 2;
  const Stroke s{thickness, type, 0};
  auto seg = [&](Index x0, Index y0, Index x1, Index y1) {
    line(image, Point{p.x + x0, p.y + y0}, Point{p.x + x1, p.y + y1}, colour, s);
  };
  switch (marker) {
    case Marker::TiltedCross:
      seg(-h, -h, h, h), seg(h, -h, -h, h);
      break;
    case Marker::Star:
      seg(-h, 0, h, 0), seg(0, -h, 0, h), seg(-h, -h, h, h), seg(h, -h, -h, h);
      break;
    case Marker::Diamond:
      seg(0, -h, h, 0), seg(h, 0, 0, h), seg(0, h, -h, 0), seg(-h, 0, 0, -h);
      break;
    case Marker::Square:
      seg(-h, -h, h, -h), seg(h, -h, h, h), seg(h, h, -h, h), seg(-h, h, -h, -h);
      break;
    case Marker::TriangleUp:
      seg(-h, h, h, h), seg(h, h, 0, -h), seg(0, -h, -h, h);
      break;
    case Marker::TriangleDown:
      seg(-h, -h, h, -h), seg(h, -h, 0, h), seg(0, h, -h, -h);
      break;
    case Marker::Cross:
    default:
      seg(-h, 0, h, 0), seg(0, -h, 0, h);
      break;
  }
}

#define VC_INSTANTIATE(T)                                                                          \
  template void line<T>(ImageView<T>, Point, Point, const Colour&, const Stroke&);                 \
  template void arrowed_line<T>(ImageView<T>, Point, Point, const Colour&, const Stroke&, double); \
  template void rectangle<T>(ImageView<T>, Point, Point, const Colour&, const Stroke&);            \
  template void rectangle<T>(ImageView<T>, Rect, const Colour&, const Stroke&);                    \
  template void circle<T>(ImageView<T>, Point, Index, const Colour&, const Stroke&);               \
  template void ellipse<T>(ImageView<T>, Point, Size2, double, double, double, const Colour&,      \
                           const Stroke&);                                                         \
  template void polylines<T>(ImageView<T>, std::span<const std::vector<Point>>, bool,              \
                             const Colour&, const Stroke&);                                        \
  template void fill_poly<T>(ImageView<T>, std::span<const std::vector<Point>>, const Colour&,     \
                             FillRule, LineType, int, Point);                                      \
  template void fill_convex_poly<T>(ImageView<T>, std::span<const Point>, const Colour&, LineType, \
                                    int);                                                          \
  template void draw_marker<T>(ImageView<T>, Point, const Colour&, Marker, int, int, LineType);
VC_RASTER_FOR_EACH_TYPE(VC_INSTANTIATE)
#undef VC_INSTANTIATE

}  // namespace vc::raster
