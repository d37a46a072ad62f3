#pragma once
// Drawing the raster shapes onto images of any element type and 1–4 channels. A colour gives
// one value per channel (extra entries are ignored), in the image's own scale (0..255 for u8,
// 0..1 is usual for f32), saturated to the element type. Pixels outside the image are
// skipped (shapes are clipped, not wrapped), so any coordinates up to kMaxCoord are allowed
// and the work of lines and polygons is bounded by the image size, not the shape size
// (circles are traced whole: radius up to 2^21).

#include <array>
#include <span>

#include "vc/core/image.hpp"
#include "vc/raster/geometry.hpp"
#include "vc/raster/polygon_fill.hpp"

namespace vc::raster {

using Colour = std::array<double, 4>;

// Sets pixel p to colour when it is inside the image.
template <PixelType T>
void plot(ImageView<T> image, Point p, const Colour& colour);

// A Bresenham line from a to b, both ends included (bresenham_line's pixels).
template <PixelType T>
void draw_line(ImageView<T> image, Point a, Point b, const Colour& colour);

// A Wu anti-aliased line: each pixel becomes (1 - c) * pixel + c * colour for coverage c.
template <PixelType T>
void draw_line_aa(ImageView<T> image, PointF a, PointF b, const Colour& colour);

// Lines joining consecutive points; closed also joins the last to the first.
template <PixelType T>
void draw_polyline(ImageView<T> image, std::span<const Point> points, bool closed,
                   const Colour& colour);

// The outline of the rectangle r (pixels r.x .. r.x + r.width - 1, likewise in y).
template <PixelType T>
void draw_rect(ImageView<T> image, Rect r, const Colour& colour);

// Midpoint circle outline and filled disc (circle.hpp); r >= 0.
template <PixelType T>
void draw_circle(ImageView<T> image, Point centre, Index r, const Colour& colour);
template <PixelType T>
void fill_circle(ImageView<T> image, Point centre, Index r, const Colour& colour);

// Scanline fill of one or more contours by the fill rule (polygon_fill.hpp).
template <PixelType T>
void fill_polygon(ImageView<T> image, std::span<const Contour> contours, FillRule rule,
                  const Colour& colour);

// Sets every pixel of the spans that lies inside the image.
template <PixelType T>
void fill_spans(ImageView<T> image, std::span<const Span> spans, const Colour& colour);

}  // namespace vc::raster
