#pragma once
// A mesh as vc::gl draws it: one vertex array and triangle indices.

#include <cstdint>
#include <vector>

#include "vc/gl/vertex.hpp"
#include "vc/mesh/mesh.hpp"

namespace vc::scene {

struct GlMesh {
  std::vector<gl::Vertex> vertices;
  std::vector<std::uint32_t> indices;  // triangles
  // face_first_index[f] is where face f's triangles start in `indices` (one more entry at the
  // end), so that a run of faces maps to a run of indices.
  std::vector<std::size_t> face_first_index;
  Index triangle_count() const { return Index(indices.size() / 3); }
};

// Polygons split into fans; flat_normals gives each face its own vertices with the face
// normal (GL_FLAT lights one normal per face), otherwise the mesh's normals or, when it has
// none, smooth ones (angle-weighted, creased at 60°).
GlMesh gl_mesh(const mesh::PolygonMesh& mesh, bool flat_normals);

}  // namespace vc::scene
