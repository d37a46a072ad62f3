/*
 * Display lists through the C API, held to Mesa: GL_COMPILE and GL_COMPILE_AND_EXECUTE,
 * lists that call lists (nesting), glCallLists with byte and int names and glListBase,
 * balanced glPushMatrix/glPopMatrix compiled at depth 1, lighting and material calls in a
 * list, vertex arrays dereferenced at compile time (changed afterwards), glRect, redefining
 * and deleting lists, glIsList and glGenLists, the list state queries and the errors.
 */
#include <GL/gl.h>

#include "record.h"

#define W 96
#define H 72

static GLfloat quad_xy[8] = {-0.4f, -0.4f, 0.4f, -0.4f, 0.4f, 0.4f, -0.4f, 0.4f};

static void camera(void) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.6 * W / H, 0.6 * W / H, -0.6, 0.6, 1.0, 12.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.f, 0.f, -5.f);
}

static void box(void) {
  static const GLfloat n[6][3] = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
  int f, k;
  glBegin(GL_QUADS);
  for (f = 0; f < 6; ++f) {
    GLfloat u[3], v[3];
    const GLfloat *d = n[f];
    /* two axes perpendicular to the face normal */
    u[0] = d[1] != 0.f || d[2] != 0.f ? 1.f : 0.f;
    u[1] = d[0] != 0.f ? 1.f : 0.f;
    u[2] = 0.f;
    v[0] = d[1] * u[2] - d[2] * u[1];
    v[1] = d[2] * u[0] - d[0] * u[2];
    v[2] = d[0] * u[1] - d[1] * u[0];
    glNormal3fv(d);
    for (k = 0; k < 4; ++k) {
      const float a = (k == 0 || k == 3) ? -0.5f : 0.5f, b = k < 2 ? -0.5f : 0.5f;
      glVertex3f(0.5f * d[0] + a * u[0] + b * v[0], 0.5f * d[1] + a * u[1] + b * v[1],
                 0.5f * d[2] + a * u[2] + b * v[2]);
    }
  }
  glEnd();
}

int main(int argc, char **argv) {
  OSMesaContext ctx;
  GLuint base;
  GLint v;
  GLfloat red[4] = {0.9f, 0.2f, 0.2f, 1.f}, green[4] = {0.2f, 0.8f, 0.3f, 1.f};
  GLfloat light[4] = {0.5f, 1.f, 1.f, 0.f};
  static const GLubyte names[3] = {0, 1, 2};
  static const GLint inames[2] = {3, 0};
  rec_open(argc, argv);
  ctx = rec_context(W, H);

  base = glGenLists(4);
  rec_int("gen_lists_nonzero", base != 0);
  rec_int("is_list_reserved", glIsList(base + 3));
  /* List base: a red box, pushed, rotated and moved left; compiled at stack depth 1. */
  glNewList(base, GL_COMPILE);
  glPushMatrix();
  glTranslatef(-1.4f, 0.f, 0.f);
  glRotatef(30.f, 1.f, 1.f, 0.f);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
  box();
  glPopMatrix();
  glEndList();
  rec_error("compile_box");
  /* List base+1: a green box that calls nothing, compiled and executed. */
  camera();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glNewList(base + 1, GL_COMPILE_AND_EXECUTE);
  glGetIntegerv(GL_LIST_INDEX, &v);
  rec_int("list_index", v == (GLint)(base + 1));
  glGetIntegerv(GL_LIST_MODE, &v);
  rec_int("list_mode", v);
  glPushMatrix();
  glTranslatef(1.4f, 0.f, 0.f);
  glRotatef(-20.f, 0.f, 1.f, 0.f);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, green);
  box();
  glPopMatrix();
  glEndList();
  rec_frame("compile_and_execute", W, H, 0.005, 2);
  /* List base+2 calls both (nesting); base+3: arrays dereferenced now and a glRect. */
  glNewList(base + 2, GL_COMPILE);
  glCallList(base);
  glCallList(base + 1);
  glEndList();
  glNewList(base + 3, GL_COMPILE);
  glDisable(GL_LIGHTING);
  glColor3f(1.f, 1.f, 0.f);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, quad_xy);
  glDrawArrays(GL_QUADS, 0, 4);
  glDisableClientState(GL_VERTEX_ARRAY);
  glColor3f(0.f, 1.f, 1.f);
  glRectf(-0.2f, 0.6f, 0.2f, 1.0f);
  glEnable(GL_LIGHTING);
  glEndList();
  quad_xy[0] = -2.f; /* no effect on the list */
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glCallList(base + 2);
  glCallList(base + 3);
  rec_frame("nested", W, H, 0.005, 2);
  /* glCallLists with glListBase. */
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glListBase(base);
  glPushMatrix();
  glTranslatef(0.f, -0.8f, -1.f);
  glCallLists(2, GL_UNSIGNED_BYTE, names);
  glPopMatrix();
  glCallLists(2, GL_INT, inames);
  glListBase(0);
  glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &v);
  rec_int("stack_depth_after_lists", v);
  rec_frame("call_lists", W, H, 0.005, 2);
  /* Redefining and deleting. */
  glNewList(base, GL_COMPILE);
  glEndList();
  glDeleteLists(base + 3, 1);
  rec_int("is_list_deleted", glIsList(base + 3));
  rec_int("is_list_kept", glIsList(base + 2));
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glCallList(base + 2); /* now only the green box */
  glCallList(base + 3); /* deleted: nothing */
  rec_frame("redefined", W, H, 0.005, 2);
  rec_error("no_error");
  /* Errors. */
  glNewList(0, GL_COMPILE);
  rec_error("new_list_zero");
  glNewList(base, GL_RENDER);
  rec_error("new_list_bad_mode");
  glEndList();
  rec_error("end_list_without_new");
  glNewList(base, GL_COMPILE);
  glNewList(base + 1, GL_COMPILE);
  rec_error("new_list_inside_new_list");
  glEndList();
  glGenLists(-1);
  rec_error("gen_lists_negative");
  glCallLists(1, GL_RGB, names);
  rec_error("call_lists_bad_type");
  glDeleteLists(base, -2);
  rec_error("delete_lists_negative");
  glDeleteLists(base, 4);
  OSMesaDestroyContext(ctx);
  free(rec_buffer_mem);
  rec_close();
  return 0;
}
