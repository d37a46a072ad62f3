/* Includes every header of the C API; compiled by headers.sh with gcc and clang as C89, C99,
 * gnu17 and C++ with -Wall -Wextra -pedantic -Werror. It also uses a few names of each, so
 * that a wrong type or prototype is an error. */
#include <GL/freeglut.h>
#include <GL/gl.h>
#include <GL/glut.h>
#include <GL/osmesa.h>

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
  OSMesaDestroyContext(c);
  glutDisplayFunc(display);
  glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
  return GL_VERSION_1_3 + GL_ARB_multitexture - 2;
}
