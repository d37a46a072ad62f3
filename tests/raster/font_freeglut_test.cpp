// GLUT's fonts against freeglut 3.4's own tables. libglut exports them as data symbols
// (fgFontFixed8x13, ..., fgStrokeRoman), so no window or glutInit is needed; the structs below
// are freeglut's layout (fg_internal.h: SFG_Font, SFG_StrokeFont).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <string>

#include "vc/raster/font.hpp"

using namespace vc;
using namespace vc::raster;

extern "C" {
struct FgFont {
  char* name;
  int quantity;
  int height;
  const unsigned char** characters;  // [0] the advance, then height rows bottom-up
  float xorig, yorig;
};
struct FgVertex {
  float x, y;
};
struct FgStrip {
  int number;
  const FgVertex* vertices;
};
struct FgStrokeChar {
  float right;
  int number;
  const FgStrip* strips;
};
struct FgStrokeFont {
  char* name;
  int quantity;
  float height;
  const FgStrokeChar** characters;
};
extern FgFont fgFontFixed8x13, fgFontFixed9x15, fgFontTimesRoman10, fgFontTimesRoman24,
    fgFontHelvetica10, fgFontHelvetica12, fgFontHelvetica18;
extern FgStrokeFont fgStrokeRoman, fgStrokeMonoRoman;
}

namespace font_freeglut {

const FgFont* freeglut_font(BitmapFontId id) {
  const FgFont* fonts[] = {&fgFontFixed8x13,    &fgFontFixed9x15,   &fgFontTimesRoman10,
                           &fgFontTimesRoman24, &fgFontHelvetica10, &fgFontHelvetica12,
                           &fgFontHelvetica18};
  return fonts[int(id)];
}

// Codes whose bitmaps in Debian's X11 fonts differ from those freeglut captured in the 1990s
// (Debian's misc-fixed fonts were redrawn since; see docs/raster.md).
const std::map<BitmapFontId, std::set<int>> kRedrawn = {
    {BitmapFontId::Fixed8x13,
     {39,  42,  45,  66,  68,  96,  168, 207, 214, 217, 224, 225, 226, 227, 228, 232, 233, 234,
      235, 236, 237, 238, 239, 241, 242, 243, 244, 245, 246, 249, 250, 251, 252, 253, 255}},
    {BitmapFontId::Fixed9x15, {36, 39, 42, 55, 66, 68, 69, 70, 96, 208}},
    {BitmapFontId::TimesRoman10, {96}},
    {BitmapFontId::TimesRoman24, {39, 47, 96}},
    {BitmapFontId::Helvetica10, {96}},
    {BitmapFontId::Helvetica12, {}},
    {BitmapFontId::Helvetica18, {}},
};

}  // namespace font_freeglut

using namespace font_freeglut;

TEST(FontFreeglut, BitmapFontsHaveFreeglutsMetricsAndBitmaps) {
  for (int i = 0; i < 7; ++i) {
    const auto id = BitmapFontId(i);
    const BitmapFont ours(id);
    const FgFont& theirs = *freeglut_font(id);
    // The same X11 font (freeglut's names are lower case), cell height and baseline.
    std::string xlfd(ours.xlfd()), name(theirs.name);
    for (char& c : xlfd) c = char(std::tolower(c));
    for (char& c : name) c = char(std::tolower(c));
    EXPECT_EQ(xlfd, name);
    EXPECT_EQ(ours.height(), theirs.height) << theirs.name;
    EXPECT_EQ(0.f, theirs.xorig);
    EXPECT_EQ(float(ours.cell_baseline()), theirs.yorig) << theirs.name;
    // Code 0 is skipped: GLUT never draws or measures it (glutBitmapCharacter and
    // glutBitmapWidth require 1..255, strings end there).
    std::set<int> differing;
    for (int code = 1; code < 256; ++code) {
      const unsigned char* face = theirs.characters[code];
      const int w = face[0], stride = (w + 7) / 8;
      ASSERT_EQ(ours.advance(char32_t(code)), w) << theirs.name << " code " << code;
      // Our glyph placed in freeglut's cell: width = advance, height rows, bottom row first.
      const auto g = ours.glyph(char32_t(code));
      bool same = true;
      for (int row = 0; row < theirs.height; ++row)
        for (int x = 0; x < w; ++x) {
          const bool fg = (face[1 + row * stride + x / 8] >> (7 - x % 8)) & 1;
          bool us = false;
          if (g) {
            const int gx = x + g->x_origin;
            const int from_bottom = row - ours.cell_baseline() + g->y_origin;  // in the ink box
            if (gx >= 0 && gx < g->width && from_bottom >= 0 && from_bottom < g->height)
              us = g->pixel(gx, g->height - 1 - from_bottom);
          }
          same = same && fg == us;
        }
      if (!same) differing.insert(code);
    }
    EXPECT_EQ(differing, kRedrawn.at(id)) << theirs.name;
  }
}

TEST(FontFreeglut, StrokeFonts) {
  for (const auto font : {GlutStrokeFont::Roman, GlutStrokeFont::MonoRoman}) {
    const FgStrokeFont& theirs = font == GlutStrokeFont::Roman ? fgStrokeRoman : fgStrokeMonoRoman;
    EXPECT_NEAR(glut_stroke_height(font), theirs.height, 1e-3);
    std::string differing;
    for (int c = 32; c < 128; ++c) {
      const auto g = glut_stroke_glyph(font, char32_t(c));
      ASSERT_TRUE(g);
      const FgStrokeChar* ch = theirs.characters[c];
      ASSERT_TRUE(ch);
      // The same strokes. freeglut's Roman spaces its glyphs by GLUT's own side bearings,
      // which the Hershey data do not give: the shapes agree up to a shift in x (and the
      // advances differ: docs/raster.md). MonoRoman agrees exactly, advances too.
      bool same = g->strokes.size() == std::size_t(ch->number);
      double dx = 0;
      for (int s = 0; same && s < ch->number; ++s) {
        same = g->strokes[std::size_t(s)].size() == std::size_t(ch->strips[s].number);
        for (int v = 0; same && v < ch->strips[s].number; ++v) {
          const PointF p = g->strokes[std::size_t(s)][std::size_t(v)];
          const FgVertex q = ch->strips[s].vertices[v];
          if (s == 0 && v == 0) dx = font == GlutStrokeFont::MonoRoman ? 0 : q.x - p.x;
          same = std::abs(p.x + dx - q.x) < 0.01 && std::abs(p.y - q.y) < 0.01;
        }
      }
      if (font == GlutStrokeFont::MonoRoman) same = same && std::abs(g->advance - ch->right) < 0.01;
      if (!same) differing += char(c);
    }
    // GLUT drew these six with other glyphs than Hershey's Roman Simplex has (a straight
    // apostrophe, a longer slash, its own @ ^ _ and a DEL glyph).
    EXPECT_EQ(differing, "'/@^_\x7f") << theirs.name;
  }
}
