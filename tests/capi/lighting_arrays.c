/*
 * Lighting and vertex arrays through the C API, drawn by viscomp and by Mesa: a sphere of
 * glDrawElements quads lit by a directional, a positional (attenuated) and a spot light set
 * under different modelviews, local viewer, two-sided lighting with a back material,
 * glColorMaterial, GL_NORMALIZE and GL_RESCALE_NORMAL under a scaled modelview, flat shading,
 * and the array calls: glDrawArrays, glDrawElements with byte/short/int indices,
 * glDrawRangeElements, glArrayElement, glInterleavedArrays, double and short positions,
 * unsigned-byte colours. Lighting: each side evaluates GL's equation in float; Mesa's pow()
 * for specular and spot terms is llvmpipe's polynomial, a level or two off (gl.md).
 */
#include <GL/gl.h>
#include <math.h>
#include <string.h>

#include "record.h"

#define W 96
#define H 72
#define SL 20
#define ST 12

static GLfloat pos[(SL + 1) * (ST + 1)][3];
static GLushort quads[SL * ST * 4];

static void make_sphere(void) {
  int i, j, k = 0;
  for (j = 0; j <= ST; ++j)
    for (i = 0; i <= SL; ++i) {
      double th = 3.14159265358979 * j / ST, ph = 2 * 3.14159265358979 * i / SL;
      GLfloat *p = pos[j * (SL + 1) + i];
      p[0] = (GLfloat)(sin(th) * cos(ph));
      p[1] = (GLfloat)cos(th);
      p[2] = (GLfloat)(-sin(th) * sin(ph));
    }
  for (j = 0; j < ST; ++j)
    for (i = 0; i < SL; ++i) {
      quads[k++] = (GLushort)(j * (SL + 1) + i);
      quads[k++] = (GLushort)((j + 1) * (SL + 1) + i);
      quads[k++] = (GLushort)((j + 1) * (SL + 1) + i + 1);
      quads[k++] = (GLushort)(j * (SL + 1) + i + 1);
    }
}

static void sphere(void) {
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, pos);
  glNormalPointer(GL_FLOAT, 0, pos);
  glDrawElements(GL_QUADS, SL * ST * 4, GL_UNSIGNED_SHORT, quads);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

static void camera(void) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5 * W / H, 0.5 * W / H, -0.5, 0.5, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.f, 0.f, -4.f);
}

static void lights(void) {
  GLfloat dir[4] = {1.f, 1.f, 1.f, 0.f}, white[4] = {1, 1, 1, 1};
  GLfloat p1[4] = {-2.f, 0.5f, 1.5f, 1.f}, red[4] = {1.f, 0.3f, 0.2f, 1.f};
  GLfloat p2[4] = {0.f, -2.5f, 1.f, 1.f}, sd[3] = {0.f, 1.f, -0.3f}, blue[4] = {0.2f, 0.4f, 1.f, 1};
  GLfloat spec[4] = {0.7f, 0.7f, 0.7f, 1.f}, diff[4] = {0.6f, 0.6f, 0.5f, 1.f};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  camera();
  glLightfv(GL_LIGHT0, GL_POSITION, dir);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glEnable(GL_LIGHT0);
  glPushMatrix();
  glRotatef(40.f, 0.f, 1.f, 0.f); /* light 1's position is taken under this modelview */
  glLightfv(GL_LIGHT1, GL_POSITION, p1);
  glPopMatrix();
  glLightfv(GL_LIGHT1, GL_DIFFUSE, red);
  glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 0.5f);
  glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.2f);
  glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.05f);
  glEnable(GL_LIGHT1);
  glLightfv(GL_LIGHT2, GL_POSITION, p2);
  glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, sd);
  glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 40.f);
  glLighti(GL_LIGHT2, GL_SPOT_EXPONENT, 8);
  glLightfv(GL_LIGHT2, GL_DIFFUSE, blue);
  glEnable(GL_LIGHT2);
  glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
  glMaterialf(GL_FRONT, GL_SHININESS, 30.f);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diff);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  sphere();
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
}

static void two_sided(void) {
  GLfloat back[4] = {0.9f, 0.2f, 0.6f, 1.f}, amb[4] = {0.1f, 0.1f, 0.3f, 1.f};
  GLdouble eq[4] = {0.0, 0.0, -1.0, 0.2};
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_LIGHT1);
  glDisable(GL_LIGHT2);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
  glMaterialfv(GL_BACK, GL_DIFFUSE, back);
  glPushMatrix();
  glRotatef(25.f, 1.f, 0.f, 0.f);
  glClipPlane(GL_CLIP_PLANE1, eq); /* cut the sphere open to show its inside */
  glEnable(GL_CLIP_PLANE1);
  sphere();
  glDisable(GL_CLIP_PLANE1);
  glPopMatrix();
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
}

static void colour_material_and_normals(void) {
  int i;
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
  for (i = 0; i < 3; ++i) {
    glPushMatrix();
    glTranslatef(-1.3f + 1.3f * (float)i, 0.f, 0.f);
    glScalef(0.5f, 0.5f, 0.5f); /* normals shrink: fixed by NORMALIZE or RESCALE_NORMAL */
    if (i == 0) glEnable(GL_NORMALIZE);
    if (i == 1) glEnable(GL_RESCALE_NORMAL);
    if (i == 2) glShadeModel(GL_FLAT);
    glColor3ub((GLubyte)(80 * i + 60), 200, (GLubyte)(200 - 70 * i));
    sphere();
    glDisable(GL_NORMALIZE);
    glDisable(GL_RESCALE_NORMAL);
    glShadeModel(GL_SMOOTH);
    glPopMatrix();
  }
  glDisable(GL_COLOR_MATERIAL);
  /* The material keeps the last tracked colour after tracking stops (GL's rule). */
  glPushMatrix();
  glTranslatef(0.f, 1.1f, 0.f);
  glScalef(0.3f, 0.3f, 0.3f);
  glEnable(GL_NORMALIZE);
  sphere();
  glDisable(GL_NORMALIZE);
  glPopMatrix();
  glDisable(GL_LIGHTING);
}

static void arrays(void) {
  static const GLdouble tri[6][2] = {{4.5, 4.5}, {40.5, 6.5}, {20.5, 30.5},
                                     {44.5, 4.5}, {80.5, 8.5}, {60.5, 34.5}};
  static const GLubyte col[6][4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255},
                                    {255, 255, 0, 255}, {0, 255, 255, 255}, {255, 0, 255, 255}};
  static const GLshort strip[8][2] = {{4, 40}, {4, 66}, {20, 42}, {20, 64},
                                      {36, 40}, {36, 68}, {52, 42}, {52, 66}};
  static const GLubyte bi[4] = {0, 1, 3, 2};
  static const GLuint ui[6] = {4, 5, 7, 4, 7, 6};
  static const GLfloat inter[4 * 4] = {
      /* C4UB_V3F: colour as 4 bytes, then x, y, z */
      0, 60.5f, 40.5f, 0, 0, 92.5f, 42.5f, 0, 0, 76.5f, 68.5f, 0, 0, 62.5f, 66.5f, 0};
  GLfloat buf[16];
  int i;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, W, 0, H, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClear(GL_COLOR_BUFFER_BIT);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_DOUBLE, 0, tri);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, col);
  glDrawArrays(GL_TRIANGLES, 0, 6);
  glVertexPointer(2, GL_SHORT, 0, strip);
  glDrawElements(GL_TRIANGLE_STRIP, 4, GL_UNSIGNED_BYTE, bi);
  glDrawRangeElements(GL_TRIANGLES, 4, 7, 6, GL_UNSIGNED_INT, ui);
  glDisableClientState(GL_COLOR_ARRAY);
  glBegin(GL_LINE_LOOP);
  glColor3f(1.f, 1.f, 1.f);
  for (i = 0; i < 3; ++i) glArrayElement(i + 1);
  glEnd();
  for (i = 0; i < 16; ++i) buf[i] = inter[i];
  for (i = 0; i < 4; ++i) {
    GLubyte c[4];
    c[0] = (GLubyte)(60 * i), c[1] = 200, c[2] = (GLubyte)(255 - 60 * i), c[3] = 255;
    memcpy(&buf[i * 4], c, 4);
  }
  glInterleavedArrays(GL_C4UB_V3F, 0, buf);
  glDrawArrays(GL_QUADS, 0, 4);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

int main(int argc, char **argv) {
  OSMesaContext ctx;
  rec_open(argc, argv);
  ctx = rec_context(W, H);
  make_sphere();
  lights();
  rec_frame("three_lights", W, H, 0.005, 2);
  two_sided();
  rec_frame("two_sided", W, H, 0.005, 2);
  colour_material_and_normals();
  rec_frame("colour_material_normals", W, H, 0.005, 2);
  arrays();
  rec_frame("arrays", W, H, 0.005, 2);
  rec_error("no_error");
  OSMesaDestroyContext(ctx);
  free(rec_buffer_mem);
  rec_close();
  return 0;
}
