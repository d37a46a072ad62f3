// The polygon tessellator: a trapezoidal decomposition of the contours' arrangement.
// docs/glu-tessellator.md explains the algorithm and how it differs from GLU's.
#include <algorithm>
#include <cmath>
#include <map>

#include "vc/core/error.hpp"
#include "vc/glu/tessellator.hpp"

namespace vc::glu {

namespace {

using math::Vec3d;
constexpr std::string_view kOp = "tessellate";

struct Pt {
  double x, y;
};

// One non-horizontal edge, stored bottom (lo) to top (hi); `wind` is what crossing it from left
// to right adds to the winding number: +1 for an edge running down, -1 for one running up.
struct Edge {
  std::uint32_t lo, hi;
  int wind;
  std::size_t ev_lo = 0, ev_hi = 0;  // event indices of its end heights
  double x_at(const std::vector<Pt>& p, double y) const {
    const Pt a = p[lo], b = p[hi];
    if (y == a.y) return a.x;
    if (y == b.y) return b.x;
    return a.x + (b.x - a.x) * ((y - a.y) / (b.y - a.y));
  }
};

Vec3d plane_normal(std::span<const std::vector<Vec3d>> contours, const Vec3d& given) {
  if (math::length_squared(given) > 0.0) return math::normalize(given);
  Vec3d sum{};
  for (const auto& c : contours)
    for (std::size_t i = 0; i < c.size(); ++i) sum += math::cross(c[i], c[(i + 1) % c.size()]);
  if (math::length_squared(sum) == 0.0) return {0.0, 0.0, 1.0};
  return math::normalize(sum);
}

// Orthonormal u, v with u x v = n: counter-clockwise about n is counter-clockwise in (u, v).
void plane_basis(const Vec3d& n, Vec3d& u, Vec3d& v) {
  const Vec3d a = std::abs(n.x) < 0.9 ? Vec3d(1, 0, 0) : Vec3d(0, 1, 0);
  u = math::normalize(math::cross(a, n));
  v = math::cross(n, u);
}

}  // namespace

bool winding_inside(WindingRule rule, int w) {
  switch (rule) {
    case WindingRule::Odd:
      return (w & 1) != 0;
    case WindingRule::NonZero:
      return w != 0;
    case WindingRule::Positive:
      return w > 0;
    case WindingRule::Negative:
      return w < 0;
    case WindingRule::AbsGeqTwo:
      return w >= 2 || w <= -2;
  }
  return false;
}

int winding_number(std::span<const std::vector<Vec3d>> contours, const Vec3d& p,
                   const Vec3d& normal) {
  Vec3d u, v;
  plane_basis(math::normalize(normal), u, v);
  const double px = math::dot(p, u), py = math::dot(p, v);
  int w = 0;
  for (const auto& c : contours)
    for (std::size_t i = 0; i < c.size(); ++i) {
      const Vec3d& a3 = c[i];
      const Vec3d& b3 = c[(i + 1) % c.size()];
      const double ax = math::dot(a3, u), ay = math::dot(a3, v);
      const double bx = math::dot(b3, u), by = math::dot(b3, v);
      const double side = (bx - ax) * (py - ay) - (px - ax) * (by - ay);  // > 0: p left of a->b
      if (ay <= py && by > py && side > 0)
        ++w;  // upward edge with p on its left
      else if (by <= py && ay > py && side < 0)
        --w;  // downward edge with p on its right
    }
  return w;
}

void Tessellator::vertex(const math::Vec3d& p) {
  check_arg(!contours_.empty(), "Tessellator::vertex", "p", "called outside a contour");
  contours_.back().push_back(p);
}

Tessellation tessellate(std::span<const std::vector<Vec3d>> contours,
                        const TessellateOptions& options) {
  std::size_t total = 0;
  for (const auto& c : contours) total += c.size();
  check_arg(total <= 16384, kOp, "contours", "more than 16384 vertices");
  for (const auto& c : contours)
    for (const Vec3d& p : c)
      check_arg(math::all_finite(p), kOp, "contours", "a vertex is not finite");
  check_arg(math::all_finite(options.normal), kOp, "options.normal", "must be finite");

  Tessellation out;
  out.normal = plane_normal(contours, options.normal);
  Vec3d u, v;
  plane_basis(out.normal, u, v);
  std::vector<Pt> pts;
  for (const auto& c : contours)
    for (const Vec3d& p : c) {
      out.vertices.push_back(p);
      pts.push_back({math::dot(p, u), math::dot(p, v)});
    }
  out.input_vertex_count = Index(out.vertices.size());

  // Edges. Horizontal ones are dropped: they lie on slab boundaries and change no winding
  // number inside a slab.
  std::vector<Edge> edges;
  std::uint32_t base = 0;
  for (const auto& c : contours) {
    const auto n = std::uint32_t(c.size());
    for (std::uint32_t i = 0; i < n && n >= 2; ++i) {
      const std::uint32_t a = base + i, b = base + (i + 1) % n;
      if (pts[a].y == pts[b].y) continue;
      if (pts[a].y < pts[b].y)
        edges.push_back({a, b, -1});
      else
        edges.push_back({b, a, +1});
    }
    base += n;
  }

  auto add_vertex = [&](const Vec3d& p3, const Pt& p2, CombinedVertex cv) {
    cv.vertex = std::uint32_t(out.vertices.size());
    out.vertices.push_back(p3);
    pts.push_back(p2);
    out.combined.push_back(cv);
    return cv.vertex;
  };

  // Proper crossings of two edges (inside both): new vertices, GLU's combine. Edges sorted by
  // bottom height; only pairs overlapping in height are tested.
  std::vector<double> heights;
  for (const Edge& e : edges) heights.push_back(pts[e.lo].y), heights.push_back(pts[e.hi].y);
  struct Crossing {
    std::size_t e1, e2;
    std::uint32_t vertex;
  };
  std::vector<Crossing> crossings;
  {
    std::vector<std::size_t> order(edges.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return pts[edges[a].lo].y < pts[edges[b].lo].y;
    });
    for (std::size_t oi = 0; oi < order.size(); ++oi) {
      const Edge& e = edges[order[oi]];
      const Pt p1 = pts[e.lo], p2 = pts[e.hi];
      for (std::size_t oj = oi + 1; oj < order.size(); ++oj) {
        const Edge& f = edges[order[oj]];
        const Pt p3 = pts[f.lo], p4 = pts[f.hi];
        if (p3.y >= p2.y) break;  // f starts above e's top: so do all later edges
        // Sides meeting at a shared end do not cross there (rounding could say they do).
        if (e.lo == f.lo || e.lo == f.hi || e.hi == f.lo || e.hi == f.hi) continue;
        if (std::max(p3.x, p4.x) <= std::min(p1.x, p2.x) ||
            std::min(p3.x, p4.x) >= std::max(p1.x, p2.x))
          continue;
        const double dx1 = p2.x - p1.x, dy1 = p2.y - p1.y, dx2 = p4.x - p3.x, dy2 = p4.y - p3.y;
        const double d = dx1 * dy2 - dy1 * dx2;
        if (d == 0.0) continue;  // parallel (collinear overlaps need no vertex: see the note)
        const double rx = p3.x - p1.x, ry = p3.y - p1.y;
        const double t = (rx * dy2 - ry * dx2) / d, s = (rx * dy1 - ry * dx1) / d;
        if (!(t > 0.0 && t < 1.0 && s > 0.0 && s < 1.0)) continue;
        const Pt c{p1.x + t * dx1, p1.y + t * dy1};
        if (!(c.y > p1.y && c.y < p2.y && c.y > p3.y && c.y < p4.y))
          continue;  // at an end's height
        CombinedVertex cv;
        cv.sources = {e.lo, e.hi, f.lo, f.hi};
        cv.weights = {0.5 * (1 - t), 0.5 * t, 0.5 * (1 - s), 0.5 * s};
        const Vec3d p3d = (math::mix(out.vertices[e.lo], out.vertices[e.hi], t) +
                           math::mix(out.vertices[f.lo], out.vertices[f.hi], s)) *
                          0.5;
        crossings.push_back({order[oi], order[oj], add_vertex(p3d, c, cv)});
        heights.push_back(c.y);
      }
    }
  }

  // Events: every height where something happens. Between two consecutive ones (a slab) no
  // edge starts, ends or crosses another, so the edges are ordered left to right.
  std::sort(heights.begin(), heights.end());
  heights.erase(std::unique(heights.begin(), heights.end()), heights.end());
  auto event_of = [&](double y) {
    return std::size_t(std::lower_bound(heights.begin(), heights.end(), y) - heights.begin());
  };
  for (Edge& e : edges) e.ev_lo = event_of(pts[e.lo].y), e.ev_hi = event_of(pts[e.hi].y);

  // The vertex of edge e at event k: its end, a crossing on it, or a new point cut on it.
  std::map<std::pair<std::size_t, std::size_t>, std::uint32_t> cut;
  for (const Crossing& c : crossings) {
    const std::size_t k = event_of(pts[c.vertex].y);
    // Three edges through one point give nearly equal crossings: keep the first per edge.
    cut.try_emplace({c.e1, k}, c.vertex);
    cut.try_emplace({c.e2, k}, c.vertex);
  }
  auto vertex_at = [&](std::size_t ei, std::size_t k) -> std::uint32_t {
    const Edge& e = edges[ei];
    if (k == e.ev_lo) return e.lo;
    if (k == e.ev_hi) return e.hi;
    const auto [it, inserted] = cut.try_emplace({ei, k}, 0u);
    if (!inserted) return it->second;
    const double y = heights[k];
    const double t = (y - pts[e.lo].y) / (pts[e.hi].y - pts[e.lo].y);
    CombinedVertex cv;
    cv.sources = {e.lo, e.hi, e.lo, e.lo};
    cv.weights = {1 - t, t, 0, 0};
    it->second =
        add_vertex(math::mix(out.vertices[e.lo], out.vertices[e.hi], t), {e.x_at(pts, y), y}, cv);
    return it->second;
  };

  // Trapezoids between consecutive edges of each slab whose winding number is inside, merged
  // up through the slabs while they keep the same two edges.
  std::vector<std::vector<std::size_t>> starting(heights.size());
  for (std::size_t i = 0; i < edges.size(); ++i) starting[edges[i].ev_lo].push_back(i);
  std::vector<std::size_t> active;
  struct Open {
    std::size_t start;
    bool seen;
  };
  std::map<std::pair<std::size_t, std::size_t>, Open> open;
  auto emit = [&](std::size_t a, std::size_t b, std::size_t k0, std::size_t k1) {
    const std::uint32_t bl = vertex_at(a, k0), br = vertex_at(b, k0);
    const std::uint32_t tr = vertex_at(b, k1), tl = vertex_at(a, k1);
    auto tri = [&](std::uint32_t p, std::uint32_t q, std::uint32_t r) {
      if (p == q || q == r || p == r) return;
      out.triangles.insert(out.triangles.end(), {p, q, r});
    };
    tri(bl, br, tr);
    tri(bl, tr, tl);
  };
  for (std::size_t k = 0; k + 1 < heights.size(); ++k) {
    std::erase_if(active, [&](std::size_t e) { return edges[e].ev_hi <= k; });
    active.insert(active.end(), starting[k].begin(), starting[k].end());
    const double ym = 0.5 * (heights[k] + heights[k + 1]);
    std::sort(active.begin(), active.end(), [&](std::size_t a, std::size_t b) {
      const double xa = edges[a].x_at(pts, ym), xb = edges[b].x_at(pts, ym);
      return xa != xb ? xa < xb : a < b;
    });
    for (auto& [key, o] : open) o.seen = false;
    int w = 0;
    for (std::size_t i = 0; i + 1 < active.size(); ++i) {
      w += edges[active[i]].wind;
      if (!winding_inside(options.rule, w)) continue;
      // Zero width at mid-height: two collinear edges overlapping over the whole slab.
      if (!(edges[active[i + 1]].x_at(pts, ym) > edges[active[i]].x_at(pts, ym))) continue;
      const std::pair key{active[i], active[i + 1]};
      const auto it = open.find(key);
      if (it != open.end())
        it->second.seen = true;
      else
        open.emplace(key, Open{k, true});
    }
    for (auto it = open.begin(); it != open.end();) {
      if (it->second.seen) {
        ++it;
        continue;
      }
      emit(it->first.first, it->first.second, it->second.start, k);
      it = open.erase(it);
    }
  }
  for (const auto& [key, o] : open) emit(key.first, key.second, o.start, heights.size() - 1);
  return out;
}

}  // namespace vc::glu
