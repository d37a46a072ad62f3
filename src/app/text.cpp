// GLUT's bitmap and stroke fonts through vc::gl (text.hpp).
#include "vc/app/text.hpp"

#include <algorithm>
#include <array>
#include <memory>
#include <optional>
#include <vector>

namespace vc::app {

namespace {

// A glyph's rows bottom row first, as glBitmap takes them (the font tables keep the top row
// first).
struct GlBitmapGlyph {
  int width = 0, height = 0, x_origin = 0, y_origin = 0, advance = 0;
  std::vector<std::uint8_t> rows;
};

const GlBitmapGlyph& gl_glyph(raster::BitmapFontId font, int code) {
  // Built once per font (7 x 256 small glyphs).
  static std::array<std::unique_ptr<std::array<GlBitmapGlyph, 256>>, 7> cache;
  auto& slot = cache[std::size_t(font)];
  if (!slot) {
    auto glyphs = std::make_unique<std::array<GlBitmapGlyph, 256>>();
    const raster::BitmapFont f(font);
    for (int c = 0; c < 256; ++c) {
      GlBitmapGlyph& g = (*glyphs)[std::size_t(c)];
      g.advance = f.advance(char32_t(c));
      const std::optional<raster::BitmapGlyph> src = f.glyph(char32_t(c));
      if (!src) continue;
      g.width = src->width;
      g.height = src->height;
      g.x_origin = src->x_origin;
      g.y_origin = src->y_origin;
      const std::size_t row_bytes = std::size_t(g.width + 7) / 8;
      g.rows.resize(row_bytes * std::size_t(g.height));
      for (int j = 0; j < g.height; ++j)
        std::copy_n(src->rows.data() + std::size_t(g.height - 1 - j) * row_bytes, row_bytes,
                    g.rows.data() + std::size_t(j) * row_bytes);
    }
    slot = std::move(glyphs);
  }
  return (*slot)[std::size_t(code)];
}

// The width of the longest '\n'-separated line, glyph widths by `width` (glutBitmapLength,
// glutStrokeLength).
template <class Width>
auto longest_line(std::string_view text, Width width) {
  decltype(width('a')) longest{}, line{};
  for (unsigned char c : text) {
    if (c == '\n') {
      longest = std::max(longest, line);
      line = {};
    } else {
      line += width(c);
    }
  }
  return std::max(longest, line);
}

}  // namespace

void bitmap_character(gl::Context& gl, raster::BitmapFontId font, int code) {
  if (code < 1 || code > 255) return;
  const GlBitmapGlyph& g = gl_glyph(font, code);
  gl.bitmap(g.width, g.height, float(g.x_origin), float(g.y_origin), float(g.advance), 0.f, g.rows);
}

void bitmap_string(gl::Context& gl, raster::BitmapFontId font, std::string_view text) {
  float x = 0.f;
  const int h = bitmap_height(font);
  for (unsigned char c : text) {
    if (c == '\n') {
      gl.bitmap(0, 0, 0.f, 0.f, -x, float(-h), {});
      x = 0.f;
    } else if (c != 0) {
      bitmap_character(gl, font, c);
      x += float(gl_glyph(font, c).advance);
    }
  }
}

int bitmap_width(raster::BitmapFontId font, int code) {
  if (code < 1 || code > 255) return 0;
  return gl_glyph(font, code).advance;
}

int bitmap_length(raster::BitmapFontId font, std::string_view text) {
  return longest_line(text, [&](unsigned char c) { return bitmap_width(font, c); });
}

int bitmap_height(raster::BitmapFontId font) {
  return raster::BitmapFont(font).height();
}

namespace {

const std::optional<raster::StrokeGlyph>& stroke_glyph(raster::GlutStrokeFont font, int code) {
  static std::array<std::unique_ptr<std::array<std::optional<raster::StrokeGlyph>, 128>>, 2> cache;
  auto& slot = cache[std::size_t(font)];
  if (!slot) {
    auto glyphs = std::make_unique<std::array<std::optional<raster::StrokeGlyph>, 128>>();
    for (int c = 0; c < 128; ++c)
      (*glyphs)[std::size_t(c)] = raster::glut_stroke_glyph(font, char32_t(c));
    slot = std::move(glyphs);
  }
  return (*slot)[std::size_t(code)];
}

}  // namespace

void stroke_character(gl::Context& gl, raster::GlutStrokeFont font, int code) {
  if (code < 0 || code > 127) return;
  const std::optional<raster::StrokeGlyph>& g = stroke_glyph(font, code);
  if (!g) return;
  for (const auto& stroke : g->strokes) {
    gl.begin(gl::Mode::LineStrip);
    for (const raster::PointF& p : stroke) gl.vertex(float(p.x), float(p.y));
    gl.end();
  }
  gl.translate(float(g->advance), 0.f, 0.f);
}

void stroke_string(gl::Context& gl, raster::GlutStrokeFont font, std::string_view text) {
  float x = 0.f;
  const float h = stroke_height(font);
  for (unsigned char c : text) {
    if (c == '\n') {
      gl.translate(-x, -h, 0.f);
      x = 0.f;
    } else {
      stroke_character(gl, font, c);
      x += stroke_width(font, c);
    }
  }
}

float stroke_width(raster::GlutStrokeFont font, int code) {
  if (code < 0 || code > 127) return 0.f;
  const std::optional<raster::StrokeGlyph>& g = stroke_glyph(font, code);
  return g ? float(g->advance) : 0.f;
}

float stroke_length(raster::GlutStrokeFont font, std::string_view text) {
  return longest_line(text, [&](unsigned char c) { return stroke_width(font, c); });
}

float stroke_height(raster::GlutStrokeFont font) {
  return float(raster::glut_stroke_height(font));
}

}  // namespace vc::app
