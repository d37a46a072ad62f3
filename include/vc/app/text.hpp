#pragma once
// GLUT's font calls drawn through a GL context (freeglut's fg_font.c): bitmap glyphs with
// glBitmap at the raster position, stroke glyphs as line strips under the modelview, each
// moving the pen by its advance. Metrics are freeglut's (vc::raster's font tables).

#include <string_view>

#include "vc/gl/context.hpp"
#include "vc/raster/font.hpp"

namespace vc::app {

// glutBitmapCharacter: codes 1..255 (others draw nothing); a code without a glyph advances by
// a space.
void bitmap_character(gl::Context& gl, raster::BitmapFontId font, int code);
// glutBitmapString: '\n' returns to the line's start and moves down by the font's height.
void bitmap_string(gl::Context& gl, raster::BitmapFontId font, std::string_view text);
int bitmap_width(raster::BitmapFontId font, int code);                // 0 outside 1..255
int bitmap_length(raster::BitmapFontId font, std::string_view text);  // the longest line
int bitmap_height(raster::BitmapFontId font);

// glutStrokeCharacter: codes 0..127 (others draw nothing): the glyph's strokes as line strips,
// then glTranslatef(advance, 0, 0).
void stroke_character(gl::Context& gl, raster::GlutStrokeFont font, int code);
// glutStrokeString: '\n' translates back to the line's start and down by the font's height.
void stroke_string(gl::Context& gl, raster::GlutStrokeFont font, std::string_view text);
float stroke_width(raster::GlutStrokeFont font, int code);  // the advance (0 outside 0..127)
float stroke_length(raster::GlutStrokeFont font, std::string_view text);  // longest line
float stroke_height(raster::GlutStrokeFont font);

}  // namespace vc::app
