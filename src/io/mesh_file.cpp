// What every mesh reader shares: normals, triangulation, dispatch by extension.
#include <algorithm>
#include <filesystem>

#include "vc/io/mesh_io.hpp"
#include "vc/mesh/normals.hpp"

namespace vc::io {

void finish_mesh(MeshFile& file, const MeshReadOptions& options) {
  mesh::PolygonMesh& m = file.mesh;
  if (!m.has_normals() && options.compute_missing_normals && m.face_count() > 0) {
    m = mesh::with_smooth_normals(m, options.crease_angle_rad);
    file.normals_computed = true;
  }
  if (file.groups.empty() && m.face_count() > 0)
    file.groups.push_back({{}, {}, {}, 0, m.face_count()});
  if (!options.triangulate) return;
  // Face f becomes size(f) - 2 triangles: map the groups' face ranges through prefix sums.
  std::vector<Index> first_triangle(std::size_t(m.face_count()) + 1, 0);
  for (Index f = 0; f < m.face_count(); ++f)
    first_triangle[std::size_t(f) + 1] =
        first_triangle[std::size_t(f)] + Index(m.face(f).size()) - 2;
  for (MeshGroup& g : file.groups) {
    const Index end = first_triangle[std::size_t(g.first_face + g.face_count)];
    g.first_face = first_triangle[std::size_t(g.first_face)];
    g.face_count = end - g.first_face;
  }
  m = mesh::to_polygon_mesh(mesh::triangulate(m));
}

MeshFile read_mesh(const std::string& path, const MeshReadOptions& options) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".obj") return read_obj(path, options);
  if (ext == ".ply") return read_ply(path, options);
  if (ext == ".stl") return read_stl(path, options);
  if (ext == ".off") return read_off(path, options);
  throw Error(ErrorCode::Unsupported, "read_mesh", path,
              "unknown mesh format '" + ext + "' (use .obj, .ply, .stl or .off)");
}

}  // namespace vc::io
