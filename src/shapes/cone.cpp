// glutSolidCone / glutWireCone, and freeglut's glutSolidCylinder.
#include <cmath>

#include "surface_grid.hpp"
#include "vc/shapes/shapes.hpp"

namespace vc::shapes {

namespace {

// A disk of radius r at height z facing +z (up) or -z, as a fan of triangles around its centre.
void append_cap(PolygonMesh& m, float r, float z, int slices, bool up) {
  const auto centre = std::uint32_t(m.positions.size());
  const math::Vec3 n{0.0f, 0.0f, up ? 1.0f : -1.0f};
  m.positions.push_back({0.0f, 0.0f, z});
  m.normals.push_back(n);
  m.texcoords.push_back({0.5f, 0.5f});
  for (int j = 0; j < slices; ++j) {
    const math::Vec2 a = detail::unit_circle(j, slices);
    m.positions.push_back({r * a.x, r * a.y, z});
    m.normals.push_back(n);
    m.texcoords.push_back({0.5f + 0.5f * a.x, 0.5f + 0.5f * a.y});
  }
  for (int j = 0; j < slices; ++j) {
    const std::uint32_t a = centre + 1 + std::uint32_t(j);
    const std::uint32_t b = centre + 1 + std::uint32_t((j + 1) % slices);
    const std::uint32_t tri_up[3] = {centre, a, b}, tri_down[3] = {centre, b, a};
    m.add_face(up ? tri_up : tri_down);
  }
}

}  // namespace

PolygonMesh solid_cone(float base, float height, int slices, int stacks) {
  detail::check_size("solid_cone", "base", base);
  detail::check_size("solid_cone", "height", height);
  detail::check_count("solid_cone", "slices", slices, 3);
  detail::check_count("solid_cone", "stacks", stacks, 1);
  PolygonMesh m;
  // The side's normal leans up by the half-angle: (h cos phi, h sin phi, b) / sqrt(h² + b²).
  const float len = std::hypot(height, base);
  const float nr = height / len, nz = base / len;
  // Row 0 is the apex, row `stacks` the rim of the base.
  detail::append_grid(m, slices, stacks, [&](int j, int i) {
    const math::Vec2 a = detail::unit_circle(j, slices);
    const float f = float(i) / float(stacks);
    return detail::SurfacePoint{{base * f * a.x, base * f * a.y, height * (1.0f - f)},
                                {nr * a.x, nr * a.y, nz}};
  });
  append_cap(m, base, 0.0f, slices, false);
  detail::compact_vertices(m);
  return m;
}

LineMesh wire_cone(float base, float height, int slices, int stacks) {
  return detail::wire_of(solid_cone(base, height, slices, stacks));
}

PolygonMesh solid_cylinder(float radius, float height, int slices, int stacks) {
  detail::check_size("solid_cylinder", "radius", radius);
  detail::check_size("solid_cylinder", "height", height);
  detail::check_count("solid_cylinder", "slices", slices, 3);
  detail::check_count("solid_cylinder", "stacks", stacks, 1);
  PolygonMesh m;
  detail::append_grid(m, slices, stacks, [&](int j, int i) {
    const math::Vec2 a = detail::unit_circle(j, slices);
    const float z = height * (1.0f - float(i) / float(stacks));
    return detail::SurfacePoint{{radius * a.x, radius * a.y, z}, {a.x, a.y, 0.0f}};
  });
  append_cap(m, radius, 0.0f, slices, false);
  append_cap(m, radius, height, slices, true);
  return m;
}

LineMesh wire_cylinder(float radius, float height, int slices, int stacks) {
  return detail::wire_of(solid_cylinder(radius, height, slices, stacks));
}

}  // namespace vc::shapes
