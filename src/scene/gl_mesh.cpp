#include "vc/scene/gl_mesh.hpp"

#include "vc/mesh/normals.hpp"

namespace vc::scene {

namespace {
constexpr float kCreaseAngleRad = 1.0471976f;  // 60°: sharper edges keep their own normals
}

GlMesh gl_mesh(const mesh::PolygonMesh& in, bool flat_normals) {
  mesh::PolygonMesh owned;
  const mesh::PolygonMesh* m = &in;
  if (flat_normals) {
    owned = mesh::with_flat_normals(in);
    m = &owned;
  } else if (!in.has_normals()) {
    owned = mesh::with_smooth_normals(in, kCreaseAngleRad);
    m = &owned;
  }
  GlMesh g;
  g.vertices.resize(m->positions.size());
  for (std::size_t i = 0; i < g.vertices.size(); ++i) {
    gl::Vertex& v = g.vertices[i];
    v.position = math::Vec4(m->positions[i], 1.f);
    if (m->has_normals()) v.normal = m->normals[i];
    if (m->has_texcoords()) v.texcoord = math::Vec4(m->texcoords[i], 0.f, 1.f);
  }
  g.face_first_index.reserve(std::size_t(m->face_count()) + 1);
  for (Index f = 0; f < m->face_count(); ++f) {
    g.face_first_index.push_back(g.indices.size());
    const auto face = m->face(f);
    for (std::size_t k = 1; k + 1 < face.size(); ++k)
      g.indices.insert(g.indices.end(), {face[0], face[k], face[k + 1]});
  }
  g.face_first_index.push_back(g.indices.size());
  return g;
}

}  // namespace vc::scene
