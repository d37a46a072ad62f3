/*
 * Immediate mode and transformations through the C API, drawn by viscomp and by Mesa:
 * the ten primitive types, glColor/glVertex in many suffix forms, glRect, flat and smooth
 * shading, polygon mode per face, culling, point size and line width; then a perspective scene
 * of the matrix calls in f and d forms with push/pop, viewport, depth range and a clip plane.
 * Coordinates sit off pixel centres and edges so that no sample is a tie between the two
 * rasterisers' snapping. Lines and points: one pixel may be decided differently at a line's
 * end (GL's diamond-exit rule is implemented differently), hence the 1 % for that frame.
 */
#include <GL/gl.h>

#include "record.h"

#define W 128
#define H 96

static void cell(int i, float *x, float *y) {
  *x = 4.3f + (float)(i % 4) * 31.f;
  *y = 4.3f + (float)(i / 4) * 31.f;
}

static void primitives(void) {
  static const GLenum modes[10] = {GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP,
                                   GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS,
                                   GL_QUAD_STRIP, GL_POLYGON};
  int i;
  float x, y;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, W, 0, H, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(0.1f, 0.1f, 0.2f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT);
  for (i = 0; i < 10; ++i) {
    cell(i, &x, &y);
    glPointSize(i == 0 ? 3.f : 1.f);
    glLineWidth(i == 2 ? 3.f : 1.f);
    glBegin(modes[i]);
    glColor3ub(255, 40, 40);
    glVertex2f(x, y);
    glColor3f(0.2f, 1.f, 0.2f);
    glVertex2i((int)x + 22, (int)y + 3);
    glColor4d(0.2, 0.3, 1.0, 1.0);
    glVertex3f(x + 20.4f, y + 24.1f, 0.f);
    glColor3us(65535, 65535, 0);
    glVertex2d(x + 3.2, y + 21.6);
    glColor4ub(0, 200, 200, 255);
    glVertex4f(x + 11.1f, y + 12.7f, 0.f, 1.f);
    {
      GLfloat v[2];
      GLfloat c[3] = {1.f, 0.5f, 0.f};
      v[0] = x + 6.6f;
      v[1] = y + 2.2f;
      glColor3fv(c);
      glVertex2fv(v);
    }
    glEnd();
  }
}

static void shading(void) {
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glShadeModel(GL_FLAT);
  glBegin(GL_QUAD_STRIP);
  glColor3f(1, 0, 0);
  glVertex2f(5.5f, 5.5f);
  glVertex2f(5.5f, 40.5f);
  glColor3f(0, 1, 0);
  glVertex2f(30.5f, 8.5f);
  glVertex2f(30.5f, 38.5f);
  glColor3f(0, 0, 1);
  glVertex2f(60.5f, 5.5f);
  glVertex2f(60.5f, 42.5f);
  glEnd();
  glShadeModel(GL_SMOOTH);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2f(70.3f, 6.2f);
  glColor3f(0, 1, 0);
  glVertex2f(122.7f, 20.1f);
  glColor3f(0, 0, 1);
  glVertex2f(90.4f, 60.6f);
  glEnd();
  /* glRect in every form, a counter-clockwise and a clockwise one. */
  glColor3f(1, 1, 1);
  glRectf(5.5f, 50.5f, 25.5f, 70.5f);
  glColor3f(1, 0, 1);
  glRecti(60, 90, 30, 52);
  {
    GLdouble a[2] = {100.5, 70.5}, b[2] = {120.5, 90.5};
    GLshort sa[2] = {5, 75}, sb[2] = {20, 92};
    glColor3f(0, 1, 1);
    glRectdv(a, b);
    glColor3f(1, 1, 0);
    glRectsv(sa, sb);
  }
}

static void polygon_modes(void) {
  glClear(GL_COLOR_BUFFER_BIT);
  glPolygonMode(GL_FRONT, GL_FILL);
  glPolygonMode(GL_BACK, GL_LINE);
  glColor3f(0.9f, 0.6f, 0.1f);
  glRectf(8.3f, 8.3f, 50.7f, 40.6f); /* front: filled */
  glRectf(110.6f, 8.3f, 64.2f, 40.6f); /* back: outlined */
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT);
  glColor3f(0.3f, 0.9f, 0.3f);
  glRectf(8.3f, 50.3f, 50.7f, 88.6f); /* culled */
  glRectf(110.6f, 50.3f, 64.2f, 88.6f); /* back, kept, outlined */
  glDisable(GL_CULL_FACE);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

static void cube(void) {
  static const GLfloat v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                  {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  static const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                              {2, 3, 7, 6}, {0, 4, 7, 3}, {1, 2, 6, 5}};
  int i, k;
  glBegin(GL_QUADS);
  for (i = 0; i < 6; ++i) {
    glColor3f(i & 1 ? 1.f : 0.3f, i & 2 ? 1.f : 0.3f, i & 4 ? 1.f : 0.4f);
    for (k = 0; k < 4; ++k) glVertex3fv(v[f[i][k]]);
  }
  glEnd();
}

static void transforms(void) {
  GLdouble plane[4] = {1.0, 0.2, 0.0, 0.3};
  GLdouble m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -7, 1};
  glClearColor(0.05f, 0.05f, 0.05f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.8, 0.8, -0.6, 0.6, 1.5, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(m);
  glPushMatrix();
  glTranslated(-1.8, 0.4, 0.0);
  glRotated(35.0, 1.0, 1.0, 0.0);
  glScalef(0.8f, 0.8f, 0.8f);
  cube();
  glPopMatrix();
  glPushMatrix();
  glTranslatef(1.6f, -0.3f, -1.f);
  glRotatef(-50.f, 0.3f, 1.f, 0.2f);
  glClipPlane(GL_CLIP_PLANE0, plane);
  glEnable(GL_CLIP_PLANE0);
  cube();
  glDisable(GL_CLIP_PLANE0);
  glPopMatrix();
  /* A second viewport with its own depth range and an orthographic view. */
  glViewport(80, 56, 44, 36);
  glDepthRange(0.0, 0.5);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-2, 2, -2, 2, -5, 5);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glRotatef(20.f, 1.f, 0.f, 0.f);
  glRotatef(30.f, 0.f, 1.f, 0.f);
  cube();
  glViewport(0, 0, W, H);
  glDepthRange(0.0, 1.0);
  glDisable(GL_DEPTH_TEST);
}

int main(int argc, char **argv) {
  OSMesaContext ctx;
  rec_open(argc, argv);
  ctx = rec_context(W, H);
  primitives();
  rec_frame("primitives", W, H, 0.01, 2);
  shading();
  rec_frame("shading_rect", W, H, 0.005, 2);
  polygon_modes();
  rec_frame("polygon_modes", W, H, 0.01, 2);
  transforms();
  rec_frame("transforms", W, H, 0.005, 2);
  rec_error("no_error");
  OSMesaDestroyContext(ctx);
  free(rec_buffer_mem);
  rec_close();
  return 0;
}
