// STL reader (3D Systems 1989, "StereoLithography Interface Specification"): ASCII and binary.
#include <algorithm>
#include <bit>
#include <cstring>

#include "mesh_text.hpp"
#include "vc/io/image_io.hpp"
#include "vc/io/mesh_io.hpp"
#include "vc/mesh/weld.hpp"

namespace vc::io {

namespace {

constexpr std::string_view kOp = "read_stl";

float le_float(const std::byte* p) {
  std::uint32_t u = 0;
  for (int i = 3; i >= 0; --i) u = (u << 8) | std::uint32_t(p[i]);
  return std::bit_cast<float>(u);
}

void add_triangle(mesh::PolygonMesh& soup, const math::Vec3 (&v)[3]) {
  const auto base = std::uint32_t(soup.positions.size());
  for (const auto& p : v) soup.positions.push_back(p);
  const std::uint32_t tri[3] = {base, base + 1, base + 2};
  soup.add_face(tri);
}

void decode_binary(std::span<const std::byte> data, std::string_view name,
                   mesh::PolygonMesh& soup) {
  const std::uint32_t n = std::uint32_t(data[80]) | std::uint32_t(data[81]) << 8 |
                          std::uint32_t(data[82]) << 16 | std::uint32_t(data[83]) << 24;
  if ((data.size() - 84) / 50 < n)
    throw Error(ErrorCode::BadFormat, kOp, name,
                "binary STL claims " + std::to_string(n) + " triangles but holds " +
                    std::to_string((data.size() - 84) / 50));
  soup.positions.reserve(std::size_t(n) * 3);
  for (std::uint32_t t = 0; t < n; ++t) {
    const std::byte* rec = data.data() + 84 + std::size_t(t) * 50;
    math::Vec3 v[3];
    for (int k = 0; k < 3; ++k) {
      const std::byte* p = rec + 12 + 12 * k;  // after the facet normal
      v[k] = {le_float(p), le_float(p + 4), le_float(p + 8)};
      if (!math::all_finite(v[k]))
        throw Error(ErrorCode::BadFormat, kOp,
                    std::string(name) + ":byte " + std::to_string(p - data.data()),
                    "a vertex is not finite");
    }
    add_triangle(soup, v);
  }
}

void decode_ascii(std::string_view text, std::string_view name, mesh::PolygonMesh& soup) {
  using detail::bad_line;
  using detail::next_token;
  detail::LineReader lines(text, false);
  std::string_view line;
  math::Vec3 v[3];
  int in_loop = -1;  // vertices seen in the current loop, -1 outside
  bool ended = false;
  std::size_t ln = 0;
  while (lines.next(line)) {
    ln = lines.number();
    std::string_view rest = line;
    const std::string_view kw = next_token(rest);
    if (kw.empty() || kw == "solid" || kw == "facet" || kw == "endfacet") continue;
    if (kw == "endsolid") {
      ended = true;
      break;
    }
    if (kw == "outer") {
      if (in_loop >= 0) bad_line(kOp, name, ln, "'outer loop' inside a loop");
      in_loop = 0;
    } else if (kw == "vertex") {
      if (in_loop < 0 || in_loop >= 3) bad_line(kOp, name, ln, "a vertex outside a loop of 3");
      float f[3];
      for (float& x : f) {
        const std::string_view tok = next_token(rest);
        if (!detail::parse_float(tok, x))
          bad_line(kOp, name, ln, "'" + std::string(tok) + "' is not a finite number");
      }
      v[in_loop++] = {f[0], f[1], f[2]};
    } else if (kw == "endloop") {
      if (in_loop != 3) bad_line(kOp, name, ln, "a facet needs exactly 3 vertices");
      add_triangle(soup, v);
      in_loop = -1;
    } else {
      bad_line(kOp, name, ln, "unexpected '" + std::string(kw) + "'");
    }
  }
  if (!ended) bad_line(kOp, name, ln, "file ends before 'endsolid'");
}

}  // namespace

MeshFile decode_stl(std::span<const std::byte> data, std::string_view name,
                    const MeshReadOptions& options) {
  check_arg(data.size() <= options.limit_bytes, kOp, "data", "larger than options.limit_bytes");
  mesh::PolygonMesh soup;
  // Binary files may also start with "solid": the size formula decides first; otherwise a
  // file is ASCII when "solid" is followed on the next line by "facet" or "endsolid".
  const bool binary_size =
      data.size() >= 84 && (data.size() - 84) % 50 == 0 &&
      (data.size() - 84) / 50 == (std::uint32_t(data[80]) | std::uint32_t(data[81]) << 8 |
                                  std::uint32_t(data[82]) << 16 | std::uint32_t(data[83]) << 24);
  const std::string_view text(reinterpret_cast<const char*>(data.data()), data.size());
  bool ascii = false;
  if (!binary_size &&
      detail::trim(text.substr(0, std::min<std::size_t>(text.size(), 80))).starts_with("solid")) {
    const std::size_t nl = text.find('\n');
    const std::string_view second =
        nl == std::string_view::npos ? std::string_view{} : detail::trim(text.substr(nl + 1, 64));
    ascii = second.starts_with("facet") || second.starts_with("endsolid");
  }
  if (ascii) {
    decode_ascii(text, name, soup);
  } else {
    if (data.size() < 84)
      throw Error(ErrorCode::BadFormat, kOp, name, "too short for a binary STL header");
    decode_binary(data, name, soup);
  }
  MeshFile out;
  out.mesh = mesh::weld(soup).mesh;  // STL repeats shared vertices: join equal positions
  finish_mesh(out, options);
  return out;
}

MeshFile read_stl(const std::string& path, const MeshReadOptions& options) {
  const std::vector<std::byte> bytes = read_file(path, options.limit_bytes);
  return decode_stl(bytes, path, options);
}

}  // namespace vc::io
