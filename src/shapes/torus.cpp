// glutSolidTorus / glutWireTorus.
#include "surface_grid.hpp"
#include "vc/shapes/shapes.hpp"

namespace vc::shapes {

PolygonMesh solid_torus(float inner_radius, float outer_radius, int sides, int rings) {
  detail::check_size("solid_torus", "inner_radius", inner_radius);
  detail::check_size("solid_torus", "outer_radius", outer_radius);
  check_arg(outer_radius > inner_radius, "solid_torus", "outer_radius",
            "must exceed inner_radius (the tube would cross the axis)");
  detail::check_count("solid_torus", "sides", sides, 3);
  detail::check_count("solid_torus", "rings", rings, 3);
  PolygonMesh m;
  // Column j: angle phi = 2 pi j / rings around z. Row i: angle theta = -2 pi i / sides around
  // the tube (rows run "south", i.e. against theta, so faces wind counter-clockwise outside).
  detail::append_grid(m, rings, sides, [&](int j, int i) {
    const math::Vec2 p = detail::unit_circle(j, rings);
    const math::Vec2 t = detail::unit_circle((sides - i) % sides, sides);
    const math::Vec3 n{p.x * t.x, p.y * t.x, t.y};
    const float r = outer_radius + inner_radius * t.x;
    return detail::SurfacePoint{{p.x * r, p.y * r, inner_radius * t.y}, n};
  });
  return m;
}

LineMesh wire_torus(float inner_radius, float outer_radius, int sides, int rings) {
  return detail::wire_of(solid_torus(inner_radius, outer_radius, sides, rings));
}

}  // namespace vc::shapes
