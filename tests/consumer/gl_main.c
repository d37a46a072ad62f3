/* A classic OSMesa program, built by scripts/check-consumer.sh with nothing but
 *   cc gl_main.c $(pkg-config --cflags --libs viscomp-gl) -lm
 * against an installed (and moved) viscomp: a red triangle into a user buffer. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>

int main(void) {
  static unsigned char buf[32 * 32 * 4];
  const unsigned char *centre = buf + (16 * 32 + 16) * 4;
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
  if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 32, 32)) return 1;
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2f(-1, -1);
  glVertex2f(1, -1);
  glVertex2f(0, 1);
  glEnd();
  glFinish();
  printf("gl consumer: %s, centre %d %d %d\n", (const char *)glGetString(GL_VERSION), centre[0],
         centre[1], centre[2]);
  OSMesaDestroyContext(ctx);
  return centre[0] == 255 && centre[2] == 0 && glGetError() == GL_NO_ERROR ? 0 : 1;
}
