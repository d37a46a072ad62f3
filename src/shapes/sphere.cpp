// glutSolidSphere / glutWireSphere.
#include "surface_grid.hpp"
#include "vc/shapes/shapes.hpp"

namespace vc::shapes {

PolygonMesh solid_sphere(float radius, int slices, int stacks) {
  detail::check_size("solid_sphere", "radius", radius);
  detail::check_count("solid_sphere", "slices", slices, 3);
  detail::check_count("solid_sphere", "stacks", stacks, 2);
  PolygonMesh m;
  // Row i at polar angle theta = pi i / stacks from +z; column j at azimuth 2 pi j / slices.
  detail::append_grid(m, slices, stacks, [&](int j, int i) {
    const math::Vec2 a = detail::unit_circle(j, slices);
    const math::Vec2 t = detail::unit_circle(i, 2 * stacks);  // (cos theta, sin theta)
    const math::Vec3 n{a.x * t.y, a.y * t.y, t.x};
    return detail::SurfacePoint{n * radius, n};
  });
  detail::compact_vertices(m);
  return m;
}

LineMesh wire_sphere(float radius, int slices, int stacks) {
  return detail::wire_of(solid_sphere(radius, slices, stacks));
}

}  // namespace vc::shapes
