/*
 * glGet and glGetError through the C API, held to Mesa's answers: every state of the subset
 * set, then read back with glGetBooleanv, glGetIntegerv, glGetFloatv and glGetDoublev (GL's
 * conversions between them), and the error cases GL names: bad enums, negative sizes, calls
 * between glBegin and glEnd, matrix stack overflow and underflow, each leaving the state as
 * it was. Implementation limits that differ by design (GL_MAX_CLIP_PLANES is 6 here, 8 in
 * Mesa; the strings) are not compared, nor glGetIntegerv of a matrix: the specification
 * rounds its elements to integers, where Mesa maps them as if they were colours.
 */
#include <GL/gl.h>
#include <string.h>

#include "record.h"

static void get_all(const char *name, GLenum pname, int n, int ints) {
  GLboolean b[16];
  GLint i[16];
  GLfloat f[16];
  GLdouble d[16];
  int k, bi[16];
  char label[96];
  glGetBooleanv(pname, b);
  glGetIntegerv(pname, i);
  glGetFloatv(pname, f);
  glGetDoublev(pname, d);
  for (k = 0; k < n; ++k) bi[k] = b[k];
  sprintf(label, "%s.b", name);
  rec_ints(label, n, bi);
  sprintf(label, "%s.i", name);
  if (ints) rec_ints(label, n, i);
  sprintf(label, "%s.f", name);
  rec_floats(label, n, f);
  for (k = 0; k < n; ++k) f[k] = (GLfloat)d[k];
  sprintf(label, "%s.d", name);
  rec_floats(label, n, f);
  sprintf(label, "%s.err", name);
  rec_error(label);
}

#define GET(p, n) get_all(#p, p, n, 1)
#define GET_MATRIX(p) get_all(#p, p, 16, 0)

static void set_state(void) {
  GLfloat c[4] = {0.25f, -0.5f, 0.75f, 1.f}, amb[4] = {0.1f, 0.2f, 0.3f, 0.4f};
  GLdouble m[16] = {2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 5, 6, 7, 1};
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-2, 3, -1, 4, 0.5, 9);
  glMatrixMode(GL_TEXTURE);
  glLoadMatrixd(m);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(1, 2, 3);
  glRotatef(30, 0, 0, 1);
  glPushMatrix();
  glPushMatrix();
  glViewport(3, 4, 50, 40);
  glDepthRange(0.25, 0.75);
  glScissor(1, 2, 30, 20);
  glColor4f(0.5f, 0.25f, 1.f, 0.75f);
  glNormal3f(0.f, 0.6f, 0.8f);
  glTexCoord4f(1, 2, 3, 4);
  glEdgeFlag(GL_FALSE);
  glShadeModel(GL_FLAT);
  glCullFace(GL_FRONT_AND_BACK);
  glFrontFace(GL_CW);
  glPolygonMode(GL_FRONT, GL_LINE);
  glPolygonMode(GL_BACK, GL_POINT);
  glPolygonOffset(1.5f, 2.f);
  glPointSize(3.f);
  glLineWidth(2.f);
  glDepthFunc(GL_GEQUAL);
  glDepthMask(GL_FALSE);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
  glClearColor(c[0], c[1], c[2], c[3]);
  glClearDepth(0.5);
  glClearStencil(7);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);
  glBlendColor(0.1f, 0.2f, 0.3f, 0.4f);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  glColorMaterial(GL_BACK, GL_SPECULAR);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT3);
  glEnable(GL_CULL_FACE);
  glEnable(GL_NORMALIZE);
  glEnable(GL_CLIP_PLANE2);
  glDisable(GL_DITHER);
  glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, 17);
  glEnableClientState(GL_NORMAL_ARRAY);
  glColorPointer(3, GL_UNSIGNED_BYTE, 12, (const void *)0);
  rec_error("set_state");
}

static void queries(void) {
  GET_MATRIX(GL_MODELVIEW_MATRIX);
  GET_MATRIX(GL_PROJECTION_MATRIX);
  GET_MATRIX(GL_TEXTURE_MATRIX);
  GET_MATRIX(GL_TRANSPOSE_MODELVIEW_MATRIX);
  GET(GL_MATRIX_MODE, 1);
  GET(GL_MODELVIEW_STACK_DEPTH, 1);
  GET(GL_PROJECTION_STACK_DEPTH, 1);
  GET(GL_MAX_MODELVIEW_STACK_DEPTH, 1);
  GET(GL_MAX_PROJECTION_STACK_DEPTH, 1);
  GET(GL_MAX_TEXTURE_STACK_DEPTH, 1);
  GET(GL_MAX_LIGHTS, 1);
  GET(GL_VIEWPORT, 4);
  GET(GL_DEPTH_RANGE, 2);
  GET(GL_SCISSOR_BOX, 4);
  GET(GL_CURRENT_COLOR, 4);
  GET(GL_CURRENT_NORMAL, 3);
  GET(GL_CURRENT_TEXTURE_COORDS, 4);
  GET(GL_EDGE_FLAG, 1);
  GET(GL_SHADE_MODEL, 1);
  GET(GL_CULL_FACE_MODE, 1);
  GET(GL_FRONT_FACE, 1);
  GET(GL_POLYGON_MODE, 2);
  GET(GL_POLYGON_OFFSET_FACTOR, 1);
  GET(GL_POLYGON_OFFSET_UNITS, 1);
  GET(GL_POINT_SIZE, 1);
  GET(GL_LINE_WIDTH, 1);
  GET(GL_DEPTH_FUNC, 1);
  GET(GL_DEPTH_WRITEMASK, 1);
  GET(GL_COLOR_WRITEMASK, 4);
  GET(GL_COLOR_CLEAR_VALUE, 4);
  GET(GL_DEPTH_CLEAR_VALUE, 1);
  GET(GL_STENCIL_CLEAR_VALUE, 1);
  GET(GL_BLEND_SRC, 1);
  GET(GL_BLEND_DST, 1);
  GET(GL_BLEND_EQUATION, 1);
  GET(GL_BLEND_COLOR, 4);
  GET(GL_LIGHT_MODEL_AMBIENT, 4);
  GET(GL_LIGHT_MODEL_TWO_SIDE, 1);
  GET(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
  GET(GL_LIGHT_MODEL_COLOR_CONTROL, 1);
  GET(GL_COLOR_MATERIAL_FACE, 1);
  GET(GL_COLOR_MATERIAL_PARAMETER, 1);
  GET(GL_LIGHTING, 1);
  GET(GL_LIGHT3, 1);
  GET(GL_LIGHT4, 1);
  GET(GL_CULL_FACE, 1);
  GET(GL_NORMALIZE, 1);
  GET(GL_CLIP_PLANE2, 1);
  GET(GL_DITHER, 1);
  GET(GL_DEPTH_TEST, 1);
  GET(GL_PERSPECTIVE_CORRECTION_HINT, 1);
  GET(GL_UNPACK_ALIGNMENT, 1);
  GET(GL_PACK_ROW_LENGTH, 1);
  GET(GL_NORMAL_ARRAY, 1);
  GET(GL_VERTEX_ARRAY, 1);
  GET(GL_COLOR_ARRAY_SIZE, 1);
  GET(GL_COLOR_ARRAY_TYPE, 1);
  GET(GL_COLOR_ARRAY_STRIDE, 1);
  GET(GL_RED_BITS, 1);
  GET(GL_DEPTH_BITS, 1);
  GET(GL_STENCIL_BITS, 1);
  GET(GL_RGBA_MODE, 1);
  GET(GL_DOUBLEBUFFER, 1);
  GET(GL_RENDER_MODE, 1);
  rec_int("is_enabled_lighting", glIsEnabled(GL_LIGHTING));
  rec_int("is_enabled_blend", glIsEnabled(GL_BLEND));
}

static void errors(void) {
  GLfloat v[16];
  GLint depth;
  int i;
  glEnable(0x1234);
  rec_error("enable_bad_enum");
  glIsEnabled(GL_TRIANGLES);
  rec_error("is_enabled_bad_enum");
  glGetFloatv(0x9999, v);
  rec_error("get_bad_enum");
  glBegin(0x77);
  rec_error("begin_bad_mode");
  glMatrixMode(GL_MODELVIEW + 5);
  rec_error("matrix_mode_bad");
  glShadeModel(GL_LINE);
  rec_error("shade_model_bad");
  glDepthFunc(GL_FRONT);
  rec_error("depth_func_bad");
  glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE);
  rec_error("blend_dst_saturate");
  glPolygonMode(GL_FRONT, GL_QUADS);
  rec_error("polygon_mode_bad");
  glLightf(GL_LIGHT0 + 9, GL_SPOT_EXPONENT, 1.f);
  rec_error("light_bad_light");
  glLightf(GL_LIGHT0, GL_POSITION, 1.f); /* Mesa: no error, the vector (1, 0, 0, 0) */
  rec_error("lightf_vector_pname");
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 95.f);
  rec_error("spot_cutoff_range");
  glMaterialf(GL_FRONT, GL_SHININESS, 200.f);
  rec_error("shininess_range");
  glViewport(0, 0, -1, 10);
  rec_error("viewport_negative");
  glScissor(0, 0, 10, -2);
  rec_error("scissor_negative");
  glPointSize(0.f);
  rec_error("point_size_zero");
  glLineWidth(-1.f);
  rec_error("line_width_negative");
  glFrustum(-1, 1, -1, 1, 0, 10);
  rec_error("frustum_near_zero");
  glOrtho(1, 1, -1, 1, 0, 10);
  rec_error("ortho_empty");
  glClear(0x100000);
  rec_error("clear_bad_bits");
  glDrawArrays(GL_TRIANGLES, 0, -3);
  rec_error("draw_arrays_negative");
  glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, v);
  rec_error("draw_elements_bad_type");
  glVertexPointer(5, GL_FLOAT, 0, v);
  rec_error("vertex_pointer_size");
  glPixelStorei(GL_UNPACK_ALIGNMENT, 3);
  rec_error("pixel_store_alignment");
  glGetFloatv(GL_UNPACK_ALIGNMENT, v);
  rec_floats("alignment_unchanged", 1, v);
  /* Calls between glBegin and glEnd. */
  glBegin(GL_TRIANGLES);
  glEnable(GL_BLEND);
  glMatrixMode(GL_PROJECTION);
  glEnd();
  rec_error("inside_begin");
  rec_int("blend_unchanged", glIsEnabled(GL_BLEND));
  glGetIntegerv(GL_MATRIX_MODE, &depth);
  rec_int("matrix_mode_unchanged", depth);
  glEnd();
  rec_error("end_without_begin");
  glBegin(GL_POINTS);
  glBegin(GL_POINTS);
  glEnd();
  rec_error("begin_in_begin");
  /* Stack overflow and underflow leave the stack as it was. */
  for (i = 0; i < 40; ++i) glPushMatrix();
  rec_error("modelview_overflow");
  glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
  rec_int("modelview_depth_after_overflow", depth);
  for (i = 0; i < 40; ++i) glPopMatrix();
  rec_error("modelview_underflow");
  glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
  rec_int("modelview_depth_after_underflow", depth);
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  rec_error("projection_underflow");
  glMatrixMode(GL_TEXTURE);
  for (i = 0; i < 12; ++i) glPushMatrix();
  rec_error("texture_overflow");
  glGetIntegerv(GL_TEXTURE_STACK_DEPTH, &depth);
  rec_int("texture_depth", depth);
  glMatrixMode(GL_MODELVIEW);
  /* The first error is kept until glGetError reads it. */
  glEnable(0x1234);
  glViewport(0, 0, -1, -1);
  rec_error("first_error_kept");
  rec_error("then_no_error");
  rec_int("get_string_version_ok", glGetString(GL_VERSION) != NULL);
  glGetString(GL_TRIANGLES);
  rec_error("get_string_bad");
}

int main(int argc, char **argv) {
  OSMesaContext ctx;
  rec_open(argc, argv);
  ctx = rec_context(64, 48);
  rec_error("initial");
  set_state();
  queries();
  errors();
  OSMesaDestroyContext(ctx);
  free(rec_buffer_mem);
  rec_close();
  return 0;
}
