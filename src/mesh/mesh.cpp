#include "vc/mesh/mesh.hpp"

#include <algorithm>
#include <limits>
#include <string>
#include <utility>

#include "vc/core/error.hpp"

namespace vc::mesh {

std::uint32_t VertexAttributes::append_vertex_from(const VertexAttributes& from, Index i) {
  check_arg(positions.size() < std::numeric_limits<std::uint32_t>::max(), "mesh", "vertices",
            "more than 2^32 - 1 vertices");
  const auto index = std::uint32_t(positions.size());
  positions.push_back(from.positions[i]);
  if (from.has_normals()) normals.push_back(from.normals[i]);
  if (from.has_texcoords()) texcoords.push_back(from.texcoords[i]);
  if (from.has_colours()) colours.push_back(from.colours[i]);
  return index;
}

void PolygonMesh::add_face(std::span<const std::uint32_t> vertices) {
  check_arg(vertices.size() >= 3, "mesh", "face", "a face needs at least 3 vertices");
  indices.insert(indices.end(), vertices.begin(), vertices.end());
  face_starts.push_back(std::uint32_t(indices.size()));
}

namespace {

void validate_attributes(const VertexAttributes& m, std::string_view op) {
  const auto n = m.positions.size();
  check_arg(n <= std::numeric_limits<std::uint32_t>::max(), op, "mesh", "too many vertices");
  check_arg(m.normals.empty() || m.normals.size() == n, op, "mesh.normals",
            "must be empty or one per position");
  check_arg(m.texcoords.empty() || m.texcoords.size() == n, op, "mesh.texcoords",
            "must be empty or one per position");
  check_arg(m.colours.empty() || m.colours.size() == n, op, "mesh.colours",
            "must be empty or one per position");
  for (const Vec3& p : m.positions)
    check_arg(math::all_finite(p), op, "mesh.positions", "a position is not finite");
}

void validate_indices(std::span<const std::uint32_t> indices, std::size_t n, std::string_view op) {
  for (const std::uint32_t i : indices)
    check_arg(i < n, op, "mesh.indices", "an index is out of range");
}

}  // namespace

void validate(const TriangleMesh& mesh, std::string_view op) {
  validate_attributes(mesh, op);
  check_arg(mesh.indices.size() % 3 == 0, op, "mesh.indices", "size must be a multiple of 3");
  validate_indices(mesh.indices, mesh.positions.size(), op);
}

void validate(const PolygonMesh& mesh, std::string_view op) {
  validate_attributes(mesh, op);
  check_arg(!mesh.face_starts.empty() && mesh.face_starts.front() == 0, op, "mesh.face_starts",
            "must start with 0");
  check_arg(mesh.face_starts.back() == mesh.indices.size(), op, "mesh.face_starts",
            "must end with indices.size()");
  for (std::size_t f = 0; f + 1 < mesh.face_starts.size(); ++f)
    check_arg(mesh.face_starts[f + 1] >= mesh.face_starts[f] + 3, op, "mesh.face_starts",
              "every face needs at least 3 vertices, in increasing offsets");
  validate_indices(mesh.indices, mesh.positions.size(), op);
}

void validate(const LineMesh& mesh, std::string_view op) {
  check_arg(mesh.indices.size() % 2 == 0, op, "mesh.indices", "size must be a multiple of 2");
  for (const Vec3& p : mesh.positions)
    check_arg(math::all_finite(p), op, "mesh.positions", "a position is not finite");
  validate_indices(mesh.indices, mesh.positions.size(), op);
}

TriangleMesh triangulate(const PolygonMesh& mesh) {
  validate(mesh, "triangulate");
  TriangleMesh out;
  static_cast<VertexAttributes&>(out) = static_cast<const VertexAttributes&>(mesh);
  out.indices.reserve(3 * (mesh.indices.size() - 2 * std::size_t(mesh.face_count())));
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const auto face = mesh.face(f);
    for (std::size_t k = 1; k + 1 < face.size(); ++k) {
      out.indices.push_back(face[0]);
      out.indices.push_back(face[k]);
      out.indices.push_back(face[k + 1]);
    }
  }
  return out;
}

PolygonMesh to_polygon_mesh(const TriangleMesh& mesh) {
  validate(mesh, "to_polygon_mesh");
  PolygonMesh out;
  static_cast<VertexAttributes&>(out) = static_cast<const VertexAttributes&>(mesh);
  out.indices = mesh.indices;
  out.face_starts.resize(std::size_t(mesh.triangle_count()) + 1);
  for (std::size_t f = 0; f < out.face_starts.size(); ++f)
    out.face_starts[f] = std::uint32_t(3 * f);
  return out;
}

LineMesh edges_as_lines(const PolygonMesh& mesh) {
  validate(mesh, "edges_as_lines");
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  edges.reserve(mesh.indices.size());
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const auto face = mesh.face(f);
    for (std::size_t k = 0; k < face.size(); ++k) {
      const std::uint32_t a = face[k], b = face[(k + 1) % face.size()];
      if (a != b) edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  LineMesh out;
  out.positions = mesh.positions;
  out.indices.reserve(2 * edges.size());
  for (const auto& [a, b] : edges) {
    out.indices.push_back(a);
    out.indices.push_back(b);
  }
  return out;
}

}  // namespace vc::mesh
