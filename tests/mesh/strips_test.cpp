// Triangle strips, fans, quad strips and the stripifier.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>

#include "vc/mesh/bounds.hpp"
#include "vc/mesh/statistics.hpp"
#include "vc/mesh/strips.hpp"

namespace vc::mesh {
namespace {

using Tri = std::array<std::uint32_t, 3>;

// A triangle up to rotation (winding kept): the rotation starting at its smallest index.
Tri canonical(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  if (b < a && b < c) return {b, c, a};
  if (c < a && c < b) return {c, a, b};
  return {a, b, c};
}
std::vector<Tri> sorted_triangles(const std::vector<std::uint32_t>& idx) {
  std::vector<Tri> out;
  for (std::size_t i = 0; i + 2 < idx.size(); i += 3)
    out.push_back(canonical(idx[i], idx[i + 1], idx[i + 2]));
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Strips, NPlusTwoVerticesGiveNTrianglesOfOneWinding) {
  const std::vector<std::uint32_t> s = {0, 1, 2, 3, 4, 5};
  const auto t = triangles_from_strip(s);
  EXPECT_EQ(t, (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3, 2, 3, 4, 4, 3, 5}));
  EXPECT_TRUE(triangles_from_strip(std::vector<std::uint32_t>{0, 1}).empty());
}

TEST(Strips, FanAroundTheFirstVertex) {
  const std::vector<std::uint32_t> f = {9, 1, 2, 3, 4};
  EXPECT_EQ(triangles_from_fan(f), (std::vector<std::uint32_t>{9, 1, 2, 9, 2, 3, 9, 3, 4}));
}

TEST(Strips, QuadStripOfTwoNPlusTwoVerticesGivesNQuads) {
  const std::vector<std::uint32_t> q = {0, 1, 2, 3, 4, 5, 6};  // odd last index ignored
  EXPECT_EQ(quads_from_quad_strip(q), (std::vector<std::uint32_t>{0, 1, 3, 2, 2, 3, 5, 4}));
}

double signed_area_z(const PolygonMesh& m) {
  double z = 0;
  for (Index f = 0; f < m.face_count(); ++f) {
    const auto face = m.face(f);
    for (std::size_t k = 0; k < face.size(); ++k)
      z += double(math::cross(m.positions[face[k]], m.positions[face[(k + 1) % face.size()]]).z);
  }
  return z / 2;
}

TEST(Strips, QuadGridOfNByMQuadsUsesNPlusOneTimesMPlusOneVertices) {
  const PolygonMesh g = quad_grid(4, 3);
  EXPECT_EQ(g.face_count(), 12);
  std::uint32_t max_index = 0;
  for (const auto i : g.indices) max_index = std::max(max_index, i);
  EXPECT_EQ(max_index + 1, 5u * 4u);
  // Counter-clockwise in the (i, j) plane: positive area.
  PolygonMesh p = g;
  for (std::uint32_t j = 0; j <= 3; ++j)
    for (std::uint32_t i = 0; i <= 4; ++i) p.positions.push_back({float(i), float(j), 0});
  EXPECT_DOUBLE_EQ(surface_area(p), 12.0);
  EXPECT_GT(signed_area_z(p), 0.0);
}

TEST(Stripify, GridBecomesFewLongStripsWithTheSameTriangles) {
  PolygonMesh g = quad_grid(10, 10);
  for (std::uint32_t j = 0; j <= 10; ++j)
    for (std::uint32_t i = 0; i <= 10; ++i) g.positions.push_back({float(i), float(j), 0});
  const TriangleMesh t = triangulate(g);
  const Stripification s = stripify(t);
  EXPECT_EQ(s.vertices_before, 600);
  std::vector<std::uint32_t> all;
  Index total = 0;
  for (const auto& strip : s.strips) {
    ASSERT_GE(strip.size(), 3u);
    total += Index(strip.size());
    const auto tris = triangles_from_strip(strip);
    all.insert(all.end(), tris.begin(), tris.end());
  }
  EXPECT_EQ(total, s.vertices_after);
  EXPECT_EQ(sorted_triangles(all), sorted_triangles(t.indices));  // same triangles, same winding
  // A 10 x 10 grid is 10 strips of 22 in the best case; greedy must stay well below 3 per
  // triangle (each strip of k triangles costs k + 2).
  EXPECT_LT(s.vertices_after, 300);
}

TEST(Stripify, IsolatedAndDegenerateTrianglesAreStripsOfThree) {
  TriangleMesh t;
  t.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}};
  t.indices = {0, 1, 2, 3, 3, 0};
  const Stripification s = stripify(t);
  ASSERT_EQ(s.strips.size(), 2u);
  EXPECT_EQ(s.vertices_after, 6);
}

TEST(Bounds, SmallestBoxAroundThePoints) {
  const std::vector<Vec3> pts = {{1, -2, 3}, {-1, 5, 0}, {0, 0, 7}};
  const Aabb b = bounds(pts);
  EXPECT_FALSE(b.empty);
  EXPECT_EQ(b.min, Vec3(-1, -2, 0));
  EXPECT_EQ(b.max, Vec3(1, 5, 7));
  EXPECT_EQ(b.centre(), Vec3(0, 1.5f, 3.5f));
  EXPECT_TRUE(bounds({}).empty);
}

}  // namespace
}  // namespace vc::mesh
