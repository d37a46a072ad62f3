#pragma once
// The layout of the generated font tables (font_hershey_data.cpp, font_bitmap_data.cpp, made by
// scripts/gen-fonts.py from Debian's font packages). Private to vc::raster.
#include <cstdint>

#include "vc/raster/font.hpp"

namespace vc::raster::detail {

struct HersheyGlyphData {
  signed char left, right;  // the glyph's extent along x; its advance is right - left
  std::uint32_t offset;     // into kHersheyCoords: x, y pairs, (-128, -128) between strokes
  std::uint32_t count;      // values (twice the pairs)
};

struct HersheyFaceData {
  const char* name;
  double scale;  // glyph units per face unit (1, or the size of a substituted glyph set)
  int cap, base;
  std::uint16_t glyphs[95];  // ASCII 32..126 into kHersheyGlyphs
};

struct BitmapGlyphData {
  std::uint8_t width, height;  // the ink box
  std::int8_t x_origin;        // the box's left edge is x_origin pixels left of the pen
  std::int8_t y_origin;        // its bottom row is y_origin rows below the baseline
  std::uint8_t advance;
  std::uint32_t offset;  // into kBitmapBits
  std::uint8_t present;
};

struct BitmapFontData {
  const char* name;
  const char* xlfd;     // the X11 font it was made from
  int ascent, descent;  // the largest ink extents above and below the baseline
  BitmapGlyphData glyphs[256];
};

// hershey_glyph's result for printable ASCII, built once per face (put_text's glyphs without
// an allocation per character); nullptr outside 32..126.
const StrokeGlyph* cached_hershey_glyph(HersheyFont font, char32_t c);

extern const signed char kHersheyCoords[];
extern const HersheyGlyphData kHersheyGlyphs[];
extern const HersheyFaceData kHersheyFaces[];
extern const unsigned char kBitmapBits[];
extern const BitmapFontData kBitmapFonts[];

}  // namespace vc::raster::detail
