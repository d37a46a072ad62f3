// The fonts of font.hpp over the generated tables (font_data.hpp).
#include "vc/raster/font.hpp"

#include <algorithm>
#include <array>
#include <mutex>
#include <string>

#include "font_data.hpp"
#include "vc/core/error.hpp"

namespace vc::raster {
namespace {

const detail::HersheyFaceData& face_data(HersheyFont font) {
  int index = int(font.face);
  if (font.italic) {
    switch (font.face) {
      case HersheyFace::Plain:
        index = 8;
        break;
      case HersheyFace::Complex:
        index = 9;
        break;
      case HersheyFace::Triplex:
        index = 10;
        break;
      case HersheyFace::ComplexSmall:
        index = 11;
        break;
      default:
        break;  // as OpenCV, the other faces have no italic glyphs
    }
  }
  return detail::kHersheyFaces[index];
}

// The strokes of a generated glyph, its left edge moved to x = 0, scaled, mapped by `to`.
template <class Map>
StrokeGlyph make_glyph(const detail::HersheyGlyphData& g, double scale, Map to) {
  StrokeGlyph out;
  out.advance = double(g.right - g.left) * scale;
  std::vector<PointF> stroke;
  for (std::uint32_t i = 0; i < g.count; i += 2) {
    const int x = detail::kHersheyCoords[g.offset + i],
              y = detail::kHersheyCoords[g.offset + i + 1];
    if (x == -128) {
      out.strokes.push_back(std::move(stroke));
      stroke.clear();
      continue;
    }
    stroke.push_back(to(double(x - g.left) * scale, double(y) * scale));
  }
  if (!stroke.empty()) out.strokes.push_back(std::move(stroke));
  return out;
}

}  // namespace

namespace detail {

const StrokeGlyph* cached_hershey_glyph(HersheyFont font, char32_t c) {
  if (c < 32 || c > 126) return nullptr;
  // One table per face and slant, built on first use.
  static std::array<std::vector<StrokeGlyph>, 16> tables;
  static std::array<std::once_flag, 16> built;
  const std::size_t t = std::size_t((font.italic ? 8 : 0) + int(font.face));
  std::call_once(built[t], [&] {
    for (char32_t k = 32; k < 127; ++k) tables[t].push_back(*hershey_glyph(font, k));
  });
  return &tables[t][std::size_t(c - 32)];
}

}  // namespace detail

HersheyMetrics hershey_metrics(HersheyFont font) {
  const auto& f = face_data(font);
  return {f.cap, f.base};
}

std::optional<StrokeGlyph> hershey_glyph(HersheyFont font, char32_t c) {
  if (c < 32 || c > 126) return std::nullopt;
  const auto& f = face_data(font);
  return make_glyph(detail::kHersheyGlyphs[f.glyphs[c - 32]], f.scale, [](double x, double y) {
    return PointF{x, y};
  });
}

// GLUT's Roman fonts are Hershey's Roman Simplex (rowmans, the Simplex face's main file):
// 100 units for its 21 from the baseline (y = 9) to the cap line (y = -12), y up. MonoRoman
// centres every glyph's ink in 104.762 units (22 Hershey units), as freeglut's; Roman advances
// by the Hershey extents.
std::optional<StrokeGlyph> glut_stroke_glyph(GlutStrokeFont font, char32_t c) {
  if (c < 32 || c > 127) return std::nullopt;
  constexpr double unit = 100.0 / 21.0, mono = 22 * unit;
  if (c == 127) return StrokeGlyph{{}, font == GlutStrokeFont::MonoRoman ? mono : 0};
  const auto& g = detail::kHersheyGlyphs[detail::kHersheyFaces[0].glyphs[c - 32]];
  StrokeGlyph s = make_glyph(g, unit, [](double x, double y) { return PointF{x, 9 * unit - y}; });
  if (font == GlutStrokeFont::MonoRoman) {
    double lo = 1e9, hi = -1e9;
    for (const auto& stroke : s.strokes)
      for (const PointF& p : stroke) lo = std::min(lo, p.x), hi = std::max(hi, p.x);
    const double shift = s.strokes.empty() ? 0 : mono / 2 - (lo + hi) / 2;
    for (auto& stroke : s.strokes)
      for (PointF& p : stroke) p.x += shift;
    s.advance = mono;
  }
  return s;
}

double glut_stroke_height(GlutStrokeFont) {
  return 152.381;
}

BitmapFont::BitmapFont(BitmapFontId id) : index_(int(id)) {
  check_arg(index_ >= 0 && index_ < 7, "BitmapFont", "id", "is not a bitmap font");
}
std::string_view BitmapFont::name() const {
  return detail::kBitmapFonts[index_].name;
}
std::string_view BitmapFont::xlfd() const {
  return detail::kBitmapFonts[index_].xlfd;
}
int BitmapFont::ascent() const {
  return detail::kBitmapFonts[index_].ascent;
}
int BitmapFont::descent() const {
  return detail::kBitmapFonts[index_].descent;
}

std::optional<BitmapGlyph> BitmapFont::glyph(char32_t code) const {
  if (code > 255) return std::nullopt;
  const auto& g = detail::kBitmapFonts[index_].glyphs[code];
  if (!g.present) return std::nullopt;
  const std::size_t bytes = std::size_t((g.width + 7) / 8) * g.height;
  return BitmapGlyph{
      g.width,    g.height,  g.x_origin,
      g.y_origin, g.advance, std::span<const std::uint8_t>(detail::kBitmapBits + g.offset, bytes)};
}

int BitmapFont::advance(char32_t code) const {
  return detail::kBitmapFonts[index_].glyphs[code > 255 ? 32 : code].advance;
}

namespace {
constexpr std::array<std::string_view, 19> kFontNames = {
    "simplex",      "plain",          "duplex",         "complex",
    "triplex",      "complex-small",  "script-simplex", "script-complex",
    "plain-italic", "complex-italic", "triplex-italic", "complex-small-italic",
    "8x13",         "9x15",           "times-10",       "times-24",
    "helvetica-10", "helvetica-12",   "helvetica-18"};
}  // namespace

std::span<const std::string_view> font_names() {
  return kFontNames;
}

std::optional<FontChoice> font_by_name(std::string_view name) {
  for (std::size_t i = 0; i < kFontNames.size(); ++i) {
    if (kFontNames[i] != name) continue;
    FontChoice f;
    if (i < 8) {
      f.hershey = {HersheyFace(i), false};
    } else if (i < 12) {
      constexpr HersheyFace italic[] = {HersheyFace::Plain, HersheyFace::Complex,
                                        HersheyFace::Triplex, HersheyFace::ComplexSmall};
      f.hershey = {italic[i - 8], true};
    } else {
      f.bitmap = true;
      f.bitmap_id = BitmapFontId(i - 12);
    }
    return f;
  }
  return std::nullopt;
}

}  // namespace vc::raster
