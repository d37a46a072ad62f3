// PLY, STL and OFF writers, and writing by extension.
#include <algorithm>
#include <bit>
#include <cstring>
#include <filesystem>

#include "mesh_text.hpp"
#include "vc/io/image_io.hpp"
#include "vc/io/mesh_io.hpp"
#include "vc/mesh/normals.hpp"

namespace vc::io {

namespace {

// Little-endian bytes of a value.
template <class T>
void put_le(std::vector<std::byte>& out, T v) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) std::reverse(b, b + sizeof(T));
  const auto* p = reinterpret_cast<const std::byte*>(b);
  out.insert(out.end(), p, p + sizeof(T));
}

void append(std::vector<std::byte>& out, std::string_view s) {
  const auto* p = reinterpret_cast<const std::byte*>(s.data());
  out.insert(out.end(), p, p + s.size());
}

std::uint8_t unorm8(float c) {
  return std::uint8_t(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f));
}

// A number for OFF that always has a decimal point or exponent, so that a colour of 1 is not
// read back as the integer 1 of 0..255.
void put_real(std::string& s, float f) {
  const std::size_t at = s.size();
  detail::put_float(s, f);
  if (s.find_first_of(".eEn", at) == std::string::npos) s += ".0";
}

}  // namespace

std::vector<std::byte> encode_ply(const MeshFile& file, bool ascii) {
  const mesh::PolygonMesh& m = file.mesh;
  mesh::validate(m, "write_ply");
  std::string h = "ply\nformat ";
  h += ascii ? "ascii 1.0\n" : "binary_little_endian 1.0\n";
  h += "comment written by viscomp\nelement vertex " + std::to_string(m.vertex_count()) + "\n";
  h += "property float x\nproperty float y\nproperty float z\n";
  if (m.has_normals()) h += "property float nx\nproperty float ny\nproperty float nz\n";
  if (m.has_texcoords()) h += "property float u\nproperty float v\n";
  if (m.has_colours())
    h += "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n";
  h += "element face " + std::to_string(m.face_count()) + "\n";
  h += "property list uchar uint vertex_indices\nend_header\n";
  for (Index f = 0; f < m.face_count(); ++f)
    check_arg(m.face(f).size() <= 255, "write_ply", "mesh",
              "a face has more than 255 corners (the uchar list count)");
  std::vector<std::byte> out;
  append(out, h);
  if (ascii) {
    std::string s;
    for (Index i = 0; i < m.vertex_count(); ++i) {
      auto num = [&](float f) { detail::put_float(s, f), s += ' '; };
      for (int c = 0; c < 3; ++c) num(m.positions[i][c]);
      if (m.has_normals())
        for (int c = 0; c < 3; ++c) num(m.normals[i][c]);
      if (m.has_texcoords()) num(m.texcoords[i].x), num(m.texcoords[i].y);
      if (m.has_colours())
        for (int c = 0; c < 4; ++c) s += std::to_string(unorm8(m.colours[i][c])) + ' ';
      s.back() = '\n';
    }
    for (Index f = 0; f < m.face_count(); ++f) {
      s += std::to_string(m.face(f).size());
      for (const std::uint32_t v : m.face(f)) s += ' ' + std::to_string(v);
      s += '\n';
    }
    append(out, s);
    return out;
  }
  out.reserve(out.size() + std::size_t(m.vertex_count()) * 36 + m.indices.size() * 4 +
              std::size_t(m.face_count()));
  for (Index i = 0; i < m.vertex_count(); ++i) {
    for (int c = 0; c < 3; ++c) put_le(out, m.positions[i][c]);
    if (m.has_normals())
      for (int c = 0; c < 3; ++c) put_le(out, m.normals[i][c]);
    if (m.has_texcoords()) put_le(out, m.texcoords[i].x), put_le(out, m.texcoords[i].y);
    if (m.has_colours())
      for (int c = 0; c < 4; ++c) put_le(out, unorm8(m.colours[i][c]));
  }
  for (Index f = 0; f < m.face_count(); ++f) {
    put_le(out, std::uint8_t(m.face(f).size()));
    for (const std::uint32_t v : m.face(f)) put_le(out, v);
  }
  return out;
}

std::vector<std::byte> encode_stl(const MeshFile& file) {
  const mesh::PolygonMesh& m = file.mesh;
  mesh::validate(m, "write_stl");
  std::size_t triangles = 0;
  for (Index f = 0; f < m.face_count(); ++f) triangles += m.face(f).size() - 2;
  check_arg(triangles <= 0xffffffffu, "write_stl", "mesh", "more than 2^32 - 1 triangles");
  std::vector<std::byte> out;
  std::string header = "binary STL written by viscomp";
  header.resize(80, ' ');
  append(out, header);
  put_le(out, std::uint32_t(triangles));
  out.reserve(out.size() + triangles * 50);
  for (Index f = 0; f < m.face_count(); ++f) {
    const auto face = m.face(f);
    for (std::size_t k = 1; k + 1 < face.size(); ++k) {
      const math::Vec3 p[3] = {m.positions[face[0]], m.positions[face[k]],
                               m.positions[face[k + 1]]};
      const math::Vec3 n = mesh::face_normal(p);
      for (int c = 0; c < 3; ++c) put_le(out, n[c]);
      for (const math::Vec3& v : p)
        for (int c = 0; c < 3; ++c) put_le(out, v[c]);
      put_le(out, std::uint16_t(0));
    }
  }
  return out;
}

std::string encode_off(const MeshFile& file) {
  const mesh::PolygonMesh& m = file.mesh;
  mesh::validate(m, "write_off");
  std::string s;
  if (m.has_texcoords()) s += "ST";
  if (m.has_colours()) s += "C";
  if (m.has_normals()) s += "N";
  s += "OFF\n# written by viscomp\n";
  s += std::to_string(m.vertex_count()) + " " + std::to_string(m.face_count()) + " 0\n";
  for (Index i = 0; i < m.vertex_count(); ++i) {
    auto num = [&](float f) { detail::put_float(s, f), s += ' '; };
    for (int c = 0; c < 3; ++c) num(m.positions[i][c]);
    if (m.has_normals())
      for (int c = 0; c < 3; ++c) num(m.normals[i][c]);
    if (m.has_colours())
      for (int c = 0; c < 4; ++c) put_real(s, m.colours[i][c]), s += ' ';
    if (m.has_texcoords()) num(m.texcoords[i].x), num(m.texcoords[i].y);
    s.back() = '\n';
  }
  for (Index f = 0; f < m.face_count(); ++f) {
    s += std::to_string(m.face(f).size());
    for (const std::uint32_t v : m.face(f)) s += ' ' + std::to_string(v);
    s += '\n';
  }
  return s;
}

void write_mesh(const std::string& path, const MeshFile& file) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".obj") return write_obj(path, file);
  if (ext == ".ply") return write_file_atomic(path, encode_ply(file));
  if (ext == ".stl") return write_file_atomic(path, encode_stl(file));
  if (ext == ".off") {
    const std::string text = encode_off(file);
    return write_file_atomic(path, std::as_bytes(std::span(text)));
  }
  throw Error(ErrorCode::Unsupported, "write_mesh", path,
              "unknown mesh format '" + ext + "' (use .obj, .ply, .stl or .off)");
}

}  // namespace vc::io
