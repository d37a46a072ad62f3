/*
 * GLU's quadrics through the C API, held to Mesa's libGLU: gluSphere, gluCylinder (a cone
 * frustum), gluDisk and gluPartialDisk in every draw style (GLU_FILL, GLU_LINE,
 * GLU_SILHOUETTE, GLU_POINT), with smooth, flat and no normals, inside orientation, texture
 * coordinates on a checker texture, and the same drawn from a display list; lit, one small
 * viewport per case. Flat normals are not drawn in point and silhouette style: Mesa's libGLU
 * reads normal tables it never filled there. The filled ones and those drawn as lines and
 * points are two pictures, held to different tolerances (said below). The errors GLU reports
 * through GLU_ERROR (bad enums and values) are counted.
 */
#include <GL/gl.h>
#include <GL/glu.h>

#include "record.h"

#define CELL 40
#define COLS 8
#define ROWS 5
#define W (CELL * COLS)
#define H (CELL * ROWS)

static int cell_index = 0;
static int pass = 0; /* 0: the GLU_FILL cells, 1: the others */
static int glu_errors[8], glu_error_count = 0;

static void on_error(GLenum e) {
  if (glu_error_count < 8) glu_errors[glu_error_count] = (int)e;
  ++glu_error_count;
}

/* The next cell's viewport, camera and light. */
static void next_cell(void) {
  const int c = cell_index % COLS, r = cell_index / COLS;
  ++cell_index;
  glViewport(c * CELL, r * CELL, CELL, CELL);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, 1.0, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.0, -3.2, 2.4, 0.0, 0.0, 0.1, 0.0, 0.0, 1.0);
}

/* shape 0 sphere, 1 cylinder, 2 disk, 3 partial disk */
static void draw(GLUquadric* q, int shape) {
  switch (shape) {
    case 0:
      gluSphere(q, 0.9, 12, 8);
      break;
    case 1:
      glTranslatef(0.f, 0.f, -0.7f);
      gluCylinder(q, 0.8, 0.4, 1.4, 10, 3);
      break;
    case 2:
      gluDisk(q, 0.3, 1.0, 12, 3);
      break;
    default:
      gluPartialDisk(q, 0.0, 1.0, 10, 3, 30.0, 250.0);
      break;
  }
}

static void cell(GLUquadric* q, int shape, GLenum style, GLenum normals, GLenum orientation,
                 GLboolean texture) {
  next_cell();
  if ((style == GLU_FILL) != (pass == 0)) return;
  gluQuadricDrawStyle(q, style);
  gluQuadricNormals(q, normals);
  gluQuadricOrientation(q, orientation);
  gluQuadricTexture(q, texture);
  if (texture) glEnable(GL_TEXTURE_2D);
  glNormal3f(0.f, -0.6f, 0.8f); /* what GLU_NONE leaves in place */
  draw(q, shape);
  glDisable(GL_TEXTURE_2D);
}

int main(int argc, char** argv) {
  OSMesaContext ctx;
  GLUquadric* q;
  GLuint list;
  int s;
  static const GLenum styles[4] = {GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT};
  GLfloat light[4] = {0.3f, -0.5f, 1.f, 0.f}, diffuse[4] = {0.9f, 0.7f, 0.3f, 1.f};
  GLubyte checker[8][8][3];
  GLuint tex;
  int i, j;
  rec_open(argc, argv);
  ctx = rec_context(W, H);
  glClearColor(0.1f, 0.1f, 0.2f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glPointSize(2.f);
  for (i = 0; i < 8; ++i)
    for (j = 0; j < 8; ++j) {
      const GLubyte v = ((i + j) & 1) ? 255 : 60;
      checker[i][j][0] = v;
      checker[i][j][1] = (GLubyte)(255 - v / 2);
      checker[i][j][2] = (GLubyte)(i * 30);
    }
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);

  q = gluNewQuadric();
  gluQuadricCallback(q, GLU_ERROR, (_GLUfuncptr)on_error);
  list = glGenLists(1);
  for (pass = 0; pass < 2; ++pass) {
    cell_index = 0;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    /* Every shape in every style, smooth normals, outside. */
    for (s = 0; s < 4; ++s) {
      int k;
      for (k = 0; k < 4; ++k) cell(q, s, styles[k], GLU_SMOOTH, GLU_OUTSIDE, GL_FALSE);
    }
    /* Flat normals (fill and line), no normals, inside, textured. */
    for (s = 0; s < 4; ++s) {
      cell(q, s, GLU_FILL, GLU_FLAT, GLU_OUTSIDE, GL_FALSE);
      cell(q, s, GLU_LINE, GLU_FLAT, GLU_OUTSIDE, GL_FALSE);
      cell(q, s, GLU_FILL, GLU_NONE, GLU_OUTSIDE, GL_FALSE);
      cell(q, s, GLU_FILL, GLU_SMOOTH, GLU_INSIDE, GL_FALSE);
      cell(q, s, GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, GL_TRUE);
    }
    cell(q, 0, GLU_POINT, GLU_SMOOTH, GLU_INSIDE, GL_TRUE);
    cell(q, 1, GLU_LINE, GLU_NONE, GLU_INSIDE, GL_TRUE);
    if (pass == 0) {
      /* A display list records what GLU sends. */
      gluQuadricDrawStyle(q, GLU_FILL);
      gluQuadricNormals(q, GLU_SMOOTH);
      gluQuadricOrientation(q, GLU_OUTSIDE);
      gluQuadricTexture(q, GL_FALSE);
      glNewList(list, GL_COMPILE);
      gluCylinder(q, 0.6, 0.6, 1.2, 9, 2);
      glEndList();
      next_cell();
      glTranslatef(0.f, 0.f, -0.6f);
      glCallList(list);
      rec_error("fill_error");
      /* The filled quadrics: GL's geometry, the 0.5 % / 2 levels of the other GL tests. */
      rec_frame("fills", W, H, 0.005, 2);
    } else {
      rec_error("line_point_error");
      /* The quadrics drawn as lines and points, with the same GL calls as Mesa's libGLU
       * (capi.glu_quadric_calls): at most 1 % of the picture may differ by more than 8
       * levels (0.6 % do), because each GL puts the pixels of a 1-pixel line whose centres lie
       * near the line's edge by its own rules; the filled cells above agree. */
      rec_frame("lines_points", W, H, 0.01, 8);
    }
  }

  /* GLU's errors: bad enums leave the state, bad values draw nothing. */
  gluQuadricDrawStyle(q, GL_LINE);
  gluQuadricNormals(q, 7);
  gluQuadricOrientation(q, GLU_FLAT);
  gluSphere(q, 1.0, 1, 4);
  gluCylinder(q, -1.0, 1.0, 1.0, 8, 2);
  gluDisk(q, 0.5, 0.2, 8, 2);
  gluPartialDisk(q, 0.0, 1.0, 8, 0, 0.0, 90.0);
  rec_int("glu_error_count", glu_error_count);
  rec_ints("glu_errors", glu_error_count < 8 ? glu_error_count : 8, glu_errors);
  rec_error("final_error");
  gluDeleteQuadric(q);
  OSMesaDestroyContext(ctx);
  free(rec_buffer_mem);
  rec_close();
  return 0;
}
