// OFF reader (Geomview manual, "OFF Files": [ST][C][N][4][n]OFF, vertices, polygons, colours).
#include <cstring>
#include <unordered_map>

#include "mesh_text.hpp"
#include "vc/io/image_io.hpp"
#include "vc/io/mesh_io.hpp"

namespace vc::io {

namespace {

constexpr std::string_view kOp = "read_off";
using detail::bad_line;
using detail::next_token;
using math::Vec2;
using math::Vec3;
using math::Vec4;

// The lines that hold something: comments ('#' to the end of the line) and blank lines skipped.
class ContentLines {
 public:
  explicit ContentLines(std::string_view text) : lines_(text, false) {}
  bool next(std::string_view& line) {
    while (lines_.next(line)) {
      if (const std::size_t hash = line.find('#'); hash != std::string_view::npos)
        line = line.substr(0, hash);
      line = detail::trim(line);
      if (!line.empty()) return true;
    }
    return false;
  }
  std::size_t number() const { return lines_.number(); }

 private:
  detail::LineReader lines_;
};

struct Header {
  bool st = false, colour = false, normal = false, homogeneous = false, ndim = false;
};

// "[ST][C][N][4][n]OFF" at the start of tok; the rest of tok is left in `after`.
bool parse_keyword(std::string_view tok, Header& h, std::string_view& after) {
  auto take = [&](std::string_view p) {
    if (!tok.starts_with(p)) return false;
    tok.remove_prefix(p.size());
    return true;
  };
  h.st = take("ST");
  h.colour = take("C");
  h.normal = take("N");
  h.homogeneous = take("4");
  h.ndim = take("n");
  if (!take("OFF")) return false;
  after = tok;
  return true;
}

bool is_integer_token(std::string_view tok) {
  return tok.find_first_of(".eE") == std::string_view::npos;
}

// 3 or 4 colour components: integers are 0..255, other numbers 0..1 (Geomview's rule).
Vec4 parse_colour(const std::string_view* toks, std::size_t n, std::string_view name,
                  std::size_t line) {
  float c[4] = {0, 0, 0, 1};
  bool all_integers = true;
  for (std::size_t i = 0; i < n; ++i) {
    if (!detail::parse_float(toks[i], c[i]))
      bad_line(kOp, name, line, "'" + std::string(toks[i]) + "' is not a finite number");
    all_integers = all_integers && is_integer_token(toks[i]);
  }
  if (all_integers) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!(c[i] >= 0.f && c[i] <= 255.f))
        bad_line(kOp, name, line, "an integer colour component must be in 0..255");
      c[i] /= 255.f;
    }
  }
  return {c[0], c[1], c[2], c[3]};
}

}  // namespace

MeshFile decode_off(std::string_view text, std::string_view name, const MeshReadOptions& options) {
  check_arg(text.size() <= options.limit_bytes, kOp, "data", "larger than options.limit_bytes");
  MeshFile out;
  ContentLines lines(text);
  std::string_view line;
  if (!lines.next(line)) throw Error(ErrorCode::BadFormat, kOp, name, "empty file");

  // The keyword line (optional: many files start with the counts).
  Header h;
  std::string_view counts_text = line;
  std::size_t counts_line = lines.number();
  std::string_view rest = line;
  const std::string_view kw = next_token(rest);
  std::string_view glued;
  const bool has_keyword = parse_keyword(kw, h, glued);  // "4OFF" starts with a digit too
  if (!has_keyword) h = {};
  if (has_keyword || !(std::isdigit(static_cast<unsigned char>(line[0])) || line[0] == '+')) {
    if (!has_keyword)
      bad_line(
          kOp, name, lines.number(),
          "not an OFF file (expected [ST][C][N][4][n]OFF or the vertex and face counts, got '" +
              std::string(kw.substr(0, 40)) + "')");
    if (detail::trim(rest).starts_with("BINARY"))
      throw Error(ErrorCode::Unsupported, kOp,
                  std::string(name) + ":" + std::to_string(lines.number()),
                  "binary OFF is not supported");
    if (!glued.empty()) {
      // Some ModelNet files run the counts into the keyword: "OFF1234 5678 0".
      if (!std::isdigit(static_cast<unsigned char>(glued[0])))
        bad_line(kOp, name, lines.number(), "unknown keyword '" + std::string(kw) + "'");
      detail::warn_line(&out.warnings, kOp, name, lines.number(),
                        "the counts follow the keyword without a space");
      counts_text = line.substr(std::size_t(glued.data() - line.data()));
    } else {
      counts_text = detail::trim(rest);
    }
    if (h.ndim) {
      std::string_view dim_text = counts_text;
      if (dim_text.empty()) {
        if (!lines.next(dim_text)) bad_line(kOp, name, lines.number(), "file ends before Ndim");
      }
      int ndim = 0;
      if (!detail::parse_int(next_token(dim_text), ndim))
        bad_line(kOp, name, lines.number(), "bad Ndim");
      if (ndim != 3)
        throw Error(ErrorCode::Unsupported, kOp,
                    std::string(name) + ":" + std::to_string(lines.number()),
                    "nOFF with dimension " + std::to_string(ndim) + " (only 3 is drawable)");
      counts_text = detail::trim(dim_text);
    }
    if (counts_text.empty() && !lines.next(counts_text))
      bad_line(kOp, name, lines.number(), "file ends before the counts");
    counts_line = lines.number();
  }

  // "NVertices NFaces NEdges": NEdges is not used (Geomview does not check it either).
  std::uint64_t nv = 0, nf = 0, ne = 0;
  {
    std::string_view rest = counts_text;
    if (!detail::parse_int(next_token(rest), nv) || !detail::parse_int(next_token(rest), nf))
      bad_line(kOp, name, counts_line, "expected the vertex and face counts");
    const std::string_view edges = next_token(rest);
    if (edges.empty())
      detail::warn_line(&out.warnings, kOp, name, counts_line, "the edge count is missing");
    else if (!detail::parse_int(edges, ne))
      bad_line(kOp, name, counts_line, "bad edge count '" + std::string(edges) + "'");
    if (!detail::trim(rest).empty())
      bad_line(kOp, name, counts_line, "extra values after the counts");
  }
  // A vertex line takes at least two bytes a number, a face line at least 8 ("3 0 1 2\n").
  const std::size_t left = text.size() - std::size_t(counts_text.data() - text.data());
  const std::size_t numbers = (h.homogeneous ? 4 : 3) + (h.normal ? 3 : 0) + (h.st ? 2 : 0);
  if (nv > left / (2 * numbers) || nf > left / 8 || nv * 2 * numbers + nf * 8 > left)
    bad_line(kOp, name, counts_line,
             "the counts (" + std::to_string(nv) + " vertices, " + std::to_string(nf) +
                 " faces) are more than the " + std::to_string(left) + " bytes left can hold");

  mesh::PolygonMesh& m = out.mesh;
  m.positions.reserve(std::size_t(nv));
  if (h.normal) m.normals.reserve(std::size_t(nv));
  if (h.colour) m.colours.reserve(std::size_t(nv));
  if (h.st) m.texcoords.reserve(std::size_t(nv));
  std::vector<std::string_view> toks;
  auto tokenise = [&](std::string_view s) {
    toks.clear();
    for (std::string_view t; !(t = next_token(s)).empty();) toks.push_back(t);
  };
  auto number = [&](std::size_t i) {
    float f = 0;
    if (!detail::parse_float(toks[i], f))
      bad_line(kOp, name, lines.number(), "'" + std::string(toks[i]) + "' is not a finite number");
    return f;
  };
  for (std::uint64_t i = 0; i < nv; ++i) {
    if (!lines.next(line))
      bad_line(kOp, name, lines.number(),
               "file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices");
    tokenise(line);
    const std::size_t fixed = numbers;
    const std::size_t n_colour = h.colour ? toks.size() - std::min(toks.size(), fixed) : 0;
    if (toks.size() < fixed || (h.colour && n_colour != 3 && n_colour != 4) ||
        (!h.colour && toks.size() != fixed))
      bad_line(kOp, name, lines.number(),
               "a vertex has " + std::to_string(toks.size()) + " numbers, expected " +
                   std::to_string(fixed) + (h.colour ? " plus 3 or 4 colour components" : ""));
    std::size_t k = 0;
    Vec3 p{number(0), number(1), number(2)};
    k = 3;
    if (h.homogeneous) {
      const float w = number(k++);
      if (w == 0.f) bad_line(kOp, name, lines.number(), "a 4OFF vertex has w = 0");
      p = p / w;
    }
    if (!math::all_finite(p))
      bad_line(kOp, name, lines.number(), "a vertex position is not finite");
    m.positions.push_back(p);
    if (h.normal) {
      const Vec3 n{number(k), number(k + 1), number(k + 2)};
      k += 3;
      m.normals.push_back(math::normalize(n));
    }
    if (h.colour) {
      m.colours.push_back(parse_colour(toks.data() + k, n_colour, name, lines.number()));
      k += n_colour;
    }
    if (h.st) m.texcoords.push_back({number(k), number(k + 1)});
  }

  // Faces, with their colours (index into `palette`, -1 for none) while they are read.
  std::vector<Vec4> palette;
  std::vector<std::int32_t> face_colour;
  bool any_face_colour = false;
  std::size_t skipped_small = 0, skipped_degenerate = 0, colour_maps = 0;
  std::size_t first_small = 0, first_degenerate = 0;  // the lines of the first of each
  std::vector<std::uint32_t> face;
  for (std::uint64_t f = 0; f < nf; ++f) {
    if (!lines.next(line))
      bad_line(kOp, name, lines.number(),
               "file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
    tokenise(line);
    std::int64_t k = 0;
    if (!detail::parse_int(toks[0], k) || k < 1)
      bad_line(kOp, name, lines.number(), "bad vertex count '" + std::string(toks[0]) + "'");
    if (std::uint64_t(k) + 1 > toks.size())
      bad_line(
          kOp, name, lines.number(),
          "a face of " + std::to_string(k) + " vertices lists " + std::to_string(toks.size() - 1));
    face.clear();
    for (std::int64_t j = 1; j <= k; ++j) {
      std::int64_t v = -1;
      if (!detail::parse_int(toks[std::size_t(j)], v))
        bad_line(kOp, name, lines.number(),
                 "bad vertex index '" + std::string(toks[std::size_t(j)]) + "'");
      if (v < 0 || std::uint64_t(v) >= nv)
        bad_line(kOp, name, lines.number(),
                 "vertex index " + std::to_string(v) + " is out of range (" + std::to_string(nv) +
                     " vertices)");
      if (face.empty() || face.back() != std::uint32_t(v)) face.push_back(std::uint32_t(v));
    }
    while (face.size() > 1 && face.front() == face.back()) face.pop_back();
    const std::size_t n_colour = toks.size() - std::size_t(k) - 1;
    std::int32_t colour = -1;
    if (n_colour == 1) {
      ++colour_maps;  // an index into Geomview's colour map, which is not in the file
    } else if (n_colour == 3 || n_colour == 4) {
      palette.push_back(parse_colour(toks.data() + k + 1, n_colour, name, lines.number()));
      colour = std::int32_t(palette.size() - 1);
    } else if (n_colour != 0) {
      bad_line(kOp, name, lines.number(),
               "a face colour has " + std::to_string(n_colour) + " numbers (0, 1, 3 or 4)");
    }
    if (k < 3 || face.size() < 3) {
      // Geomview draws 1- and 2-vertex faces as points and lines; neither is a polygon.
      std::size_t& count = k < 3 ? skipped_small : skipped_degenerate;
      if (count++ == 0) (k < 3 ? first_small : first_degenerate) = lines.number();
      continue;
    }
    m.add_face(face);
    face_colour.push_back(colour);
    any_face_colour = any_face_colour || colour >= 0;
  }
  if (lines.next(line)) bad_line(kOp, name, lines.number(), "data after the last face");
  if (skipped_small > 0)
    detail::warn_line(
        &out.warnings, kOp, name, first_small,
        std::to_string(skipped_small) + " faces of one or two vertices (points, lines) skipped");
  if (skipped_degenerate > 0)
    detail::warn_line(
        &out.warnings, kOp, name, first_degenerate,
        std::to_string(skipped_degenerate) + " faces with fewer than 3 distinct vertices skipped");
  if (colour_maps > 0)
    detail::warn_line(&out.warnings, kOp, name, counts_line,
                      std::to_string(colour_maps) + " colour-map indices ignored (no colour map)");

  if (any_face_colour) {
    // Face colours become corner colours: one vertex per (vertex, colour) in order of use.
    // Faces without a colour keep the vertex's (COFF), else Geomview's default grey.
    mesh::PolygonMesh split;
    split.face_starts = m.face_starts;
    split.indices.reserve(m.indices.size());
    std::unordered_map<std::uint64_t, std::uint32_t> made;
    const Vec4 grey(0.666f, 0.666f, 0.666f, 1.f);
    for (Index fi = 0; fi < m.face_count(); ++fi) {
      const std::int32_t c = face_colour[std::size_t(fi)];
      for (const std::uint32_t v : m.face(fi)) {
        const std::uint64_t key = std::uint64_t(v) << 32 | std::uint32_t(c + 1);
        auto [it, inserted] = made.try_emplace(key, std::uint32_t(split.positions.size()));
        if (inserted) {
          split.positions.push_back(m.positions[v]);
          if (h.normal) split.normals.push_back(m.normals[v]);
          if (h.st) split.texcoords.push_back(m.texcoords[v]);
          split.colours.push_back(c >= 0     ? palette[std::size_t(c)]
                                  : h.colour ? m.colours[v]
                                             : grey);
        }
        split.indices.push_back(it->second);
      }
    }
    m = std::move(split);
  }
  finish_mesh(out, options);
  return out;
}

MeshFile read_off(const std::string& path, const MeshReadOptions& options) {
  const std::vector<std::byte> bytes = read_file(path, options.limit_bytes);
  return decode_off(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                    path, options);
}

}  // namespace vc::io
