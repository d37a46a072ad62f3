#pragma once
// The oracle side of the gl tests: an OSMesa context (Mesa's fixed-function OpenGL 1.x) behind
// the same method names as vc::gl::Context, so one scene function template draws the same
// calls through both. Rendering goes into a buffer whose row 0 is the bottom row (OSMesa's
// default), the layout of vc::pipeline::Framebuffer's storage.

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

#include "vc/gl/context.hpp"

namespace vc::gl::test {

class GlSide {
 public:
  GlSide(int w, int h) : w_(w), h_(h), buf_(std::size_t(w) * std::size_t(h) * 4) {
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (ctx_) ok_ = OSMesaMakeCurrent(ctx_, buf_.data(), GL_UNSIGNED_BYTE, w, h);
    if (ok_) {
      glViewport(0, 0, w, h);
      glClearColor(0, 0, 0, 0);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
  }
  ~GlSide() {
    if (ctx_) OSMesaDestroyContext(ctx_);
  }
  GlSide(const GlSide&) = delete;
  GlSide& operator=(const GlSide&) = delete;
  bool ok() const { return ok_; }
  const std::vector<u8>& pixels() {
    glFinish();
    return buf_;
  }

  static GLenum cap(Cap c) {
    switch (c) {
      case Cap::DepthTest:
        return GL_DEPTH_TEST;
      case Cap::CullFace:
        return GL_CULL_FACE;
      case Cap::Lighting:
        return GL_LIGHTING;
      case Cap::Texture2D:
        return GL_TEXTURE_2D;
      case Cap::Blend:
        return GL_BLEND;
      case Cap::PolygonOffsetFill:
        return GL_POLYGON_OFFSET_FILL;
      case Cap::Normalize:
        return GL_NORMALIZE;
      case Cap::ColourMaterial:
        return GL_COLOR_MATERIAL;
      case Cap::ScissorTest:
        return GL_SCISSOR_TEST;
      default:
        return GLenum(GL_LIGHT0 + (int(c) - int(Cap::Light0)));
    }
  }
  static GLenum face(Face f) {
    return f == Face::Front ? GL_FRONT : f == Face::Back ? GL_BACK : GL_FRONT_AND_BACK;
  }
  static GLenum mode(Mode m) {
    switch (m) {
      case Mode::Points:
        return GL_POINTS;
      case Mode::Lines:
        return GL_LINES;
      case Mode::LineStrip:
        return GL_LINE_STRIP;
      case Mode::LineLoop:
        return GL_LINE_LOOP;
      case Mode::Triangles:
        return GL_TRIANGLES;
      case Mode::TriangleStrip:
        return GL_TRIANGLE_STRIP;
      case Mode::TriangleFan:
        return GL_TRIANGLE_FAN;
      case Mode::Quads:
        return GL_QUADS;
      case Mode::QuadStrip:
        return GL_QUAD_STRIP;
      case Mode::Polygon:
        return GL_POLYGON;
    }
    return GL_POINTS;
  }

  void matrix_mode(MatrixMode m) {
    glMatrixMode(m == MatrixMode::Modelview    ? GL_MODELVIEW
                 : m == MatrixMode::Projection ? GL_PROJECTION
                                               : GL_TEXTURE);
  }
  void load_identity() { glLoadIdentity(); }
  void push_matrix() { glPushMatrix(); }
  void pop_matrix() { glPopMatrix(); }
  void translate(float x, float y, float z) { glTranslatef(x, y, z); }
  void rotate(float a, float x, float y, float z) { glRotatef(a, x, y, z); }
  void scale(float x, float y, float z) { glScalef(x, y, z); }
  void frustum(float l, float r, float b, float t, float n, float f) {
    glFrustum(l, r, b, t, n, f);
  }
  void ortho(float l, float r, float b, float t, float n, float f) { glOrtho(l, r, b, t, n, f); }
  void mult_matrix(const Mat4& m) { glMultMatrixf(&m.cols[0].x); }
  void load_matrix(const Mat4& m) { glLoadMatrixf(&m.cols[0].x); }

  void begin(Mode m) { glBegin(mode(m)); }
  void end() { glEnd(); }
  void vertex(float x, float y, float z = 0.f, float w = 1.f) { glVertex4f(x, y, z, w); }
  void normal(float x, float y, float z) { glNormal3f(x, y, z); }
  void colour(float r, float g, float b, float a = 1.f) { glColor4f(r, g, b, a); }
  void tex_coord(float s, float t = 0.f, float r = 0.f, float q = 1.f) { glTexCoord4f(s, t, r, q); }

  void enable(Cap c) { glEnable(cap(c)); }
  void disable(Cap c) { glDisable(cap(c)); }

  static GLenum light(int i) { return GLenum(GL_LIGHT0 + i); }
  void light_ambient(int i, const Vec4& c) { glLightfv(light(i), GL_AMBIENT, &c.x); }
  void light_diffuse(int i, const Vec4& c) { glLightfv(light(i), GL_DIFFUSE, &c.x); }
  void light_specular(int i, const Vec4& c) { glLightfv(light(i), GL_SPECULAR, &c.x); }
  void light_position(int i, const Vec4& p) { glLightfv(light(i), GL_POSITION, &p.x); }
  void light_spot(int i, const Vec3& d, float e, float c) {
    glLightfv(light(i), GL_SPOT_DIRECTION, &d.x);
    glLightf(light(i), GL_SPOT_EXPONENT, e);
    glLightf(light(i), GL_SPOT_CUTOFF, c);
  }
  void light_attenuation(int i, float c, float l, float q) {
    glLightf(light(i), GL_CONSTANT_ATTENUATION, c);
    glLightf(light(i), GL_LINEAR_ATTENUATION, l);
    glLightf(light(i), GL_QUADRATIC_ATTENUATION, q);
  }
  void material_ambient(Face f, const Vec4& c) { glMaterialfv(face(f), GL_AMBIENT, &c.x); }
  void material_diffuse(Face f, const Vec4& c) { glMaterialfv(face(f), GL_DIFFUSE, &c.x); }
  void material_specular(Face f, const Vec4& c) { glMaterialfv(face(f), GL_SPECULAR, &c.x); }
  void material_emission(Face f, const Vec4& c) { glMaterialfv(face(f), GL_EMISSION, &c.x); }
  void material_shininess(Face f, float s) { glMaterialf(face(f), GL_SHININESS, s); }
  void light_model_ambient(const Vec4& c) { glLightModelfv(GL_LIGHT_MODEL_AMBIENT, &c.x); }
  void light_model_local_viewer(bool on) { glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, on); }
  void light_model_two_side(bool on) { glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, on); }
  void colour_material(Face f, ColourMaterial m) {
    glColorMaterial(face(f), m == ColourMaterial::Ambient    ? GL_AMBIENT
                             : m == ColourMaterial::Diffuse  ? GL_DIFFUSE
                             : m == ColourMaterial::Specular ? GL_SPECULAR
                             : m == ColourMaterial::Emission ? GL_EMISSION
                                                             : GL_AMBIENT_AND_DIFFUSE);
  }
  void shade_model(ShadeModel m) { glShadeModel(m == ShadeModel::Flat ? GL_FLAT : GL_SMOOTH); }
  void tex_env(TexEnv m) {
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE,
              m == TexEnv::Modulate  ? GL_MODULATE
              : m == TexEnv::Replace ? GL_REPLACE
                                     : GL_DECAL);
  }
  void polygon_mode(pipeline::PolygonMode m) {
    glPolygonMode(GL_FRONT_AND_BACK, m == pipeline::PolygonMode::Fill   ? GL_FILL
                                     : m == pipeline::PolygonMode::Line ? GL_LINE
                                                                        : GL_POINT);
  }
  void line_width(float w) { glLineWidth(w); }
  void point_size(float s) { glPointSize(s); }
  void cull_face(Face f) { glCullFace(face(f)); }
  void front_face(pipeline::FrontFace f) {
    glFrontFace(f == pipeline::FrontFace::CounterClockwise ? GL_CCW : GL_CW);
  }
  void depth_func(pipeline::CompareFunc f) { glDepthFunc(GLenum(GL_NEVER + int(f))); }
  void polygon_offset(float f, float u) { glPolygonOffset(f, u); }
  void viewport(int x, int y, int w, int h) { glViewport(x, y, w, h); }
  void scissor(int x, int y, int w, int h) { glScissor(x, y, w, h); }
  void clear_colour(float r, float g, float b, float a) { glClearColor(r, g, b, a); }
  void clear(bool c, bool d) {
    glClear((c ? GL_COLOR_BUFFER_BIT : 0) | (d ? GL_DEPTH_BUFFER_BIT : 0));
  }

 private:
  int w_, h_;
  std::vector<u8> buf_;
  OSMesaContext ctx_ = nullptr;
  bool ok_ = false;
};

}  // namespace vc::gl::test
