// glutSolidCube / glutWireCube.
#include "surface_grid.hpp"
#include "vc/shapes/shapes.hpp"

namespace vc::shapes {

PolygonMesh solid_cube(float size) {
  detail::check_size("solid_cube", "size", size);
  const float h = 0.5f * size;
  // Each face: its outward normal n and two in-plane axes (s, t) with s x t = n, so the corners
  // c + (±s ±t) h in the order (-,-), (+,-), (+,+), (-,+) run counter-clockwise from outside.
  struct Face {
    math::Vec3 n, s, t;
  };
  const Face faces[6] = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                         {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
                         {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}}};
  const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  PolygonMesh m;
  for (const Face& f : faces) {
    std::uint32_t quad[4];
    for (int c = 0; c < 4; ++c) {
      quad[c] = std::uint32_t(m.positions.size());
      m.positions.push_back((f.n + f.s * corners[c][0] + f.t * corners[c][1]) * h);
      m.normals.push_back(f.n);
      m.texcoords.push_back({0.5f + 0.5f * corners[c][0], 0.5f + 0.5f * corners[c][1]});
    }
    m.add_face(quad);
  }
  return m;
}

LineMesh wire_cube(float size) {
  return detail::wire_of(solid_cube(size));
}

}  // namespace vc::shapes
