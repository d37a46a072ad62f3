// Wavefront OBJ reader (Wavefront Technologies, "Advanced Visualizer" manual, appendix B1).
#include <bit>
#include <filesystem>
#include <limits>
#include <map>
#include <numbers>
#include <tuple>
#include <unordered_map>

#include "mesh_text.hpp"
#include "vc/io/image_io.hpp"
#include "vc/io/mesh_io.hpp"
#include "vc/mesh/normals.hpp"

namespace vc::io {

namespace {

using detail::bad_line;
using detail::next_token;
using math::Vec2;
using math::Vec3;
using math::Vec4;

constexpr std::string_view kOp = "read_obj";

// One corner of a face: indices into the file's v, vt, vn lists (-1: absent).
struct Corner {
  std::int64_t v, vt, vn;
};

// Resolves an OBJ index: 1-based, or negative counting back from the last defined element.
std::int64_t resolve(std::string_view tok, std::size_t count, std::string_view what,
                     std::string_view name, std::size_t line) {
  std::int64_t i = 0;
  if (!detail::parse_int(tok, i))
    bad_line(kOp, name, line, "bad " + std::string(what) + " index '" + std::string(tok) + "'");
  if (i == 0) bad_line(kOp, name, line, std::string(what) + " index 0 (OBJ indices start at 1)");
  const std::int64_t n = std::int64_t(count);
  const std::int64_t r = i > 0 ? i - 1 : n + i;
  if (r < 0 || r >= n)
    bad_line(kOp, name, line,
             std::string(what) + " index " + std::string(tok) + " is out of range (" +
                 std::to_string(n) + " defined so far)");
  return r;
}

struct Parsed {
  std::vector<Vec3> v;
  std::vector<Vec4> colour;  // per v; only kept if some v had one
  bool any_colour = false;
  std::vector<Vec2> vt;
  std::vector<Vec3> vn;
  std::vector<Corner> corners;
  std::vector<std::uint32_t> face_starts{0};
  std::vector<MeshGroup> groups;
  std::vector<std::string> mtllibs;
  std::vector<std::size_t> mtllib_lines;
};

void parse(std::string_view text, std::string_view name, Parsed& p) {
  detail::LineReader lines(text, true);
  std::string_view line;
  MeshGroup current;
  auto start_group = [&](auto&& change) {
    current.face_count = Index(p.face_starts.size()) - 1 - current.first_face;
    if (current.face_count > 0) p.groups.push_back(current);
    change();
    current.first_face = Index(p.face_starts.size()) - 1;
  };
  std::vector<Corner> face;
  while (lines.next(line)) {
    const std::size_t ln = lines.number();
    // A '#' at the start of a token begins a comment.
    for (std::size_t i = 0; i < line.size(); ++i)
      if (line[i] == '#' && (i == 0 || detail::is_space(line[i - 1]))) {
        line = line.substr(0, i);
        break;
      }
    std::string_view rest = line;
    const std::string_view kw = next_token(rest);
    if (kw.empty()) continue;
    auto floats = [&](float* out, int min, int max) {
      int n = 0;
      for (std::string_view tok; !(tok = next_token(rest)).empty(); ++n) {
        if (n == max) bad_line(kOp, name, ln, "too many numbers after '" + std::string(kw) + "'");
        if (!detail::parse_float(tok, out[n]))
          bad_line(kOp, name, ln, "'" + std::string(tok) + "' is not a finite number");
      }
      if (n < min) bad_line(kOp, name, ln, "too few numbers after '" + std::string(kw) + "'");
      return n;
    };
    if (kw == "v") {
      float f[7] = {0, 0, 0, 1, 1, 1, 1};
      const int n = floats(f, 3, 7);
      if (n == 5)
        bad_line(kOp, name, ln, "a vertex has 3, 4 (x y z w) or 6-7 (x y z r g b [a]) numbers");
      p.v.push_back({f[0], f[1], f[2]});
      // 4 numbers: a rational weight w, ignored (it is 1 for polygons); 6-7: a colour.
      if (n >= 6) {
        p.any_colour = true;
        p.colour.resize(p.v.size() - 1, Vec4(1.0f));
        p.colour.push_back({f[3], f[4], f[5], n == 7 ? f[6] : 1.0f});
      }
    } else if (kw == "vt") {
      float f[3] = {0, 0, 0};
      floats(f, 1, 3);
      p.vt.push_back({f[0], f[1]});
    } else if (kw == "vn") {
      float f[3];
      floats(f, 3, 3);
      p.vn.push_back(math::normalize(Vec3(f[0], f[1], f[2])));
    } else if (kw == "f") {
      face.clear();
      for (std::string_view tok; !(tok = next_token(rest)).empty();) {
        // v, v/vt, v//vn or v/vt/vn
        Corner c{-1, -1, -1};
        const std::size_t s1 = tok.find('/');
        c.v = resolve(tok.substr(0, s1), p.v.size(), "vertex", name, ln);
        if (s1 != std::string_view::npos) {
          const std::string_view r = tok.substr(s1 + 1);
          const std::size_t s2 = r.find('/');
          const std::string_view t = r.substr(0, s2);
          if (!t.empty()) c.vt = resolve(t, p.vt.size(), "texcoord", name, ln);
          if (s2 != std::string_view::npos) {
            const std::string_view nn = r.substr(s2 + 1);
            if (!nn.empty())
              c.vn = resolve(nn, p.vn.size(), "normal", name, ln);
            else if (t.empty())
              bad_line(kOp, name, ln, "face corner '" + std::string(tok) + "' is malformed");
          } else if (t.empty()) {
            bad_line(kOp, name, ln, "face corner '" + std::string(tok) + "' is malformed");
          }
        }
        // Consecutive repeats of a position are no polygon corner (some exporters write them).
        if (!face.empty() && face.back().v == c.v) continue;
        face.push_back(c);
      }
      while (face.size() > 1 && face.front().v == face.back().v) face.pop_back();
      if (face.size() < 3)
        bad_line(kOp, name, ln,
                 "a face needs at least 3 distinct vertices, this one has " +
                     std::to_string(face.size()));
      if (p.corners.size() + face.size() > std::numeric_limits<std::uint32_t>::max())
        bad_line(kOp, name, ln, "too many face corners");
      p.corners.insert(p.corners.end(), face.begin(), face.end());
      p.face_starts.push_back(std::uint32_t(p.corners.size()));
    } else if (kw == "o") {
      start_group([&] { current.object = std::string(detail::trim(rest)), current.group.clear(); });
    } else if (kw == "g") {
      start_group([&] { current.group = std::string(detail::trim(rest)); });
    } else if (kw == "usemtl") {
      start_group([&] { current.material = std::string(detail::trim(rest)); });
    } else if (kw == "mtllib") {
      const std::string_view names = detail::trim(rest);
      if (names.empty()) bad_line(kOp, name, ln, "mtllib without a file name");
      p.mtllibs.emplace_back(names);
      p.mtllib_lines.push_back(ln);
    }
    // Other statements (s, l, p, curves, ...) carry nothing a polygon mesh holds: skipped.
  }
  start_group([] {});
}

void load_materials(const Parsed& p, std::string_view name, const std::string& base_dir,
                    MeshFile& out) {
  namespace fs = std::filesystem;
  for (std::size_t i = 0; i < p.mtllibs.size(); ++i) {
    // mtllib may list several files, but names may contain spaces: the whole rest of the line
    // wins if such a file exists, else each word is a file.
    std::vector<std::string> files;
    const fs::path whole = fs::path(base_dir) / p.mtllibs[i];
    if (fs::exists(whole)) {
      files.push_back(p.mtllibs[i]);
    } else {
      std::string_view rest = p.mtllibs[i];
      for (std::string_view tok; !(tok = next_token(rest)).empty();) files.emplace_back(tok);
    }
    for (const std::string& f : files) {
      const fs::path path = fs::path(base_dir) / f;
      std::error_code ec;
      if (!fs::is_regular_file(path, ec))
        bad_line(kOp, name, p.mtllib_lines[i], "material library '" + f + "' not found");
      const std::vector<std::byte> bytes = read_file(path.string(), std::size_t(64) << 20);
      const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
      for (Material& m : decode_mtl(text, path.string(), &out.warnings)) {
        m.library = path.string();
        out.materials.push_back(std::move(m));
      }
    }
  }
}

}  // namespace

MeshFile decode_obj(std::string_view text, std::string_view name, const std::string& base_dir,
                    const MeshReadOptions& options) {
  Parsed p;
  parse(text, name, p);
  MeshFile out;
  out.groups = std::move(p.groups);
  out.material_libraries = p.mtllibs;
  if (options.load_materials && !base_dir.empty()) load_materials(p, name, base_dir, out);
  if (p.any_colour) p.colour.resize(p.v.size(), Vec4(1.0f));

  // Normals for corners without one: smooth over the faces sharing the file's positions
  // (not the split vertices), so texture seams do not show as creases.
  bool need_normals = false;
  for (const Corner& c : p.corners) need_normals = need_normals || c.vn < 0;
  std::vector<Vec3> computed;
  if (need_normals && options.compute_missing_normals) {
    mesh::PolygonMesh by_position;
    by_position.positions = p.v;
    by_position.face_starts = p.face_starts;
    by_position.indices.reserve(p.corners.size());
    for (const Corner& c : p.corners) by_position.indices.push_back(std::uint32_t(c.v));
    computed = mesh::corner_normals(by_position, options.crease_angle_rad);
    out.normals_computed = true;
  }
  const bool has_vt = !p.vt.empty(), has_vn = !p.vn.empty() || !computed.empty();

  // One output vertex per distinct (v, vt, normal) in order of first use.
  using Key = std::tuple<std::int64_t, std::int64_t, std::int64_t, std::uint32_t, std::uint32_t,
                         std::uint32_t>;
  std::map<Key, std::uint32_t> made;
  mesh::PolygonMesh& m = out.mesh;
  m.face_starts = p.face_starts;
  m.indices.reserve(p.corners.size());
  for (std::size_t k = 0; k < p.corners.size(); ++k) {
    const Corner& c = p.corners[k];
    Vec3 n{};
    std::uint32_t nb[3] = {0, 0, 0};
    if (c.vn < 0 && !computed.empty()) {
      n = computed[k];
      nb[0] = std::bit_cast<std::uint32_t>(n.x), nb[1] = std::bit_cast<std::uint32_t>(n.y),
      nb[2] = std::bit_cast<std::uint32_t>(n.z);
    } else if (c.vn >= 0) {
      n = p.vn[std::size_t(c.vn)];
    }
    const Key key{c.v, c.vt, c.vn, nb[0], nb[1], nb[2]};
    auto [it, inserted] = made.try_emplace(key, std::uint32_t(m.positions.size()));
    if (inserted) {
      m.positions.push_back(p.v[std::size_t(c.v)]);
      if (p.any_colour) m.colours.push_back(p.colour[std::size_t(c.v)]);
      if (has_vt) m.texcoords.push_back(c.vt >= 0 ? p.vt[std::size_t(c.vt)] : Vec2(0.0f));
      if (has_vn) m.normals.push_back(n);
    }
    m.indices.push_back(it->second);
  }
  MeshReadOptions rest = options;
  rest.compute_missing_normals = false;  // done above, per file position
  finish_mesh(out, rest);
  return out;
}

MeshFile read_obj(const std::string& path, const MeshReadOptions& options) {
  const std::vector<std::byte> bytes = read_file(path, options.limit_bytes);
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return decode_obj(text, path, dir.empty() ? "." : dir, options);
}

}  // namespace vc::io
