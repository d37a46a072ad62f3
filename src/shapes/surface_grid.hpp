#pragma once
// A parametric surface sampled on a grid, the shared construction of GLUT's curved solids.

#include <cmath>
#include <numbers>
#include <string_view>

#include "vc/core/error.hpp"
#include "vc/mesh/mesh.hpp"

namespace vc::shapes::detail {

using math::Vec2;
using math::Vec3;

struct SurfacePoint {
  Vec3 position;
  Vec3 normal;
};

// cos and sin of 2 pi k / n, exact at the quarter turns so poles and seams coincide exactly.
inline Vec2 unit_circle(int k, int n) {
  if (k % n == 0) return {1.0f, 0.0f};
  if (4 * k == n) return {0.0f, 1.0f};
  if (2 * k == n) return {-1.0f, 0.0f};
  if (4 * k == 3 * n) return {0.0f, -1.0f};
  const double a = 2.0 * std::numbers::pi * double(k) / double(n);
  return {float(std::cos(a)), float(std::sin(a))};
}

// Appends the grid of (cols + 1) × (rows + 1) vertices surface(j, i) (column j "east", row i
// "south") with texcoords (j / cols, 1 - i / rows) and the quads between them, counter-clockwise
// seen from the side the normals point to when normal ∝ ∂/∂row × ∂/∂col. Quads whose corners
// coincide (at a pole) lose the repeated corner: a pole row gives triangles.
template <class F>
void append_grid(mesh::PolygonMesh& m, int cols, int rows, F&& surface) {
  const auto base = std::uint32_t(m.positions.size());
  for (int i = 0; i <= rows; ++i)
    for (int j = 0; j <= cols; ++j) {
      const SurfacePoint p = surface(j, i);
      m.positions.push_back(p.position);
      m.normals.push_back(p.normal);
      m.texcoords.push_back({float(j) / float(cols), 1.0f - float(i) / float(rows)});
    }
  const auto w = std::uint32_t(cols + 1);
  for (std::uint32_t i = 0; i < std::uint32_t(rows); ++i)
    for (std::uint32_t j = 0; j < std::uint32_t(cols); ++j) {
      const std::uint32_t quad[4] = {base + (i + 1) * w + j, base + (i + 1) * w + j + 1,
                                     base + i * w + j + 1, base + i * w + j};
      std::uint32_t face[4];
      int n = 0;
      for (int c = 0; c < 4; ++c) {
        const std::uint32_t v = quad[c];
        const bool repeats = n > 0 && m.positions[face[n - 1]] == m.positions[v];
        if (!repeats) face[n++] = v;
      }
      if (n > 1 && m.positions[face[0]] == m.positions[face[n - 1]]) --n;
      if (n >= 3) m.add_face(std::span<const std::uint32_t>(face, std::size_t(n)));
    }
}

// The wireframe of a solid: its faces' unique edges once the copies of a position (seams,
// poles, per-face vertices) are welded.
mesh::LineMesh wire_of(const mesh::PolygonMesh& solid);

// Drops vertices no face uses (the pole copies a collapsed row leaves) and renumbers.
void compact_vertices(mesh::PolygonMesh& m);

inline void check_count(std::string_view op, std::string_view arg, int n, int min) {
  check_arg(n >= min && n <= (1 << 14), op, arg, "must be in [" + std::to_string(min) + ", 16384]");
}
inline void check_size(std::string_view op, std::string_view arg, float v) {
  check_arg(std::isfinite(v) && v > 0.0f, op, arg, "must be finite and > 0");
}

}  // namespace vc::shapes::detail
