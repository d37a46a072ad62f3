// GL/glut.h's fonts: the seven bitmap fonts and two stroke fonts drawn through the current
// context (vc::app's text.hpp), with freeglut's checks and warnings.
#include "glut_font.hpp"

#include <GL/freeglut.h>

#include <cstdio>
#include <string_view>

#include "context.hpp"
#include "glut_state.hpp"
#include "vc/app/text.hpp"

using vc::capi::glut;
using vc::raster::BitmapFontId;
using vc::raster::GlutStrokeFont;

extern "C" {
// The handles' objects: only their addresses matter.
void* glutStrokeRoman = nullptr;
void* glutStrokeMonoRoman = nullptr;
void* glutBitmap9By15 = nullptr;
void* glutBitmap8By13 = nullptr;
void* glutBitmapTimesRoman10 = nullptr;
void* glutBitmapTimesRoman24 = nullptr;
void* glutBitmapHelvetica10 = nullptr;
void* glutBitmapHelvetica12 = nullptr;
void* glutBitmapHelvetica18 = nullptr;
}

namespace vc::capi {

int bitmap_font_id(const void* f) {
  if (f == &glutBitmap8By13) return int(BitmapFontId::Fixed8x13);
  if (f == &glutBitmap9By15) return int(BitmapFontId::Fixed9x15);
  if (f == &glutBitmapTimesRoman10) return int(BitmapFontId::TimesRoman10);
  if (f == &glutBitmapTimesRoman24) return int(BitmapFontId::TimesRoman24);
  if (f == &glutBitmapHelvetica10) return int(BitmapFontId::Helvetica10);
  if (f == &glutBitmapHelvetica12) return int(BitmapFontId::Helvetica12);
  if (f == &glutBitmapHelvetica18) return int(BitmapFontId::Helvetica18);
  return -1;
}

int stroke_font_id(const void* f) {
  if (f == &glutStrokeRoman) return int(GlutStrokeFont::Roman);
  if (f == &glutStrokeMonoRoman) return int(GlutStrokeFont::MonoRoman);
  return -1;
}

}  // namespace vc::capi

namespace {

std::string hex(const void* p) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%08x", unsigned(reinterpret_cast<std::uintptr_t>(p)));
  return buf;
}

// The font, or -1 after freeglut's warning.
int bitmap(const void* font, const char* function) {
  glut().require_init(function);
  const int id = vc::capi::bitmap_font_id(font);
  if (id < 0)
    glut().warning(std::string(function) + ": bitmap font " + hex(font) +
                   " not found. Make sure you're not passing a stroke font.");
  return id;
}
int stroke(const void* font, const char* function) {
  glut().require_init(function);
  const int id = vc::capi::stroke_font_id(font);
  if (id < 0)
    glut().warning(std::string(function) + ": stroke font " + hex(font) +
                   " not found. Make sure you're not passing a bitmap font.");
  return id;
}
std::string_view text(const unsigned char* s) {
  return s ? std::string_view(reinterpret_cast<const char*>(s)) : std::string_view();
}

}  // namespace

extern "C" {

void glutBitmapCharacter(void* font, int character) {
  const int id = bitmap(font, "glutBitmapCharacter");
  if (id < 0) return;
  vc::capi::gl_call_outside_begin([&](vc::capi::Context& c) {
    vc::app::bitmap_character(c.gl(), BitmapFontId(id), character);
  });
}
void glutBitmapString(void* font, const unsigned char* string) {
  const int id = bitmap(font, "glutBitmapString");
  if (id < 0 || !string) return;
  vc::capi::gl_call_outside_begin([&](vc::capi::Context& c) {
    vc::app::bitmap_string(c.gl(), BitmapFontId(id), text(string));
  });
}
int glutBitmapWidth(void* font, int character) {
  const int id = bitmap(font, "glutBitmapWidth");
  return id < 0 ? 0 : vc::app::bitmap_width(BitmapFontId(id), character);
}
int glutBitmapLength(void* font, const unsigned char* string) {
  const int id = bitmap(font, "glutBitmapLength");
  return id < 0 ? 0 : vc::app::bitmap_length(BitmapFontId(id), text(string));
}
int glutBitmapHeight(void* font) {
  const int id = bitmap(font, "glutBitmapHeight");
  return id < 0 ? 0 : vc::app::bitmap_height(BitmapFontId(id));
}

void glutStrokeCharacter(void* font, int character) {
  const int id = stroke(font, "glutStrokeCharacter");
  if (id < 0) return;
  vc::capi::gl_call_outside_begin([&](vc::capi::Context& c) {
    vc::app::stroke_character(c.gl(), GlutStrokeFont(id), character);
  });
}
void glutStrokeString(void* font, const unsigned char* string) {
  const int id = stroke(font, "glutStrokeString");
  if (id < 0 || !string) return;
  vc::capi::gl_call_outside_begin([&](vc::capi::Context& c) {
    vc::app::stroke_string(c.gl(), GlutStrokeFont(id), text(string));
  });
}
// freeglut rounds the advances to the nearest integer.
int glutStrokeWidth(void* font, int character) {
  const int id = stroke(font, "glutStrokeWidth");
  return id < 0 ? 0 : int(vc::app::stroke_width(GlutStrokeFont(id), character) + 0.5f);
}
GLfloat glutStrokeWidthf(void* font, int character) {
  const int id = stroke(font, "glutStrokeWidth");
  return id < 0 ? 0.f : vc::app::stroke_width(GlutStrokeFont(id), character);
}
int glutStrokeLength(void* font, const unsigned char* string) {
  const int id = stroke(font, "glutStrokeLength");
  return id < 0 ? 0 : int(vc::app::stroke_length(GlutStrokeFont(id), text(string)) + 0.5f);
}
GLfloat glutStrokeLengthf(void* font, const unsigned char* string) {
  const int id = stroke(font, "glutStrokeLength");
  return id < 0 ? 0.f : vc::app::stroke_length(GlutStrokeFont(id), text(string));
}
GLfloat glutStrokeHeight(void* font) {
  const int id = stroke(font, "glutStrokeHeight");
  return id < 0 ? 0.f : vc::app::stroke_height(GlutStrokeFont(id));
}

}  // extern "C"
