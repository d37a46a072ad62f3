/*
 * The OSMesa interface, held to Mesa's libOSMesa: rendering into user buffers of each format
 * (RGBA, BGRA, ARGB bytes; RGBA floats; not RGB and BGR, which viscomp writes too: Mesa 22's
 * gallium OSMesa refuses BGR and scrambles drawn RGB rows, so neither can be held to it), OSMesaPixelStore's row length and Y_UP,
 * OSMesaGetIntegerv, OSMesaGetColorBuffer, OSMesaGetDepthBuffer, OSMesaGetProcAddress, and two
 * contexts drawn in turn, each keeping its own state and buffer.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <string.h>

#include "record.h"

#define W 40
#define H 30

static void scene(float r) {
  glClearColor(0.1f, 0.2f, 0.3f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, W, 0, H, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_TRIANGLES);
  glColor4f(r, 0.2f, 0.1f, 0.5f);
  glVertex2f(2.5f, 2.5f);
  glColor4f(0.1f, 1.f, 0.2f, 1.f);
  glVertex2f(37.5f, 6.5f);
  glColor4f(0.2f, 0.3f, 1.f, 0.25f);
  glVertex2f(12.5f, 27.5f);
  glEnd();
}

/* A buffer of `channels` bytes per pixel, `row` pixels per row, as RGBA bottom-up. */
static void to_rgba(const unsigned char *src, int channels, const int *order, int row,
                    int y_up, unsigned char *out) {
  int x, y, c;
  for (y = 0; y < H; ++y)
    for (x = 0; x < W; ++x) {
      const unsigned char *s = src + ((y_up ? y : H - 1 - y) * row + x) * channels;
      unsigned char *d = out + (y * W + x) * 4;
      for (c = 0; c < 4; ++c) d[c] = 255;
      for (c = 0; c < channels; ++c) d[order[c]] = s[c];
    }
}

static void format_case(const char *name, GLenum format, int channels, const int *order,
                        int row, int y_up) {
  static unsigned char buf[64 * H * 4], rgba[W * H * 4];
  OSMesaContext c = OSMesaCreateContextExt(format, 24, 8, 0, NULL);
  GLint v;
  char label[64];
  memset(buf, 0, sizeof buf);
  rec_int(name, c != NULL && OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H));
  if (row) OSMesaPixelStore(OSMESA_ROW_LENGTH, row);
  if (!y_up) OSMesaPixelStore(OSMESA_Y_UP, 0);
  scene(1.f);
  glFinish();
  to_rgba(buf, channels, order, row ? row : W, y_up, rgba);
  rec_buffer(name, W, H, rgba, 0.005, 2);
  OSMesaGetIntegerv(OSMESA_FORMAT, &v);
  sprintf(label, "%s.format", name);
  rec_int(label, v);
  OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v);
  sprintf(label, "%s.row_length", name);
  rec_int(label, v);
  OSMesaGetIntegerv(OSMESA_Y_UP, &v);
  sprintf(label, "%s.y_up", name);
  rec_int(label, v);
  OSMesaDestroyContext(c);
}

int main(int argc, char **argv) {
  static const int rgba[4] = {0, 1, 2, 3}, bgra[4] = {2, 1, 0, 3}, argb[4] = {3, 0, 1, 2};
  static float fbuf[W * H * 4];
  static unsigned char a[W * H * 4], b[W * H * 4], bytes[W * H * 4];
  OSMesaContext c1, c2;
  GLint w, h, f, bpv, v;
  void *p;
  int i;
  rec_open(argc, argv);
  format_case("rgba", OSMESA_RGBA, 4, rgba, 0, 1);
  format_case("bgra", OSMESA_BGRA, 4, bgra, 0, 1);
  format_case("argb", OSMESA_ARGB, 4, argb, 0, 1);
  format_case("rgba_row64_ydown", OSMESA_RGBA, 4, rgba, 64, 0);

  /* Float buffer. */
  c1 = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
  rec_int("float_current", OSMesaMakeCurrent(c1, fbuf, GL_FLOAT, W, H));
  scene(0.6f);
  glFinish();
  for (i = 0; i < W * H * 4; ++i) bytes[i] = (unsigned char)(fbuf[i] * 255.f + 0.5f);
  rec_buffer("float_rgba", W, H, bytes, 0.005, 2);
  OSMesaGetIntegerv(OSMESA_TYPE, &v);
  rec_int("float_type", v);
  OSMesaDestroyContext(c1);

  /* Two contexts in turn: each keeps its own state and renders into its own buffer. */
  c1 = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
  c2 = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
  OSMesaMakeCurrent(c1, a, GL_UNSIGNED_BYTE, W, H);
  glShadeModel(GL_FLAT);
  scene(1.f);
  OSMesaMakeCurrent(c2, b, GL_UNSIGNED_BYTE, W, H);
  rec_int("c2_current", OSMesaGetCurrentContext() == c2);
  glGetIntegerv(GL_SHADE_MODEL, &v);
  rec_int("c2_shade_model", v);
  scene(0.3f);
  OSMesaMakeCurrent(c1, a, GL_UNSIGNED_BYTE, W, H);
  glGetIntegerv(GL_SHADE_MODEL, &v);
  rec_int("c1_shade_model", v);
  glEnable(GL_DEPTH_TEST);
  glBegin(GL_QUADS);
  glColor3f(1, 1, 1);
  glVertex3f(20.5f, 10.5f, 0.5f);
  glVertex3f(35.5f, 10.5f, 0.5f);
  glVertex3f(35.5f, 25.5f, 0.5f);
  glVertex3f(20.5f, 25.5f, 0.5f);
  glEnd();
  glFinish();
  rec_buffer("context1", W, H, a, 0.005, 2);
  OSMesaMakeCurrent(c2, b, GL_UNSIGNED_BYTE, W, H);
  glFinish();
  rec_buffer("context2", W, H, b, 0.005, 2);
  rec_int("get_colour_buffer", OSMesaGetColorBuffer(c1, &w, &h, &f, &p));
  rec_int("colour_buffer_is_user_buffer", p == (void *)a);
  rec_int("colour_buffer_w", w);
  rec_int("colour_buffer_h", h);
  rec_int("colour_buffer_format", f);
  rec_int("get_depth_buffer", OSMesaGetDepthBuffer(c1, &w, &h, &bpv, &p));
  rec_int("depth_bytes", bpv);
  if (p) {
    /* The quad at z = 0.5 (window depth 0.25) and the cleared far value, 24-bit depth. */
    const unsigned int *z = (const unsigned int *)p;
    int zs[2];
    zs[0] = (int)(z[15 * W + 25] & 0xffffffu);
    zs[1] = (int)(z[2 * W + 2] & 0xffffffu);
    rec_ints("depth_values", 2, zs);
  }
  rec_int("c2_depth_buffer", OSMesaGetDepthBuffer(c2, &w, &h, &bpv, &p));
  rec_int("c2_depth_bytes", bpv);
  OSMesaGetIntegerv(OSMESA_WIDTH, &w);
  OSMesaGetIntegerv(OSMESA_HEIGHT, &h);
  rec_int("width", w);
  rec_int("height", h);
  /* Mesa answers with its dispatch stubs, not the exported functions, and for any name that
   * starts with "gl": only non-NULL and NULL are compared. */
  rec_int("proc_glBegin", OSMesaGetProcAddress("glBegin") != NULL);
  rec_int("proc_osmesa", OSMesaGetProcAddress("OSMesaGetCurrentContext") != NULL);
  rec_int("proc_unknown", OSMesaGetProcAddress("vcNoSuchFunction") == NULL);
  rec_int("make_current_bad_type", OSMesaMakeCurrent(c1, a, GL_SHORT, W, H));
  rec_int("release", OSMesaMakeCurrent(NULL, NULL, 0, 0, 0));
  rec_int("none_current", OSMesaGetCurrentContext() == NULL);
  OSMesaDestroyContext(c1);
  OSMesaDestroyContext(c2);
  rec_close();
  return 0;
}
