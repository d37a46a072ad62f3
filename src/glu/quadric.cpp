// GLU's quadrics as meshes (after the formulas of SGI's reference libGLU, quad.c).
#include "vc/glu/quadric.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "vc/core/error.hpp"
#include "vc/mesh/normals.hpp"

namespace vc::glu {

namespace {

using math::Vec3;
constexpr double kPi = std::numbers::pi;

void check_counts(std::string_view op, int a, int amin, const char* an, int b, int bmin,
                  const char* bn) {
  check_arg(a >= amin && a <= (1 << 14), op, an,
            "must be in [" + std::to_string(amin) + ", 16384]");
  check_arg(b >= bmin && b <= (1 << 14), op, bn,
            "must be in [" + std::to_string(bmin) + ", 16384]");
}

// A (cols + 1) x (rows + 1) grid of vertices from fn(i, j) -> {position, outward normal,
// texcoord}, its quads wound counter-clockwise about the outward normal (GLU_OUTSIDE) or the
// reverse with normals negated (GLU_INSIDE); then GLU's normal mode applied.
template <class F>
mesh::PolygonMesh grid(const Quadric& q, int cols, int rows, F&& fn) {
  mesh::PolygonMesh m;
  const bool inside = q.orientation == QuadricOrientation::Inside;
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i <= cols; ++i) {
      const auto [p, n, t] = fn(i, j);
      m.positions.push_back(p);
      m.normals.push_back(inside ? -n : n);
      if (q.texture) m.texcoords.push_back(t);
    }
  const auto w = std::uint32_t(cols + 1);
  for (std::uint32_t j = 0; j < std::uint32_t(rows); ++j)
    for (std::uint32_t i = 0; i < std::uint32_t(cols); ++i) {
      std::uint32_t quad[4] = {j * w + i, j * w + i + 1, (j + 1) * w + i + 1, (j + 1) * w + i};
      // Wind to agree with the normals (the parametrisations differ in handedness).
      Vec3 c[4], nsum{};
      for (int k = 0; k < 4; ++k) c[k] = m.positions[quad[k]], nsum += m.normals[quad[k]];
      if (math::dot(mesh::newell_area_vector(c), nsum) < 0) std::swap(quad[1], quad[3]);
      // Drop corners that coincide (poles, a zero radius) so faces stay proper polygons.
      std::uint32_t f[4];
      int n = 0;
      for (int k = 0; k < 4; ++k)
        if (n == 0 || m.positions[f[n - 1]] != m.positions[quad[k]]) f[n++] = quad[k];
      if (n > 1 && m.positions[f[0]] == m.positions[f[n - 1]]) --n;
      if (n >= 3) m.add_face(std::span<const std::uint32_t>(f, std::size_t(n)));
    }
  if (q.normals == QuadricNormals::None) m.normals.clear();
  if (q.normals == QuadricNormals::Flat) {
    // Face normals follow the winding, which already faces inwards for GLU_INSIDE.
    m.normals.clear();
    m = mesh::with_flat_normals(m);
  }
  return m;
}

struct Sample {
  Vec3 p, n;
  math::Vec2 t;
};

}  // namespace

mesh::PolygonMesh sphere(const Quadric& q, double radius, int slices, int stacks) {
  check_arg(std::isfinite(radius) && radius > 0, "glu::sphere", "radius", "must be finite and > 0");
  check_counts("glu::sphere", slices, 2, "slices", stacks, 1, "stacks");
  return grid(q, slices, stacks, [&](int i, int j) {
    const double th = 2 * kPi * i / slices, rho = kPi * j / stacks;
    const double sr = j == stacks ? 0.0 : std::sin(rho), cr = std::cos(rho);
    const Vec3 n(float(std::sin(th) * sr), float(std::cos(th) * sr), float(cr));
    return Sample{
        n * float(radius), n, {float(i) / float(slices), 1.0f - float(j) / float(stacks)}};
  });
}

mesh::PolygonMesh cylinder(const Quadric& q, double base, double top, double height, int slices,
                           int stacks) {
  check_arg(std::isfinite(base) && base >= 0, "glu::cylinder", "base", "must be finite and >= 0");
  check_arg(std::isfinite(top) && top >= 0, "glu::cylinder", "top", "must be finite and >= 0");
  check_arg(base > 0 || top > 0, "glu::cylinder", "base/top", "cannot both be 0");
  check_arg(std::isfinite(height) && height > 0, "glu::cylinder", "height",
            "must be finite and > 0");
  check_counts("glu::cylinder", slices, 2, "slices", stacks, 1, "stacks");
  // GLU's normal leans by the slope: (sin, cos) * height / l and z (base - top) / l.
  const double len = std::hypot(height, base - top);
  const double nxy = height / len, nz = (base - top) / len;
  return grid(q, slices, stacks, [&](int i, int j) {
    const double th = 2 * kPi * i / slices, r = base + (top - base) * j / stacks;
    const double s = std::sin(th), c = std::cos(th);
    return Sample{Vec3(float(r * s), float(r * c), float(height * j / stacks)),
                  Vec3(float(s * nxy), float(c * nxy), float(nz)),
                  {float(i) / float(slices), float(j) / float(stacks)}};
  });
}

mesh::PolygonMesh partial_disk(const Quadric& q, double inner, double outer, int slices, int loops,
                               double start_deg, double sweep_deg) {
  check_arg(std::isfinite(inner) && inner >= 0, "glu::partial_disk", "inner",
            "must be finite and >= 0");
  check_arg(std::isfinite(outer) && outer > inner, "glu::partial_disk", "outer",
            "must exceed inner");
  check_arg(std::isfinite(start_deg) && std::isfinite(sweep_deg), "glu::partial_disk", "angles",
            "must be finite");
  check_counts("glu::partial_disk", slices, 2, "slices", loops, 1, "loops");
  sweep_deg = std::clamp(sweep_deg, -360.0, 360.0);
  const bool full = std::abs(sweep_deg) == 360.0;
  auto m = grid(q, slices, loops, [&](int i, int j) {
    // Loop j at radius outer - (outer - inner) j / loops, as GLU steps inwards.
    const double a = (start_deg + sweep_deg * (full && i == slices ? 0 : i) / slices) * kPi / 180;
    const double r = outer - (outer - inner) * j / loops;
    const double s = std::sin(a), c = std::cos(a);
    return Sample{Vec3(float(r * s), float(r * c), 0.0f),
                  Vec3(0, 0, 1),
                  {float((r * s / outer + 1) / 2), float((r * c / outer + 1) / 2)}};
  });
  return m;
}

mesh::PolygonMesh disk(const Quadric& q, double inner, double outer, int slices, int loops) {
  return partial_disk(q, inner, outer, slices, loops, 0.0, 360.0);
}

}  // namespace vc::glu
