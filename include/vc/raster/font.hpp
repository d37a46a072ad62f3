#pragma once
// The fonts that put_text (text.hpp) and GLUT's font calls draw with, made from Debian's font
// packages by scripts/gen-fonts.py (docs/raster.md, "Fonts"):
//
// - Hershey stroke fonts, the faces of OpenCV's putText (FONT_HERSHEY_SIMPLEX ... and
//   FONT_ITALIC), from hershey-fonts-data;
// - GLUT's stroke fonts GLUT_STROKE_ROMAN and GLUT_STROKE_MONO_ROMAN (Hershey's Roman Simplex
//   in freeglut's units: baseline at y = 0, y up, cap height 100, glutStrokeHeight 152.381);
// - GLUT's seven bitmap fonts, from the X11 core fonts freeglut's were captured from
//   (xfonts-base, xfonts-75dpi).

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "vc/raster/geometry.hpp"

namespace vc::raster {

// OpenCV's putText faces, in the order of cv::HersheyFonts.
enum class HersheyFace {
  Simplex,
  Plain,
  Duplex,
  Complex,
  Triplex,
  ComplexSmall,
  ScriptSimplex,
  ScriptComplex
};

// A Hershey face, upright or italic (cv::FONT_ITALIC; only Plain, Complex, Triplex and
// ComplexSmall have italic glyphs, as in OpenCV).
struct HersheyFont {
  HersheyFace face = HersheyFace::Simplex;
  bool italic = false;
};

// GLUT's bitmap fonts.
enum class BitmapFontId {
  Fixed8x13,     // GLUT_BITMAP_8_BY_13
  Fixed9x15,     // GLUT_BITMAP_9_BY_15
  TimesRoman10,  // GLUT_BITMAP_TIMES_ROMAN_10
  TimesRoman24,  // GLUT_BITMAP_TIMES_ROMAN_24
  Helvetica10,   // GLUT_BITMAP_HELVETICA_10
  Helvetica12,   // GLUT_BITMAP_HELVETICA_12
  Helvetica18,   // GLUT_BITMAP_HELVETICA_18
};

enum class GlutStrokeFont { Roman, MonoRoman };

// A stroke glyph: polylines and the pen's advance, in the font's units.
struct StrokeGlyph {
  std::vector<std::vector<PointF>> strokes;
  double advance = 0;
};

// The metrics of a Hershey face in its units (y down): glyphs' baselines are at y = base,
// capitals reach y = -cap; OpenCV's text height is cap + base.
struct HersheyMetrics {
  int cap = 0;
  int base = 0;
};
HersheyMetrics hershey_metrics(HersheyFont font);

// The glyph of a character of a Hershey face (ASCII 32..126), positioned with its left edge at
// x = 0, or nullopt when the face lacks it (put_text then draws a box).
std::optional<StrokeGlyph> hershey_glyph(HersheyFont font, char32_t c);

// GLUT's stroke glyph for codes 32..127 (freeglut's units: y up, baseline 0), or nullopt.
std::optional<StrokeGlyph> glut_stroke_glyph(GlutStrokeFont font, char32_t c);
// glutStrokeHeight: 152.381 for both (ascent 119.048 + descent 33.333).
double glut_stroke_height(GlutStrokeFont font);

// A bitmap glyph as glBitmap takes it: the ink box of width x height pixels whose lower-left
// corner is x_origin pixels left of and y_origin pixels below the pen, and the advance.
// rows: top row first, (width + 7) / 8 bytes a row, most significant bit leftmost.
struct BitmapGlyph {
  int width = 0, height = 0;
  int x_origin = 0, y_origin = 0;
  int advance = 0;
  std::span<const std::uint8_t> rows;
  bool pixel(int x, int y_from_top) const {
    return (rows[std::size_t(y_from_top * ((width + 7) / 8) + x / 8)] >> (7 - x % 8)) & 1;
  }
};

class BitmapFont {
 public:
  explicit BitmapFont(BitmapFontId id);
  std::string_view name() const;  // "fixed_8x13", ...
  std::string_view xlfd() const;  // the X11 font it was made from
  int ascent() const;             // the largest ink extent above the baseline
  int descent() const;            // ... and below it
  // GLUT's glutBitmapHeight: ascent + descent + 1 (freeglut's cells have a blank bottom row),
  // and the cells' baseline, descent + 1 rows above their bottom.
  int height() const { return ascent() + descent() + 1; }
  int cell_baseline() const { return descent() + 1; }
  // The glyph of code 0..255 (ISO 8859-1), or nullopt when the font has none (GLUT then
  // advances by the width of a space and draws nothing).
  std::optional<BitmapGlyph> glyph(char32_t code) const;
  // The advance of a code as glutBitmapWidth gives it (a space's for codes without a glyph).
  int advance(char32_t code) const;

 private:
  int index_;
};

// The font names of the CLI and the gallery: "simplex", "plain", "duplex", "complex",
// "triplex", "complex-small", "script-simplex", "script-complex" (each also with "-italic"),
// and the bitmap fonts "8x13", "9x15", "times-10", "times-24", "helvetica-10",
// "helvetica-12", "helvetica-18".
struct FontChoice {
  bool bitmap = false;
  HersheyFont hershey;
  BitmapFontId bitmap_id = BitmapFontId::Fixed8x13;
};
std::optional<FontChoice> font_by_name(std::string_view name);
std::span<const std::string_view> font_names();

}  // namespace vc::raster
