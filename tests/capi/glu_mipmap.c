/*
 * GLU's image scaling and mipmaps through the C API, held to Mesa's libGLU: gluScaleImage of
 * an RGB image read with unpack modes (row length, skipped pixels and rows, alignment) to an
 * odd size, down and up, into bytes and floats; gluBuild2DMipmaps of a 6×5 image (rescaled to
 * GLU's power of two, 8×4, then halved to 1×1) and gluBuild2DMipmapLevels of an 8×8 one,
 * each level drawn by a quad of its own size with GL_NEAREST_MIPMAP_NEAREST, so that every
 * pixel is one texel of that level; and GLU's errors for bad arguments.
 */
#include <GL/gl.h>
#include <GL/glu.h>

#include "record.h"

#define W 64
#define H 16

/* Draws levels 0..3 of the bound texture of level-0 size w × h side by side. */
static void draw_levels(int w, int h, int x0) {
  int l;
  for (l = 0; l < 4; ++l) {
    const int lw = w >> l > 0 ? w >> l : 1, lh = h >> l > 0 ? h >> l : 1;
    glBegin(GL_QUADS);
    glTexCoord2f(0.f, 0.f);
    glVertex2i(x0, 0);
    glTexCoord2f(1.f, 0.f);
    glVertex2i(x0 + lw, 0);
    glTexCoord2f(1.f, 1.f);
    glVertex2i(x0 + lw, lh);
    glTexCoord2f(0.f, 1.f);
    glVertex2i(x0, lh);
    glEnd();
    x0 += lw + 1;
  }
}

int main(int argc, char** argv) {
  OSMesaContext ctx;
  /* 7 × 5 RGB pixels inside rows of 9 pixels (27 bytes, padded to 28 by alignment 4), one
   * row and one pixel skipped. */
  static GLubyte src[7 * 28];
  static GLubyte out[5 * 3 * 3 + 64];
  static GLfloat outf[11 * 9 * 3];
  static GLubyte img6x5[5][6][4], img8[8][8][3];
  GLuint tex[2];
  int i, j, values[64];
  rec_open(argc, argv);
  ctx = rec_context(W, H);
  for (i = 0; i < (int)sizeof src; ++i) src[i] = (GLubyte)((i * 37 + (i / 28) * 11) & 255);

  glPixelStorei(GL_UNPACK_ROW_LENGTH, 9);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  rec_int("scale_down",
          gluScaleImage(GL_RGB, 7, 5, GL_UNSIGNED_BYTE, src, 5, 3, GL_UNSIGNED_BYTE, out));
  for (i = 0; i < 45; ++i) values[i] = out[i];
  rec_ints("scaled_down", 45, values);
  rec_int("scale_up", gluScaleImage(GL_RGB, 7, 5, GL_UNSIGNED_BYTE, src, 11, 9, GL_FLOAT, outf));
  rec_floats("scaled_up_row0", 33, outf);
  rec_floats("scaled_up_row8", 33, outf + 8 * 33);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);

  for (j = 0; j < 5; ++j)
    for (i = 0; i < 6; ++i) {
      img6x5[j][i][0] = (GLubyte)(i * 50);
      img6x5[j][i][1] = (GLubyte)(j * 60);
      img6x5[j][i][2] = (GLubyte)((i + j) & 1 ? 255 : 0);
      img6x5[j][i][3] = 255;
    }
  for (j = 0; j < 8; ++j)
    for (i = 0; i < 8; ++i) {
      img8[j][i][0] = (GLubyte)((i * 31 + j * 7) & 255);
      img8[j][i][1] = (GLubyte)(i == j ? 255 : 20);
      img8[j][i][2] = (GLubyte)(j * 36);
    }
  glGenTextures(2, tex);
  glBindTexture(GL_TEXTURE_2D, tex[0]);
  rec_int("build2d",
          gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 6, 5, GL_RGBA, GL_UNSIGNED_BYTE, img6x5));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, tex[1]);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  rec_int("build2d_levels", gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGB, 8, 8, GL_RGB,
                                                   GL_UNSIGNED_BYTE, 0, 0, 3, img8));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);

  glClearColor(0.f, 0.f, 0.f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(0.0, W, 0.0, H);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glBindTexture(GL_TEXTURE_2D, tex[0]);
  draw_levels(8, 4, 0);
  glBindTexture(GL_TEXTURE_2D, tex[1]);
  draw_levels(8, 8, 24);
  rec_error("draw_error");
  /* Every pixel is one texel of a level: exact. */
  rec_frame("levels", W, H, 0.0, 0);

  rec_int("bad_size",
          gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 0, 4, GL_RGB, GL_UNSIGNED_BYTE, img8));
  rec_int("bad_format",
          gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 4, 4, GL_RGB + 100, GL_UNSIGNED_BYTE, img8));
  rec_int("bad_type", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 4, 4, GL_RGB, GL_RGB, img8));
  rec_int("bad_packed",
          gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 4, 4, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, img8));
  rec_int("scale_bad",
          gluScaleImage(GL_RGB, -1, 4, GL_UNSIGNED_BYTE, src, 2, 2, GL_UNSIGNED_BYTE, out));
  rec_error("final_error");
  OSMesaDestroyContext(ctx);
  free(rec_buffer_mem);
  rec_close();
  return 0;
}
