// Area, volume and the statistics record.
#include <gtest/gtest.h>

#include "vc/mesh/statistics.hpp"

namespace vc::mesh {
namespace {

PolygonMesh box(float a, float b, float c) {
  PolygonMesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.push_back({a * float(i & 1), b * float((i >> 1) & 1), c * float(i >> 2)});
  const std::uint32_t faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) m.add_face(f);
  return m;
}

TEST(Statistics, BoxAreaVolumeAndCounts) {
  const MeshStatistics s = statistics(box(2, 3, 4));
  EXPECT_EQ(s.vertices, 8);
  EXPECT_EQ(s.faces, 6);
  EXPECT_EQ(s.triangles, 12);
  EXPECT_EQ(s.edges, 12);
  EXPECT_EQ(s.boundary_edges, 0);
  EXPECT_EQ(s.euler_characteristic, 2);
  EXPECT_TRUE(s.closed && s.manifold && s.oriented);
  EXPECT_DOUBLE_EQ(s.area, 2 * (6 + 8 + 12));
  EXPECT_DOUBLE_EQ(s.volume, 24.0);  // positive: counter-clockwise from outside
  EXPECT_EQ(s.bounds.max, Vec3(2, 3, 4));
}

}  // namespace
}  // namespace vc::mesh
