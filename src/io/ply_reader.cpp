// PLY reader (Turk 1994, "The PLY Polygon File Format"): ascii and binary of both endians.
#include <bit>
#include <cstring>
#include <optional>

#include "mesh_text.hpp"
#include "vc/io/image_io.hpp"
#include "vc/io/mesh_io.hpp"

namespace vc::io {

namespace {

constexpr std::string_view kOp = "read_ply";
using detail::bad_line;
using detail::next_token;

enum class Type { I8, U8, I16, U16, I32, U32, F32, F64 };

std::optional<Type> parse_type(std::string_view s) {
  if (s == "char" || s == "int8") return Type::I8;
  if (s == "uchar" || s == "uint8") return Type::U8;
  if (s == "short" || s == "int16") return Type::I16;
  if (s == "ushort" || s == "uint16") return Type::U16;
  if (s == "int" || s == "int32") return Type::I32;
  if (s == "uint" || s == "uint32") return Type::U32;
  if (s == "float" || s == "float32") return Type::F32;
  if (s == "double" || s == "float64") return Type::F64;
  return std::nullopt;
}
std::size_t type_size(Type t) {
  switch (t) {
    case Type::I8:
    case Type::U8:
      return 1;
    case Type::I16:
    case Type::U16:
      return 2;
    case Type::I32:
    case Type::U32:
    case Type::F32:
      return 4;
    case Type::F64:
      return 8;
  }
  return 1;
}

struct Property {
  std::string name;
  Type type = Type::F32;
  bool list = false;
  Type count_type = Type::U8;
};
struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> props;
};
enum class Format { Ascii, Little, Big };

// Reads values one at a time from the body, in the header's format, checking every byte.
class BodyReader {
 public:
  BodyReader(std::span<const std::byte> body, std::size_t body_offset, Format format,
             std::size_t first_line, std::string_view name)
      : body_(body),
        offset0_(body_offset),
        format_(format),
        name_(name),
        lines_(std::string_view(reinterpret_cast<const char*>(body.data()), body.size()), false),
        line_no_(first_line) {}

  double read(Type t) {
    if (format_ == Format::Ascii) return read_ascii(t);
    const std::size_t n = type_size(t);
    if (pos_ + n > body_.size())
      throw Error(ErrorCode::BadFormat, kOp,
                  std::string(name_) + ":byte " + std::to_string(offset0_ + pos_),
                  "file ends inside the data");
    unsigned char b[8];
    std::memcpy(b, body_.data() + pos_, n);
    pos_ += n;
    if ((format_ == Format::Big) == (std::endian::native == std::endian::little))
      for (std::size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    switch (t) {
      case Type::I8: {
        std::int8_t v;
        std::memcpy(&v, b, 1);
        return v;
      }
      case Type::U8:
        return b[0];
      case Type::I16: {
        std::int16_t v;
        std::memcpy(&v, b, 2);
        return v;
      }
      case Type::U16: {
        std::uint16_t v;
        std::memcpy(&v, b, 2);
        return v;
      }
      case Type::I32: {
        std::int32_t v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case Type::U32: {
        std::uint32_t v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case Type::F32: {
        float v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case Type::F64: {
        double v;
        std::memcpy(&v, b, 8);
        return v;
      }
    }
    return 0;
  }
  // Ends an element's record: in ASCII, the rest of the line must be empty.
  void end_record() {
    if (format_ != Format::Ascii) return;
    if (!detail::trim(rest_).empty()) fail("extra values at the end of an element's line");
    have_line_ = false;
  }
  std::string where() const {
    if (format_ == Format::Ascii) return std::string(name_) + ":" + std::to_string(line_no_);
    return std::string(name_) + ":byte " + std::to_string(offset0_ + pos_);
  }
  [[noreturn]] void fail(std::string_view reason) const {
    throw Error(ErrorCode::BadFormat, kOp, where(), reason);
  }

 private:
  double read_ascii(Type t) {
    while (!have_line_ || detail::trim(rest_).empty()) {
      if (have_line_) fail("too few values on an element's line");
      std::string_view line;
      if (!lines_.next(line)) fail("file ends inside the data");
      line_no_ = first_line_offset() + lines_.number();
      rest_ = line;
      have_line_ = true;
      if (detail::trim(rest_).empty()) have_line_ = false;
    }
    const std::string_view tok = next_token(rest_);
    if (t == Type::F32 || t == Type::F64) {
      float f;
      if (!detail::parse_float(tok, f)) fail("'" + std::string(tok) + "' is not a finite number");
      return f;
    }
    std::int64_t i;
    if (!detail::parse_int(tok, i)) fail("'" + std::string(tok) + "' is not an integer");
    return double(i);
  }
  std::size_t first_line_offset() const { return first_line_ - 1; }

  std::span<const std::byte> body_;
  std::size_t offset0_, pos_ = 0;
  Format format_;
  std::string_view name_;
  detail::LineReader lines_;
  std::string_view rest_;
  bool have_line_ = false;
  std::size_t line_no_;
  std::size_t first_line_ = line_no_;
};

}  // namespace

MeshFile decode_ply(std::span<const std::byte> data, std::string_view name,
                    const MeshReadOptions& options) {
  check_arg(data.size() <= options.limit_bytes, kOp, "data", "larger than options.limit_bytes");
  const std::string_view text(reinterpret_cast<const char*>(data.data()), data.size());
  // The header: ASCII lines up to "end_header".
  const std::size_t end = text.find("end_header");
  if (!text.starts_with("ply") || end == std::string_view::npos)
    throw Error(ErrorCode::BadFormat, kOp, name, "not a PLY file (no 'ply' ... 'end_header')");
  std::size_t body_start = text.find('\n', end);
  body_start = body_start == std::string_view::npos ? text.size() : body_start + 1;
  std::optional<Format> format;
  std::vector<Element> elements;
  std::vector<std::string> warnings;
  detail::LineReader lines(text.substr(0, body_start), false);
  std::string_view line;
  std::size_t header_lines = 0;
  while (lines.next(line)) {
    const std::size_t ln = header_lines = lines.number();
    std::string_view rest = line;
    const std::string_view kw = next_token(rest);
    if (kw == "ply" || kw == "comment" || kw == "obj_info" || kw.empty() || kw == "end_header")
      continue;
    if (kw == "format") {
      const std::string_view f = next_token(rest);
      if (f == "ascii")
        format = Format::Ascii;
      else if (f == "binary_little_endian")
        format = Format::Little;
      else if (f == "binary_big_endian")
        format = Format::Big;
      else
        bad_line(kOp, name, ln, "unknown format '" + std::string(f) + "'");
    } else if (kw == "element") {
      Element e;
      e.name = std::string(next_token(rest));
      if (!detail::parse_int(next_token(rest), e.count))
        bad_line(kOp, name, ln, "bad element count");
      elements.push_back(std::move(e));
    } else if (kw == "property") {
      if (elements.empty()) bad_line(kOp, name, ln, "property before any element");
      Property p;
      std::string_view t = next_token(rest);
      if (t == "list") {
        p.list = true;
        const auto ct = parse_type(next_token(rest));
        if (!ct || *ct == Type::F32 || *ct == Type::F64)
          bad_line(kOp, name, ln, "bad list count type");
        p.count_type = *ct;
        t = next_token(rest);
      }
      const auto ty = parse_type(t);
      if (!ty) bad_line(kOp, name, ln, "unknown property type '" + std::string(t) + "'");
      p.type = *ty;
      p.name = std::string(next_token(rest));
      elements.back().props.push_back(std::move(p));
    } else {
      // Blender 2.4x and assimp 3.0 wrote "Created by ..." without `comment`; the common
      // readers skip such a line.
      detail::warn_line(
          &warnings, kOp, name, ln,
          "unknown header line '" + std::string(detail::trim(line).substr(0, 60)) + "' ignored");
    }
  }
  if (!format) throw Error(ErrorCode::BadFormat, kOp, name, "no format line in the header");

  // Every record needs at least this many bytes (binary: its fixed part; ASCII: one digit and a
  // separator per value): the claimed counts must fit in what is left of the file.
  const std::size_t body_bytes = data.size() - body_start;
  for (const Element& e : elements) {
    std::size_t min_bytes = 0;
    for (const Property& p : e.props)
      min_bytes += *format == Format::Ascii ? 2
                   : p.list                 ? type_size(p.count_type)
                                            : type_size(p.type);
    if (min_bytes == 0) min_bytes = 1;
    if (e.count > body_bytes / min_bytes)
      throw Error(ErrorCode::BadFormat, kOp, name,
                  "header claims " + std::to_string(e.count) + " '" + e.name +
                      "' elements, more than the " + std::to_string(body_bytes) +
                      " bytes of data can hold");
  }

  MeshFile out;
  out.warnings = std::move(warnings);
  mesh::PolygonMesh& m = out.mesh;
  BodyReader r(data.subspan(body_start), body_start, *format, header_lines + 1, name);
  std::vector<std::uint32_t> face;
  for (const Element& e : elements) {
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    int ix = -1, iy = -1, iz = -1, inx = -1, iny = -1, inz = -1, ir = -1, ig = -1, ib = -1, ia = -1,
        iu = -1, iv = -1, iface = -1;
    for (int k = 0; k < int(e.props.size()); ++k) {
      const std::string& n = e.props[std::size_t(k)].name;
      const bool list = e.props[std::size_t(k)].list;
      if (list) {
        if (n == "vertex_indices" || n == "vertex_index") iface = k;
        continue;
      }
      if (n == "x")
        ix = k;
      else if (n == "y")
        iy = k;
      else if (n == "z")
        iz = k;
      else if (n == "nx")
        inx = k;
      else if (n == "ny")
        iny = k;
      else if (n == "nz")
        inz = k;
      else if (n == "red" || n == "r")
        ir = k;
      else if (n == "green" || n == "g")
        ig = k;
      else if (n == "blue" || n == "b")
        ib = k;
      else if (n == "alpha" || n == "a")
        ia = k;
      else if (n == "u" || n == "s" || n == "texture_u")
        iu = k;
      else if (n == "v" || n == "t" || n == "texture_v")
        iv = k;
    }
    if (is_vertex) {
      if (ix < 0 || iy < 0 || iz < 0)
        throw Error(ErrorCode::BadFormat, kOp, name, "vertex element without x, y, z");
      if (e.count > std::numeric_limits<std::uint32_t>::max())
        throw Error(ErrorCode::LimitExceeded, kOp, name, "more than 2^32 - 1 vertices");
      m.positions.reserve(std::size_t(e.count));
    }
    if (is_face && iface < 0)
      throw Error(ErrorCode::BadFormat, kOp, name, "face element without vertex_indices");
    std::vector<double> vals(e.props.size());
    for (std::uint64_t i = 0; i < e.count; ++i) {
      face.clear();
      for (std::size_t k = 0; k < e.props.size(); ++k) {
        const Property& p = e.props[k];
        if (!p.list) {
          vals[k] = r.read(p.type);
          continue;
        }
        const double n = r.read(p.count_type);
        if (n < 0 || n > 1e6) r.fail("bad list length " + std::to_string(std::int64_t(n)));
        for (std::int64_t j = 0; j < std::int64_t(n); ++j) {
          const double v = r.read(p.type);
          if (is_face && int(k) == iface) {
            if (!(v >= 0 && v < double(m.positions.size())))
              r.fail("face index " + std::to_string(std::int64_t(v)) + " is out of range (" +
                     std::to_string(m.positions.size()) + " vertices)");
            face.push_back(std::uint32_t(v));
          }
        }
      }
      r.end_record();
      if (is_vertex) {
        const math::Vec3 pos{float(vals[std::size_t(ix)]), float(vals[std::size_t(iy)]),
                             float(vals[std::size_t(iz)])};
        if (!math::all_finite(pos)) r.fail("a vertex position is not finite");
        m.positions.push_back(pos);
        if (inx >= 0 && iny >= 0 && inz >= 0)
          m.normals.push_back(math::normalize(math::Vec3(float(vals[std::size_t(inx)]),
                                                         float(vals[std::size_t(iny)]),
                                                         float(vals[std::size_t(inz)]))));
        if (ir >= 0 && ig >= 0 && ib >= 0) {
          // Integer colours are 0..255, float ones 0..1.
          const bool integer = e.props[std::size_t(ir)].type != Type::F32 &&
                               e.props[std::size_t(ir)].type != Type::F64;
          const float s = integer ? 1.0f / 255.0f : 1.0f;
          m.colours.push_back({float(vals[std::size_t(ir)]) * s, float(vals[std::size_t(ig)]) * s,
                               float(vals[std::size_t(ib)]) * s,
                               ia >= 0 ? float(vals[std::size_t(ia)]) * s : 1.0f});
        }
        if (iu >= 0 && iv >= 0)
          m.texcoords.push_back({float(vals[std::size_t(iu)]), float(vals[std::size_t(iv)])});
      } else if (is_face) {
        // Drop consecutive repeats; fewer than 3 corners left is a broken face.
        std::vector<std::uint32_t> f;
        for (const std::uint32_t v : face)
          if (f.empty() || f.back() != v) f.push_back(v);
        while (f.size() > 1 && f.front() == f.back()) f.pop_back();
        if (f.size() < 3) r.fail("a face needs at least 3 distinct vertices");
        m.add_face(f);
      }
    }
  }
  finish_mesh(out, options);
  return out;
}

MeshFile read_ply(const std::string& path, const MeshReadOptions& options) {
  const std::vector<std::byte> bytes = read_file(path, options.limit_bytes);
  return decode_ply(bytes, path, options);
}

}  // namespace vc::io
