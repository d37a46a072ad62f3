/*
 * GLU's viewing helpers and strings through the C API, held to Mesa's libGLU: the matrices
 * gluPerspective, gluLookAt, gluOrtho2D and gluPickMatrix leave (each multiplied onto a
 * non-identity matrix, as GLU multiplies), the calls GLU ignores (a zero aspect, a zero pick
 * region), gluProject / gluUnProject / gluUnProject4 values and their failures, and
 * gluErrorString, gluGetString(GLU_VERSION) and gluCheckExtension.
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <string.h>

#include "record.h"

static void rec_matrix(const char* name, GLenum which) {
  GLfloat m[16];
  glGetFloatv(which, m);
  rec_floats(name, 16, m);
}

static void rec_doubles(const char* name, int n, const GLdouble* v) {
  GLfloat f[8];
  int i;
  for (i = 0; i < n; ++i) f[i] = (GLfloat)v[i];
  rec_floats(name, n, f);
}

static void rec_string(const char* name, const GLubyte* s) {
  int v[64], n = 0;
  if (s)
    for (; s[n] && n < 64; ++n) v[n] = s[n];
  rec_ints(name, n, v);
}

int main(int argc, char** argv) {
  OSMesaContext ctx;
  GLdouble model[16], proj[16], w[4], o[4];
  GLint view[4] = {10, 20, 300, 200}, pick_view[4] = {0, 0, 64, 48};
  rec_open(argc, argv);
  ctx = rec_context(64, 48);

  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glScalef(1.f, 2.f, 0.5f);
  gluPerspective(50.0, 1.5, 0.5, 40.0);
  rec_matrix("perspective", GL_PROJECTION_MATRIX);
  gluPerspective(30.0, 0.0, 1.0, 10.0); /* aspect 0: ignored */
  gluPerspective(30.0, 1.0, 2.0, 2.0);  /* near = far: ignored */
  rec_matrix("perspective_ignored", GL_PROJECTION_MATRIX);
  glLoadIdentity();
  gluOrtho2D(-2.0, 3.0, -1.0, 4.0);
  rec_matrix("ortho2d", GL_PROJECTION_MATRIX);
  glLoadIdentity();
  gluPickMatrix(20.0, 30.0, 5.0, 4.0, pick_view);
  gluPerspective(60.0, 64.0 / 48.0, 1.0, 20.0);
  rec_matrix("pick", GL_PROJECTION_MATRIX);
  gluPickMatrix(20.0, 30.0, 0.0, 4.0, pick_view); /* empty region: ignored */
  rec_matrix("pick_ignored", GL_PROJECTION_MATRIX);
  rec_error("view_error");

  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glRotatef(10.f, 0.f, 1.f, 0.f);
  gluLookAt(3.0, 2.0, 5.0, 0.5, 0.0, -1.0, 0.1, 1.0, 0.0);
  rec_matrix("lookat", GL_MODELVIEW_MATRIX);
  glLoadIdentity();
  gluLookAt(0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  rec_matrix("lookat_axis", GL_MODELVIEW_MATRIX);

  glGetDoublev(GL_MODELVIEW_MATRIX, model);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, 1.5, 1.0, 30.0);
  glGetDoublev(GL_PROJECTION_MATRIX, proj);
  rec_int("project_ok", gluProject(0.3, -0.2, 0.5, model, proj, view, &w[0], &w[1], &w[2]));
  rec_doubles("project", 3, w);
  rec_int("unproject_ok", gluUnProject(w[0], w[1], w[2], model, proj, view, &o[0], &o[1], &o[2]));
  rec_doubles("unproject", 3, o);
  rec_int("unproject4_ok", gluUnProject4(100.0, 80.0, 0.25, 1.0, model, proj, view, 0.0, 1.0, &o[0],
                                         &o[1], &o[2], &o[3]));
  rec_doubles("unproject4", 4, o);
  /* A point in the eye's plane (w = 0) cannot be projected; a singular matrix not inverted. */
  rec_int("project_w0", gluProject(0.0, 0.0, 4.0, model, proj, view, &w[0], &w[1], &w[2]));
  memset(proj, 0, sizeof proj);
  rec_int("unproject_singular",
          gluUnProject(1.0, 1.0, 0.5, model, proj, view, &o[0], &o[1], &o[2]));

  rec_string("err_glu_enum", gluErrorString(GLU_INVALID_ENUM));
  rec_string("err_glu_value", gluErrorString(GLU_INVALID_VALUE));
  rec_string("err_glu_op", gluErrorString(GLU_INVALID_OPERATION));
  rec_string("err_glu_mem", gluErrorString(GLU_OUT_OF_MEMORY));
  rec_string("err_glu_version", gluErrorString(GLU_INCOMPATIBLE_GL_VERSION));
  rec_string("err_gl_none", gluErrorString(GL_NO_ERROR));
  rec_string("err_gl_overflow", gluErrorString(GL_STACK_OVERFLOW));
  rec_string("err_gl_underflow", gluErrorString(GL_STACK_UNDERFLOW));
  rec_string("err_tess_combine", gluErrorString(GLU_TESS_NEED_COMBINE_CALLBACK));
  rec_string("err_tess_begin", gluErrorString(GLU_TESS_MISSING_BEGIN_POLYGON));
  rec_string("err_nurbs1", gluErrorString(GLU_NURBS_ERROR1));
  rec_string("err_nurbs14", gluErrorString(GLU_NURBS_ERROR14));
  rec_string("err_nurbs37", gluErrorString(GLU_NURBS_ERROR37));
  rec_string("err_unknown", gluErrorString(12345));
  rec_string("version", gluGetString(GLU_VERSION));
  rec_string("bad_string", gluGetString(GL_VENDOR));
  rec_int("ext_found",
          gluCheckExtension((const GLubyte*)"GL_B", (const GLubyte*)"GL_A GL_B  GL_BC"));
  rec_int("ext_prefix", gluCheckExtension((const GLubyte*)"GL_B", (const GLubyte*)"GL_BC GL_A"));
  rec_int("ext_empty", gluCheckExtension((const GLubyte*)"GL_A", (const GLubyte*)""));
  rec_error("final_error");
  OSMesaDestroyContext(ctx);
  free(rec_buffer_mem);
  rec_close();
  return 0;
}
