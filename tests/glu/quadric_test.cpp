// GLU's quadrics as meshes: GLU's vertex formulas (quad.c), orientation and analytic measures.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "vc/core/error.hpp"
#include "vc/glu/quadric.hpp"
#include "vc/mesh/normals.hpp"
#include "vc/mesh/statistics.hpp"

namespace vc::glu {
namespace {

using math::Vec3;
constexpr double kPi = std::numbers::pi;

void expect_winding_follows_normals(const mesh::PolygonMesh& m) {
  const auto fn = mesh::face_normals(m);
  for (Index f = 0; f < m.face_count(); ++f)
    for (const auto v : m.face(f)) ASSERT_GT(math::dot(fn[std::size_t(f)], m.normals[v]), 0.0f);
}

TEST(Quadric, SphereVerticesAreGlus) {
  const Quadric q{.texture = true};
  const auto m = sphere(q, 2.0, 8, 4);
  ASSERT_EQ(m.vertex_count(), 9 * 5);
  // Vertex (i, j): (r sin(theta) sin(rho), r cos(theta) sin(rho), r cos(rho)), s = i/slices,
  // t = 1 - j/stacks.
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 8; ++i) {
      const double th = 2 * kPi * i / 8, rho = kPi * j / 4;
      const Vec3 p = m.positions[std::size_t(j * 9 + i)];
      EXPECT_NEAR(p.x, 2 * std::sin(th) * std::sin(rho), 1e-6);
      EXPECT_NEAR(p.y, 2 * std::cos(th) * std::sin(rho), 1e-6);
      EXPECT_NEAR(p.z, 2 * std::cos(rho), 1e-6);
      EXPECT_EQ(m.texcoords[std::size_t(j * 9 + i)], math::Vec2(float(i) / 8, 1 - float(j) / 4));
      EXPECT_NEAR(math::dot(m.normals[std::size_t(j * 9 + i)], p / 2.0f), 1.0f, 1e-6f);
    }
  expect_winding_follows_normals(m);
  EXPECT_GT(mesh::signed_volume(m), 0);  // outside: counter-clockwise seen from outside
}

TEST(Quadric, InsideReversesNormalsAndWinding) {
  const auto out = sphere({}, 1.0, 12, 6);
  const auto in = sphere({.orientation = QuadricOrientation::Inside}, 1.0, 12, 6);
  for (std::size_t i = 0; i < out.normals.size(); ++i) EXPECT_EQ(in.normals[i], -out.normals[i]);
  EXPECT_NEAR(mesh::signed_volume(in), -mesh::signed_volume(out), 1e-9);
  expect_winding_follows_normals(in);
  const auto flat_in = sphere(
      {.normals = QuadricNormals::Flat, .orientation = QuadricOrientation::Inside}, 1.0, 12, 6);
  for (std::size_t i = 0; i < flat_in.positions.size(); ++i)
    EXPECT_LT(math::dot(flat_in.normals[i], flat_in.positions[i]), 0.0f);
  EXPECT_FALSE(sphere({.normals = QuadricNormals::None}, 1.0, 4, 2).has_normals());
}

TEST(Quadric, CylinderIsAFrustumWithGlusSlantNormals) {
  const auto m = cylinder({.texture = true}, 2.0, 1.0, 3.0, 16, 3);
  const float len = std::hypot(3.0f, 1.0f);
  for (std::size_t k = 0; k < m.positions.size(); ++k) {
    const Vec3 p = m.positions[k];
    const float r = 2.0f + (1.0f - 2.0f) * p.z / 3.0f;
    EXPECT_NEAR(std::hypot(p.x, p.y), r, 1e-5f);
    EXPECT_NEAR(m.normals[k].z, 1.0f / len, 1e-6f);  // (base - top) / l
    EXPECT_NEAR(m.texcoords[k].y, p.z / 3.0f, 1e-6f);
  }
  expect_winding_follows_normals(m);
  // The lateral area of the inscribed frustum on a 16-gon: 16 trapezoids.
  const double chord = 2 * std::sin(kPi / 16), slant = std::hypot(3.0, std::cos(kPi / 16) * 1.0);
  EXPECT_NEAR(mesh::surface_area(m), 16 * 0.5 * (2 * chord + 1 * chord) * slant, 1e-4);
}

TEST(Quadric, DiskAndPartialDiskAreas) {
  // A disk on an n-gon: n annulus sectors of area (1/2) sin(2 pi / n) (outer^2 - inner^2).
  const auto d = disk({.texture = true}, 0.5, 2.0, 24, 3);
  EXPECT_NEAR(mesh::surface_area(d), 12 * std::sin(2 * kPi / 24) * (4 - 0.25), 1e-5);
  for (const Vec3& n : d.normals) EXPECT_EQ(n, Vec3(0, 0, 1));
  expect_winding_follows_normals(d);
  const auto full_centre = disk({}, 0.0, 1.0, 8, 2);  // centre loop collapses to triangles
  EXPECT_NEAR(mesh::surface_area(full_centre), 4 * std::sin(2 * kPi / 8), 1e-6);
  // A quarter from 90 degrees: GLU measures angles from +y towards +x, so it starts on +x.
  const auto p = partial_disk({}, 0.0, 1.0, 6, 1, 90.0, 90.0);
  EXPECT_NEAR(mesh::surface_area(p), 6 * 0.5 * std::sin(kPi / 12), 1e-6);
  EXPECT_NEAR(p.positions[0].x, 1.0f, 1e-6f);
  EXPECT_NEAR(p.positions[0].y, 0.0f, 1e-6f);
  expect_winding_follows_normals(p);
}

TEST(Quadric, BadArguments) {
  EXPECT_THROW(sphere({}, 0, 8, 8), Error);
  EXPECT_THROW(sphere({}, 1, 1, 8), Error);
  EXPECT_THROW(cylinder({}, 0, 0, 1, 8, 1), Error);
  EXPECT_THROW(cylinder({}, 1, 1, -1, 8, 1), Error);
  EXPECT_THROW(disk({}, 2, 1, 8, 1), Error);
  EXPECT_THROW(partial_disk({}, 0, 1, 8, 1, std::nan(""), 90), Error);
}

}  // namespace
}  // namespace vc::glu
