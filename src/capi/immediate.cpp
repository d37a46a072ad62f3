// Immediate mode (GL 1.x §2.6–2.7): glBegin/glEnd, the current vertex attributes in every
// suffix form, glRect, glEdgeFlag, glIndex. Integer colours and normals are normalised as GL
// says (unsigned c / (2^n - 1), signed (2c + 1) / (2^n - 1), as Mesa); positions and texture
// coordinates are converted as they are.
#include <GL/gl.h>

#include "context.hpp"
#include "int_colour.hpp"

using vc::capi::Context;
using vc::capi::gl_call;

namespace {

float norm_b(GLbyte c) {
  return (2.f * float(c) + 1.f) / 255.f;
}
float norm_s(GLshort c) {
  return (2.f * float(c) + 1.f) / 65535.f;
}
float norm_i(GLint c) {
  return vc::capi::int_colour(c);
}
float norm_ub(GLubyte c) {
  return float(c) / 255.f;
}
float norm_us(GLushort c) {
  return float(c) / 65535.f;
}
float norm_ui(GLuint c) {
  return float(double(c) / 4294967295.0);
}
float norm_f(GLfloat c) {
  return c;
}
float norm_d(GLdouble c) {
  return float(c);
}

// A NULL pointer where GL takes an array: GL names no error for it; here it is
// GL_INVALID_VALUE rather than a crash.
void null_pointer() {
  gl_call([](Context& c) { c.set_error(GL_INVALID_VALUE); });
}

void vertex(double x, double y, double z, double w) {
  gl_call([&](Context& c) {
    // Outside glBegin/glEnd a vertex has no effect (GL leaves it undefined; Mesa ignores it).
    // (While a list is compiled in GL_COMPILE mode, the vertex is recorded.)
    if (c.gl().in_begin() || c.gl().compile_only())
      c.gl().vertex(float(x), float(y), float(z), float(w));
  });
}
void colour(float r, float g, float b, float a) {
  gl_call([&](Context& c) { c.gl().colour(r, g, b, a); });
}
void normal(float x, float y, float z) {
  gl_call([&](Context& c) { c.gl().normal(x, y, z); });
}
void tex_coord(double s, double t, double r, double q) {
  gl_call([&](Context& c) { c.gl().tex_coord(float(s), float(t), float(r), float(q)); });
}
// One texture unit (GL_MAX_TEXTURE_UNITS = 1): GL_TEXTURE0 is the only target.
void multi_tex_coord(GLenum target, double s, double t, double r, double q) {
  gl_call([&](Context& c) {
    if (target != GL_TEXTURE0) return c.set_error(GL_INVALID_ENUM);
    c.gl().tex_coord(float(s), float(t), float(r), float(q));
  });
}
void index(double i) {
  gl_call([&](Context& c) { c.gl().index(float(i)); });
}
void edge_flag(bool on) {
  gl_call([&](Context& c) { c.gl().edge_flag(on); });
}

// glRect: a polygon (x1, y1), (x2, y1), (x2, y2), (x1, y2) in z = 0 (GL 1.x §2.10).
void rect(double x1, double y1, double x2, double y2) {
  vc::capi::gl_call_outside_begin([&](Context& c) {
    vc::gl::Context& g = c.gl();
    g.begin(vc::gl::Mode::Polygon);
    g.vertex(float(x1), float(y1));
    g.vertex(float(x2), float(y1));
    g.vertex(float(x2), float(y2));
    g.vertex(float(x1), float(y2));
    g.end();
  });
}

}  // namespace

extern "C" {

void GLAPIENTRY glBegin(GLenum mode) {
  gl_call([&](Context& c) {
    vc::gl::Mode m;
    if (!vc::capi::to_mode(mode, m)) return c.set_error(GL_INVALID_ENUM);
    if (c.gl().in_begin()) return c.set_error(GL_INVALID_OPERATION);
    c.gl().begin(m);
  });
}

void GLAPIENTRY glEnd(void) {
  gl_call([&](Context& c) {
    if (!c.gl().in_begin() && !c.gl().compile_only()) return c.set_error(GL_INVALID_OPERATION);
    c.gl().end();
  });
}

void GLAPIENTRY glVertex2d(GLdouble x, GLdouble y) {
  vertex(x, y, 0, 1);
}
void GLAPIENTRY glVertex2dv(const GLdouble* v) {
  if (v)
    vertex(v[0], v[1], 0, 1);
  else
    null_pointer();
}
void GLAPIENTRY glVertex2f(GLfloat x, GLfloat y) {
  vertex(x, y, 0, 1);
}
void GLAPIENTRY glVertex2fv(const GLfloat* v) {
  if (v)
    vertex(v[0], v[1], 0, 1);
  else
    null_pointer();
}
void GLAPIENTRY glVertex2i(GLint x, GLint y) {
  vertex(x, y, 0, 1);
}
void GLAPIENTRY glVertex2iv(const GLint* v) {
  if (v)
    vertex(v[0], v[1], 0, 1);
  else
    null_pointer();
}
void GLAPIENTRY glVertex2s(GLshort x, GLshort y) {
  vertex(x, y, 0, 1);
}
void GLAPIENTRY glVertex2sv(const GLshort* v) {
  if (v)
    vertex(v[0], v[1], 0, 1);
  else
    null_pointer();
}
void GLAPIENTRY glVertex3d(GLdouble x, GLdouble y, GLdouble z) {
  vertex(x, y, z, 1);
}
void GLAPIENTRY glVertex3dv(const GLdouble* v) {
  if (v)
    vertex(v[0], v[1], v[2], 1);
  else
    null_pointer();
}
void GLAPIENTRY glVertex3f(GLfloat x, GLfloat y, GLfloat z) {
  vertex(x, y, z, 1);
}
void GLAPIENTRY glVertex3fv(const GLfloat* v) {
  if (v)
    vertex(v[0], v[1], v[2], 1);
  else
    null_pointer();
}
void GLAPIENTRY glVertex3i(GLint x, GLint y, GLint z) {
  vertex(x, y, z, 1);
}
void GLAPIENTRY glVertex3iv(const GLint* v) {
  if (v)
    vertex(v[0], v[1], v[2], 1);
  else
    null_pointer();
}
void GLAPIENTRY glVertex3s(GLshort x, GLshort y, GLshort z) {
  vertex(x, y, z, 1);
}
void GLAPIENTRY glVertex3sv(const GLshort* v) {
  if (v)
    vertex(v[0], v[1], v[2], 1);
  else
    null_pointer();
}
void GLAPIENTRY glVertex4d(GLdouble x, GLdouble y, GLdouble z, GLdouble w) {
  vertex(x, y, z, w);
}
void GLAPIENTRY glVertex4dv(const GLdouble* v) {
  if (v)
    vertex(v[0], v[1], v[2], v[3]);
  else
    null_pointer();
}
void GLAPIENTRY glVertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
  vertex(x, y, z, w);
}
void GLAPIENTRY glVertex4fv(const GLfloat* v) {
  if (v)
    vertex(v[0], v[1], v[2], v[3]);
  else
    null_pointer();
}
void GLAPIENTRY glVertex4i(GLint x, GLint y, GLint z, GLint w) {
  vertex(x, y, z, w);
}
void GLAPIENTRY glVertex4iv(const GLint* v) {
  if (v)
    vertex(v[0], v[1], v[2], v[3]);
  else
    null_pointer();
}
void GLAPIENTRY glVertex4s(GLshort x, GLshort y, GLshort z, GLshort w) {
  vertex(x, y, z, w);
}
void GLAPIENTRY glVertex4sv(const GLshort* v) {
  if (v)
    vertex(v[0], v[1], v[2], v[3]);
  else
    null_pointer();
}
void GLAPIENTRY glColor3b(GLbyte r, GLbyte g, GLbyte b) {
  colour(norm_b(r), norm_b(g), norm_b(b), 1);
}
void GLAPIENTRY glColor3bv(const GLbyte* v) {
  if (v)
    colour(norm_b(v[0]), norm_b(v[1]), norm_b(v[2]), 1);
  else
    null_pointer();
}
void GLAPIENTRY glColor3d(GLdouble r, GLdouble g, GLdouble b) {
  colour(norm_d(r), norm_d(g), norm_d(b), 1);
}
void GLAPIENTRY glColor3dv(const GLdouble* v) {
  if (v)
    colour(norm_d(v[0]), norm_d(v[1]), norm_d(v[2]), 1);
  else
    null_pointer();
}
void GLAPIENTRY glColor3f(GLfloat r, GLfloat g, GLfloat b) {
  colour(norm_f(r), norm_f(g), norm_f(b), 1);
}
void GLAPIENTRY glColor3fv(const GLfloat* v) {
  if (v)
    colour(norm_f(v[0]), norm_f(v[1]), norm_f(v[2]), 1);
  else
    null_pointer();
}
void GLAPIENTRY glColor3i(GLint r, GLint g, GLint b) {
  colour(norm_i(r), norm_i(g), norm_i(b), 1);
}
void GLAPIENTRY glColor3iv(const GLint* v) {
  if (v)
    colour(norm_i(v[0]), norm_i(v[1]), norm_i(v[2]), 1);
  else
    null_pointer();
}
void GLAPIENTRY glColor3s(GLshort r, GLshort g, GLshort b) {
  colour(norm_s(r), norm_s(g), norm_s(b), 1);
}
void GLAPIENTRY glColor3sv(const GLshort* v) {
  if (v)
    colour(norm_s(v[0]), norm_s(v[1]), norm_s(v[2]), 1);
  else
    null_pointer();
}
void GLAPIENTRY glColor3ub(GLubyte r, GLubyte g, GLubyte b) {
  colour(norm_ub(r), norm_ub(g), norm_ub(b), 1);
}
void GLAPIENTRY glColor3ubv(const GLubyte* v) {
  if (v)
    colour(norm_ub(v[0]), norm_ub(v[1]), norm_ub(v[2]), 1);
  else
    null_pointer();
}
void GLAPIENTRY glColor3ui(GLuint r, GLuint g, GLuint b) {
  colour(norm_ui(r), norm_ui(g), norm_ui(b), 1);
}
void GLAPIENTRY glColor3uiv(const GLuint* v) {
  if (v)
    colour(norm_ui(v[0]), norm_ui(v[1]), norm_ui(v[2]), 1);
  else
    null_pointer();
}
void GLAPIENTRY glColor3us(GLushort r, GLushort g, GLushort b) {
  colour(norm_us(r), norm_us(g), norm_us(b), 1);
}
void GLAPIENTRY glColor3usv(const GLushort* v) {
  if (v)
    colour(norm_us(v[0]), norm_us(v[1]), norm_us(v[2]), 1);
  else
    null_pointer();
}
void GLAPIENTRY glColor4b(GLbyte r, GLbyte g, GLbyte b, GLbyte a) {
  colour(norm_b(r), norm_b(g), norm_b(b), norm_b(a));
}
void GLAPIENTRY glColor4bv(const GLbyte* v) {
  if (v)
    colour(norm_b(v[0]), norm_b(v[1]), norm_b(v[2]), norm_b(v[3]));
  else
    null_pointer();
}
void GLAPIENTRY glColor4d(GLdouble r, GLdouble g, GLdouble b, GLdouble a) {
  colour(norm_d(r), norm_d(g), norm_d(b), norm_d(a));
}
void GLAPIENTRY glColor4dv(const GLdouble* v) {
  if (v)
    colour(norm_d(v[0]), norm_d(v[1]), norm_d(v[2]), norm_d(v[3]));
  else
    null_pointer();
}
void GLAPIENTRY glColor4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  colour(norm_f(r), norm_f(g), norm_f(b), norm_f(a));
}
void GLAPIENTRY glColor4fv(const GLfloat* v) {
  if (v)
    colour(norm_f(v[0]), norm_f(v[1]), norm_f(v[2]), norm_f(v[3]));
  else
    null_pointer();
}
void GLAPIENTRY glColor4i(GLint r, GLint g, GLint b, GLint a) {
  colour(norm_i(r), norm_i(g), norm_i(b), norm_i(a));
}
void GLAPIENTRY glColor4iv(const GLint* v) {
  if (v)
    colour(norm_i(v[0]), norm_i(v[1]), norm_i(v[2]), norm_i(v[3]));
  else
    null_pointer();
}
void GLAPIENTRY glColor4s(GLshort r, GLshort g, GLshort b, GLshort a) {
  colour(norm_s(r), norm_s(g), norm_s(b), norm_s(a));
}
void GLAPIENTRY glColor4sv(const GLshort* v) {
  if (v)
    colour(norm_s(v[0]), norm_s(v[1]), norm_s(v[2]), norm_s(v[3]));
  else
    null_pointer();
}
void GLAPIENTRY glColor4ub(GLubyte r, GLubyte g, GLubyte b, GLubyte a) {
  colour(norm_ub(r), norm_ub(g), norm_ub(b), norm_ub(a));
}
void GLAPIENTRY glColor4ubv(const GLubyte* v) {
  if (v)
    colour(norm_ub(v[0]), norm_ub(v[1]), norm_ub(v[2]), norm_ub(v[3]));
  else
    null_pointer();
}
void GLAPIENTRY glColor4ui(GLuint r, GLuint g, GLuint b, GLuint a) {
  colour(norm_ui(r), norm_ui(g), norm_ui(b), norm_ui(a));
}
void GLAPIENTRY glColor4uiv(const GLuint* v) {
  if (v)
    colour(norm_ui(v[0]), norm_ui(v[1]), norm_ui(v[2]), norm_ui(v[3]));
  else
    null_pointer();
}
void GLAPIENTRY glColor4us(GLushort r, GLushort g, GLushort b, GLushort a) {
  colour(norm_us(r), norm_us(g), norm_us(b), norm_us(a));
}
void GLAPIENTRY glColor4usv(const GLushort* v) {
  if (v)
    colour(norm_us(v[0]), norm_us(v[1]), norm_us(v[2]), norm_us(v[3]));
  else
    null_pointer();
}
void GLAPIENTRY glNormal3b(GLbyte x, GLbyte y, GLbyte z) {
  normal(norm_b(x), norm_b(y), norm_b(z));
}
void GLAPIENTRY glNormal3bv(const GLbyte* v) {
  if (v)
    normal(norm_b(v[0]), norm_b(v[1]), norm_b(v[2]));
  else
    null_pointer();
}
void GLAPIENTRY glNormal3d(GLdouble x, GLdouble y, GLdouble z) {
  normal(norm_d(x), norm_d(y), norm_d(z));
}
void GLAPIENTRY glNormal3dv(const GLdouble* v) {
  if (v)
    normal(norm_d(v[0]), norm_d(v[1]), norm_d(v[2]));
  else
    null_pointer();
}
void GLAPIENTRY glNormal3f(GLfloat x, GLfloat y, GLfloat z) {
  normal(norm_f(x), norm_f(y), norm_f(z));
}
void GLAPIENTRY glNormal3fv(const GLfloat* v) {
  if (v)
    normal(norm_f(v[0]), norm_f(v[1]), norm_f(v[2]));
  else
    null_pointer();
}
void GLAPIENTRY glNormal3i(GLint x, GLint y, GLint z) {
  normal(norm_i(x), norm_i(y), norm_i(z));
}
void GLAPIENTRY glNormal3iv(const GLint* v) {
  if (v)
    normal(norm_i(v[0]), norm_i(v[1]), norm_i(v[2]));
  else
    null_pointer();
}
void GLAPIENTRY glNormal3s(GLshort x, GLshort y, GLshort z) {
  normal(norm_s(x), norm_s(y), norm_s(z));
}
void GLAPIENTRY glNormal3sv(const GLshort* v) {
  if (v)
    normal(norm_s(v[0]), norm_s(v[1]), norm_s(v[2]));
  else
    null_pointer();
}
void GLAPIENTRY glTexCoord1d(GLdouble s) {
  tex_coord(s, 0, 0, 1);
}
void GLAPIENTRY glTexCoord1dv(const GLdouble* v) {
  if (v)
    tex_coord(v[0], 0, 0, 1);
  else
    null_pointer();
}
void GLAPIENTRY glTexCoord1f(GLfloat s) {
  tex_coord(s, 0, 0, 1);
}
void GLAPIENTRY glTexCoord1fv(const GLfloat* v) {
  if (v)
    tex_coord(v[0], 0, 0, 1);
  else
    null_pointer();
}
void GLAPIENTRY glTexCoord1i(GLint s) {
  tex_coord(s, 0, 0, 1);
}
void GLAPIENTRY glTexCoord1iv(const GLint* v) {
  if (v)
    tex_coord(v[0], 0, 0, 1);
  else
    null_pointer();
}
void GLAPIENTRY glTexCoord1s(GLshort s) {
  tex_coord(s, 0, 0, 1);
}
void GLAPIENTRY glTexCoord1sv(const GLshort* v) {
  if (v)
    tex_coord(v[0], 0, 0, 1);
  else
    null_pointer();
}
void GLAPIENTRY glTexCoord2d(GLdouble s, GLdouble t) {
  tex_coord(s, t, 0, 1);
}
void GLAPIENTRY glTexCoord2dv(const GLdouble* v) {
  if (v)
    tex_coord(v[0], v[1], 0, 1);
  else
    null_pointer();
}
void GLAPIENTRY glTexCoord2f(GLfloat s, GLfloat t) {
  tex_coord(s, t, 0, 1);
}
void GLAPIENTRY glTexCoord2fv(const GLfloat* v) {
  if (v)
    tex_coord(v[0], v[1], 0, 1);
  else
    null_pointer();
}
void GLAPIENTRY glTexCoord2i(GLint s, GLint t) {
  tex_coord(s, t, 0, 1);
}
void GLAPIENTRY glTexCoord2iv(const GLint* v) {
  if (v)
    tex_coord(v[0], v[1], 0, 1);
  else
    null_pointer();
}
void GLAPIENTRY glTexCoord2s(GLshort s, GLshort t) {
  tex_coord(s, t, 0, 1);
}
void GLAPIENTRY glTexCoord2sv(const GLshort* v) {
  if (v)
    tex_coord(v[0], v[1], 0, 1);
  else
    null_pointer();
}
void GLAPIENTRY glTexCoord3d(GLdouble s, GLdouble t, GLdouble r) {
  tex_coord(s, t, r, 1);
}
void GLAPIENTRY glTexCoord3dv(const GLdouble* v) {
  if (v)
    tex_coord(v[0], v[1], v[2], 1);
  else
    null_pointer();
}
void GLAPIENTRY glTexCoord3f(GLfloat s, GLfloat t, GLfloat r) {
  tex_coord(s, t, r, 1);
}
void GLAPIENTRY glTexCoord3fv(const GLfloat* v) {
  if (v)
    tex_coord(v[0], v[1], v[2], 1);
  else
    null_pointer();
}
void GLAPIENTRY glTexCoord3i(GLint s, GLint t, GLint r) {
  tex_coord(s, t, r, 1);
}
void GLAPIENTRY glTexCoord3iv(const GLint* v) {
  if (v)
    tex_coord(v[0], v[1], v[2], 1);
  else
    null_pointer();
}
void GLAPIENTRY glTexCoord3s(GLshort s, GLshort t, GLshort r) {
  tex_coord(s, t, r, 1);
}
void GLAPIENTRY glTexCoord3sv(const GLshort* v) {
  if (v)
    tex_coord(v[0], v[1], v[2], 1);
  else
    null_pointer();
}
void GLAPIENTRY glTexCoord4d(GLdouble s, GLdouble t, GLdouble r, GLdouble q) {
  tex_coord(s, t, r, q);
}
void GLAPIENTRY glTexCoord4dv(const GLdouble* v) {
  if (v)
    tex_coord(v[0], v[1], v[2], v[3]);
  else
    null_pointer();
}
void GLAPIENTRY glTexCoord4f(GLfloat s, GLfloat t, GLfloat r, GLfloat q) {
  tex_coord(s, t, r, q);
}
void GLAPIENTRY glTexCoord4fv(const GLfloat* v) {
  if (v)
    tex_coord(v[0], v[1], v[2], v[3]);
  else
    null_pointer();
}
void GLAPIENTRY glTexCoord4i(GLint s, GLint t, GLint r, GLint q) {
  tex_coord(s, t, r, q);
}
void GLAPIENTRY glTexCoord4iv(const GLint* v) {
  if (v)
    tex_coord(v[0], v[1], v[2], v[3]);
  else
    null_pointer();
}
void GLAPIENTRY glTexCoord4s(GLshort s, GLshort t, GLshort r, GLshort q) {
  tex_coord(s, t, r, q);
}
void GLAPIENTRY glTexCoord4sv(const GLshort* v) {
  if (v)
    tex_coord(v[0], v[1], v[2], v[3]);
  else
    null_pointer();
}
void GLAPIENTRY glMultiTexCoord1d(GLenum target, GLdouble s) {
  multi_tex_coord(target, s, 0, 0, 1);
}
void GLAPIENTRY glMultiTexCoord1dv(GLenum target, const GLdouble* v) {
  if (v)
    multi_tex_coord(target, v[0], 0, 0, 1);
  else
    null_pointer();
}
void GLAPIENTRY glMultiTexCoord1f(GLenum target, GLfloat s) {
  multi_tex_coord(target, s, 0, 0, 1);
}
void GLAPIENTRY glMultiTexCoord1fv(GLenum target, const GLfloat* v) {
  if (v)
    multi_tex_coord(target, v[0], 0, 0, 1);
  else
    null_pointer();
}
void GLAPIENTRY glMultiTexCoord1i(GLenum target, GLint s) {
  multi_tex_coord(target, s, 0, 0, 1);
}
void GLAPIENTRY glMultiTexCoord1iv(GLenum target, const GLint* v) {
  if (v)
    multi_tex_coord(target, v[0], 0, 0, 1);
  else
    null_pointer();
}
void GLAPIENTRY glMultiTexCoord1s(GLenum target, GLshort s) {
  multi_tex_coord(target, s, 0, 0, 1);
}
void GLAPIENTRY glMultiTexCoord1sv(GLenum target, const GLshort* v) {
  if (v)
    multi_tex_coord(target, v[0], 0, 0, 1);
  else
    null_pointer();
}
void GLAPIENTRY glMultiTexCoord2d(GLenum target, GLdouble s, GLdouble t) {
  multi_tex_coord(target, s, t, 0, 1);
}
void GLAPIENTRY glMultiTexCoord2dv(GLenum target, const GLdouble* v) {
  if (v)
    multi_tex_coord(target, v[0], v[1], 0, 1);
  else
    null_pointer();
}
void GLAPIENTRY glMultiTexCoord2f(GLenum target, GLfloat s, GLfloat t) {
  multi_tex_coord(target, s, t, 0, 1);
}
void GLAPIENTRY glMultiTexCoord2fv(GLenum target, const GLfloat* v) {
  if (v)
    multi_tex_coord(target, v[0], v[1], 0, 1);
  else
    null_pointer();
}
void GLAPIENTRY glMultiTexCoord2i(GLenum target, GLint s, GLint t) {
  multi_tex_coord(target, s, t, 0, 1);
}
void GLAPIENTRY glMultiTexCoord2iv(GLenum target, const GLint* v) {
  if (v)
    multi_tex_coord(target, v[0], v[1], 0, 1);
  else
    null_pointer();
}
void GLAPIENTRY glMultiTexCoord2s(GLenum target, GLshort s, GLshort t) {
  multi_tex_coord(target, s, t, 0, 1);
}
void GLAPIENTRY glMultiTexCoord2sv(GLenum target, const GLshort* v) {
  if (v)
    multi_tex_coord(target, v[0], v[1], 0, 1);
  else
    null_pointer();
}
void GLAPIENTRY glMultiTexCoord3d(GLenum target, GLdouble s, GLdouble t, GLdouble r) {
  multi_tex_coord(target, s, t, r, 1);
}
void GLAPIENTRY glMultiTexCoord3dv(GLenum target, const GLdouble* v) {
  if (v)
    multi_tex_coord(target, v[0], v[1], v[2], 1);
  else
    null_pointer();
}
void GLAPIENTRY glMultiTexCoord3f(GLenum target, GLfloat s, GLfloat t, GLfloat r) {
  multi_tex_coord(target, s, t, r, 1);
}
void GLAPIENTRY glMultiTexCoord3fv(GLenum target, const GLfloat* v) {
  if (v)
    multi_tex_coord(target, v[0], v[1], v[2], 1);
  else
    null_pointer();
}
void GLAPIENTRY glMultiTexCoord3i(GLenum target, GLint s, GLint t, GLint r) {
  multi_tex_coord(target, s, t, r, 1);
}
void GLAPIENTRY glMultiTexCoord3iv(GLenum target, const GLint* v) {
  if (v)
    multi_tex_coord(target, v[0], v[1], v[2], 1);
  else
    null_pointer();
}
void GLAPIENTRY glMultiTexCoord3s(GLenum target, GLshort s, GLshort t, GLshort r) {
  multi_tex_coord(target, s, t, r, 1);
}
void GLAPIENTRY glMultiTexCoord3sv(GLenum target, const GLshort* v) {
  if (v)
    multi_tex_coord(target, v[0], v[1], v[2], 1);
  else
    null_pointer();
}
void GLAPIENTRY glMultiTexCoord4d(GLenum target, GLdouble s, GLdouble t, GLdouble r, GLdouble q) {
  multi_tex_coord(target, s, t, r, q);
}
void GLAPIENTRY glMultiTexCoord4dv(GLenum target, const GLdouble* v) {
  if (v)
    multi_tex_coord(target, v[0], v[1], v[2], v[3]);
  else
    null_pointer();
}
void GLAPIENTRY glMultiTexCoord4f(GLenum target, GLfloat s, GLfloat t, GLfloat r, GLfloat q) {
  multi_tex_coord(target, s, t, r, q);
}
void GLAPIENTRY glMultiTexCoord4fv(GLenum target, const GLfloat* v) {
  if (v)
    multi_tex_coord(target, v[0], v[1], v[2], v[3]);
  else
    null_pointer();
}
void GLAPIENTRY glMultiTexCoord4i(GLenum target, GLint s, GLint t, GLint r, GLint q) {
  multi_tex_coord(target, s, t, r, q);
}
void GLAPIENTRY glMultiTexCoord4iv(GLenum target, const GLint* v) {
  if (v)
    multi_tex_coord(target, v[0], v[1], v[2], v[3]);
  else
    null_pointer();
}
void GLAPIENTRY glMultiTexCoord4s(GLenum target, GLshort s, GLshort t, GLshort r, GLshort q) {
  multi_tex_coord(target, s, t, r, q);
}
void GLAPIENTRY glMultiTexCoord4sv(GLenum target, const GLshort* v) {
  if (v)
    multi_tex_coord(target, v[0], v[1], v[2], v[3]);
  else
    null_pointer();
}
void GLAPIENTRY glMultiTexCoord1dARB(GLenum target, GLdouble s) {
  glMultiTexCoord1d(target, s);
}
void GLAPIENTRY glMultiTexCoord1dvARB(GLenum target, const GLdouble* v) {
  glMultiTexCoord1dv(target, v);
}
void GLAPIENTRY glMultiTexCoord1fARB(GLenum target, GLfloat s) {
  glMultiTexCoord1f(target, s);
}
void GLAPIENTRY glMultiTexCoord1fvARB(GLenum target, const GLfloat* v) {
  glMultiTexCoord1fv(target, v);
}
void GLAPIENTRY glMultiTexCoord1iARB(GLenum target, GLint s) {
  glMultiTexCoord1i(target, s);
}
void GLAPIENTRY glMultiTexCoord1ivARB(GLenum target, const GLint* v) {
  glMultiTexCoord1iv(target, v);
}
void GLAPIENTRY glMultiTexCoord1sARB(GLenum target, GLshort s) {
  glMultiTexCoord1s(target, s);
}
void GLAPIENTRY glMultiTexCoord1svARB(GLenum target, const GLshort* v) {
  glMultiTexCoord1sv(target, v);
}
void GLAPIENTRY glMultiTexCoord2dARB(GLenum target, GLdouble s, GLdouble t) {
  glMultiTexCoord2d(target, s, t);
}
void GLAPIENTRY glMultiTexCoord2dvARB(GLenum target, const GLdouble* v) {
  glMultiTexCoord2dv(target, v);
}
void GLAPIENTRY glMultiTexCoord2fARB(GLenum target, GLfloat s, GLfloat t) {
  glMultiTexCoord2f(target, s, t);
}
void GLAPIENTRY glMultiTexCoord2fvARB(GLenum target, const GLfloat* v) {
  glMultiTexCoord2fv(target, v);
}
void GLAPIENTRY glMultiTexCoord2iARB(GLenum target, GLint s, GLint t) {
  glMultiTexCoord2i(target, s, t);
}
void GLAPIENTRY glMultiTexCoord2ivARB(GLenum target, const GLint* v) {
  glMultiTexCoord2iv(target, v);
}
void GLAPIENTRY glMultiTexCoord2sARB(GLenum target, GLshort s, GLshort t) {
  glMultiTexCoord2s(target, s, t);
}
void GLAPIENTRY glMultiTexCoord2svARB(GLenum target, const GLshort* v) {
  glMultiTexCoord2sv(target, v);
}
void GLAPIENTRY glMultiTexCoord3dARB(GLenum target, GLdouble s, GLdouble t, GLdouble r) {
  glMultiTexCoord3d(target, s, t, r);
}
void GLAPIENTRY glMultiTexCoord3dvARB(GLenum target, const GLdouble* v) {
  glMultiTexCoord3dv(target, v);
}
void GLAPIENTRY glMultiTexCoord3fARB(GLenum target, GLfloat s, GLfloat t, GLfloat r) {
  glMultiTexCoord3f(target, s, t, r);
}
void GLAPIENTRY glMultiTexCoord3fvARB(GLenum target, const GLfloat* v) {
  glMultiTexCoord3fv(target, v);
}
void GLAPIENTRY glMultiTexCoord3iARB(GLenum target, GLint s, GLint t, GLint r) {
  glMultiTexCoord3i(target, s, t, r);
}
void GLAPIENTRY glMultiTexCoord3ivARB(GLenum target, const GLint* v) {
  glMultiTexCoord3iv(target, v);
}
void GLAPIENTRY glMultiTexCoord3sARB(GLenum target, GLshort s, GLshort t, GLshort r) {
  glMultiTexCoord3s(target, s, t, r);
}
void GLAPIENTRY glMultiTexCoord3svARB(GLenum target, const GLshort* v) {
  glMultiTexCoord3sv(target, v);
}
void GLAPIENTRY glMultiTexCoord4dARB(GLenum target, GLdouble s, GLdouble t, GLdouble r,
                                     GLdouble q) {
  glMultiTexCoord4d(target, s, t, r, q);
}
void GLAPIENTRY glMultiTexCoord4dvARB(GLenum target, const GLdouble* v) {
  glMultiTexCoord4dv(target, v);
}
void GLAPIENTRY glMultiTexCoord4fARB(GLenum target, GLfloat s, GLfloat t, GLfloat r, GLfloat q) {
  glMultiTexCoord4f(target, s, t, r, q);
}
void GLAPIENTRY glMultiTexCoord4fvARB(GLenum target, const GLfloat* v) {
  glMultiTexCoord4fv(target, v);
}
void GLAPIENTRY glMultiTexCoord4iARB(GLenum target, GLint s, GLint t, GLint r, GLint q) {
  glMultiTexCoord4i(target, s, t, r, q);
}
void GLAPIENTRY glMultiTexCoord4ivARB(GLenum target, const GLint* v) {
  glMultiTexCoord4iv(target, v);
}
void GLAPIENTRY glMultiTexCoord4sARB(GLenum target, GLshort s, GLshort t, GLshort r, GLshort q) {
  glMultiTexCoord4s(target, s, t, r, q);
}
void GLAPIENTRY glMultiTexCoord4svARB(GLenum target, const GLshort* v) {
  glMultiTexCoord4sv(target, v);
}

void GLAPIENTRY glIndexd(GLdouble c) {
  index(c);
}
void GLAPIENTRY glIndexdv(const GLdouble* c) {
  if (c)
    index(*c);
  else
    null_pointer();
}
void GLAPIENTRY glIndexf(GLfloat c) {
  index(c);
}
void GLAPIENTRY glIndexfv(const GLfloat* c) {
  if (c)
    index(*c);
  else
    null_pointer();
}
void GLAPIENTRY glIndexi(GLint c) {
  index(c);
}
void GLAPIENTRY glIndexiv(const GLint* c) {
  if (c)
    index(*c);
  else
    null_pointer();
}
void GLAPIENTRY glIndexs(GLshort c) {
  index(c);
}
void GLAPIENTRY glIndexsv(const GLshort* c) {
  if (c)
    index(*c);
  else
    null_pointer();
}
void GLAPIENTRY glIndexub(GLubyte c) {
  index(c);
}
void GLAPIENTRY glIndexubv(const GLubyte* c) {
  if (c)
    index(*c);
  else
    null_pointer();
}

void GLAPIENTRY glEdgeFlag(GLboolean flag) {
  edge_flag(flag != GL_FALSE);
}
void GLAPIENTRY glEdgeFlagv(const GLboolean* flag) {
  if (flag)
    edge_flag(*flag != GL_FALSE);
  else
    null_pointer();
}

void GLAPIENTRY glRectd(GLdouble x1, GLdouble y1, GLdouble x2, GLdouble y2) {
  rect(x1, y1, x2, y2);
}
void GLAPIENTRY glRectf(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2) {
  rect(x1, y1, x2, y2);
}
void GLAPIENTRY glRecti(GLint x1, GLint y1, GLint x2, GLint y2) {
  rect(x1, y1, x2, y2);
}
void GLAPIENTRY glRects(GLshort x1, GLshort y1, GLshort x2, GLshort y2) {
  rect(x1, y1, x2, y2);
}
void GLAPIENTRY glRectdv(const GLdouble* a, const GLdouble* b) {
  if (a && b)
    rect(a[0], a[1], b[0], b[1]);
  else
    null_pointer();
}
void GLAPIENTRY glRectfv(const GLfloat* a, const GLfloat* b) {
  if (a && b)
    rect(a[0], a[1], b[0], b[1]);
  else
    null_pointer();
}
void GLAPIENTRY glRectiv(const GLint* a, const GLint* b) {
  if (a && b)
    rect(a[0], a[1], b[0], b[1]);
  else
    null_pointer();
}
void GLAPIENTRY glRectsv(const GLshort* a, const GLshort* b) {
  if (a && b)
    rect(a[0], a[1], b[0], b[1]);
  else
    null_pointer();
}

}  // extern "C"
