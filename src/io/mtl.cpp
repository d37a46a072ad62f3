// Wavefront MTL material libraries (Advanced Visualizer manual, appendix B2): read and write.
#include <charconv>

#include "mesh_text.hpp"
#include "vc/io/mesh_io.hpp"

namespace vc::io {

namespace {
constexpr std::string_view kOp = "read_mtl";
}  // namespace

std::vector<Material> decode_mtl(std::string_view text, std::string_view name) {
  using detail::bad_line;
  using detail::next_token;
  std::vector<Material> out;
  detail::LineReader lines(text, true);
  std::string_view line;
  while (lines.next(line)) {
    const std::size_t ln = lines.number();
    std::string_view rest = line;
    const std::string_view kw = next_token(rest);
    if (kw.empty() || kw.front() == '#') continue;
    if (kw == "newmtl") {
      out.push_back({});
      out.back().name = std::string(detail::trim(rest));
      if (out.back().name.empty()) bad_line(kOp, name, ln, "newmtl without a name");
      continue;
    }
    if (out.empty()) bad_line(kOp, name, ln, "'" + std::string(kw) + "' before any newmtl");
    Material& m = out.back();
    auto number = [&] {
      float f = 0;
      const std::string_view tok = next_token(rest);
      if (!detail::parse_float(tok, f))
        bad_line(kOp, name, ln, "'" + std::string(tok) + "' is not a finite number");
      return f;
    };
    auto colour = [&] {
      // "Ka r g b" or "Ka r" (grey); the spectral and xyz forms are not supported.
      std::string_view peek = rest;
      if (next_token(peek) == "spectral" || detail::trim(rest).starts_with("xyz"))
        bad_line(kOp, name, ln, "spectral and xyz colours are not supported");
      const float r = number();
      if (detail::trim(rest).empty()) return math::Vec3(r);
      const float g = number(), b = number();
      return math::Vec3(r, g, b);
    };
    // A map statement's options (-o u v w, -s ..., -bm 1, -clamp on ...) precede the file name.
    auto map_name = [&] {
      std::string_view r = detail::trim(rest);
      while (r.starts_with('-')) {
        next_token(r);  // the option
        for (std::string_view peek = r;;) {
          const std::string_view tok = next_token(peek);
          float f;
          if (tok.empty() || !(detail::parse_float(tok, f) || tok == "on" || tok == "off")) break;
          r = peek;
        }
        r = detail::trim(r);
      }
      if (r.empty()) bad_line(kOp, name, ln, "a map without a file name");
      return std::string(r);
    };
    if (kw == "Ka")
      m.ambient = colour();
    else if (kw == "Kd")
      m.diffuse = colour();
    else if (kw == "Ks")
      m.specular = colour();
    else if (kw == "Ke")
      m.emission = colour();
    else if (kw == "Ns")
      m.shininess = number();
    else if (kw == "d")
      m.opacity = number();
    else if (kw == "Tr")
      m.opacity = 1.0f - number();
    else if (kw == "illum") {
      const std::string_view tok = next_token(rest);
      if (!detail::parse_int(tok, m.illum))
        bad_line(kOp, name, ln, "bad illum '" + std::string(tok) + "'");
    } else if (kw == "map_Kd")
      m.diffuse_map = map_name();
    else if (kw == "map_Ka")
      m.ambient_map = map_name();
    else if (kw == "map_Ks")
      m.specular_map = map_name();
    else if (kw == "map_Bump" || kw == "map_bump" || kw == "bump")
      m.bump_map = map_name();
    // Other statements (Tf, Ni, sharpness, map_d, refl, ...) are skipped.
  }
  return out;
}

namespace {
void put(std::string& s, float f) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, f);
  s.append(buf, r.ptr);
}
void put3(std::string& s, std::string_view kw, const math::Vec3& v) {
  s += kw;
  for (int i = 0; i < 3; ++i) s += ' ', put(s, v[i]);
  s += '\n';
}
}  // namespace

std::string encode_mtl(std::span<const Material> materials) {
  std::string s = "# written by viscomp\n";
  for (const Material& m : materials) {
    s += "\nnewmtl " + m.name + "\n";
    put3(s, "Ka", m.ambient);
    put3(s, "Kd", m.diffuse);
    put3(s, "Ks", m.specular);
    put3(s, "Ke", m.emission);
    s += "Ns ", put(s, m.shininess), s += '\n';
    s += "d ", put(s, m.opacity), s += '\n';
    s += "illum " + std::to_string(m.illum) + "\n";
    if (!m.diffuse_map.empty()) s += "map_Kd " + m.diffuse_map + "\n";
    if (!m.ambient_map.empty()) s += "map_Ka " + m.ambient_map + "\n";
    if (!m.specular_map.empty()) s += "map_Ks " + m.specular_map + "\n";
    if (!m.bump_map.empty()) s += "map_Bump " + m.bump_map + "\n";
  }
  return s;
}

}  // namespace vc::io
