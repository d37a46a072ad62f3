/*
 * Fog, the alpha test, the logic op, line and polygon stipple and the accumulation buffer
 * through the C API, held to Mesa: LINEAR, EXP and EXP2 fog on a receding lit plane; the
 * alpha test with several functions over a ramp; glLogicOp (XOR, AND_REVERSE, INVERT); a
 * stippled line strip and loop with factors 1 and 3; a polygon stipple given with GL_UNPACK_LSB_FIRST
 * and read back; an accumulation-buffer antialiasing pass (four jittered frames with
 * GL_ACCUM, GL_RETURN), GL_LOAD, GL_MULT, GL_ADD and a scissored glClear of the accumulation
 * buffer; and the state queries with GL's errors.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <string.h>

#include "record.h"

#define W 64
#define H 48

static void ortho(void) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, W, 0, H, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

static void rect(float x0, float y0, float x1, float y1) {
  glBegin(GL_QUADS);
  glVertex2f(x0, y0);
  glVertex2f(x1, y0);
  glVertex2f(x1, y1);
  glVertex2f(x0, y1);
  glEnd();
}

static void fog(void) {
  static const float colour[4] = {0.6f, 0.7f, 0.9f, 1.f};
  static const GLint modes[3] = {GL_LINEAR, GL_EXP, GL_EXP2};
  int m;
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5, 0.5, -0.375, 0.375, 1, 30);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_FOG);
  glFogfv(GL_FOG_COLOR, colour);
  glFogf(GL_FOG_START, 2.f);
  glFogf(GL_FOG_END, 14.f);
  glFogf(GL_FOG_DENSITY, 0.18f);
  for (m = 0; m < 3; ++m) {
    const float x = -1.5f + 1.05f * (float)m;
    glFogi(GL_FOG_MODE, modes[m]);
    glBegin(GL_QUADS);
    glColor3f(1.f, 0.3f, 0.1f);
    glVertex3f(x, -1.f, -1.5f);
    glVertex3f(x + 1.f, -1.f, -1.5f);
    glColor3f(0.2f, 0.9f, 0.3f);
    glVertex3f(x + 1.f, -1.f, -20.f);
    glVertex3f(x, -1.f, -20.f);
    glEnd();
  }
  glDisable(GL_FOG);
  ortho();
}

static void alpha_logic(void) {
  static const GLenum funcs[4] = {GL_LESS, GL_GEQUAL, GL_EQUAL, GL_NOTEQUAL};
  int i;
  glClearColor(0.3f, 0.1f, 0.5f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_ALPHA_TEST);
  for (i = 0; i < 4; ++i) {
    glAlphaFunc(funcs[i], i == 2 ? 0.f : 0.5f);
    glBegin(GL_QUADS); /* alpha from 0 at the left to 1 at the right */
    glColor4f(1.f, 0.8f, 0.2f * (float)i, 0.f);
    glVertex2f(0.f, 6.f * (float)i);
    glColor4f(0.2f, 0.8f, 1.f, 1.f);
    glVertex2f((float)W, 6.f * (float)i);
    glVertex2f((float)W, 6.f * (float)i + 5.f);
    glColor4f(1.f, 0.8f, 0.2f * (float)i, 0.f);
    glVertex2f(0.f, 6.f * (float)i + 5.f);
    glEnd();
  }
  glDisable(GL_ALPHA_TEST);
  glEnable(GL_COLOR_LOGIC_OP);
  glLogicOp(GL_XOR);
  glColor3f(0.f, 1.f, 1.f);
  rect(4.f, 26.f, 24.f, 46.f);
  glLogicOp(GL_AND_REVERSE);
  glColor3f(1.f, 0.5f, 1.f);
  rect(18.f, 20.f, 40.f, 36.f);
  glLogicOp(GL_INVERT);
  rect(34.f, 30.f, 60.f, 46.f);
  glDisable(GL_COLOR_LOGIC_OP);
}

static void stipples(void) {
  static GLubyte mask[32 * 4 + 8];
  GLubyte back[32 * 4];
  int i, same = 1;
  for (i = 0; i < (int)sizeof mask; ++i) mask[i] = (GLubyte)(i * 29 + 7);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(1, 0xF0F3);
  glColor3f(1.f, 1.f, 0.f);
  glBegin(GL_LINE_STRIP);
  glVertex2f(2.5f, 2.5f);
  glVertex2f(40.5f, 9.5f);
  glVertex2f(60.5f, 3.5f);
  glEnd();
  glLineStipple(3, 0x5A3C);
  glColor3f(0.f, 1.f, 1.f);
  glBegin(GL_LINE_LOOP);
  glVertex2f(4.5f, 14.5f);
  glVertex2f(58.5f, 15.5f);
  glVertex2f(30.5f, 22.5f);
  glEnd();
  glBegin(GL_LINES);
  glVertex2f(6.5f, 18.5f);
  glVertex2f(22.5f, 21.5f);
  glEnd();
  glDisable(GL_LINE_STIPPLE);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
  glPolygonStipple(mask);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
  glEnable(GL_POLYGON_STIPPLE);
  glColor3f(1.f, 0.4f, 0.7f);
  glBegin(GL_TRIANGLES);
  glVertex2f(3.f, 24.f);
  glVertex2f(61.f, 26.f);
  glVertex2f(20.f, 47.f);
  glEnd();
  glDisable(GL_POLYGON_STIPPLE);
  glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);
  glGetPolygonStipple(back);
  glPixelStorei(GL_PACK_LSB_FIRST, GL_FALSE);
  for (i = 0; i < 32 * 4; ++i) same &= back[i] == mask[i];
  rec_int("stipple_read_back", same);
}

/* Four frames with sub-pixel jitter accumulated at 1/4 each: the classic antialiasing pass. */
static void accumulation(void) {
  static const float jitter[4][2] = {{0.125f, 0.375f}, {0.375f, -0.125f}, {-0.125f, -0.375f},
                                     {-0.375f, 0.125f}};
  int j;
  glClearAccum(0.f, 0.f, 0.f, 0.f);
  glClear(GL_ACCUM_BUFFER_BIT);
  for (j = 0; j < 4; ++j) {
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glPushMatrix();
    glTranslatef(jitter[j][0], jitter[j][1], 0.f);
    glBegin(GL_TRIANGLES);
    glColor3f(1.f, 0.5f, 0.f);
    glVertex2f(3.f, 3.f);
    glColor3f(0.f, 0.6f, 1.f);
    glVertex2f(60.f, 12.f);
    glColor3f(0.9f, 0.9f, 0.2f);
    glVertex2f(14.f, 44.f);
    glEnd();
    glPopMatrix();
    glAccum(GL_ACCUM, 0.25f);
  }
  glAccum(GL_RETURN, 1.f);
  rec_frame("accum_antialias", W, H, 0.005, 2);
  /* LOAD, MULT, ADD, a masked RETURN above 1 (clamped), a scissored accumulation clear. */
  glAccum(GL_LOAD, 0.5f);
  glAccum(GL_MULT, 1.5f);
  glAccum(GL_ADD, 0.1f);
  glEnable(GL_SCISSOR_TEST);
  glScissor(40, 20, 20, 20);
  glClearAccum(0.2f, -0.3f, 0.9f, 0.5f);
  glClear(GL_ACCUM_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
  glAccum(GL_RETURN, 1.6f);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  rec_frame("accum_ops", W, H, 0.005, 2);
}

static void queries(void) {
  GLint v[8];
  GLfloat f[8];
  glFogi(GL_FOG_MODE, GL_EXP2);
  glFogf(GL_FOG_DENSITY, 0.5f);
  glFogf(GL_FOG_START, -1.f);
  glFogf(GL_FOG_END, 7.f);
  glGetIntegerv(GL_FOG_MODE, &v[0]);
  glAlphaFunc(GL_GREATER, 1.5f); /* clamped to 1 */
  glGetIntegerv(GL_ALPHA_TEST_FUNC, &v[1]);
  glLogicOp(GL_NAND);
  glGetIntegerv(GL_LOGIC_OP_MODE, &v[2]);
  glLineStipple(300, 0xBEEF); /* factor clamped to 256 */
  glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &v[3]);
  glGetIntegerv(GL_LINE_STIPPLE_PATTERN, &v[4]);
  glEnable(GL_FOG);
  v[5] = glIsEnabled(GL_FOG);
  glDisable(GL_FOG);
  glGetIntegerv(GL_ACCUM_RED_BITS, &v[6]);
  v[7] = v[6] > 0;
  v[6] = 0;
  rec_ints("state", 8, v);
  glGetFloatv(GL_FOG_DENSITY, &f[0]);
  glGetFloatv(GL_FOG_START, &f[1]);
  glGetFloatv(GL_FOG_END, &f[2]);
  glGetFloatv(GL_ALPHA_TEST_REF, &f[3]);
  glClearAccum(0.25f, -0.5f, 2.f, 1.f);
  glGetFloatv(GL_ACCUM_CLEAR_VALUE, &f[4]);
  rec_floats("values", 8, f);
  rec_error("queries_error");
  glFogi(GL_FOG_MODE, GL_LINEAR_MIPMAP_LINEAR);
  v[0] = (GLint)glGetError();
  glFogf(GL_FOG_DENSITY, -1.f);
  v[1] = (GLint)glGetError();
  glAlphaFunc(GL_LINEAR, 0.f);
  v[2] = (GLint)glGetError();
  glLogicOp(GL_NEVER);
  v[3] = (GLint)glGetError();
  glAccum(GL_LINEAR, 1.f);
  v[4] = (GLint)glGetError();
  glBegin(GL_POINTS);
  glAccum(GL_RETURN, 1.f);
  glEnd();
  v[5] = (GLint)glGetError();
  rec_ints("errors", 6, v);
}

int main(int argc, char **argv) {
  OSMesaContext ctx, plain;
  unsigned char *buffer;
  GLint v;
  rec_open(argc, argv);
  /* 16 accumulation bits per channel: what Mesa gives a context asked for them. */
  ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
  buffer = (unsigned char *)calloc((size_t)W * H, 4);
  if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
    fprintf(stderr, "cannot make an OSMesa context with an accumulation buffer\n");
    return 1;
  }
  ortho();
  fog();
  rec_frame("fog", W, H, 0.005, 2);
  alpha_logic();
  rec_frame("alpha_logic", W, H, 0.005, 2);
  stipples();
  rec_frame("stipples", W, H, 0.005, 2);
  accumulation();
  queries();
  /* Without an accumulation buffer glAccum is GL_INVALID_OPERATION. */
  plain = rec_context(8, 8);
  glAccum(GL_ACCUM, 1.f);
  v = (GLint)glGetError();
  rec_int("no_accum_buffer", v);
  OSMesaDestroyContext(plain);
  OSMesaDestroyContext(ctx);
  free(rec_buffer_mem);
  free(buffer);
  rec_close();
  return 0;
}
