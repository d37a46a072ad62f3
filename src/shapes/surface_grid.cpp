#include "surface_grid.hpp"

#include "vc/mesh/weld.hpp"

namespace vc::shapes::detail {

mesh::LineMesh wire_of(const mesh::PolygonMesh& solid) {
  return mesh::edges_as_lines(mesh::weld(solid).mesh);
}

void compact_vertices(mesh::PolygonMesh& m) {
  std::vector<std::uint32_t> remap(m.positions.size(), UINT32_MAX);
  mesh::PolygonMesh out;
  out.face_starts = m.face_starts;
  out.indices.reserve(m.indices.size());
  for (const std::uint32_t v : m.indices) {
    if (remap[v] == UINT32_MAX) remap[v] = out.append_vertex_from(m, v);
    out.indices.push_back(remap[v]);
  }
  m = std::move(out);
}

}  // namespace vc::shapes::detail
