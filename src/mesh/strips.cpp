#include "vc/mesh/strips.hpp"

#include <algorithm>
#include <unordered_map>

#include "vc/core/error.hpp"

namespace vc::mesh {

std::vector<std::uint32_t> triangles_from_strip(std::span<const std::uint32_t> strip) {
  std::vector<std::uint32_t> out;
  if (strip.size() < 3) return out;
  out.reserve(3 * (strip.size() - 2));
  for (std::size_t i = 0; i + 2 < strip.size(); ++i) {
    if (i % 2 == 0)
      out.insert(out.end(), {strip[i], strip[i + 1], strip[i + 2]});
    else
      out.insert(out.end(), {strip[i + 1], strip[i], strip[i + 2]});
  }
  return out;
}

std::vector<std::uint32_t> triangles_from_fan(std::span<const std::uint32_t> fan) {
  std::vector<std::uint32_t> out;
  if (fan.size() < 3) return out;
  out.reserve(3 * (fan.size() - 2));
  for (std::size_t i = 1; i + 1 < fan.size(); ++i)
    out.insert(out.end(), {fan[0], fan[i], fan[i + 1]});
  return out;
}

std::vector<std::uint32_t> quads_from_quad_strip(std::span<const std::uint32_t> strip) {
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; 2 * i + 3 < strip.size(); ++i)
    out.insert(out.end(), {strip[2 * i], strip[2 * i + 1], strip[2 * i + 3], strip[2 * i + 2]});
  return out;
}

PolygonMesh quad_grid(Index columns, Index rows) {
  check_arg(columns >= 0 && rows >= 0, "quad_grid", "columns/rows", "must be >= 0");
  check_arg(
      (columns + 1) * (rows + 1) < (Index(1) << 32) && columns < (1 << 20) && rows < (1 << 20),
      "quad_grid", "columns/rows", "grid too large");
  PolygonMesh m;
  const auto w = std::uint32_t(columns + 1);
  for (std::uint32_t j = 0; j < std::uint32_t(rows); ++j)
    for (std::uint32_t i = 0; i < std::uint32_t(columns); ++i) {
      const std::uint32_t q[4] = {j * w + i, j * w + i + 1, (j + 1) * w + i + 1, (j + 1) * w + i};
      m.add_face(q);
    }
  return m;
}

namespace {

std::uint64_t key(std::uint32_t a, std::uint32_t b) {
  return (std::uint64_t(a) << 32) | b;
}

}  // namespace

Stripification stripify(const TriangleMesh& mesh) {
  validate(mesh, "stripify");
  const std::size_t t_count = std::size_t(mesh.triangle_count());
  // Directed edge (a -> b) of each triangle's cyclic order -> triangles having it.
  std::unordered_multimap<std::uint64_t, std::uint32_t> by_edge;
  by_edge.reserve(3 * t_count);
  for (std::size_t t = 0; t < t_count; ++t) {
    const std::uint32_t* v = mesh.indices.data() + 3 * t;
    for (int k = 0; k < 3; ++k) by_edge.emplace(key(v[k], v[(k + 1) % 3]), std::uint32_t(t));
  }
  std::vector<char> used(t_count, 0);
  // stamp[t] == attempt: taken by the walk being tried (O(1) instead of searching `taken`).
  std::vector<std::uint32_t> stamp(t_count, 0);
  std::uint32_t attempt = 0;
  auto third = [&](std::uint32_t t, std::uint32_t a, std::uint32_t b) {
    const std::uint32_t* v = mesh.indices.data() + 3 * t;
    for (int k = 0; k < 3; ++k)
      if (v[k] == a && v[(k + 1) % 3] == b) return v[(k + 2) % 3];
    return UINT32_MAX;
  };
  // Extends strip s while an unused neighbour continues it, recording the triangles taken.
  auto walk = [&](std::vector<std::uint32_t>& s, std::vector<std::uint32_t>& taken) {
    for (;;) {
      const std::size_t n = s.size();
      // The next triangle, index n - 2, has directed edge (s[n-2] -> s[n-1]) if even.
      const bool even = (n - 2) % 2 == 0;
      const std::uint32_t a = even ? s[n - 2] : s[n - 1], b = even ? s[n - 1] : s[n - 2];
      std::uint32_t next = UINT32_MAX, c = UINT32_MAX;
      const auto [lo, hi] = by_edge.equal_range(key(a, b));
      for (auto it = lo; it != hi; ++it) {
        const std::uint32_t t = it->second;
        if (used[t] || stamp[t] == attempt) continue;
        const std::uint32_t v = third(t, a, b);
        if (v == a || v == b) continue;
        if (next == UINT32_MAX || t < next) next = t, c = v;
      }
      if (next == UINT32_MAX) return;
      taken.push_back(next);
      stamp[next] = attempt;
      s.push_back(c);
    }
  };

  Stripification out;
  out.vertices_before = Index(3 * t_count);
  std::vector<std::uint32_t> best, cand, best_taken, taken;
  for (std::size_t t = 0; t < t_count; ++t) {
    if (used[t]) continue;
    const std::uint32_t* v = mesh.indices.data() + 3 * t;
    best.clear();
    best_taken.clear();
    const bool degenerate = v[0] == v[1] || v[1] == v[2] || v[0] == v[2];
    for (int r = 0; r < (degenerate ? 1 : 3); ++r) {
      cand = {v[r], v[(r + 1) % 3], v[(r + 2) % 3]};
      taken = {std::uint32_t(t)};
      stamp[t] = ++attempt;
      if (!degenerate) walk(cand, taken);
      if (cand.size() > best.size()) best = cand, best_taken = taken;
    }
    for (const std::uint32_t u : best_taken) used[u] = 1;
    out.vertices_after += Index(best.size());
    out.strips.push_back(best);
  }
  return out;
}

}  // namespace vc::mesh
