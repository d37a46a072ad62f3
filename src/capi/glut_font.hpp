#pragma once
// GLUT's font handles (GLUT_BITMAP_8_BY_13 ...: the addresses of exported objects).

namespace vc::capi {

// The raster::BitmapFontId of a bitmap font handle, or -1.
int bitmap_font_id(const void* font);
// The raster::GlutStrokeFont of a stroke font handle, or -1.
int stroke_font_id(const void* font);

}  // namespace vc::capi
