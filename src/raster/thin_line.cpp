// One-pixel lines as OpenCV draws them (drawing_kernels.hpp): whole-pixel Bresenham lines after
// cv::clipLine, and the 16.16 fixed-point DDA of sub-pixel coordinates.
#include <utility>

#include "bresenham_stepper.hpp"
#include "drawing_kernels.hpp"

namespace vc::raster::detail {

template <PixelType T>
void thin_line(const Canvas<T>& canvas, Point a, Point b, LineType type) {
  // OpenCV clips first and traces the clipped segment, so a line that crosses the border
  // starts from the rounded-down intersection (its pixels inside can differ from those of the
  // unclipped line; draw_line keeps the unclipped line's pixels).
  if (!canvas.contains(a.x, a.y) || !canvas.contains(b.x, b.y))
    if (!clip_segment(canvas.width(), canvas.height(), a, b)) return;
  const BresenhamSetup s = bresenham_setup(a, b);
  auto plot = [&](Point p) { canvas.set(p.x, p.y); };
  if (type == LineType::Four)
    bresenham4_steps(s, plot);
  else
    bresenham_steps(s, 0, s.major, plot);
}

template <PixelType T>
void fixed_line(const Canvas<T>& canvas, Point a, Point b) {
  if (!clip_segment(canvas.width() << kShift, canvas.height() << kShift, a, b)) return;
  const Index dx = b.x - a.x, dy = b.y - a.y;
  const bool x_major = std::abs(dx) > std::abs(dy);
  // Trace along the long axis in increasing order; the short axis moves by its slope in 16.16
  // (truncated), and each pixel is that position rounded.
  if (x_major ? dx < 0 : dy < 0) std::swap(a, b);
  const Index major = x_major ? b.x - a.x : b.y - a.y;
  const Index minor = x_major ? b.y - a.y : b.x - a.x;
  const Index step = (minor << kShift) / (major | 1);
  canvas.set((b.x + kHalf) >> kShift, (b.y + kHalf) >> kShift);  // the end point, rounded
  Index m = ((x_major ? a.x : a.y) + kHalf) >> kShift;
  Index n = (x_major ? a.y : a.x) + kHalf;
  for (Index count = major >> kShift; count >= 0; --count, ++m, n += step) {
    if (x_major)
      canvas.set(m, n >> kShift);
    else
      canvas.set(n >> kShift, m);
  }
}

#define VC_INSTANTIATE(T)                                               \
  template void thin_line<T>(const Canvas<T>&, Point, Point, LineType); \
  template void fixed_line<T>(const Canvas<T>&, Point, Point);
VC_RASTER_FOR_EACH_TYPE(VC_INSTANTIATE)
#undef VC_INSTANTIATE

}  // namespace vc::raster::detail
