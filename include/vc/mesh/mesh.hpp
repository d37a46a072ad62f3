#pragma once
// Indexed meshes: one array per vertex attribute and faces that index them.
//
// Layout: vertex i has positions[i] and, when the attribute is present, normals[i],
// texcoords[i], colours[i]; an attribute is either empty or exactly as long as positions.
// A TriangleMesh holds triangles (indices[3t], indices[3t+1], indices[3t+2]), counter-clockwise
// seen from the front (OpenGL's default front face). A PolygonMesh holds faces of any size >= 3:
// face f is indices[face_starts[f] .. face_starts[f+1]), so face_starts has face_count() + 1
// entries and starts with 0. A LineMesh (GLUT's wire shapes) holds segments as index pairs.
// Indices are 32-bit, so a mesh holds at most 2^32 - 1 vertices.

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "vc/core/pixel.hpp"
#include "vc/math/vec.hpp"

namespace vc::mesh {

using math::Vec2;
using math::Vec3;
using math::Vec4;

// The per-vertex attributes shared by every mesh type.
struct VertexAttributes {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;    // unit length when present
  std::vector<Vec2> texcoords;  // (s, t), usually in [0, 1]
  std::vector<Vec4> colours;    // RGBA in [0, 1]

  Index vertex_count() const { return Index(positions.size()); }
  bool has_normals() const { return !normals.empty(); }
  bool has_texcoords() const { return !texcoords.empty(); }
  bool has_colours() const { return !colours.empty(); }
  // Appends vertex i of `from` (which has the same attributes present) and returns its index.
  std::uint32_t append_vertex_from(const VertexAttributes& from, Index i);
};

struct TriangleMesh : VertexAttributes {
  std::vector<std::uint32_t> indices;  // 3 per triangle

  Index triangle_count() const { return Index(indices.size() / 3); }
  std::span<const std::uint32_t, 3> triangle(Index t) const {
    return std::span<const std::uint32_t, 3>(indices.data() + 3 * t, 3);
  }
};

struct PolygonMesh : VertexAttributes {
  std::vector<std::uint32_t> indices;
  std::vector<std::uint32_t> face_starts{0};  // face_count() + 1 offsets into indices

  Index face_count() const { return Index(face_starts.size()) - 1; }
  std::span<const std::uint32_t> face(Index f) const {
    return {indices.data() + face_starts[f], indices.data() + face_starts[f + 1]};
  }
  // Appends a face of the given vertex indices (at least 3).
  void add_face(std::span<const std::uint32_t> vertices);
};

struct LineMesh {
  std::vector<Vec3> positions;
  std::vector<std::uint32_t> indices;  // 2 per segment

  Index segment_count() const { return Index(indices.size() / 2); }
};

// Checks the invariants above (attribute sizes, index ranges, face sizes >= 3, offsets
// increasing, finite positions); throws vc::Error(InvalidArgument) naming `op` otherwise.
void validate(const TriangleMesh& mesh, std::string_view op);
void validate(const PolygonMesh& mesh, std::string_view op);
void validate(const LineMesh& mesh, std::string_view op);

// A polygon mesh with every face split into a fan of triangles around its first vertex
// (f - 2 triangles for an f-gon). Exact for convex faces, which is what OBJ and PLY files
// hold in practice; concave faces need vc::glu's tessellator. Vertices are shared unchanged.
TriangleMesh triangulate(const PolygonMesh& mesh);
// The same triangles as a polygon mesh of 3-gons.
PolygonMesh to_polygon_mesh(const TriangleMesh& mesh);

// The unique undirected edges of the triangles as a line mesh (a wireframe), each edge once,
// sorted by (min index, max index).
LineMesh edges_as_lines(const PolygonMesh& mesh);

}  // namespace vc::mesh
