/*
 * record.h: what a C API test program writes, so that the same program built against
 * viscomp (libviscomp-gl) and against Mesa (libOSMesa) can be compared by compare_records:
 *
 *   image NAME W H FRACTION LEVELS\n  then W*H*4 bytes of RGBA, bottom row first
 *   ints NAME N v1 ... vN\n           compared exactly
 *   floats NAME N v1 ... vN\n         compared to 1e-5 relative (or 1e-6 absolute)
 *
 * An image matches when at most FRACTION of its pixels differ by more than LEVELS in a
 * channel. C89, header-only, for the test programs only.
 */
#ifndef VC_TEST_RECORD_H
#define VC_TEST_RECORD_H

#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>

static FILE *rec_file = NULL;

static void rec_open(int argc, char **argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: %s RECORD\n", argv[0]);
    exit(2);
  }
  rec_file = fopen(argv[1], "wb");
  if (!rec_file) {
    perror(argv[1]);
    exit(1);
  }
}

static void rec_close(void) {
  if (rec_file && fclose(rec_file) != 0) exit(1);
  rec_file = NULL;
}

/* The colour buffer, read with glReadPixels (RGBA, bytes, bottom row first). */
static void rec_frame(const char *name, int w, int h, double fraction, int levels) {
  unsigned char *p = (unsigned char *)malloc((size_t)w * (size_t)h * 4);
  if (!p) exit(1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, p);
  fprintf(rec_file, "image %s %d %d %g %d\n", name, w, h, fraction, levels);
  fwrite(p, 1, (size_t)w * (size_t)h * 4, rec_file);
  free(p);
}

/* An RGBA8 buffer the program holds (an OSMesa user buffer). */
static void rec_buffer(const char *name, int w, int h, const unsigned char *rgba, double fraction,
                       int levels) {
  fprintf(rec_file, "image %s %d %d %g %d\n", name, w, h, fraction, levels);
  fwrite(rgba, 1, (size_t)w * (size_t)h * 4, rec_file);
}

static void rec_ints(const char *name, int n, const int *v) {
  int i;
  fprintf(rec_file, "ints %s %d", name, n);
  for (i = 0; i < n; ++i) fprintf(rec_file, " %d", v[i]);
  fprintf(rec_file, "\n");
}

static void rec_int(const char *name, int v) { rec_ints(name, 1, &v); }

static void rec_floats(const char *name, int n, const float *v) {
  int i;
  fprintf(rec_file, "floats %s %d", name, n);
  for (i = 0; i < n; ++i) fprintf(rec_file, " %.9g", (double)v[i]);
  fprintf(rec_file, "\n");
}

/* glGetError's value after the calls just made (and clears it). */
static void rec_error(const char *name) { rec_int(name, (int)glGetError()); }

/* An RGBA context with 24-bit depth and 8-bit stencil drawing into a w × h buffer (the
 * same on both sides), current on return. */
#include <GL/osmesa.h>
static unsigned char *rec_buffer_mem = NULL;
static OSMesaContext rec_context(int w, int h) {
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
  rec_buffer_mem = (unsigned char *)calloc((size_t)w * (size_t)h, 4);
  if (!c || !rec_buffer_mem || !OSMesaMakeCurrent(c, rec_buffer_mem, GL_UNSIGNED_BYTE, w, h)) {
    fprintf(stderr, "cannot make an OSMesa context\n");
    exit(1);
  }
  return c;
}

#endif
