// The Utah teapot: GLUT's placement, patch continuity, outward normals.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "shapes/teapot_data.hpp"
#include "vc/mesh/bounds.hpp"
#include "vc/mesh/normals.hpp"
#include "vc/mesh/topology.hpp"
#include "vc/mesh/weld.hpp"
#include "vc/shapes/shapes.hpp"

namespace vc::shapes {
namespace {

using math::Vec3;

TEST(Teapot, GlutPlacementAndSize) {
  // Newell's data spans z in [0, 3.15] (bottom centre to the lid's knob); GLUT lowers it by 1.5
  // and scales by size / 2, with +z turned to +y. A Bézier patch passes through its corner
  // control points, so these extremes are attained exactly.
  const PolygonMesh m = solid_teapot(2.0f, 8);
  const mesh::Aabb b = mesh::bounds(m.positions);
  EXPECT_NEAR(b.min.y, -1.5f, 1e-6f);
  EXPECT_NEAR(b.max.y, 1.65f, 1e-6f);
  // A Bézier patch lies in the convex hull of its control points and passes through its four
  // corner control points: the tessellation's box lies between those two boxes.
  mesh::Aabb hull, corners;
  for (int p = 0; p < detail::kTeapotPatchCount; ++p)
    for (int k = 0; k < 16; ++k) {
      const float* c = detail::kTeapotVertices[detail::kTeapotPatches[p][k]];
      const Vec3 placed(c[0], c[2] - 1.5f, -c[1]);  // size 2: scale 1
      hull.add(placed);
      if (k == 0 || k == 3 || k == 12 || k == 15) corners.add(placed);
    }
  for (int a = 0; a < 3; ++a) {
    EXPECT_GE(b.min[a], hull.min[a] - 1e-6f);
    EXPECT_LE(b.max[a], hull.max[a] + 1e-6f);
    EXPECT_LE(b.min[a], corners.min[a] + 1e-6f);
    EXPECT_GE(b.max[a], corners.max[a] - 1e-6f);
  }
  EXPECT_GT(b.max.x, 3.4f);   // the spout's tip towards +x
  EXPECT_LT(b.min.x, -2.9f);  // the handle towards -x
  // Symmetric about the plane z = 0 (Newell's y = 0).
  EXPECT_NEAR(b.min.z, -b.max.z, 1e-6f);
}

TEST(Teapot, CountsFromTheGrid) {
  // 32 patches of grid^2 quads; the 8 patches with a collapsed row (lid knob, bottom centre)
  // have triangles there. Unused collapsed-corner copies are dropped.
  for (const int g : {1, 4, 10}) {
    const PolygonMesh m = solid_teapot(1.0f, g);
    EXPECT_EQ(m.face_count(), 32 * g * g);
    Index triangles = 0;
    for (Index f = 0; f < m.face_count(); ++f) triangles += m.face(f).size() == 3;
    EXPECT_EQ(triangles, 8 * g);
  }
}

// The boundary curve of a patch (side 0: v = 0, 1: u = 1, 2: v = 1, 3: u = 0) as its 4
// control point indices.
std::array<int, 4> side(int patch, int s) {
  std::array<int, 4> r{};
  for (int k = 0; k < 4; ++k) {
    const int row = s == 0 ? 0 : s == 2 ? 3 : k, col = s == 1 ? 3 : s == 3 ? 0 : k;
    r[std::size_t(k)] = detail::kTeapotPatches[patch][4 * row + col];
  }
  return r;
}

TEST(Teapot, PatchesMeetWithoutGaps) {
  // Two patches sharing a boundary's four control points (in either direction) must produce
  // the same points along it: C0 continuity. Check it on the tessellation: after welding
  // within 1e-6, every shared boundary's grid points are single vertices, so the edges
  // along it have two faces.
  int shared = 0;
  for (int p = 0; p < 32; ++p)
    for (int q = p + 1; q < 32; ++q)
      for (int s = 0; s < 4; ++s)
        for (int t = 0; t < 4; ++t) {
          auto a = side(p, s), b = side(q, t);
          if (a[0] == a[3] && a[1] == a[0]) continue;  // collapsed side
          auto rb = b;
          std::reverse(rb.begin(), rb.end());
          if (a == b || a == rb) ++shared;
        }
  EXPECT_GE(shared, 40);  // rim, body, lid and bottom rings, handle and spout seams

  const int g = 6;
  const PolygonMesh w = mesh::weld(solid_teapot(1.0f, g), {.tolerance = 1e-6f}).mesh;
  const mesh::MeshTopology topo(w);
  // Every shared boundary has g edges with two faces; the open ones (rim top, lid edge,
  // handle and spout ends) are all that is left on the boundary. The body surface of revolution
  // is one manifold piece: no edge has more than two faces.
  EXPECT_TRUE(topo.non_manifold_edges().empty());
  Index interior = 0;
  for (Index e = 0; e < topo.edge_count(); ++e) interior += topo.edge_faces(e).size() == 2;
  const Index inside_patches = 32 * (2 * g * (g - 1)) - 8 * (g - 1);  // collapsed rows
  EXPECT_GE(interior, inside_patches + shared * g);
  EXPECT_TRUE(topo.is_consistently_oriented());
}

TEST(Teapot, NormalsPointOutOfTheBodyAndDownUnderTheBottom) {
  const int g = 8;
  for (int patch = 0; patch < 32; ++patch) {
    PolygonMesh m;
    detail::append_teapot_patch(m, patch, 1.0f, g);
    const auto fn = mesh::face_normals(m);
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
      ASSERT_NEAR(math::length(m.normals[i]), 1.0f, 1e-5f) << "patch " << patch;
      const Vec3 p = m.positions[i], n = m.normals[i];
      if (patch >= 4 && patch < 12) {
        EXPECT_GT(n.x * p.x + n.z * p.z, 0.0f) << "body patch " << patch;  // away from the axis
      }
      if (patch >= 28) {
        // Down, or sideways on the rounded rim where the bottom meets the body.
        EXPECT_LE(n.y, 1e-6f) << "bottom patch " << patch;
        EXPECT_GE(n.x * p.x + n.z * p.z, -1e-6f) << "bottom patch " << patch;
      }
    }
    // Faces wind counter-clockwise about the normals.
    for (Index f = 0; f < m.face_count(); ++f)
      for (const std::uint32_t v : m.face(f))
        EXPECT_GT(math::dot(fn[std::size_t(f)], m.normals[v]), 0.0f) << "patch " << patch;
  }
}

TEST(Teapot, WireIsTheGridLines) {
  const LineMesh l = wire_teapot(1.0f, 4);
  EXPECT_GT(l.segment_count(), 32 * 4 * 4);
  EXPECT_LT(l.segment_count(), 32 * 2 * 4 * 5);
}

}  // namespace
}  // namespace vc::shapes
