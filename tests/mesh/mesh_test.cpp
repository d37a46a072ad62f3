// vc::mesh: the containers, validation, triangulation and wireframe edges.
#include <gtest/gtest.h>

#include "vc/core/error.hpp"
#include "vc/mesh/mesh.hpp"

namespace vc::mesh {
namespace {

PolygonMesh unit_square_and_triangle() {
  PolygonMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}};
  const std::uint32_t quad[] = {0, 1, 2, 3};
  const std::uint32_t tri[] = {1, 4, 2};
  m.add_face(quad);
  m.add_face(tri);
  return m;
}

TEST(Mesh, FacesAreSlicesOfTheIndexArray) {
  const PolygonMesh m = unit_square_and_triangle();
  ASSERT_EQ(m.face_count(), 2);
  EXPECT_EQ(m.face(0).size(), 4u);
  EXPECT_EQ(m.face(1)[1], 4u);
  EXPECT_EQ(m.face_starts, (std::vector<std::uint32_t>{0, 4, 7}));
}

TEST(Mesh, TriangulateMakesFansOfFMinusTwoTriangles) {
  const TriangleMesh t = triangulate(unit_square_and_triangle());
  EXPECT_EQ(t.triangle_count(), 3);
  EXPECT_EQ(t.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 1, 4, 2}));
  const PolygonMesh back = to_polygon_mesh(t);
  EXPECT_EQ(back.face_count(), 3);
  EXPECT_EQ(back.indices, t.indices);
}

TEST(Mesh, EdgesAsLinesListsEachUndirectedEdgeOnce) {
  const LineMesh l = edges_as_lines(unit_square_and_triangle());
  // Square: 4 edges; triangle adds 1-4 and 4-2 and shares 1-2 with the square's diagonal?
  // No: the square's sides are 0-1,1-2,2-3,3-0; the triangle's 1-4,4-2,2-1 shares 1-2.
  EXPECT_EQ(l.segment_count(), 6);
  EXPECT_EQ(l.indices, (std::vector<std::uint32_t>{0, 1, 0, 3, 1, 2, 1, 4, 2, 3, 2, 4}));
}

TEST(Mesh, ValidateRejectsBrokenMeshes) {
  PolygonMesh m = unit_square_and_triangle();
  m.indices[2] = 99;
  EXPECT_THROW(validate(m, "test"), Error);
  m = unit_square_and_triangle();
  m.normals.resize(2);
  EXPECT_THROW(validate(m, "test"), Error);
  m = unit_square_and_triangle();
  m.positions[0].x = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(validate(m, "test"), Error);
  m = unit_square_and_triangle();
  m.face_starts[1] = 2;  // a 2-gon
  EXPECT_THROW(validate(m, "test"), Error);
  const std::uint32_t two[] = {0, 1};
  EXPECT_THROW(m.add_face(two), Error);
  TriangleMesh t;
  t.positions = {{0, 0, 0}};
  t.indices = {0, 0};
  EXPECT_THROW(validate(t, "test"), Error);
}

TEST(Mesh, ErrorNamesTheOperation) {
  PolygonMesh m = unit_square_and_triangle();
  m.indices[0] = 7;
  try {
    triangulate(m);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("triangulate"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vc::mesh
