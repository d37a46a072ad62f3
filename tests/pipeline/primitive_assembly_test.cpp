// Primitive assembly: every topology, provoking vertices, primitive restart.

#include <gtest/gtest.h>

#include "vc/core/error.hpp"
#include "vc/pipeline/primitive_assembly.hpp"

namespace vc::pipeline {
namespace {

std::vector<std::uint32_t> run(Topology t, std::vector<std::uint32_t> idx,
                               std::optional<std::uint32_t> restart = std::nullopt) {
  return assemble_primitives(t, idx, restart, 100, "test").indices;
}

TEST(PrimitiveAssembly, Topologies) {
  using V = std::vector<std::uint32_t>;
  EXPECT_EQ(run(Topology::Points, {4, 5}), (V{4, 5}));
  EXPECT_EQ(run(Topology::Lines, {0, 1, 2, 3, 4}), (V{0, 1, 2, 3}));
  EXPECT_EQ(run(Topology::LineStrip, {0, 1, 2}), (V{0, 1, 1, 2}));
  EXPECT_EQ(run(Topology::LineLoop, {0, 1, 2}), (V{0, 1, 1, 2, 2, 0}));
  EXPECT_EQ(run(Topology::Triangles, {0, 1, 2, 3, 4}), (V{0, 1, 2, 2}));
  // Strip: odd triangles swap their first two vertices; the provoking vertex is the last.
  EXPECT_EQ(run(Topology::TriangleStrip, {0, 1, 2, 3}), (V{0, 1, 2, 2, 2, 1, 3, 3}));
  EXPECT_EQ(run(Topology::TriangleFan, {0, 1, 2, 3}), (V{0, 1, 2, 2, 0, 2, 3, 3}));
  EXPECT_EQ(run(Topology::Quads, {0, 1, 2, 3}), (V{0, 1, 3, 3, 1, 2, 3, 3}));
  EXPECT_EQ(run(Topology::QuadStrip, {0, 1, 2, 3}), (V{0, 1, 2, 3, 1, 3, 2, 3}));
  // Polygon: a fan, flat shading from the first vertex.
  EXPECT_EQ(run(Topology::Polygon, {0, 1, 2, 3}), (V{0, 1, 2, 0, 0, 2, 3, 0}));
}

TEST(PrimitiveAssembly, RestartSplitsStrips) {
  using V = std::vector<std::uint32_t>;
  EXPECT_EQ(run(Topology::TriangleStrip, {0, 1, 2, 99, 3, 4, 5}, 99u), (V{0, 1, 2, 2, 3, 4, 5, 5}));
  EXPECT_EQ(run(Topology::LineStrip, {0, 1, 99, 2, 3}, 99u), (V{0, 1, 2, 3}));
}

TEST(PrimitiveAssembly, EdgeFlagsMarkPolygonBoundaries) {
  const auto a = assemble_primitives(Topology::Polygon, std::vector<std::uint32_t>{0, 1, 2, 3, 4},
                                     std::nullopt, 5, "test");
  ASSERT_EQ(a.edge_flags.size(), 3u);
  EXPECT_EQ(a.edge_flags[0], 1 | 2);  // v0-v1, v1-v2
  EXPECT_EQ(a.edge_flags[1], 2);      // v2-v3 only
  EXPECT_EQ(a.edge_flags[2], 2 | 4);  // v3-v4, v4-v0
}

TEST(PrimitiveAssembly, OutOfRangeIndexThrows) {
  EXPECT_THROW(assemble_primitives(Topology::Triangles, std::vector<std::uint32_t>{0, 1, 5},
                                   std::nullopt, 5, "test"),
               Error);
  EXPECT_NO_THROW(assemble_primitives(Topology::Triangles, std::vector<std::uint32_t>{0, 1, 7}, 7u,
                                      5, "test"));  // the restart value is not an index
}

}  // namespace
}  // namespace vc::pipeline
