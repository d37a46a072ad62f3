// Coordinate transformations (GL 1.x §2.10–2.11): the matrix stacks in f and d forms,
// glFrustum/glOrtho, glViewport, glDepthRange and the user clip planes. vc::gl keeps floats
// (as Mesa): the d forms convert.
#include <GL/gl.h>

#include <algorithm>
#include <cmath>

#include "context.hpp"
#include "vc/pipeline/framebuffer.hpp"

using vc::capi::Context;
using vc::capi::gl_call_outside_begin;
using vc::math::Mat4;

namespace {

template <class T>
Mat4 matrix_of(const T* m, bool transpose) {
  Mat4 r;
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 4; ++k) r.cols[c][k] = float(transpose ? m[k * 4 + c] : m[c * 4 + k]);
  return r;
}

template <class T>
void load(const T* m, bool transpose) {
  gl_call_outside_begin([&](Context& c) {
    if (!m) return c.set_error(GL_INVALID_VALUE);
    c.gl().load_matrix(matrix_of(m, transpose));
  });
}
template <class T>
void mult(const T* m, bool transpose) {
  gl_call_outside_begin([&](Context& c) {
    if (!m) return c.set_error(GL_INVALID_VALUE);
    c.gl().mult_matrix(matrix_of(m, transpose));
  });
}

void rotate(double a, double x, double y, double z) {
  gl_call_outside_begin([&](Context& c) {
    if (!std::isfinite(a) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) return;
    c.gl().rotate(float(a), float(x), float(y), float(z));
  });
}

// The current stack's depth and GL's limit for it.
int depth(Context& c) {
  return c.gl().stack_depth(c.gl().state().mode);
}
int max_depth(Context& c) {
  switch (c.gl().state().mode) {
    case vc::gl::MatrixMode::Projection:
      return vc::gl::kMaxProjectionStackDepth;
    case vc::gl::MatrixMode::Texture:
      return vc::gl::kMaxTextureStackDepth;
    default:
      return vc::gl::kMaxModelviewStackDepth;
  }
}

void clip_plane(GLenum plane, const double* eq) {
  gl_call_outside_begin([&](Context& c) {
    if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + vc::gl::kMaxClipPlanes)
      return c.set_error(GL_INVALID_ENUM);
    if (!eq) return c.set_error(GL_INVALID_VALUE);
    c.gl().clip_plane(int(plane - GL_CLIP_PLANE0),
                      vc::math::Vec4(float(eq[0]), float(eq[1]), float(eq[2]), float(eq[3])));
  });
}

}  // namespace

extern "C" {

void GLAPIENTRY glMatrixMode(GLenum mode) {
  gl_call_outside_begin([&](Context& c) {
    switch (mode) {
      case GL_MODELVIEW:
        return c.gl().matrix_mode(vc::gl::MatrixMode::Modelview);
      case GL_PROJECTION:
        return c.gl().matrix_mode(vc::gl::MatrixMode::Projection);
      case GL_TEXTURE:
        return c.gl().matrix_mode(vc::gl::MatrixMode::Texture);
      default:
        return c.set_error(GL_INVALID_ENUM);
    }
  });
}

void GLAPIENTRY glLoadIdentity(void) {
  gl_call_outside_begin([](Context& c) { c.gl().load_identity(); });
}
void GLAPIENTRY glLoadMatrixf(const GLfloat* m) {
  load(m, false);
}
void GLAPIENTRY glLoadMatrixd(const GLdouble* m) {
  load(m, false);
}
void GLAPIENTRY glMultMatrixf(const GLfloat* m) {
  mult(m, false);
}
void GLAPIENTRY glMultMatrixd(const GLdouble* m) {
  mult(m, false);
}
void GLAPIENTRY glLoadTransposeMatrixf(const GLfloat* m) {
  load(m, true);
}
void GLAPIENTRY glLoadTransposeMatrixd(const GLdouble* m) {
  load(m, true);
}
void GLAPIENTRY glMultTransposeMatrixf(const GLfloat* m) {
  mult(m, true);
}
void GLAPIENTRY glMultTransposeMatrixd(const GLdouble* m) {
  mult(m, true);
}

void GLAPIENTRY glPushMatrix(void) {
  gl_call_outside_begin([](Context& c) {
    // In GL_COMPILE mode the depth at execution decides (vc::gl's stack checks).
    if (!c.gl().compile_only() && depth(c) >= max_depth(c)) return c.set_error(GL_STACK_OVERFLOW);
    c.gl().push_matrix();
  });
}
void GLAPIENTRY glPopMatrix(void) {
  gl_call_outside_begin([](Context& c) {
    if (!c.gl().compile_only() && depth(c) <= 1) return c.set_error(GL_STACK_UNDERFLOW);
    c.gl().pop_matrix();
  });
}

void GLAPIENTRY glTranslatef(GLfloat x, GLfloat y, GLfloat z) {
  gl_call_outside_begin([&](Context& c) { c.gl().translate(x, y, z); });
}
void GLAPIENTRY glTranslated(GLdouble x, GLdouble y, GLdouble z) {
  glTranslatef(GLfloat(x), GLfloat(y), GLfloat(z));
}
void GLAPIENTRY glScalef(GLfloat x, GLfloat y, GLfloat z) {
  gl_call_outside_begin([&](Context& c) { c.gl().scale(x, y, z); });
}
void GLAPIENTRY glScaled(GLdouble x, GLdouble y, GLdouble z) {
  glScalef(GLfloat(x), GLfloat(y), GLfloat(z));
}
void GLAPIENTRY glRotatef(GLfloat a, GLfloat x, GLfloat y, GLfloat z) {
  rotate(a, x, y, z);
}
void GLAPIENTRY glRotated(GLdouble a, GLdouble x, GLdouble y, GLdouble z) {
  rotate(a, x, y, z);
}

void GLAPIENTRY glFrustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  gl_call_outside_begin([&](Context& c) {
    if (n <= 0 || f <= 0 || l == r || b == t || n == f) return c.set_error(GL_INVALID_VALUE);
    c.gl().frustum(float(l), float(r), float(b), float(t), float(n), float(f));
  });
}
void GLAPIENTRY glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  gl_call_outside_begin([&](Context& c) {
    if (l == r || b == t || n == f) return c.set_error(GL_INVALID_VALUE);
    c.gl().ortho(float(l), float(r), float(b), float(t), float(n), float(f));
  });
}

void GLAPIENTRY glViewport(GLint x, GLint y, GLsizei width, GLsizei height) {
  gl_call_outside_begin([&](Context& c) {
    if (width < 0 || height < 0) return c.set_error(GL_INVALID_VALUE);
    // GL clamps the size to GL_MAX_VIEWPORT_DIMS; a zero size is drawn as one pixel here.
    const auto side = [](GLsizei v) {
      return std::clamp<vc::Index>(v, 1, vc::pipeline::kMaxFramebufferSide);
    };
    const auto pos = [](GLint v) {
      return std::clamp<vc::Index>(v, -vc::pipeline::kMaxFramebufferSide,
                                   vc::pipeline::kMaxFramebufferSide);
    };
    c.gl().viewport(pos(x), pos(y), side(width), side(height));
  });
}

void GLAPIENTRY glDepthRange(GLclampd near_val, GLclampd far_val) {
  gl_call_outside_begin([&](Context& c) { c.gl().depth_range(float(near_val), float(far_val)); });
}

void GLAPIENTRY glClipPlane(GLenum plane, const GLdouble* equation) {
  clip_plane(plane, equation);
}

void GLAPIENTRY glGetClipPlane(GLenum plane, GLdouble* equation) {
  gl_call_outside_begin([&](Context& c) {
    if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + vc::gl::kMaxClipPlanes)
      return c.set_error(GL_INVALID_ENUM);
    if (!equation) return c.set_error(GL_INVALID_VALUE);
    const vc::math::Vec4& e = c.gl().state().clip_planes_eye[plane - GL_CLIP_PLANE0];
    for (int k = 0; k < 4; ++k) equation[k] = e[k];
  });
}

}  // extern "C"
