// OpenCV's convex polygon fill (drawing_kernels.hpp). From the top vertex two chains walk
// down, one forwards and one backwards through the vertices; on each row the pixels between
// the chains' x (16.16, rounded) are filled. Each chain's edge starts at the row where the
// previous one ended, at its upper vertex's x, and moves by the rounded mean slope per row.
#include <algorithm>

#include "drawing_kernels.hpp"

namespace vc::raster::detail {

template <PixelType T>
void fill_convex(const Canvas<T>& canvas, std::span<const Point> v, LineType type, int shift) {
  const Index n = Index(v.size());
  if (n == 0) return;
  const int up = kShift - shift;
  const Index delta = (Index(1) << shift) >> 1;  // half a unit, to round to whole pixels
  // Rounding of the span ends: to nearest for aliased fills, inwards for anti-aliased ones
  // (whose edges are the blended lines).
  const Index round_left = type == LineType::AntiAliased ? kOne - 1 : kHalf;
  const Index round_right = type == LineType::AntiAliased ? 0 : kHalf;

  // The outline, and the bounds.
  Index xmin = v[0].x, xmax = v[0].x, ymin = v[0].y, ymax = v[0].y, top = 0;
  Point prev{v[std::size_t(n - 1)].x << up, v[std::size_t(n - 1)].y << up};
  for (Index i = 0; i < n; ++i) {
    const Point p0 = v[std::size_t(i)];
    if (p0.y < ymin) ymin = p0.y, top = i;
    ymax = std::max(ymax, p0.y);
    xmax = std::max(xmax, p0.x);
    xmin = std::min(xmin, p0.x);
    const Point p{p0.x << up, p0.y << up};
    if (type == LineType::AntiAliased)
      aa_line(canvas, prev, p);
    else if (shift == 0)
      thin_line(canvas, {prev.x >> kShift, prev.y >> kShift}, {p.x >> kShift, p.y >> kShift}, type);
    else
      fixed_line(canvas, prev, p);
    prev = p;
  }
  xmin = (xmin + delta) >> shift, xmax = (xmax + delta) >> shift;
  ymin = (ymin + delta) >> shift, ymax = (ymax + delta) >> shift;
  if (n < 3 || xmax < 0 || ymax < 0 || xmin >= canvas.width() || ymin >= canvas.height()) return;
  ymax = std::min(ymax, canvas.height() - 1);

  struct Chain {
    Index idx, di;  // the current edge's lower vertex, and the walking direction
    Index x, dx;    // 16.16 x on the current row, and per row
    Index ye;       // the row where the current edge ends
  };
  Chain chain[2] = {{top, 1, -kOne, 0, ymin}, {top, n - 1, -kOne, 0, ymin}};
  Index edges_left = n;  // each edge is taken once by one of the chains
  auto row_of = [&](Index i) { return (v[std::size_t(i)].y + delta) >> shift; };

  Index y = ymin;
  for (;;) {
    if (type != LineType::AntiAliased || y < ymax || y == ymin) {
      for (Chain& c : chain) {
        if (y < c.ye) continue;
        // The next edge of this chain that ends below row y.
        Index i0 = c.idx, i = i0 + c.di;
        if (i >= n) i -= n;
        while (edges_left-- > 0) {
          const Index ty = row_of(i);
          if (ty > y) {
            const Index xs = v[std::size_t(i0)].x << up, xe = v[std::size_t(i)].x << up;
            c.ye = ty;
            c.dx = ((xe - xs) * 2 + (ty - y)) / (2 * (ty - y));
            c.x = xs;
            c.idx = i;
            break;
          }
          i0 = i;
          i += c.di;
          if (i >= n) i -= n;
        }
      }
    }
    if (edges_left < 0) break;
    if (y >= 0) {
      const bool swap = chain[0].x > chain[1].x;
      const Index left = (chain[swap ? 1 : 0].x + round_left) >> kShift;
      const Index right = (chain[swap ? 0 : 1].x + round_right) >> kShift;
      canvas.hline(y, left, right);
      chain[0].x += chain[0].dx, chain[1].x += chain[1].dx;
    } else {
      // Rows above the image only move the chains: jump to the next row where a chain takes
      // a new edge or the image starts (the same sums as row by row).
      const Index next = std::min({chain[0].ye, chain[1].ye, Index(0)});
      const Index rows = std::max<Index>(next - y, 1);
      chain[0].x += chain[0].dx * rows, chain[1].x += chain[1].dx * rows;
      y += rows - 1;
    }
    if (++y > ymax) break;
  }
}

#define VC_INSTANTIATE(T) \
  template void fill_convex<T>(const Canvas<T>&, std::span<const Point>, LineType, int);
VC_RASTER_FOR_EACH_TYPE(VC_INSTANTIATE)
#undef VC_INSTANTIATE

}  // namespace vc::raster::detail
