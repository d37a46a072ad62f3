// Welding a polygon soup into an indexed mesh.
#include <gtest/gtest.h>

#include "vc/core/error.hpp"
#include "vc/mesh/topology.hpp"
#include "vc/mesh/weld.hpp"

namespace vc::mesh {
namespace {

// The unit cube as a soup: 6 quads with their own 4 vertices each, jittered by up to `jitter`.
PolygonMesh cube_soup(float jitter) {
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  PolygonMesh m;
  int k = 0;
  for (const auto& f : faces) {
    std::uint32_t idx[4];
    for (int c = 0; c < 4; ++c) {
      const int i = f[c];
      const float j = jitter * float(k++ - 12) / 12.0f;  // distinct, in [-jitter, jitter]
      idx[c] = std::uint32_t(m.positions.size());
      m.positions.push_back({float(i & 1) + j, float((i >> 1) & 1) - j, float(i >> 2) + j});
    }
    m.add_face(idx);
  }
  return m;
}

TEST(Weld, ExactSoupBecomesTheClosedCube) {
  const WeldResult r = weld(cube_soup(0.0f));
  EXPECT_EQ(r.mesh.vertex_count(), 8);
  EXPECT_EQ(r.merged_vertices, 16);
  EXPECT_EQ(r.removed_faces, 0);
  const MeshTopology t(r.mesh);
  EXPECT_TRUE(t.is_closed());
  EXPECT_EQ(t.euler_characteristic(), 2);
}

TEST(Weld, ToleranceDecidesWhatMerges) {
  // Jitter up to 1e-3 per coordinate: the corners' copies lie within 2 * sqrt(3) * 1e-3.
  EXPECT_EQ(weld(cube_soup(1e-3f), {.tolerance = 4e-3f}).mesh.vertex_count(), 8);
  EXPECT_EQ(weld(cube_soup(1e-3f), {.tolerance = 0.0f}).mesh.vertex_count(), 24);
  EXPECT_EQ(weld(cube_soup(0.0f), {.tolerance = 0.9f}).mesh.vertex_count(), 8);
  // Tolerance above the edge length collapses the cube: every face degenerates.
  const WeldResult all = weld(cube_soup(0.0f), {.tolerance = 2.0f});
  EXPECT_EQ(all.mesh.vertex_count(), 1);
  EXPECT_EQ(all.removed_faces, 6);
}

TEST(Weld, MatchesBruteForceOnARandomCloud) {
  // Against the O(n^2) definition: vertex i maps to the smallest earlier representative
  // within tolerance.
  PolygonMesh m;
  std::uint32_t state = 12345;
  auto next = [&] { return float((state = state * 1664525u + 1013904223u) >> 8) / float(1 << 24); };
  for (int i = 0; i < 600; ++i) m.positions.push_back({next(), next(), next() * 0.1f});
  for (std::uint32_t i = 0; i + 2 < 600; i += 3) {
    const std::uint32_t f[] = {i, i + 1, i + 2};
    m.add_face(f);
  }
  const float tol = 0.03f;
  const WeldResult r = weld(m, {.tolerance = tol});
  std::vector<Vec3> reps;
  std::vector<std::uint32_t> remap;
  for (const Vec3& p : m.positions) {
    std::uint32_t found = UINT32_MAX;
    for (std::uint32_t o = 0; o < reps.size() && found == UINT32_MAX; ++o)
      if (math::length_squared(reps[o] - p) <= tol * tol) found = o;
    if (found == UINT32_MAX) {
      found = std::uint32_t(reps.size());
      reps.push_back(p);
    }
    remap.push_back(found);
  }
  EXPECT_EQ(r.remap, remap);
  EXPECT_EQ(r.mesh.positions, reps);
}

TEST(Weld, AttributesCanKeepSeamsSplit) {
  PolygonMesh m = cube_soup(0.0f);
  for (std::size_t i = 0; i < m.positions.size(); ++i) m.texcoords.push_back({float(i / 4), 0});
  EXPECT_EQ(weld(m).mesh.vertex_count(), 8);
  EXPECT_EQ(weld(m, {.tolerance = 0.0f, .compare_attributes = true}).mesh.vertex_count(), 24);
}

TEST(Weld, RejectsBadTolerance) {
  EXPECT_THROW(weld(cube_soup(0), {.tolerance = -1.0f}), Error);
  EXPECT_THROW(weld(cube_soup(0), {.tolerance = std::numeric_limits<float>::infinity()}), Error);
}

}  // namespace
}  // namespace vc::mesh
