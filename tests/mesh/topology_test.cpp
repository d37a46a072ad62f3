// vc::mesh::MeshTopology against hand-counted small meshes.
#include <gtest/gtest.h>

#include "vc/mesh/topology.hpp"

namespace vc::mesh::topology_test {
namespace {

// A cube as 6 quads on 8 shared vertices, counter-clockwise seen from outside.
PolygonMesh cube() {
  PolygonMesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.push_back({float(i & 1), float((i >> 1) & 1), float(i >> 2)});
  const std::uint32_t faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) m.add_face(f);
  return m;
}

TEST(Topology, CubeIsAClosedOrientedManifoldWithEulerTwo) {
  const MeshTopology t(cube());
  EXPECT_EQ(t.vertex_count(), 8);
  EXPECT_EQ(t.edge_count(), 12);
  EXPECT_EQ(t.face_count(), 6);
  EXPECT_EQ(t.euler_characteristic(), 2);
  EXPECT_TRUE(t.is_manifold());
  EXPECT_TRUE(t.is_closed());
  EXPECT_TRUE(t.is_consistently_oriented());
  EXPECT_EQ(t.component_count(), 1);
  for (Index e = 0; e < t.edge_count(); ++e) EXPECT_EQ(t.edge_faces(e).size(), 2u);
  for (Index v = 0; v < 8; ++v) {
    EXPECT_EQ(t.vertex_faces(v).size(), 3u);
    EXPECT_EQ(t.vertex_edges(v).size(), 3u);
  }
}

TEST(Topology, FaceEdgesFollowTheFaceSides) {
  const PolygonMesh m = cube();
  const MeshTopology t(m);
  for (Index f = 0; f < m.face_count(); ++f) {
    const auto face = m.face(f);
    const auto fe = t.face_edges(f);
    ASSERT_EQ(fe.size(), face.size());
    for (std::size_t k = 0; k < face.size(); ++k) {
      const Edge e = t.edges()[fe[k]];
      const std::uint32_t a = face[k], b = face[(k + 1) % face.size()];
      EXPECT_EQ(e, (Edge{std::min(a, b), std::max(a, b)}));
      EXPECT_EQ(t.find_edge(b, a), Index(fe[k]));
    }
  }
  EXPECT_EQ(t.find_edge(0, 7), -1);  // a body diagonal is no edge
}

TEST(Topology, OpenBoxHasFourBoundaryEdges) {
  PolygonMesh m = cube();
  m.indices.resize(20);
  m.face_starts.pop_back();  // drop the last face
  const MeshTopology t(m);
  EXPECT_EQ(t.boundary_edges().size(), 4u);
  EXPECT_TRUE(t.is_manifold());
  EXPECT_FALSE(t.is_closed());
  EXPECT_EQ(t.euler_characteristic(), 1);  // a disk
}

TEST(Topology, FlippedFaceBreaksOrientation) {
  PolygonMesh m = cube();
  std::reverse(m.indices.begin(), m.indices.begin() + 4);
  EXPECT_FALSE(MeshTopology(m).is_consistently_oriented());
}

TEST(Topology, ThreeTrianglesOnOneEdgeAreNonManifold) {
  PolygonMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  const std::uint32_t a[] = {0, 1, 2}, b[] = {1, 0, 3}, c[] = {0, 1, 4};
  m.add_face(a);
  m.add_face(b);
  m.add_face(c);
  const MeshTopology t(m);
  EXPECT_EQ(t.non_manifold_edges().size(), 1u);
  EXPECT_FALSE(t.is_manifold());
}

TEST(Topology, TwoTrianglesTouchingAtAVertexAreNonManifoldThere) {
  PolygonMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  const std::uint32_t a[] = {0, 1, 2}, b[] = {0, 3, 4};
  m.add_face(a);
  m.add_face(b);
  const MeshTopology t(m);
  EXPECT_TRUE(t.non_manifold_edges().empty());
  EXPECT_EQ(t.non_manifold_vertices(), (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(t.component_count(), 2);
}

TEST(Topology, IsolatedVerticesDoNotCountInEuler) {
  PolygonMesh m = cube();
  m.positions.push_back({5, 5, 5});
  const MeshTopology t(m);
  EXPECT_EQ(t.isolated_vertex_count(), 1);
  EXPECT_EQ(t.euler_characteristic(), 2);
}

}  // namespace
}  // namespace vc::mesh::topology_test
