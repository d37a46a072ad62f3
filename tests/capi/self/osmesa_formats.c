/*
 * OSMesa buffer formats that Mesa 22's gallium OSMesa cannot be held to (it refuses BGR and
 * scrambles drawn RGB rows; RGB 565 it takes): the same scene drawn into RGBA, RGB, BGR and
 * 565 buffers by viscomp must give the RGBA buffer's channels in each layout (565: each channel
 * the nearest 5- or 6-bit value, c * 31 / 255 rounded). Exits 1 on the first difference. Built against viscomp only.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <string.h>

#define W 24
#define H 16

static void scene(void) {
  glClearColor(0.2f, 0.4f, 0.6f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  glColor3f(1.f, 0.f, 0.2f);
  glVertex2f(-0.9f, -0.9f);
  glColor3f(0.f, 1.f, 0.5f);
  glVertex2f(0.9f, -0.7f);
  glColor3f(0.3f, 0.2f, 1.f);
  glVertex2f(0.f, 0.9f);
  glEnd();
  glFinish();
}

static int draw(GLenum format, GLenum type, void *buf) {
  OSMesaContext c = OSMesaCreateContextExt(format, 0, 0, 0, NULL);
  int ok = c && OSMesaMakeCurrent(c, buf, type, W, H);
  if (ok) scene();
  if (c) OSMesaDestroyContext(c);
  return ok;
}

int main(void) {
  static unsigned char rgba[W * H * 4], rgb[W * H * 3], bgr[W * H * 3];
  static unsigned short p565[W * H];
  int i;
  if (!draw(OSMESA_RGBA, GL_UNSIGNED_BYTE, rgba) || !draw(OSMESA_RGB, GL_UNSIGNED_BYTE, rgb) ||
      !draw(OSMESA_BGR, GL_UNSIGNED_BYTE, bgr) ||
      !draw(OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5, p565)) {
    fprintf(stderr, "osmesa_formats: a context or MakeCurrent failed\n");
    return 1;
  }
  for (i = 0; i < W * H; ++i) {
    const unsigned char *p = rgba + i * 4;
    const unsigned short want = (unsigned short)(((p[0] * 31u + 127u) / 255u) << 11 |
                                                 ((p[1] * 63u + 127u) / 255u) << 5 |
                                                 ((p[2] * 31u + 127u) / 255u));
    if (memcmp(rgb + i * 3, p, 3) != 0 || bgr[i * 3] != p[2] || bgr[i * 3 + 1] != p[1] ||
        bgr[i * 3 + 2] != p[0] || p565[i] != want) {
      fprintf(stderr, "osmesa_formats: pixel %d differs\n", i);
      return 1;
    }
  }
  printf("osmesa_formats: RGB, BGR and 565 buffers match the RGBA one\n");
  return 0;
}
