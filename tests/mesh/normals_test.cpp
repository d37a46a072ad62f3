// Face normals (the course's two-edge cross product) and angle-weighted smooth normals.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "vc/core/error.hpp"
#include "vc/mesh/normals.hpp"
#include "vc/mesh/topology.hpp"

namespace vc::mesh {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

TEST(FaceNormal, CounterClockwiseTriangleFacesTheViewer) {
  const Vec3 tri[] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_EQ(face_normal(tri), Vec3(0, 0, 1));
  const Vec3 cw[] = {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}};
  EXPECT_EQ(face_normal(cw), Vec3(0, 0, -1));
}

TEST(FaceNormal, IsTheNormalisedCrossOfTwoEdgesFromTheSharedVertex) {
  const Vec3 tri[] = {{1, 2, 3}, {4, -1, 2}, {0, 5, -2}};
  // Definition spelled out: V = tri[1], edges V->tri[2] and V->tri[0].
  const Vec3 c = math::cross(tri[2] - tri[1], tri[0] - tri[1]);
  const Vec3 n = face_normal(tri);
  EXPECT_FLOAT_EQ(n.x, c.x / math::length(c));
  EXPECT_FLOAT_EQ(n.y, c.y / math::length(c));
  EXPECT_FLOAT_EQ(n.z, c.z / math::length(c));
}

TEST(FaceNormal, ConcavePolygonAndCollinearStartKeepTheAreaSide) {
  // An arrow pointing +x, counter-clockwise seen from +z, with a reflex vertex at (1, 0.5)
  // and three collinear vertices at the start.
  const Vec3 arrow[] = {{0, 0, 0}, {1, 0, 0},    {2, 0, 0}, {3, 1, 0},
                        {2, 2, 0}, {1, 0.5f, 0}, {0, 2, 0}};
  EXPECT_EQ(face_normal(arrow), Vec3(0, 0, 1));
  const Vec3 line[] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  EXPECT_EQ(face_normal(line), Vec3(0, 0, 0));
}

TEST(FaceNormal, NewellVectorIsTwiceTheArea) {
  const Vec3 square[] = {{0, 0, 0}, {2, 0, 0}, {2, 3, 0}, {0, 3, 0}};
  EXPECT_EQ(newell_area_vector(square), Vec3(0, 0, 12));
}

// A unit cube on 8 shared vertices (counter-clockwise from outside).
PolygonMesh cube() {
  PolygonMesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.push_back({float(i & 1), float((i >> 1) & 1), float(i >> 2)});
  const std::uint32_t faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) m.add_face(f);
  return m;
}

TEST(SmoothNormals, CubeFullySmoothPointsAlongTheDiagonals) {
  const PolygonMesh s = with_smooth_normals(cube(), kPi);
  ASSERT_EQ(s.vertex_count(), 8);  // nothing split
  for (Index v = 0; v < 8; ++v) {
    const Vec3 d = math::normalize(s.positions[v] - Vec3(0.5f));
    EXPECT_NEAR(math::dot(s.normals[v], d), 1.0f, 1e-6f);
  }
}

TEST(SmoothNormals, CubeWithCreaseBelowNinetyDegreesIsFlat) {
  const PolygonMesh s = with_smooth_normals(cube(), 80.0f * kPi / 180.0f);
  EXPECT_EQ(s.vertex_count(), 24);  // each corner of each face its own vertex
  const auto fn = face_normals(cube());
  for (Index f = 0; f < s.face_count(); ++f)
    for (const std::uint32_t v : s.face(f)) EXPECT_EQ(s.normals[v], fn[std::size_t(f)]);
}

TEST(SmoothNormals, AreAngleWeighted) {
  // Vertex 0 is shared by a right-angled triangle in z = 0 (angle pi/2 at vertex 0) and a
  // thin one in x = 0 (angle atan(0.1) at vertex 0). The normal at 0 is the angle-weighted mean.
  PolygonMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 1, 0.1f}};
  const std::uint32_t a[] = {0, 1, 2}, b[] = {0, 2, 3};
  m.add_face(a);
  m.add_face(b);
  const PolygonMesh s = with_smooth_normals(m, kPi);
  const float wa = kPi / 2, wb = std::atan(0.1f);
  const Vec3 expect = math::normalize(Vec3(0, 0, 1) * wa + Vec3(1, 0, 0) * wb);
  const Vec3 got = s.normals[s.indices[0]];
  EXPECT_NEAR(got.x, expect.x, 1e-6f);
  EXPECT_NEAR(got.z, expect.z, 1e-6f);
}

TEST(SmoothNormals, RejectsBadCreaseAngle) {
  EXPECT_THROW(with_smooth_normals(cube(), -1.0f), Error);
  EXPECT_THROW(with_smooth_normals(cube(), 4.0f), Error);
}

TEST(FlatNormals, OneVertexPerCorner) {
  const PolygonMesh f = with_flat_normals(cube());
  EXPECT_EQ(f.vertex_count(), 24);
  EXPECT_EQ(f.normals[0], Vec3(0, 0, -1));
}

}  // namespace
}  // namespace vc::mesh
