// GLUT's solids: closed, outward, unit normals, and the volumes and sizes of their definitions.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "vc/core/error.hpp"
#include "vc/mesh/normals.hpp"
#include "vc/mesh/statistics.hpp"
#include "vc/mesh/topology.hpp"
#include "vc/mesh/weld.hpp"
#include "vc/shapes/shapes.hpp"

namespace vc::shapes {
namespace {

using math::Vec3;
constexpr double kPi = std::numbers::pi;

struct Case {
  const char* name;
  std::function<PolygonMesh()> make;
  double volume;      // of the exact solid
  double volume_tol;  // relative: 0 for polyhedra (exact), the tessellation error otherwise
};

std::vector<Case> cases() {
  const double phi = (1 + std::sqrt(5.0)) / 2;
  const double tet_edge = std::sqrt(8.0 / 3.0);         // circumradius 1
  const double ico_edge = 1.0 / std::sin(2 * kPi / 5);  // circumradius 1
  const double dod_edge = 2.0 / phi;                    // the cube (±1)^3 inside
  return {
      {"cube", [] { return solid_cube(2.5f); }, 2.5 * 2.5 * 2.5, 0},
      {"tetrahedron", [] { return solid_tetrahedron(); },
       std::pow(tet_edge, 3) / (6 * std::sqrt(2.0)), 0},
      {"octahedron", [] { return solid_octahedron(); }, 4.0 / 3.0, 0},
      {"icosahedron", [] { return solid_icosahedron(); },
       5.0 / 12 * (3 + std::sqrt(5.0)) * std::pow(ico_edge, 3), 0},
      {"dodecahedron", [] { return solid_dodecahedron(); },
       (15 + 7 * std::sqrt(5.0)) / 4 * std::pow(dod_edge, 3), 0},
      // The cone and cylinder on an n-gon are a pyramid and a prism of the n-gon's area
      // (n/2) r^2 sin(2 pi / n): exact.
      {"cone", [] { return solid_cone(1.5f, 3.0f, 96, 4); },
       48 * 1.5 * 1.5 * std::sin(2 * kPi / 96) * 3 / 3, 0},
      {"cylinder", [] { return solid_cylinder(1.0f, 2.0f, 96, 3); },
       48 * std::sin(2 * kPi / 96) * 2, 0},
      // Inscribed polyhedra of curved solids lie below the exact volume and hold the solid of
      // their faces' smallest distance from the centre: the sphere's faces (96 x 48) are at
      // least r cos(pi/96) cos(pi/96) away.
      {"sphere", [] { return solid_sphere(2.0f, 96, 48); }, 4.0 / 3 * kPi * 8,
       1 - std::pow(std::cos(kPi / 96), 6)},
      // The inscribed torus holds the solid torus whose tube radius shrinks by the 64-gon's
      // apothem and by the 96-gon ring's sagitta: r' = r cos(pi/64) - R (1 - cos(pi/96)).
      {"torus", [] { return solid_torus(0.25f, 1.0f, 64, 96); }, 2 * kPi * kPi * 1.0 * 0.0625,
       1 - std::pow((0.25 * std::cos(kPi / 64) - (1 - std::cos(kPi / 96))) / 0.25, 2)},
  };
}

class Solids : public ::testing::TestWithParam<Case> {};

TEST_P(Solids, WeldedIsAClosedOrientedSurfaceOfGenusOfItsShape) {
  const PolygonMesh m = GetParam().make();
  validate(m, "test");
  const PolygonMesh w = mesh::weld(m).mesh;
  const mesh::MeshTopology t(w);
  EXPECT_TRUE(t.is_closed());
  EXPECT_TRUE(t.is_consistently_oriented());
  EXPECT_EQ(t.component_count(), 1);
  const bool torus = std::string(GetParam().name) == "torus";
  EXPECT_EQ(t.euler_characteristic(), torus ? 0 : 2);  // genus 1 for the torus
}

TEST_P(Solids, VolumeMatchesTheFormula) {
  const double v = mesh::signed_volume(GetParam().make());
  const double want = GetParam().volume;
  if (GetParam().volume_tol == 0) {
    EXPECT_NEAR(v, want, 1e-5 * want);  // float vertex positions
  } else {
    EXPECT_LT(v, want);
    EXPECT_GT(v, want * (1 - GetParam().volume_tol));
  }
}

TEST_P(Solids, NormalsAreUnitAndAgreeWithTheWinding) {
  const PolygonMesh m = GetParam().make();
  ASSERT_TRUE(m.has_normals());
  for (const Vec3& n : m.normals) EXPECT_NEAR(math::length(n), 1.0f, 1e-6f);
  const auto fn = mesh::face_normals(m);
  for (Index f = 0; f < m.face_count(); ++f)
    for (const std::uint32_t v : m.face(f))
      ASSERT_GT(math::dot(fn[std::size_t(f)], m.normals[v]), 0.0f);
}

INSTANTIATE_TEST_SUITE_P(Glut, Solids, ::testing::ValuesIn(cases()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(Sphere, VerticesOnTheSphereNormalsRadialCountsAsGlut) {
  const PolygonMesh m = solid_sphere(1.5f, 12, 7);
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_NEAR(math::length(m.positions[i]), 1.5f, 1e-6f);
    EXPECT_NEAR(math::dot(m.normals[i], m.positions[i] / 1.5f), 1.0f, 1e-6f);
  }
  EXPECT_EQ(m.face_count(), 12 * 7);  // triangles at the poles, quads between
  EXPECT_EQ(mesh::weld(m).mesh.vertex_count(), 12 * 6 + 2);
  EXPECT_EQ(wire_sphere(1.5f, 12, 7).segment_count(), 12 * 6 + 12 * 7);  // rings + meridians
}

TEST(Cone, ApexOnZAndSlantNormals) {
  const PolygonMesh m = solid_cone(1.0f, 2.0f, 16, 3);
  const mesh::Aabb b = mesh::bounds(m.positions);
  EXPECT_NEAR(b.min.z, 0.0f, 0);
  EXPECT_NEAR(b.max.z, 2.0f, 0);
  EXPECT_NEAR(b.max.x, 1.0f, 1e-6f);
  // Side normals are perpendicular to the slant lines from the apex.
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    if (m.normals[i].z < 0) continue;  // base
    const Vec3 slant = m.positions[i] - Vec3(0, 0, 2);
    if (math::length(slant) < 1e-6f) continue;
    EXPECT_NEAR(math::dot(math::normalize(slant), m.normals[i]), 0.0f, 1e-6f);
  }
}

TEST(Torus, TubeAroundTheRingCircle) {
  const PolygonMesh m = solid_torus(0.5f, 2.0f, 8, 12);
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const Vec3 p = m.positions[i];
    const float r = std::hypot(p.x, p.y);
    const Vec3 ring = Vec3(p.x / r * 2.0f, p.y / r * 2.0f, 0);  // nearest point of the ring
    EXPECT_NEAR(math::length(p - ring), 0.5f, 1e-6f);
    EXPECT_NEAR(math::dot(m.normals[i], (p - ring) / 0.5f), 1.0f, 1e-5f);
  }
  EXPECT_EQ(mesh::weld(m).mesh.vertex_count(), 8 * 12);
  EXPECT_THROW(solid_torus(2.0f, 1.0f, 8, 8), Error);
}

TEST(Platonic, GlutSizes) {
  auto radius_range = [](const PolygonMesh& m) {
    float lo = 1e9f, hi = 0;
    for (const Vec3& p : m.positions)
      lo = std::min(lo, math::length(p)), hi = std::max(hi, math::length(p));
    return std::pair{lo, hi};
  };
  for (const auto& m : {solid_tetrahedron(), solid_octahedron(), solid_icosahedron()}) {
    const auto [lo, hi] = radius_range(m);
    EXPECT_NEAR(lo, 1.0f, 1e-6f);
    EXPECT_NEAR(hi, 1.0f, 1e-6f);
  }
  const auto [lo, hi] = radius_range(solid_dodecahedron());
  EXPECT_NEAR(lo, std::sqrt(3.0f), 1e-6f);
  EXPECT_NEAR(hi, std::sqrt(3.0f), 1e-6f);
  EXPECT_EQ(solid_tetrahedron().positions[0] == Vec3(1, 0, 0) ||
                mesh::weld(solid_tetrahedron()).mesh.positions.size() == 4,
            true);
  // Face counts and shapes: 4 triangles, 8 triangles, 12 pentagons, 20 triangles.
  EXPECT_EQ(solid_tetrahedron().face_count(), 4);
  EXPECT_EQ(solid_octahedron().face_count(), 8);
  EXPECT_EQ(solid_dodecahedron().face_count(), 12);
  EXPECT_EQ(solid_dodecahedron().face(0).size(), 5u);
  EXPECT_EQ(solid_icosahedron().face_count(), 20);
  EXPECT_EQ(wire_tetrahedron().segment_count(), 6);
  EXPECT_EQ(wire_octahedron().segment_count(), 12);
  EXPECT_EQ(wire_cube(1.0f).segment_count(), 12);
  EXPECT_EQ(wire_dodecahedron().segment_count(), 30);
  EXPECT_EQ(wire_icosahedron().segment_count(), 30);
}

TEST(Cube, SizeIsTheEdgeLength) {
  const mesh::Aabb b = mesh::bounds(solid_cube(3.0f).positions);
  EXPECT_EQ(b.min, Vec3(-1.5f));
  EXPECT_EQ(b.max, Vec3(1.5f));
}

TEST(Shapes, BadArgumentsThrowNamingTheArgument) {
  EXPECT_THROW(solid_sphere(0.0f, 8, 8), Error);
  EXPECT_THROW(solid_sphere(1.0f, 2, 8), Error);
  EXPECT_THROW(solid_sphere(1.0f, 8, 1), Error);
  EXPECT_THROW(solid_sphere(std::nanf(""), 8, 8), Error);
  EXPECT_THROW(solid_cone(1.0f, 1.0f, 1 << 20, 2), Error);
  EXPECT_THROW(solid_by_name("teacup"), Error);
  try {
    solid_sphere(1.0f, -5, 8);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("slices"), std::string::npos) << e.what();
  }
  for (const auto name : shape_names()) EXPECT_GT(solid_by_name(name).face_count(), 0) << name;
}

}  // namespace
}  // namespace vc::shapes
