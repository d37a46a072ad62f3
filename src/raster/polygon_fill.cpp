// Scanline polygon fill with even-odd and non-zero winding rules, see polygon_fill.hpp.
#include "vc/raster/polygon_fill.hpp"

#include <algorithm>
#include <cmath>

#include "vc/core/error.hpp"

namespace vc::raster {
namespace {

struct Edge {
  PointF p, q;  // p.y < q.y
  int dir;      // +1 when the contour runs downwards (y increasing) along it
};

std::vector<Edge> collect_edges(std::span<const Contour> contours, const char* op) {
  std::vector<Edge> edges;
  for (const Contour& c : contours) {
    for (const PointF& p : c) detail::check_point(op, "contours", p);
    const std::size_t n = c.size();
    for (std::size_t i = 0; i < n && n >= 2; ++i) {
      const PointF a = c[i], b = c[(i + 1) % n];
      if (a.y == b.y) continue;  // horizontal edges never cross a row
      edges.push_back(a.y < b.y ? Edge{a, b, +1} : Edge{b, a, -1});
    }
  }
  return edges;
}

// Where the edge crosses row y (the edge must satisfy p.y <= y < q.y).
double crossing_x(const Edge& e, double y) {
  return e.p.x + (y - e.p.y) * (e.q.x - e.p.x) / (e.q.y - e.p.y);
}

bool inside(int winding, FillRule rule) {
  return rule == FillRule::EvenOdd ? (winding & 1) != 0 : winding != 0;
}

}  // namespace

std::vector<Span> polygon_spans(std::span<const Contour> contours, FillRule rule, Rect clip) {
  check_arg(clip.width >= 0 && clip.height >= 0, "polygon_spans", "clip", "must not be negative");
  const std::vector<Edge> edges = collect_edges(contours, "polygon_spans");
  std::vector<Span> spans;
  if (edges.empty() || clip.width == 0 || clip.height == 0) return spans;
  double ymin = edges[0].p.y, ymax = edges[0].q.y;
  for (const Edge& e : edges) ymin = std::min(ymin, e.p.y), ymax = std::max(ymax, e.q.y);
  // Rows whose centre y satisfies ymin <= y < ymax.
  const Index y0 = std::max(clip.y, Index(std::ceil(ymin)));
  const Index y1 = std::min(clip.y + clip.height, Index(std::ceil(ymax)));

  struct Crossing {
    double x;
    int dir;
  };
  std::vector<Crossing> xs;
  for (Index y = y0; y < y1; ++y) {
    const double fy = double(y);
    xs.clear();
    for (const Edge& e : edges)
      if (e.p.y <= fy && fy < e.q.y) xs.push_back({crossing_x(e, fy), e.dir});
    std::sort(xs.begin(), xs.end(), [](const Crossing& a, const Crossing& b) { return a.x < b.x; });
    // Walk the crossings left to right; pixel x belongs to the interval [xs[i], xs[i+1]) when
    // the winding number after crossing i is inside, i.e. ceil(xs[i]) <= x < ceil(xs[i+1]).
    int winding = 0;
    for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
      winding += xs[i].dir;
      if (!inside(winding, rule)) continue;
      const Index xa = std::max(clip.x, Index(std::ceil(xs[i].x)));
      const Index xb = std::min(clip.x + clip.width, Index(std::ceil(xs[i + 1].x)));
      if (xa >= xb) continue;
      if (!spans.empty() && spans.back().y == y && spans.back().x1 == xa)
        spans.back().x1 = xb;  // join intervals that touch (non-zero rule, overlapping parts)
      else
        spans.push_back({y, xa, xb});
    }
  }
  return spans;
}

bool polygon_contains(std::span<const Contour> contours, FillRule rule, Index x, Index y) {
  const std::vector<Edge> edges = collect_edges(contours, "polygon_contains");
  const double fx = double(x), fy = double(y);
  int winding = 0;
  for (const Edge& e : edges)
    if (e.p.y <= fy && fy < e.q.y && crossing_x(e, fy) <= fx) winding += e.dir;
  return inside(winding, rule);
}

}  // namespace vc::raster
