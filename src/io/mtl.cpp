// Wavefront MTL material libraries (Advanced Visualizer manual, appendix B2): read and write.
#include <charconv>

#include "mesh_text.hpp"
#include "vc/io/mesh_io.hpp"

namespace vc::io {

namespace {
constexpr std::string_view kOp = "read_mtl";
}  // namespace

namespace {

// Statements of the MTL appendix and its common extensions that carry nothing this reader keeps
// (transmission, refraction, reflection and PBR maps, ...): skipped without a warning.
bool known_unused(std::string_view kw) {
  static constexpr std::string_view kKnown[] = {
      "Tf",    "Ni",      "sharpness", "map_Ns", "map_Ke", "disp",    "decal",
      "refl",  "map_aat", "Pr",        "Pm",     "Ps",     "Pc",      "Pcr",
      "aniso", "anisor",  "map_Pr",    "map_Pm", "map_Ps", "map_refl"};
  for (std::string_view k : kKnown)
    if (kw == k) return true;
  return false;
}

// Collects one warning per unknown keyword: its first line and how often it came.
class UnknownStatements {
 public:
  void add(std::string_view kw, std::size_t line) {
    for (Entry& e : entries_)
      if (e.keyword == kw) {
        ++e.count;
        return;
      }
    entries_.push_back({std::string(kw), line, 1});
  }
  void report(std::string_view name, std::vector<std::string>* warnings) const {
    for (const Entry& e : entries_)
      detail::warn_line(warnings, kOp, name, e.line,
                        "unknown statement '" + e.keyword + "' ignored" +
                            (e.count > 1 ? " (" + std::to_string(e.count) + " lines)" : ""));
  }

 private:
  struct Entry {
    std::string keyword;
    std::size_t line, count;
  };
  std::vector<Entry> entries_;
};

}  // namespace

std::vector<Material> decode_mtl(std::string_view text, std::string_view name,
                                 std::vector<std::string>* warnings) {
  using detail::bad_line;
  using detail::next_token;
  std::vector<Material> out;
  UnknownStatements unknown;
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
      // Exporters write it for a material without a name; `usemtl` with no name selects it.
      if (out.back().name.empty())
        detail::warn_line(warnings, kOp, name, ln, "newmtl without a name (kept as '')");
      continue;
    }
    if (out.empty()) bad_line(kOp, name, ln, "'" + std::string(kw) + "' before any newmtl");
    Material& m = out.back();
    auto number_token = [&](std::string_view tok) {
      float f = 0;
      if (!detail::parse_float(tok, f))
        bad_line(kOp, name, ln, "'" + std::string(tok) + "' is not a finite number");
      return f;
    };
    auto number = [&] { return number_token(next_token(rest)); };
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
    // A map statement: options (appendix B2) and then the file name, which may hold spaces.
    auto texture_map = [&] {
      TextureMap map;
      std::string_view r = detail::trim(rest);
      auto on_off = [&](std::string_view opt) {
        const std::string_view v = next_token(r);
        if (v != "on" && v != "off")
          bad_line(kOp, name, ln,
                   std::string(opt) + " takes on or off, not '" + std::string(v) + "'");
        return v == "on";
      };
      // -o, -s, -t take u [v [w]]: the numbers that follow.
      auto uvw = [&](std::string_view opt, math::Vec3 fill) {
        int n = 0;
        for (std::string_view peek = r; n < 3; ++n) {
          const std::string_view tok = next_token(peek);
          float f;
          if (!detail::parse_float(tok, f)) break;
          fill[n] = f;
          r = peek;
        }
        if (n == 0) bad_line(kOp, name, ln, std::string(opt) + " needs 1 to 3 numbers");
        return fill;
      };
      while (r.starts_with('-')) {
        const std::string_view opt = next_token(r);
        if (opt == "-o") {
          map.offset = uvw(opt, math::Vec3(0.0f));
        } else if (opt == "-s") {
          map.scale = uvw(opt, math::Vec3(1.0f));
        } else if (opt == "-t") {
          uvw(opt, math::Vec3(0.0f));  // turbulence: not applied
        } else if (opt == "-clamp") {
          map.clamp = on_off(opt);
        } else if (opt == "-blendu" || opt == "-blendv" || opt == "-cc") {
          on_off(opt);
        } else if (opt == "-bm") {
          map.bump_multiplier = number_token(next_token(r));
        } else if (opt == "-boost" || opt == "-texres") {
          number_token(next_token(r));
        } else if (opt == "-mm") {
          number_token(next_token(r));
          number_token(next_token(r));
        } else if (opt == "-imfchan") {
          const std::string_view c = next_token(r);
          if (c.size() != 1 || std::string_view("rgbmlz").find(c[0]) == std::string_view::npos)
            bad_line(kOp, name, ln,
                     "-imfchan takes r, g, b, m, l or z, not '" + std::string(c) + "'");
          map.channel = c[0];
        } else if (opt == "-type") {
          next_token(r);  // reflection map types: not applied
        } else {
          bad_line(kOp, name, ln, "unknown map option '" + std::string(opt) + "'");
        }
        r = detail::trim(r);
      }
      if (r.empty()) bad_line(kOp, name, ln, "a map without a file name");
      map.path = std::string(r);
      return map;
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
    else if (kw == "d") {
      if (std::string_view peek = rest; next_token(peek) == "-halo") rest = peek;  // not applied
      m.opacity = number();
    } else if (kw == "Tr")
      m.opacity = 1.0f - number();
    else if (kw == "illum") {
      const std::string_view tok = next_token(rest);
      if (!detail::parse_int(tok, m.illum))
        bad_line(kOp, name, ln, "bad illum '" + std::string(tok) + "'");
    } else if (kw == "map_Kd")
      m.diffuse_map = texture_map();
    else if (kw == "map_Ka")
      m.ambient_map = texture_map();
    else if (kw == "map_Ks")
      m.specular_map = texture_map();
    else if (kw == "map_d")
      m.alpha_map = texture_map();
    else if (kw == "map_Bump" || kw == "map_bump" || kw == "bump")
      m.bump_map = texture_map();
    else if (kw == "norm" || kw == "map_Kn")
      m.normal_map = texture_map();
    else if (!known_unused(kw))
      unknown.add(kw, ln);
  }
  unknown.report(name, warnings);
  return out;
}

namespace {
void put3(std::string& s, std::string_view kw, const math::Vec3& v) {
  s += kw;
  for (int i = 0; i < 3; ++i) s += ' ', detail::put_float(s, v[i]);
  s += '\n';
}
void put_map(std::string& s, std::string_view kw, const TextureMap& map) {
  if (map.empty()) return;
  s += kw;
  auto vec = [&](std::string_view opt, const math::Vec3& v) {
    s += ' ', s += opt;
    for (int i = 0; i < 3; ++i) s += ' ', detail::put_float(s, v[i]);
  };
  if (map.offset != math::Vec3(0.0f)) vec("-o", map.offset);
  if (map.scale != math::Vec3(1.0f)) vec("-s", map.scale);
  if (map.clamp) s += " -clamp on";
  if (map.bump_multiplier != 1.0f) s += " -bm ", detail::put_float(s, map.bump_multiplier);
  if (map.channel != 0) s += " -imfchan ", s += map.channel;
  s += ' ', s += map.path, s += '\n';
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
    s += "Ns ", detail::put_float(s, m.shininess), s += '\n';
    s += "d ", detail::put_float(s, m.opacity), s += '\n';
    s += "illum " + std::to_string(m.illum) + "\n";
    put_map(s, "map_Kd", m.diffuse_map);
    put_map(s, "map_Ka", m.ambient_map);
    put_map(s, "map_Ks", m.specular_map);
    put_map(s, "map_d", m.alpha_map);
    put_map(s, "map_Bump", m.bump_map);
    put_map(s, "norm", m.normal_map);
  }
  return s;
}

}  // namespace vc::io
