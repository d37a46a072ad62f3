// Lines of any thickness and polylines as OpenCV draws them (drawing_kernels.hpp): a thick
// segment is the quadrilateral of half-width t/2 around it (t/2 + 1/2 for odd t, so that a
// 3-pixel line covers 3 rows), filled, with a disc of radius t/2 at each capped end.
#include <cfloat>
#include <cmath>

#include "drawing_kernels.hpp"

namespace vc::raster::detail {

template <PixelType T>
void thick_line(const Canvas<T>& canvas, Point a, Point b, int thickness, LineType type, int caps,
                int shift) {
  const int up = kShift - shift;
  a = {a.x << up, a.y << up};
  b = {b.x << up, b.y << up};
  if (thickness <= 1) {
    if (type == LineType::AntiAliased) {
      aa_line(canvas, a, b);
    } else if (type == LineType::Four || shift == 0) {
      thin_line(canvas, {(a.x + kHalf) >> kShift, (a.y + kHalf) >> kShift},
                {(b.x + kHalf) >> kShift, (b.y + kHalf) >> kShift}, type);
    } else {
      fixed_line(canvas, a, b);
    }
    return;
  }
  const double dx = double(a.x - b.x) / double(kOne), dy = double(b.y - a.y) / double(kOne);
  const double len2 = dx * dx + dy * dy;
  const Index half_fx = Index(thickness) << (kShift - 1);
  if (std::fabs(len2) > DBL_EPSILON) {
    const double r = (double(half_fx) + (thickness & 1) * double(kOne) * 0.5) / std::sqrt(len2);
    const Point d{round_even(dy * r), round_even(dx * r)};  // the normal, half-width long
    const Point quad[4] = {{a.x + d.x, a.y + d.y},
                           {a.x - d.x, a.y - d.y},
                           {b.x - d.x, b.y - d.y},
                           {b.x + d.x, b.y + d.y}};
    fill_convex(canvas, std::span<const Point>(quad, 4), type, kShift);
  }
  for (int end = 0; end < 2; ++end, a = b) {
    if (!(caps & (end + 1))) continue;
    if (type == LineType::AntiAliased)
      ellipse_fx(canvas, a, {half_fx, half_fx}, 0, 0, 360, kFilled, type);
    else
      integer_circle(canvas, {(a.x + kHalf) >> kShift, (a.y + kHalf) >> kShift},
                     (half_fx + kHalf) >> kShift, true);
  }
}

template <PixelType T>
void poly_line(const Canvas<T>& canvas, std::span<const Point> points, bool closed, int thickness,
               LineType type, int shift) {
  if (points.empty()) return;
  // An open polyline caps both ends of its first segment and the far end of the others; a
  // closed one starts with the closing segment and caps only far ends.
  int caps = closed ? 2 : 3;
  Point prev = closed ? points.back() : points.front();
  for (std::size_t i = closed ? 0 : 1; i < points.size(); ++i) {
    thick_line(canvas, prev, points[i], thickness, type, caps, shift);
    prev = points[i];
    caps = 2;
  }
}

#define VC_INSTANTIATE(T)                                                               \
  template void thick_line<T>(const Canvas<T>&, Point, Point, int, LineType, int, int); \
  template void poly_line<T>(const Canvas<T>&, std::span<const Point>, bool, int, LineType, int);
VC_RASTER_FOR_EACH_TYPE(VC_INSTANTIATE)
#undef VC_INSTANTIATE

}  // namespace vc::raster::detail
