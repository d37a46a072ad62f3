/* Includes every header of the C API; compiled by headers.sh with gcc and clang as C89, C99,
 * gnu17 and C++ with -Wall -Wextra -pedantic -Werror. It also uses a few names of each, so
 * that a wrong type or prototype is an error. */
#include <GL/freeglut.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/glut.h>
#include <GL/osmesa.h>

/* An untyped Red-Book-era callback passes as _GLUfuncptr without a cast in C. */
static void tess_vertex(GLdouble *v) { glVertex3dv(v); }

static void display(void) { glutBitmapString(GLUT_BITMAP_HELVETICA_18, (const unsigned char*)"x"); }

int main(void) {
  GLfloat m[16];
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, 0);
  PFNGLDRAWRANGEELEMENTSPROC draw_range = glDrawRangeElements;
  OSMESAproc p = OSMesaGetProcAddress("glBegin");
  (void)draw_range;
  (void)p;
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  glBegin(GL_TRIANGLES);
  glVertex3f(m[0], 0.f, 0.f);
  glEnd();
  glMultiTexCoord2fARB(GL_TEXTURE0_ARB, 0.f, 1.f);
  {
    GLUquadric *q = gluNewQuadric();
    GLUtesselator *t = gluNewTess();
    gluQuadricDrawStyle(q, GLU_SILHOUETTE);
    gluSphere(q, 1.0, 8, 4);
    gluDeleteQuadric(q);
#ifdef __cplusplus
    gluTessCallback(t, GLU_TESS_VERTEX, (_GLUfuncptr)tess_vertex);
#else
    gluTessCallback(t, GLU_TESS_VERTEX, tess_vertex);
#endif
    gluDeleteTess(t);
    gluPerspective(45.0, 1.0, 1.0, 10.0);
  }
  OSMesaDestroyContext(c);
  glutDisplayFunc(display);
  glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
  return GL_VERSION_1_3 + GL_ARB_multitexture + GLU_VERSION_1_3 - 3;
}
