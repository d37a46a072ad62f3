/*
 * The raster position and glBitmap through the C API, held to Mesa: glRasterPos in several
 * forms through modelview and projection (valid and clipped positions, the raster colour
 * taken at the call, a lit raster colour), glWindowPos, bitmaps with unpack alignment,
 * row length, skipped pixels and rows and LSB-first bits, the pen moving by xmove/ymove, a
 * NULL bitmap that only moves, a bitmap in a display list, whole-pixel positions that float
 * rounding puts just short of a pixel corner, and bitmaps through the depth test, blending
 * and the colour mask.
 */
#define GL_GLEXT_PROTOTYPES 1 /* glWindowPos is GL 1.4: Mesa declares it in glext.h */
#include <GL/gl.h>
#include <GL/glext.h>

#include "record.h"

#define W 64
#define H 48

/* An 'F' of 7 x 9 bits, bottom row first, one byte a row. */
static const GLubyte letter_f[9] = {0xc0, 0xc0, 0xc0, 0xc0, 0xfc, 0xc0, 0xc0, 0xc0, 0xfe};

static void raster(void) {
  GLfloat pos[4], colour[4];
  GLint valid;
  glClearColor(0.1f, 0.1f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1, 1, -1, 1, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor3f(1, 1, 0);
  glRasterPos2f(-0.9f, -0.9f);
  glColor3f(0, 0, 1); /* the raster colour was taken at glRasterPos */
  glBitmap(7, 9, 0, 0, 8, 0, letter_f);
  glBitmap(7, 9, 0, 0, 8, 2, letter_f);
  glBitmap(7, 9, 2.5f, 1.5f, 8, 0, letter_f);
  glGetFloatv(GL_CURRENT_RASTER_POSITION, pos);
  rec_floats("raster_after_moves", 4, pos);
  glTranslatef(0.3f, 0.2f, 0.f);
  glRotatef(30.f, 0, 0, 1);
  glRasterPos3d(0.1, 0.1, 0.5);
  glGetFloatv(GL_CURRENT_RASTER_POSITION, pos);
  glGetFloatv(GL_CURRENT_RASTER_COLOR, colour);
  rec_floats("raster_transformed", 4, pos);
  rec_floats("raster_colour", 4, colour);
  glBitmap(7, 9, 0, 0, 0, 0, letter_f);
  glRasterPos2i(3, 0); /* outside the view volume: invalid, nothing drawn */
  glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
  rec_int("valid_outside", valid);
  glBitmap(7, 9, 0, 0, 8, 0, letter_f);
  glLoadIdentity();
  glColor3f(0, 1, 0);
  glWindowPos2i(40, 30);
  glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
  rec_int("valid_window_pos", valid);
  glBitmap(0, 0, 0, 0, 3.5f, -2.f, NULL); /* moves only */
  glBitmap(7, 9, 0, 0, 0, 0, letter_f);
  glGetFloatv(GL_CURRENT_RASTER_POSITION, pos);
  rec_floats("window_pos_moved", 4, pos);
}

static void unpack(void) {
  /* Row length 16 bits, skip 3 pixels and 1 row, alignment 2, LSB first. */
  static const GLubyte bits[2 * 2 * 8] = {0xff, 0xff, 0x81, 0x0f, 0x42, 0xf0, 0x24, 0x3c,
                                          0x18, 0xc3, 0x18, 0x99, 0x24, 0x66, 0x42, 0x55,
                                          0x81, 0xaa, 0xff, 0x00, 0x33, 0xcc, 0x0f, 0xf0,
                                          0xf0, 0x0f, 0xcc, 0x33, 0x00, 0xff, 0x55, 0xaa};
  GLuint list = glGenLists(1);
  glClear(GL_COLOR_BUFFER_BIT);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 16);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  glColor3f(1, 0.5f, 0.25f);
  glWindowPos2f(4.7f, 5.2f);
  glBitmap(11, 7, 0, 0, 12, 0, bits);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
  glBitmap(11, 7, 0, 0, 12, 0, bits);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  /* A display list keeps the bits as they were unpacked at compile time. */
  glNewList(list, GL_COMPILE);
  glBitmap(7, 9, 1, 1, 9, 1, letter_f);
  glEndList();
  glWindowPos2i(10, 25);
  glCallList(list);
  glCallList(list);
  glCallList(list);
  glDeleteLists(list, 1);
  /* Whole-pixel positions through glOrtho(0, 60, 0, 45) in a 60 x 45 viewport (a GLUT text
   * label's set-up): in float the window position falls a rounding error short of the pixel
   * corner, and the bitmap starts where Mesa's truncation puts it. */
  glViewport(0, 0, 60, 45);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  glOrtho(0, 60, 0, 45, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glLoadIdentity();
  {
    int i;
    for (i = 0; i < 6; ++i) {
      glRasterPos2i(1 + 9 * i, 36 - 5 * i);
      glBitmap(7, 9, 0, 0, 8, 0, letter_f);
    }
  }
  glPopMatrix();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  glViewport(0, 0, W, H);
}

/* Mesa 22 keeps consecutive bitmaps in a cache and draws them later, and a change of depth
 * test, blending or colour mask does not always flush it first (tried alone, each group below
 * draws as the specification says): glFinish after each group makes Mesa draw the bitmaps with
 * the state of their calls, which is what viscomp does anyway. */
static void fragment_ops(void) {
  GLfloat light_pos[4] = {0, 0, 1, 0}, diffuse[4] = {0.8f, 0.3f, 0.2f, 1};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, W, 0, H, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  /* A quad at z = 0 (window 0.5); bitmaps in front of it and behind it. */
  glEnable(GL_DEPTH_TEST);
  glColor3f(0.3f, 0.3f, 0.3f);
  glRectf(0, 0, 32, 48);
  glColor3f(1, 0, 0);
  glRasterPos3f(20, 10, 0.5f); /* in front: window z 0.25 < the quad's 0.5 */
  glBitmap(7, 9, 0, 0, 0, 0, letter_f);
  glRasterPos3f(20, 30, -0.5f); /* behind: window z 0.75 */
  glBitmap(7, 9, 0, 0, 0, 0, letter_f);
  glFinish();
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColor4f(0, 1, 1, 0.5f);
  glRasterPos2f(40, 10);
  glBitmap(7, 9, 0, 0, 0, 0, letter_f);
  glFinish();
  glDisable(GL_BLEND);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
  glColor3f(1, 1, 1);
  glRasterPos2f(50, 10);
  glBitmap(7, 9, 0, 0, 0, 0, letter_f);
  glFinish();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  /* The raster colour of a lit position. */
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glNormal3f(0, 0.6f, 0.8f);
  glRasterPos2f(45, 30);
  glDisable(GL_LIGHTING);
  glBitmap(7, 9, 0, 0, 0, 0, letter_f);
}

int main(int argc, char **argv) {
  OSMesaContext ctx;
  rec_open(argc, argv);
  ctx = rec_context(W, H);
  raster();
  rec_frame("raster_positions", W, H, 0, 0);
  unpack();
  rec_frame("unpack_modes_and_lists", W, H, 0, 0);
  fragment_ops();
  rec_frame("depth_blend_mask_lit", W, H, 0, 1);
  rec_error("no_error");
  OSMesaDestroyContext(ctx);
  free(rec_buffer_mem);
  rec_close();
  return 0;
}
