// Drawing lines, circles and polygons onto images (draw.hpp).
#include "vc/raster/draw.hpp"

#include <algorithm>

#include "bresenham_stepper.hpp"
#include "vc/core/saturate.hpp"
#include "vc/raster/circle.hpp"
#include "vc/raster/line.hpp"
#include "vc/raster/line_clip.hpp"

namespace vc::raster {
namespace {

template <PixelType T>
struct Pen {
  T value[4];
  int channels;
  Pen(ImageView<T> image, const Colour& colour) : channels(image.channels()) {
    for (int c = 0; c < 4; ++c) value[c] = saturate<T>(colour[std::size_t(c)]);
  }
  bool inside(ImageView<T> image, Index x, Index y) const {
    return x >= 0 && y >= 0 && x < image.width() && y < image.height();
  }
  void set(ImageView<T> image, Index x, Index y) const {
    T* px = image.row(y) + x * channels;
    for (int c = 0; c < channels; ++c) px[c] = value[c];
  }
};

}  // namespace

template <PixelType T>
void plot(ImageView<T> image, Point p, const Colour& colour) {
  const Pen<T> pen(image, colour);
  if (pen.inside(image, p.x, p.y)) pen.set(image, p.x, p.y);
}

template <PixelType T>
void draw_line(ImageView<T> image, Point a, Point b, const Colour& colour) {
  detail::check_point("draw_line", "a", a);
  detail::check_point("draw_line", "b", b);
  if (image.empty()) return;
  const Pen<T> pen(image, colour);
  const auto s = detail::bresenham_setup(a, b);
  // Only the steps whose long-axis coordinate is inside the image can be visible, so at most
  // max(width, height) steps are visited however long the line is.
  Index k0 = 0, k1 = s.major;
  const Index start = s.major_step.x != 0 ? s.start.x : s.start.y;
  const Index extent = s.major_step.x != 0 ? image.width() : image.height();
  const Index dir = s.major_step.x + s.major_step.y;
  if (dir > 0) {
    k0 = std::max(k0, -start), k1 = std::min(k1, extent - 1 - start);
  } else {
    k0 = std::max(k0, start - (extent - 1)), k1 = std::min(k1, start);
  }
  if (k0 > k1) return;
  detail::bresenham_steps(s, k0, k1, [&](Point p) {
    if (pen.inside(image, p.x, p.y)) pen.set(image, p.x, p.y);
  });
}

template <PixelType T>
void draw_line_aa(ImageView<T> image, PointF a, PointF b, const Colour& colour) {
  detail::check_point("draw_line_aa", "a", a);
  detail::check_point("draw_line_aa", "b", b);
  if (image.empty()) return;
  // Clip to a window two pixels larger than the image: the clipped ends fall outside, so the
  // visible pixels are those of the whole line, and the work is bounded by the image size.
  const ClipWindow w{-2.0, -2.0, double(image.width() + 1), double(image.height() + 1)};
  const auto seg = clip_line_liang_barsky(a, b, w);
  if (!seg) return;
  const int ch = image.channels();
  for (const AaSample& s : wu_line(seg->a, seg->b)) {
    if (s.x < 0 || s.y < 0 || s.x >= image.width() || s.y >= image.height()) continue;
    T* px = image.row(s.y) + s.x * ch;
    for (int c = 0; c < ch; ++c)
      px[c] = saturate<T>((1 - s.coverage) * double(px[c]) + s.coverage * colour[std::size_t(c)]);
  }
}

template <PixelType T>
void draw_polyline(ImageView<T> image, std::span<const Point> points, bool closed,
                   const Colour& colour) {
  for (std::size_t i = 0; i + 1 < points.size(); ++i)
    draw_line(image, points[i], points[i + 1], colour);
  if (closed && points.size() > 2) draw_line(image, points.back(), points.front(), colour);
}

template <PixelType T>
void draw_rect(ImageView<T> image, Rect r, const Colour& colour) {
  if (r.width <= 0 || r.height <= 0) return;
  const Point p[4] = {{r.x, r.y},
                      {r.x + r.width - 1, r.y},
                      {r.x + r.width - 1, r.y + r.height - 1},
                      {r.x, r.y + r.height - 1}};
  draw_polyline(image, std::span<const Point>(p, 4), true, colour);
}

template <PixelType T>
void draw_circle(ImageView<T> image, Point centre, Index r, const Colour& colour) {
  const Pen<T> pen(image, colour);
  for (const Point& p : circle_outline(centre, r))
    if (pen.inside(image, p.x, p.y)) pen.set(image, p.x, p.y);
}

template <PixelType T>
void fill_circle(ImageView<T> image, Point centre, Index r, const Colour& colour) {
  const auto spans = circle_spans(centre, r);
  fill_spans(image, std::span<const Span>(spans), colour);
}

template <PixelType T>
void fill_polygon(ImageView<T> image, std::span<const Contour> contours, FillRule rule,
                  const Colour& colour) {
  const auto spans = polygon_spans(contours, rule, Rect{0, 0, image.width(), image.height()});
  fill_spans(image, std::span<const Span>(spans), colour);
}

template <PixelType T>
void fill_spans(ImageView<T> image, std::span<const Span> spans, const Colour& colour) {
  const Pen<T> pen(image, colour);
  for (const Span& s : spans) {
    if (s.y < 0 || s.y >= image.height()) continue;
    const Index x0 = std::max<Index>(s.x0, 0), x1 = std::min(s.x1, image.width());
    for (Index x = x0; x < x1; ++x) pen.set(image, x, s.y);
  }
}

#define VC_INSTANTIATE_DRAW(T)                                                                    \
  template void plot<T>(ImageView<T>, Point, const Colour&);                                      \
  template void draw_line<T>(ImageView<T>, Point, Point, const Colour&);                          \
  template void draw_line_aa<T>(ImageView<T>, PointF, PointF, const Colour&);                     \
  template void draw_polyline<T>(ImageView<T>, std::span<const Point>, bool, const Colour&);      \
  template void draw_rect<T>(ImageView<T>, Rect, const Colour&);                                  \
  template void draw_circle<T>(ImageView<T>, Point, Index, const Colour&);                        \
  template void fill_circle<T>(ImageView<T>, Point, Index, const Colour&);                        \
  template void fill_polygon<T>(ImageView<T>, std::span<const Contour>, FillRule, const Colour&); \
  template void fill_spans<T>(ImageView<T>, std::span<const Span>, const Colour&);
VC_INSTANTIATE_DRAW(u8)
VC_INSTANTIATE_DRAW(u16)
VC_INSTANTIATE_DRAW(s16)
VC_INSTANTIATE_DRAW(f32)

}  // namespace vc::raster
