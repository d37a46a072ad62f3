/* Includes every header of the C API; compiled by headers.sh with gcc and clang as C89, C99,
 * gnu17 and C++ with -Wall -Wextra -pedantic -Werror. It also uses a few names of each, so
 * that a wrong type or prototype is an error. */
#include <GL/gl.h>
#include <GL/osmesa.h>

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
  return GL_VERSION_1_3 + GL_ARB_multitexture - 2;
}
