// Capabilities, rasterisation and per-fragment state, clears, and the context-wide calls
// (glEnable/glDisable/glIsEnabled, glPointSize ... glBlendFunc, glClear, glHint, glFlush,
// glFinish, glGetError, glGetString).
#include <GL/gl.h>

#include <cmath>

#include "context.hpp"

using vc::capi::Context;
using vc::capi::gl_call;
using vc::capi::gl_call_outside_begin;

namespace {

void set_cap(GLenum cap, bool on) {
  gl_call_outside_begin([&](Context& c) {
    vc::gl::Cap k;
    if (vc::capi::to_cap(cap, k)) return c.gl().set(k, on);
    if (!vc::capi::set_accepted_cap(c, cap, on)) c.set_error(GL_INVALID_ENUM);
  });
}

bool to_blend_factor(GLenum e, vc::pipeline::BlendFactor& out) {
  using F = vc::pipeline::BlendFactor;
  switch (e) {
    case GL_ZERO:
      out = F::Zero;
      return true;
    case GL_ONE:
      out = F::One;
      return true;
    case GL_SRC_COLOR:
      out = F::SrcColour;
      return true;
    case GL_ONE_MINUS_SRC_COLOR:
      out = F::OneMinusSrcColour;
      return true;
    case GL_DST_COLOR:
      out = F::DstColour;
      return true;
    case GL_ONE_MINUS_DST_COLOR:
      out = F::OneMinusDstColour;
      return true;
    case GL_SRC_ALPHA:
      out = F::SrcAlpha;
      return true;
    case GL_ONE_MINUS_SRC_ALPHA:
      out = F::OneMinusSrcAlpha;
      return true;
    case GL_DST_ALPHA:
      out = F::DstAlpha;
      return true;
    case GL_ONE_MINUS_DST_ALPHA:
      out = F::OneMinusDstAlpha;
      return true;
    case GL_CONSTANT_COLOR:
      out = F::ConstantColour;
      return true;
    case GL_ONE_MINUS_CONSTANT_COLOR:
      out = F::OneMinusConstantColour;
      return true;
    case GL_CONSTANT_ALPHA:
      out = F::ConstantAlpha;
      return true;
    case GL_ONE_MINUS_CONSTANT_ALPHA:
      out = F::OneMinusConstantAlpha;
      return true;
    case GL_SRC_ALPHA_SATURATE:  // GL 1.x names it a source factor; Mesa takes it for both
      out = F::SrcAlphaSaturate;
      return true;
    default:
      return false;
  }
}

bool to_stencil_op(GLenum e, vc::pipeline::StencilOp& out) {
  using S = vc::pipeline::StencilOp;
  switch (e) {
    case GL_KEEP:
      out = S::Keep;
      return true;
    case GL_ZERO:
      out = S::Zero;
      return true;
    case GL_REPLACE:
      out = S::Replace;
      return true;
    case GL_INCR:
      out = S::Increment;
      return true;
    case GL_DECR:
      out = S::Decrement;
      return true;
    case GL_INVERT:
      out = S::Invert;
      return true;
    default:
      return false;
  }
}

bool to_polygon_mode(GLenum e, vc::pipeline::PolygonMode& out) {
  switch (e) {
    case GL_FILL:
      out = vc::pipeline::PolygonMode::Fill;
      return true;
    case GL_LINE:
      out = vc::pipeline::PolygonMode::Line;
      return true;
    case GL_POINT:
      out = vc::pipeline::PolygonMode::Point;
      return true;
    default:
      return false;
  }
}

// The one colour buffer an OSMesa context has is the front-left one.
void check_colour_buffer(Context& c, GLenum mode) {
  switch (mode) {
    case GL_FRONT:
    case GL_FRONT_LEFT:
    case GL_LEFT:
      return;
    case GL_BACK:
    case GL_BACK_LEFT:
    case GL_BACK_RIGHT:
    case GL_FRONT_RIGHT:
    case GL_RIGHT:
    case GL_AUX0:
    case GL_AUX1:
    case GL_AUX2:
    case GL_AUX3:
      return c.set_error(GL_INVALID_OPERATION);
    default:
      return c.set_error(GL_INVALID_ENUM);
  }
}

}  // namespace

extern "C" {

void GLAPIENTRY glEnable(GLenum cap) {
  set_cap(cap, true);
}
void GLAPIENTRY glDisable(GLenum cap) {
  set_cap(cap, false);
}

GLboolean GLAPIENTRY glIsEnabled(GLenum cap) {
  GLboolean r = GL_FALSE;
  gl_call_outside_begin([&](Context& c) {
    vc::gl::Cap k;
    bool on = false;
    if (vc::capi::to_cap(cap, k))
      r = c.gl().is_enabled(k) ? GL_TRUE : GL_FALSE;
    else if (vc::capi::get_accepted_cap(c, cap, on))
      r = on ? GL_TRUE : GL_FALSE;
    else
      c.set_error(GL_INVALID_ENUM);
  });
  return r;
}

void GLAPIENTRY glPointSize(GLfloat size) {
  gl_call_outside_begin([&](Context& c) {
    if (!(size > 0.f)) return c.set_error(GL_INVALID_VALUE);
    c.gl().point_size(std::fmin(size, 256.f));  // clamped to the size range, as GL
  });
}

void GLAPIENTRY glLineWidth(GLfloat width) {
  gl_call_outside_begin([&](Context& c) {
    if (!(width > 0.f)) return c.set_error(GL_INVALID_VALUE);
    c.gl().line_width(std::fmin(width, 256.f));
  });
}

void GLAPIENTRY glPolygonMode(GLenum face, GLenum mode) {
  gl_call_outside_begin([&](Context& c) {
    vc::gl::Face f;
    vc::pipeline::PolygonMode m;
    if (!vc::capi::to_face(face, f) || !to_polygon_mode(mode, m))
      return c.set_error(GL_INVALID_ENUM);
    c.gl().polygon_mode(f, m);
  });
}

void GLAPIENTRY glPolygonOffset(GLfloat factor, GLfloat units) {
  gl_call_outside_begin([&](Context& c) {
    if (!std::isfinite(factor) || !std::isfinite(units)) return;
    c.gl().polygon_offset(factor, units);
  });
}

void GLAPIENTRY glCullFace(GLenum mode) {
  gl_call_outside_begin([&](Context& c) {
    vc::gl::Face f;
    if (!vc::capi::to_face(mode, f)) return c.set_error(GL_INVALID_ENUM);
    c.gl().cull_face(f);
  });
}

void GLAPIENTRY glFrontFace(GLenum mode) {
  gl_call_outside_begin([&](Context& c) {
    if (mode == GL_CCW) return c.gl().front_face(vc::pipeline::FrontFace::CounterClockwise);
    if (mode == GL_CW) return c.gl().front_face(vc::pipeline::FrontFace::Clockwise);
    c.set_error(GL_INVALID_ENUM);
  });
}

void GLAPIENTRY glDepthFunc(GLenum func) {
  gl_call_outside_begin([&](Context& c) {
    vc::pipeline::CompareFunc f;
    if (!vc::capi::to_compare(func, f)) return c.set_error(GL_INVALID_ENUM);
    c.gl().depth_func(f);
  });
}

void GLAPIENTRY glDepthMask(GLboolean flag) {
  gl_call_outside_begin([&](Context& c) { c.gl().depth_mask(flag != GL_FALSE); });
}

void GLAPIENTRY glColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) {
  gl_call_outside_begin([&](Context& c) { c.gl().colour_mask(r != 0, g != 0, b != 0, a != 0); });
}

void GLAPIENTRY glStencilFunc(GLenum func, GLint ref, GLuint mask) {
  gl_call_outside_begin([&](Context& c) {
    vc::pipeline::CompareFunc f;
    if (!vc::capi::to_compare(func, f)) return c.set_error(GL_INVALID_ENUM);
    c.gl().stencil_func(f, ref, mask);
  });
}

void GLAPIENTRY glStencilOp(GLenum fail, GLenum zfail, GLenum zpass) {
  gl_call_outside_begin([&](Context& c) {
    vc::pipeline::StencilOp f, zf, zp;
    if (!to_stencil_op(fail, f) || !to_stencil_op(zfail, zf) || !to_stencil_op(zpass, zp))
      return c.set_error(GL_INVALID_ENUM);
    c.gl().stencil_op(f, zf, zp);
  });
}

void GLAPIENTRY glStencilMask(GLuint mask) {
  gl_call_outside_begin([&](Context& c) { c.gl().stencil_mask(mask); });
}

void GLAPIENTRY glBlendFunc(GLenum sfactor, GLenum dfactor) {
  gl_call_outside_begin([&](Context& c) {
    vc::pipeline::BlendFactor s, d;
    if (!to_blend_factor(sfactor, s) || !to_blend_factor(dfactor, d))
      return c.set_error(GL_INVALID_ENUM);
    c.gl().blend_func(s, d);
  });
}

void GLAPIENTRY glBlendEquation(GLenum mode) {
  gl_call_outside_begin([&](Context& c) {
    using E = vc::pipeline::BlendEquation;
    switch (mode) {
      case GL_FUNC_ADD:
        return c.gl().blend_equation(E::Add);
      case GL_FUNC_SUBTRACT:
        return c.gl().blend_equation(E::Subtract);
      case GL_FUNC_REVERSE_SUBTRACT:
        return c.gl().blend_equation(E::ReverseSubtract);
      case GL_MIN:
        return c.gl().blend_equation(E::Min);
      case GL_MAX:
        return c.gl().blend_equation(E::Max);
      default:
        return c.set_error(GL_INVALID_ENUM);
    }
  });
}

void GLAPIENTRY glBlendColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  gl_call_outside_begin([&](Context& c) { c.gl().blend_colour(vc::math::Vec4(r, g, b, a)); });
}

void GLAPIENTRY glScissor(GLint x, GLint y, GLsizei width, GLsizei height) {
  gl_call_outside_begin([&](Context& c) {
    if (width < 0 || height < 0) return c.set_error(GL_INVALID_VALUE);
    c.gl().scissor(x, y, width, height);
  });
}

void GLAPIENTRY glClearColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
  gl_call_outside_begin([&](Context& c) { c.gl().clear_colour(r, g, b, a); });
}
void GLAPIENTRY glClearDepth(GLclampd depth) {
  gl_call_outside_begin([&](Context& c) { c.gl().clear_depth(float(depth)); });
}
void GLAPIENTRY glClearStencil(GLint s) {
  gl_call_outside_begin([&](Context& c) { c.gl().clear_stencil(s); });
}

void GLAPIENTRY glClear(GLbitfield mask) {
  gl_call_outside_begin([&](Context& c) {
    constexpr GLbitfield kAll =
        GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
    if (mask & ~kAll) return c.set_error(GL_INVALID_VALUE);
    c.gl().clear((mask & GL_COLOR_BUFFER_BIT) != 0, (mask & GL_DEPTH_BUFFER_BIT) != 0,
                 (mask & GL_STENCIL_BUFFER_BIT) != 0);
  });
}

void GLAPIENTRY glHint(GLenum target, GLenum mode) {
  gl_call_outside_begin([&](Context& c) {
    if (mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE)
      return c.set_error(GL_INVALID_ENUM);
    if (!vc::capi::set_hint(c, target, mode)) c.set_error(GL_INVALID_ENUM);
  });
}

void GLAPIENTRY glFlush(void) {
  gl_call_outside_begin([](Context& c) { c.flush_to_user_buffer(); });
}
void GLAPIENTRY glFinish(void) {
  gl_call_outside_begin([](Context& c) { c.flush_to_user_buffer(); });
}

GLenum GLAPIENTRY glGetError(void) {
  GLenum e = GL_NO_ERROR;
  gl_call([&](Context& c) {
    if (c.gl().in_begin()) return c.set_error(GL_INVALID_OPERATION);
    e = c.error;
    c.error = GL_NO_ERROR;
  });
  return e;
}

const GLubyte* GLAPIENTRY glGetString(GLenum name) {
  const char* s = nullptr;
  gl_call_outside_begin([&](Context& c) {
    switch (name) {
      case GL_VENDOR:
        s = "viscomp";
        break;
      case GL_RENDERER:
        s = "viscomp software pipeline (vc::gl)";
        break;
      case GL_VERSION:
        s = "1.3 viscomp " VC_VERSION_STRING;
        break;
      case GL_EXTENSIONS:
        s = "GL_ARB_multitexture";
        break;
      default:
        c.set_error(GL_INVALID_ENUM);
    }
  });
  return reinterpret_cast<const GLubyte*>(s);
}

}  // extern "C"

extern "C" {

// One texture unit: GL_TEXTURE0 is the only one.
void GLAPIENTRY glActiveTexture(GLenum texture) {
  gl_call_outside_begin([&](Context& c) {
    if (texture != GL_TEXTURE0) c.set_error(GL_INVALID_ENUM);
  });
}
void GLAPIENTRY glActiveTextureARB(GLenum texture) {
  glActiveTexture(texture);
}

// Colour-index mode: the calls are accepted; drawing is RGBA only.
void GLAPIENTRY glIndexMask(GLuint) {
  gl_call_outside_begin([](Context&) {});
}
void GLAPIENTRY glClearIndex(GLfloat) {
  gl_call_outside_begin([](Context&) {});
}

// No multisample buffer: sample coverage has no effect (GL 1.3 §3.2.1).
void GLAPIENTRY glSampleCoverage(GLclampf, GLboolean) {
  gl_call_outside_begin([](Context&) {});
}

// An OSMesa context has one colour buffer, the front-left one (single-buffered, as Mesa's):
// the names of other buffers are GL_INVALID_OPERATION, other values GL_INVALID_ENUM.
void GLAPIENTRY glDrawBuffer(GLenum mode) {
  gl_call_outside_begin([&](Context& c) {
    const bool more = mode == GL_NONE || mode == GL_FRONT_AND_BACK;  // valid for drawing only
    if (!more) check_colour_buffer(c, mode);
  });
}
void GLAPIENTRY glReadBuffer(GLenum mode) {
  gl_call_outside_begin([&](Context& c) { check_colour_buffer(c, mode); });
}

}  // extern "C"
