/*
 * Per-fragment operations through the C API, held to Mesa: the stencil test with every
 * function and operation GL 1.x names (a shape written into the stencil buffer with the
 * colour mask off, then drawn through), the stencil buffer read back with glReadPixels and
 * the stencil state queried; the scissor test and a scissored, masked glClear; glColorMask;
 * glBlendFunc with constant colours, glBlendEquation (add, subtract, reverse subtract, min,
 * max) and glBlendColor; depth functions and glDepthMask.
 */
#include <GL/gl.h>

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

static void tri(float x, float y, float s) {
  glBegin(GL_TRIANGLES);
  glVertex2f(x, y);
  glVertex2f(x + s, y + 0.3f * s);
  glVertex2f(x + 0.4f * s, y + s);
  glEnd();
}

static void stencil(void) {
  static const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL,
                                  GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
  static unsigned char s[W * H];
  int i, sum[4] = {0, 0, 0, 0};
  GLint v;
  glClearStencil(1);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_STENCIL_TEST);
  /* Write 3 inside a triangle, invert inside another, increment, decrement: colour off. */
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glStencilFunc(GL_ALWAYS, 3, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  tri(4.3f, 4.2f, 30.f);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
  tri(20.6f, 10.1f, 28.f);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  tri(30.2f, 2.7f, 25.f);
  glStencilOp(GL_KEEP, GL_KEEP, GL_DECR);
  glStencilMask(0x0f);
  tri(2.2f, 25.3f, 20.f);
  glStencilMask(0xff);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  /* Draw through each comparison against 3 in its own band. */
  glStencilOp(GL_KEEP, GL_ZERO, GL_KEEP);
  for (i = 0; i < 8; ++i) {
    glStencilFunc(funcs[i], 3, 0xff);
    glColor3f((float)(i & 1), (float)((i >> 1) & 1), (float)((i >> 2) & 1) * 0.8f + 0.2f);
    glRectf((float)i * 8.f, 0.f, (float)i * 8.f + 8.f, (float)H);
  }
  glGetIntegerv(GL_STENCIL_FUNC, &v);
  rec_int("stencil_func", v);
  glGetIntegerv(GL_STENCIL_PASS_DEPTH_FAIL, &v);
  rec_int("stencil_depth_fail", v);
  glGetIntegerv(GL_STENCIL_VALUE_MASK, &v);
  rec_int("stencil_value_mask", v);
  glGetIntegerv(GL_STENCIL_WRITEMASK, &v);
  rec_int("stencil_write_mask", v);
  glStencilFunc(GL_ALWAYS, 300, 0x7f);
  glGetIntegerv(GL_STENCIL_REF, &v);
  rec_int("stencil_ref_clamped", v);
  glDisable(GL_STENCIL_TEST);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
  for (i = 0; i < W * H; ++i) sum[s[i] & 3] += 1;
  rec_ints("stencil_histogram", 4, sum);
}

static void blending(void) {
  static const GLenum eq[5] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN,
                               GL_MAX};
  int i;
  glClearColor(0.4f, 0.5f, 0.6f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendColor(0.2f, 0.7f, 0.4f, 0.5f);
  for (i = 0; i < 5; ++i) {
    glBlendEquation(eq[i]);
    glBlendFunc(i < 3 ? GL_CONSTANT_COLOR : GL_ONE, i < 3 ? GL_ONE_MINUS_CONSTANT_ALPHA : GL_ONE);
    glColor4f(0.9f, 0.3f * (float)i, 0.2f, 0.6f);
    glRectf(2.f + 12.f * (float)i, 2.f, 12.f + 12.f * (float)i, 20.f);
  }
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColor4f(1.f, 1.f, 0.f, 0.4f);
  tri(5.5f, 15.5f, 40.f);
  glBlendFunc(GL_DST_COLOR, GL_SRC_ALPHA_SATURATE);
  glColor4f(0.5f, 0.9f, 0.9f, 0.7f);
  tri(30.5f, 22.5f, 30.f);
  glDisable(GL_BLEND);
  /* Colour mask and a scissored clear of the colour buffer through it. */
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
  glEnable(GL_SCISSOR_TEST);
  glScissor(40, 30, 20, 14);
  glClearColor(1.f, 1.f, 1.f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT);
  glScissor(0, 24, 30, 24);
  glColor3f(0.1f, 0.9f, 0.9f);
  tri(-2.5f, 20.5f, 40.f);
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

static void depth(void) {
  static const GLenum funcs[4] = {GL_LESS, GL_GREATER, GL_EQUAL, GL_NOTEQUAL};
  int i;
  glClearDepth(0.5);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  for (i = 0; i < 4; ++i) {
    glDepthFunc(funcs[i]);
    glColor3f(1.f, 0.5f * (float)(i & 1), (float)(i >> 1));
    glBegin(GL_QUADS); /* from z = -1 (window 0) at the left to z = 1 (window 1) */
    glVertex3f(0.f, 12.f * (float)i, -1.f);
    glVertex3f((float)W, 12.f * (float)i, 1.f);
    glVertex3f((float)W, 12.f * (float)i + 11.f, 1.f);
    glVertex3f(0.f, 12.f * (float)i + 11.f, -1.f);
    glEnd();
  }
  glDepthMask(GL_FALSE);
  glDepthFunc(GL_ALWAYS);
  glColor3f(0.f, 1.f, 0.f);
  tri(20.5f, 20.5f, 20.f);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  glColor3f(0.f, 0.f, 1.f);
  tri(24.5f, 14.5f, 20.f); /* z = 0: passes only where the depth buffer holds > 0.5 */
  glDisable(GL_DEPTH_TEST);
}

int main(int argc, char **argv) {
  OSMesaContext ctx;
  rec_open(argc, argv);
  ctx = rec_context(W, H);
  ortho();
  stencil();
  rec_frame("stencil", W, H, 0.005, 2);
  blending();
  rec_frame("blend_masks_scissor", W, H, 0.005, 2);
  depth();
  rec_frame("depth", W, H, 0.005, 2);
  rec_error("no_error");
  OSMesaDestroyContext(ctx);
  free(rec_buffer_mem);
  rec_close();
  return 0;
}
