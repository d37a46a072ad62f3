// Wavefront OBJ writer.
#include <charconv>
#include <filesystem>

#include "mesh_text.hpp"
#include "vc/io/image_io.hpp"
#include "vc/io/mesh_io.hpp"

namespace vc::io {

std::string encode_obj(const MeshFile& file, std::string_view mtllib) {
  const mesh::PolygonMesh& m = file.mesh;
  mesh::validate(m, "write_obj");
  std::string s = "# written by viscomp\n";
  if (!mtllib.empty()) s += "mtllib " + std::string(mtllib) + "\n";
  s.reserve(s.size() + std::size_t(m.vertex_count()) * 80 + m.indices.size() * 24);
  for (Index i = 0; i < m.vertex_count(); ++i) {
    s += 'v';
    for (int c = 0; c < 3; ++c) s += ' ', detail::put_float(s, m.positions[i][c]);
    if (m.has_colours())
      for (int c = 0; c < 4; ++c) s += ' ', detail::put_float(s, m.colours[i][c]);
    s += '\n';
  }
  for (const auto& t : m.texcoords)
    s += "vt ", detail::put_float(s, t.x), s += ' ', detail::put_float(s, t.y), s += '\n';
  for (const auto& n : m.normals) {
    s += "vn";
    for (int c = 0; c < 3; ++c) s += ' ', detail::put_float(s, n[c]);
    s += '\n';
  }
  // Group starts by face index; faces outside any group are written before the first.
  std::size_t g = 0;
  std::string object, group, material;
  for (Index f = 0; f < m.face_count(); ++f) {
    while (g < file.groups.size() && file.groups[g].first_face + file.groups[g].face_count <= f)
      ++g;
    if (g < file.groups.size() && file.groups[g].first_face == f) {
      const MeshGroup& gr = file.groups[g];
      if (gr.object != object) s += "o " + gr.object + "\n", object = gr.object, group.clear();
      if (gr.group != group) s += "g " + gr.group + "\n", group = gr.group;
      if (gr.material != material) s += "usemtl " + gr.material + "\n", material = gr.material;
    }
    s += 'f';
    for (const std::uint32_t v : m.face(f)) {
      const std::string i = std::to_string(v + 1);
      s += ' ';
      s += i;
      if (m.has_texcoords() || m.has_normals()) s += '/';
      if (m.has_texcoords()) s += i;
      if (m.has_normals()) s += '/', s += i;
    }
    s += '\n';
  }
  return s;
}

void write_obj(const std::string& path, const MeshFile& file) {
  namespace fs = std::filesystem;
  std::string mtllib;
  if (!file.materials.empty() && path != "-") {
    const fs::path mtl = fs::path(path).replace_extension(".mtl");
    mtllib = mtl.filename().string();
    const std::string text = encode_mtl(file.materials);
    write_file_atomic(mtl.string(), std::as_bytes(std::span(text)));
  }
  const std::string text = encode_obj(file, mtllib);
  write_file_atomic(path, std::as_bytes(std::span(text)));
}

}  // namespace vc::io
