// OpenCV's general polygon fill (drawing_kernels.hpp): the edges of every contour in one table,
// rows rounded to whole pixels and x in 16.16; on each row the crossings sorted by x, and the
// pixels from ceil of a crossing to floor of the next filled where the fill rule says inside.
// OpenCV pairs crossings, which is the even-odd rule; the winding number gives non-zero.
#include <algorithm>

#include "drawing_kernels.hpp"

namespace vc::raster::detail {

template <PixelType T>
void collect_edges(const Canvas<T>& canvas, std::span<const Point> v, LineType type, int shift,
                   Point offset, std::vector<PolyEdge>& edges) {
  if (v.empty()) return;
  const int up = kShift - shift;
  const Index delta = offset.y + ((Index(1) << shift) >> 1);
  // x in 16.16, y rounded to whole rows.
  auto to_fx = [&](Point p) { return Point{(p.x + offset.x) << up, (p.y + delta) >> shift}; };
  Point p0 = to_fx(v.back());
  for (const Point& q : v) {
    const Point p1 = to_fx(q);
    if (type == LineType::AntiAliased)
      aa_line(canvas, {p0.x, p0.y << kShift}, {p1.x, p1.y << kShift});
    else
      thin_line(canvas, {(p0.x + kHalf) >> kShift, p0.y}, {(p1.x + kHalf) >> kShift, p1.y}, type);
    if (p0.y != p1.y) {
      PolyEdge e;
      const bool down = p0.y < p1.y;
      e.y0 = down ? p0.y : p1.y;
      e.y1 = down ? p1.y : p0.y;
      e.x = down ? p0.x : p1.x;
      e.dx = (p1.x - p0.x) / (p1.y - p0.y);
      e.dir = down ? 1 : -1;
      edges.push_back(e);
    }
    p0 = p1;
  }
}

template <PixelType T>
void fill_edges(const Canvas<T>& canvas, std::vector<PolyEdge>& edges, FillRule rule) {
  if (edges.size() < 2) return;
  std::sort(edges.begin(), edges.end(),
            [](const PolyEdge& a, const PolyEdge& b) { return a.y0 < b.y0; });
  Index y_max = edges[0].y1;
  for (const PolyEdge& e : edges) y_max = std::max(y_max, e.y1);
  const Index y_end = std::min(y_max, canvas.height());

  // The active edges with their x on the current row, kept sorted by x: from one row to the
  // next they move a little, so an insertion sort is nearly linear (OpenCV bubble-sorts its
  // active list the same way). Rows above the image are never visited: an edge that starts
  // there enters at x + (y - y0) dx, the sum OpenCV accumulates row by row.
  struct Active {
    Index x, dx, y1;
    int dir;
  };
  std::vector<Active> active;
  std::size_t next = 0;
  for (Index y = std::max<Index>(edges[0].y0, 0); y < y_end; ++y) {
    if (active.empty()) {
      if (next == edges.size()) break;
      y = std::max(y, edges[next].y0);  // skip empty rows
      if (y >= y_end) break;
    }
    std::erase_if(active, [y](const Active& a) { return a.y1 <= y; });
    for (; next < edges.size() && edges[next].y0 <= y; ++next) {
      const PolyEdge& e = edges[next];
      if (e.y1 > y) active.push_back({e.x + (y - e.y0) * e.dx, e.dx, e.y1, e.dir});
    }
    for (std::size_t i = 1; i < active.size(); ++i)
      for (std::size_t j = i; j > 0 && active[j].x < active[j - 1].x; --j)
        std::swap(active[j], active[j - 1]);
    int winding = 0;
    for (std::size_t i = 0; i + 1 < active.size(); ++i) {
      winding += rule == FillRule::EvenOdd ? 1 : active[i].dir;
      const bool inside = rule == FillRule::EvenOdd ? (winding & 1) : winding != 0;
      if (!inside) continue;
      // A run of inside intervals (non-zero) is one span.
      std::size_t j = i + 1;
      if (rule == FillRule::NonZero)
        while (j + 1 < active.size() && winding + active[j].dir != 0) winding += active[j++].dir;
      canvas.hline(y, (active[i].x + kOne - 1) >> kShift, active[j].x >> kShift);
      i = j - 1;
    }
    for (Active& a : active) a.x += a.dx;
  }
}

#define VC_INSTANTIATE(T)                                                                        \
  template void collect_edges<T>(const Canvas<T>&, std::span<const Point>, LineType, int, Point, \
                                 std::vector<PolyEdge>&);                                        \
  template void fill_edges<T>(const Canvas<T>&, std::vector<PolyEdge>&, FillRule);
VC_RASTER_FOR_EACH_TYPE(VC_INSTANTIATE)
#undef VC_INSTANTIATE

}  // namespace vc::raster::detail
