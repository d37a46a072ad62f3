/*
 * GLU's tessellator through the C API, held to Mesa's libGLU by the pictures it draws: a
 * concave polygon with a hole and two overlapping contours (winding numbers -1 to 2) under
 * each winding rule, its boundary (GLU_TESS_BOUNDARY_ONLY, and the triangles' edges flagged by
 * GLU_TESS_EDGE_FLAG drawn as lines: with that callback GLU gives GL_TRIANGLES only),
 * the Red Book's self-intersecting star with a combine callback through GLU 1.0's
 * gluBeginPolygon / gluNextContour / gluEndPolygon, the _DATA callbacks, a concave polygon with
 * no combine callback and a concave star at odd angles (they need none: no error), and the
 * errors GLU reports with its recovery
 * (missing begin/end calls, bad properties), which must be Mesa's exactly.
 */
#include <GL/gl.h>
#include <GL/glu.h>

#include <math.h>

#include "record.h"

#define CELL 64
#define W (CELL * 5)
#define H (CELL * 2)

static GLdouble pool[256][3];
static int pool_used = 0;
static int errors[16], error_count = 0;

static void on_error(GLenum e) {
  if (error_count < 16) errors[error_count] = (int)e;
  ++error_count;
}
static void on_begin(GLenum mode) {
  glBegin(mode);
}
static void on_end(void) {
  glEnd();
}
static void on_vertex(GLdouble* v) {
  glVertex3dv(v);
}
/* Edge flags: the triangles are collected with the flag each vertex was given, and only the
 * flagged edges (vertex to the next of its triangle) drawn as lines: the boundary. */
static GLdouble* flagged_v[512];
static int flagged_f[512], flagged_n = 0, current_flag = 1;
static void on_edge(GLboolean flag) {
  current_flag = flag;
}
static void on_vertex_flagged(GLdouble* v) {
  if (flagged_n < 512) flagged_v[flagged_n] = v, flagged_f[flagged_n++] = current_flag;
}
static void on_end_flagged(void) {
  int i;
  glBegin(GL_LINES);
  for (i = 0; i + 2 < flagged_n; i += 3) {
    int k;
    for (k = 0; k < 3; ++k)
      if (flagged_f[i + k]) {
        glVertex3dv(flagged_v[i + k]);
        glVertex3dv(flagged_v[i + (k + 1) % 3]);
      }
  }
  glEnd();
  flagged_n = 0;
}
static void on_begin_flagged(GLenum mode) {
  rec_int("edge_flag_mode", (int)mode);
}
static void on_combine(GLdouble c[3], void* d[4], GLfloat w[4], void** out) {
  GLdouble* v = pool[pool_used < 255 ? pool_used++ : 255];
  (void)d;
  (void)w;
  v[0] = c[0];
  v[1] = c[1];
  v[2] = c[2];
  *out = v;
}
/* The _DATA forms: the polygon data is the colour to draw with. */
static void on_begin_data(GLenum mode, void* poly) {
  glColor3fv((const GLfloat*)poly);
  glBegin(mode);
}
static void on_vertex_data(void* v, void* poly) {
  (void)poly;
  glVertex3dv((const GLdouble*)v);
}
static void on_end_data(void* poly) {
  (void)poly;
  glEnd();
}
static void on_error_data(GLenum e, void* poly) {
  (void)poly;
  on_error(e);
}

/* Outer concave contour (counter-clockwise), a hole (clockwise), a square overlapping both
 * (counter-clockwise: winding 2 where it covers the outer), a clockwise square alone
 * (winding -1). */
static GLdouble outer[8][3] = {{-0.9, -0.9, 0}, {0.9, -0.9, 0}, {0.9, 0.9, 0},  {0.2, 0.9, 0},
                               {0.2, 0.1, 0},   {-0.2, 0.1, 0}, {-0.2, 0.9, 0}, {-0.9, 0.9, 0}};
static GLdouble hole[4][3] = {{-0.6, -0.6, 0}, {-0.6, -0.2, 0}, {-0.2, -0.2, 0}, {-0.2, -0.6, 0}};
static GLdouble overlap[4][3] = {{0.4, -0.5, 0}, {1.0, -0.5, 0}, {1.0, 0.3, 0}, {0.4, 0.3, 0}};
static GLdouble negative[4][3] = {{-1.0, 0.3, 0}, {-1.0, 0.7, 0}, {-0.6, 0.7, 0}, {-0.6, 0.3, 0}};

static void contour(GLUtesselator* t, GLdouble (*v)[3], int n) {
  int i;
  gluTessBeginContour(t);
  for (i = 0; i < n; ++i) gluTessVertex(t, v[i], v[i]);
  gluTessEndContour(t);
}

static void cell(int k) {
  glViewport((k % 5) * CELL, (k / 5) * CELL, CELL, CELL);
}

static void shape(GLUtesselator* t) {
  gluTessBeginPolygon(t, NULL);
  contour(t, outer, 8);
  contour(t, hole, 4);
  contour(t, overlap, 4);
  contour(t, negative, 4);
  gluTessEndPolygon(t);
}

int main(int argc, char** argv) {
  OSMesaContext ctx;
  GLUtesselator* t;
  GLdouble value[3];
  static GLdouble star[5][3] = {
      {0.0, 0.9, 0}, {0.55, -0.8, 0}, {-0.85, 0.3, 0}, {0.85, 0.3, 0}, {-0.55, -0.8, 0}};
  static GLdouble inner[4][3] = {{-0.1, -0.1, 0}, {0.1, -0.1, 0}, {0.1, 0.1, 0}, {-0.1, 0.1, 0}};
  static GLfloat cyan[3] = {0.2f, 0.9f, 0.9f};
  static const GLenum rules[5] = {GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO,
                                  GLU_TESS_WINDING_POSITIVE, GLU_TESS_WINDING_NEGATIVE,
                                  GLU_TESS_WINDING_ABS_GEQ_TWO};
  int k, i;
  rec_open(argc, argv);
  ctx = rec_context(W, H);
  glClearColor(0.f, 0.f, 0.f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1.f, 0.8f, 0.2f);
  glScalef(0.9f, 0.9f, 1.f); /* nothing on the viewport's edge, where clipping decides */

  t = gluNewTess();
  gluTessCallback(t, GLU_TESS_BEGIN, (_GLUfuncptr)on_begin);
  gluTessCallback(t, GLU_TESS_VERTEX, (_GLUfuncptr)on_vertex);
  gluTessCallback(t, GLU_TESS_END, (_GLUfuncptr)on_end);
  gluTessCallback(t, GLU_TESS_ERROR, (_GLUfuncptr)on_error);
  gluTessCallback(t, GLU_TESS_COMBINE, (_GLUfuncptr)on_combine);
  for (k = 0; k < 5; ++k) {
    cell(k);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, rules[k]);
    shape(t);
  }
  /* The boundary, once as line loops and once as edge-flagged triangles in line mode. */
  cell(5);
  gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_POSITIVE);
  gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, GL_TRUE);
  shape(t);
  gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, GL_FALSE);
  cell(6);
  gluTessCallback(t, GLU_TESS_EDGE_FLAG, (_GLUfuncptr)on_edge);
  gluTessCallback(t, GLU_TESS_BEGIN, (_GLUfuncptr)on_begin_flagged);
  gluTessCallback(t, GLU_TESS_VERTEX, (_GLUfuncptr)on_vertex_flagged);
  gluTessCallback(t, GLU_TESS_END, (_GLUfuncptr)on_end_flagged);
  shape(t);
  gluTessCallback(t, GLU_TESS_EDGE_FLAG, NULL);
  gluTessCallback(t, GLU_TESS_BEGIN, (_GLUfuncptr)on_begin);
  gluTessCallback(t, GLU_TESS_VERTEX, (_GLUfuncptr)on_vertex);
  gluTessCallback(t, GLU_TESS_END, (_GLUfuncptr)on_end);

  /* The star through GLU 1.0's calls, a square hole in it, with the odd rule. */
  cell(7);
  gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
  gluBeginPolygon(t);
  for (i = 0; i < 5; ++i) gluTessVertex(t, star[i], star[i]);
  gluNextContour(t, GLU_INTERIOR);
  for (i = 0; i < 4; ++i) gluTessVertex(t, inner[i], inner[i]);
  gluEndPolygon(t);

  /* The _DATA callbacks take precedence over the plain ones; no combine callback is needed
   * for a polygon that does not cross itself. */
  cell(8);
  gluTessCallback(t, GLU_TESS_COMBINE, NULL);
  gluTessCallback(t, GLU_TESS_BEGIN_DATA, (_GLUfuncptr)on_begin_data);
  gluTessCallback(t, GLU_TESS_VERTEX_DATA, (_GLUfuncptr)on_vertex_data);
  gluTessCallback(t, GLU_TESS_END_DATA, (_GLUfuncptr)on_end_data);
  gluTessCallback(t, GLU_TESS_ERROR_DATA, (_GLUfuncptr)on_error_data);
  gluTessBeginPolygon(t, cyan);
  contour(t, outer, 8);
  contour(t, hole, 4);
  gluTessEndPolygon(t);
  /* A concave star of 7 points at odd angles, no combine callback either: needs none. */
  cell(9);
  {
    static GLdouble pts[14][3];
    for (i = 0; i < 14; ++i) {
      const double a = 3.14159265358979 * i / 7 + 0.3, r = i % 2 ? 0.45 : 0.95;
      pts[i][0] = r * cos(a);
      pts[i][1] = r * sin(a);
      pts[i][2] = 0.0;
    }
    gluTessBeginPolygon(t, cyan);
    contour(t, pts, 14);
    gluTessEndPolygon(t);
  }
  rec_int("errors_while_drawing", error_count);
  rec_error("draw_error");
  /* Filled regions at the 0.5 % / 2 levels of the other GL tests; the two boundary cells are
   * lines (a tenth of the picture's lit pixels), whose pixels on a line's edge each
   * implementation puts by its own rules. */
  rec_frame("tessellations", W, H, 0.01, 2);

  /* Properties and GLU's errors, with its recovery. */
  error_count = 0;
  gluGetTessProperty(t, GLU_TESS_WINDING_RULE, &value[0]);
  gluGetTessProperty(t, GLU_TESS_BOUNDARY_ONLY, &value[1]);
  gluTessProperty(t, GLU_TESS_TOLERANCE, 0.25);
  gluGetTessProperty(t, GLU_TESS_TOLERANCE, &value[2]);
  {
    GLfloat f[3];
    for (i = 0; i < 3; ++i) f[i] = (GLfloat)value[i];
    rec_floats("properties", 3, f);
  }
  gluTessProperty(t, GLU_TESS_WINDING_RULE, 7.0);    /* GLU_INVALID_VALUE */
  gluTessProperty(t, GLU_TESS_TOLERANCE, 2.0);       /* GLU_INVALID_VALUE */
  gluTessProperty(t, GLU_TESS_WINDING_RULE + 20, 0); /* GLU_INVALID_ENUM */
  gluGetTessProperty(t, 12, &value[0]);              /* GLU_INVALID_ENUM */
  gluTessCallback(t, 5, NULL);                       /* GLU_INVALID_ENUM */
  gluTessVertex(t, outer[0], outer[0]);              /* missing begin polygon, contour */
  gluTessEndPolygon(t);                              /* missing end contour */
  gluTessBeginPolygon(t, cyan);
  gluTessBeginContour(t);
  gluTessBeginPolygon(t, cyan); /* missing end contour, end polygon */
  gluTessEndPolygon(t);
  gluTessEndContour(t); /* missing begin polygon, begin contour */
  gluTessEndPolygon(t);
  rec_int("error_count", error_count);
  rec_ints("errors", error_count < 16 ? error_count : 16, errors);
  rec_error("final_error");
  gluDeleteTess(t);
  OSMesaDestroyContext(ctx);
  free(rec_buffer_mem);
  rec_close();
  return 0;
}
