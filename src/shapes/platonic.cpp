// The five Platonic solids of GLUT (the cube is in cube.cpp): vertices as freeglut places
// them, faces found as the supporting planes of the convex vertex set.
#include <algorithm>
#include <cmath>

#include "surface_grid.hpp"
#include "vc/mesh/normals.hpp"
#include "vc/shapes/shapes.hpp"

namespace vc::shapes {

namespace {

using math::Vec3;
using Vec3d = math::Vec3d;

// The convex polyhedron with these vertices (all on its hull, at most a few dozen): every
// plane through three vertices with all others behind it is a face; its vertices are sorted
// counter-clockwise around the outward normal. O(n^4), fine for n <= 20. Each face gets its
// own vertices with the face normal (GLUT draws these solids flat).
PolygonMesh convex_solid(const std::vector<Vec3d>& v) {
  const std::size_t n = v.size();
  const double eps = 1e-9;
  std::vector<std::vector<std::size_t>> faces;
  std::vector<Vec3d> normals;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      for (std::size_t c = b + 1; c < n; ++c) {
        Vec3d nrm = math::normalize(math::cross(v[b] - v[a], v[c] - v[a]));
        if (math::length(nrm) < 0.5) continue;
        int front = 0, back = 0;
        for (std::size_t k = 0; k < n; ++k) {
          const double d = math::dot(v[k] - v[a], nrm);
          front += d > eps;
          back += d < -eps;
        }
        if (front && back) continue;
        if (front) nrm = -nrm;
        bool seen = false;
        for (const Vec3d& o : normals) seen = seen || math::dot(o, nrm) > 1.0 - 1e-9;
        if (seen) continue;
        std::vector<std::size_t> face;
        for (std::size_t k = 0; k < n; ++k)
          if (std::abs(math::dot(v[k] - v[a], nrm)) <= eps) face.push_back(k);
        // Counter-clockwise around nrm: sort by angle in the face plane about its centroid.
        Vec3d centre{};
        for (const std::size_t k : face) centre += v[k];
        centre /= double(face.size());
        const Vec3d e1 = math::normalize(v[face[0]] - centre), e2 = math::cross(nrm, e1);
        std::sort(face.begin(), face.end(), [&](std::size_t p, std::size_t q) {
          const Vec3d dp = v[p] - centre, dq = v[q] - centre;
          return std::atan2(math::dot(dp, e2), math::dot(dp, e1)) <
                 std::atan2(math::dot(dq, e2), math::dot(dq, e1));
        });
        faces.push_back(face);
        normals.push_back(nrm);
      }
  PolygonMesh m;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    std::vector<std::uint32_t> idx;
    for (const std::size_t k : faces[f]) {
      idx.push_back(std::uint32_t(m.positions.size()));
      m.positions.push_back(Vec3(v[k]));
      m.normals.push_back(Vec3(normals[f]));
    }
    m.add_face(idx);
  }
  return m;
}

}  // namespace

PolygonMesh solid_tetrahedron() {
  // freeglut: circumradius 1, a vertex at (1, 0, 0) and the opposite face in x = -1/3.
  const double s2 = std::sqrt(2.0), s6 = std::sqrt(6.0);
  return convex_solid({{1, 0, 0},
                       {-1.0 / 3, 2 * s2 / 3, 0},
                       {-1.0 / 3, -s2 / 3, s6 / 3},
                       {-1.0 / 3, -s2 / 3, -s6 / 3}});
}

PolygonMesh solid_octahedron() {
  return convex_solid({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}});
}

PolygonMesh solid_icosahedron() {
  // freeglut: circumradius 1, vertices (±1, 0, 0) and two rings of 5 at x = ±1/sqrt(5),
  // radius 2/sqrt(5), the upper ring starting on +y, the lower one turned by 36 degrees.
  std::vector<Vec3d> v = {{1, 0, 0}, {-1, 0, 0}};
  const double x = 1.0 / std::sqrt(5.0), r = 2.0 / std::sqrt(5.0);
  for (int k = 0; k < 5; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 5.0, b = a + std::numbers::pi / 5.0;
    v.push_back({x, r * std::cos(a), r * std::sin(a)});
    v.push_back({-x, r * std::cos(b), r * std::sin(b)});
  }
  return convex_solid(v);
}

PolygonMesh solid_dodecahedron() {
  // freeglut: the cube (±1, ±1, ±1) plus (0, ±1/phi, ±phi) and its cyclic permutations;
  // circumradius sqrt(3).
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0, ip = 1.0 / phi;
  std::vector<Vec3d> v;
  for (int s = 0; s < 8; ++s) {
    const double a = s & 1 ? -1 : 1, b = s & 2 ? -1 : 1, c = s & 4 ? -1 : 1;
    v.push_back({a, b, c});
  }
  for (int s = 0; s < 4; ++s) {
    const double a = s & 1 ? -1 : 1, b = s & 2 ? -1 : 1;
    v.push_back({0, a * ip, b * phi});
    v.push_back({a * ip, b * phi, 0});
    v.push_back({b * phi, 0, a * ip});
  }
  return convex_solid(v);
}

LineMesh wire_tetrahedron() {
  return detail::wire_of(solid_tetrahedron());
}
LineMesh wire_octahedron() {
  return detail::wire_of(solid_octahedron());
}
LineMesh wire_dodecahedron() {
  return detail::wire_of(solid_dodecahedron());
}
LineMesh wire_icosahedron() {
  return detail::wire_of(solid_icosahedron());
}

}  // namespace vc::shapes
