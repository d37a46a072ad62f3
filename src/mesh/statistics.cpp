#include "vc/mesh/statistics.hpp"

#include "vc/mesh/normals.hpp"
#include "vc/mesh/topology.hpp"

namespace vc::mesh {

namespace {
math::Vec3d to_d(const Vec3& v) {
  return {double(v.x), double(v.y), double(v.z)};
}
}  // namespace

double surface_area(const PolygonMesh& mesh) {
  validate(mesh, "surface_area");
  double area = 0.0;
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const auto face = mesh.face(f);
    math::Vec3d sum{};
    for (std::size_t k = 0; k < face.size(); ++k)
      sum += math::cross(to_d(mesh.positions[face[k]]),
                         to_d(mesh.positions[face[(k + 1) % face.size()]]));
    area += 0.5 * math::length(sum);
  }
  return area;
}

double signed_volume(const PolygonMesh& mesh) {
  validate(mesh, "signed_volume");
  double volume = 0.0;
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const auto face = mesh.face(f);
    const math::Vec3d a = to_d(mesh.positions[face[0]]);
    for (std::size_t k = 1; k + 1 < face.size(); ++k)
      volume += math::dot(
          a, math::cross(to_d(mesh.positions[face[k]]), to_d(mesh.positions[face[k + 1]])));
  }
  return volume / 6.0;
}

MeshStatistics statistics(const PolygonMesh& mesh) {
  validate(mesh, "statistics");
  MeshStatistics s;
  const MeshTopology topo(mesh);
  s.vertices = mesh.vertex_count();
  s.faces = mesh.face_count();
  s.triangles = Index(mesh.indices.size()) - 2 * s.faces;
  s.edges = topo.edge_count();
  s.boundary_edges = Index(topo.boundary_edges().size());
  s.non_manifold_edges = Index(topo.non_manifold_edges().size());
  s.non_manifold_vertices = Index(topo.non_manifold_vertices().size());
  s.isolated_vertices = topo.isolated_vertex_count();
  s.components = topo.component_count();
  s.euler_characteristic = topo.euler_characteristic();
  s.manifold = s.non_manifold_edges == 0 && s.non_manifold_vertices == 0;
  s.closed = s.manifold && s.boundary_edges == 0;
  s.oriented = topo.is_consistently_oriented();
  s.area = surface_area(mesh);
  s.volume = signed_volume(mesh);
  s.bounds = bounds(mesh.positions);
  return s;
}

}  // namespace vc::mesh
