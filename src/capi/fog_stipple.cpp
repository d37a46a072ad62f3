// Fog (GL 1.x §3.10), the alpha test and the logic op (§4.1.4, §4.1.10), line and polygon
// stipple (§3.4.2, §3.5.5), and the accumulation buffer (§4.2.4): glFog, glAlphaFunc,
// glLogicOp, glLineStipple, glPolygonStipple, glGetPolygonStipple, glAccum, glClearAccum.
#include <GL/gl.h>

#include <algorithm>
#include <cmath>

#include "context.hpp"
#include "int_colour.hpp"

using vc::capi::Context;
using vc::capi::gl_call_outside_begin;
using vc::math::Vec4;

namespace {

// p: the parameter's values (4 for GL_FOG_COLOR); vector: a v form.
void fog(GLenum pname, const float* p, bool vector) {
  gl_call_outside_begin([&](Context& c) {
    if (!p) return c.set_error(GL_INVALID_VALUE);
    vc::gl::Context& g = c.gl();
    const vc::gl::Fog& f = g.state().fog;
    switch (pname) {
      case GL_FOG_MODE:
        switch (GLenum(GLint(p[0]))) {
          case GL_LINEAR:
            return g.fog_mode(vc::gl::FogMode::Linear);
          case GL_EXP:
            return g.fog_mode(vc::gl::FogMode::Exp);
          case GL_EXP2:
            return g.fog_mode(vc::gl::FogMode::Exp2);
          default:
            return c.set_error(GL_INVALID_ENUM);
        }
      case GL_FOG_DENSITY:
        if (!(p[0] >= 0.f)) return c.set_error(GL_INVALID_VALUE);
        return g.fog_density(p[0]);
      case GL_FOG_START:
        return g.fog_range(p[0], f.end);
      case GL_FOG_END:
        return g.fog_range(f.start, p[0]);
      case GL_FOG_INDEX:
        return g.fog_index(p[0]);
      case GL_FOG_COLOR:
        if (!vector) return c.set_error(GL_INVALID_ENUM);
        return g.fog_colour(Vec4(p[0], p[1], p[2], p[3]));
      default:
        return c.set_error(GL_INVALID_ENUM);
    }
  });
}

// The polygon stipple as GL_BITMAP data of 32 × 32 under the store modes (§3.6.4: rows of
// ceil(l / 8a) · a bytes, skip_pixels in bits, the first pixel in the high bit of its byte
// unless GL_UNPACK_LSB_FIRST).
std::size_t bitmap_row_bytes(const vc::capi::PixelStore& s) {
  const std::size_t l = std::size_t(s.row_length > 0 ? s.row_length : 32);
  const std::size_t a = std::size_t(s.alignment);
  return (l + 8 * a - 1) / (8 * a) * a;
}
std::size_t bitmap_bit(const vc::capi::PixelStore& s, int x, int y, unsigned& mask) {
  const std::size_t bit = std::size_t(s.skip_pixels) + std::size_t(x);
  mask = s.lsb_first ? 1u << (bit % 8) : 0x80u >> (bit % 8);
  return (std::size_t(s.skip_rows) + std::size_t(y)) * bitmap_row_bytes(s) + bit / 8;
}

}  // namespace

extern "C" {

void GLAPIENTRY glFogf(GLenum pname, GLfloat param) {
  const float p[4] = {param, 0, 0, 0};
  fog(pname, p, false);
}
void GLAPIENTRY glFogi(GLenum pname, GLint param) {
  const float p[4] = {float(param), 0, 0, 0};
  fog(pname, p, false);
}
void GLAPIENTRY glFogfv(GLenum pname, const GLfloat* params) {
  float p[4] = {};
  if (params) std::copy(params, params + (pname == GL_FOG_COLOR ? 4 : 1), p);
  fog(pname, params ? p : nullptr, true);
}
void GLAPIENTRY glFogiv(GLenum pname, const GLint* params) {
  float p[4] = {};
  if (params) {
    if (pname == GL_FOG_COLOR)  // integer colours map [-2^31, 2^31 - 1] onto [-1, 1]
      for (int k = 0; k < 4; ++k) p[k] = vc::capi::int_colour(params[k]);
    else
      p[0] = float(params[0]);
  }
  fog(pname, params ? p : nullptr, true);
}

void GLAPIENTRY glAlphaFunc(GLenum func, GLclampf ref) {
  gl_call_outside_begin([&](Context& c) {
    vc::pipeline::CompareFunc f;
    if (!vc::capi::to_compare(func, f)) return c.set_error(GL_INVALID_ENUM);
    c.gl().alpha_func(f, ref);
  });
}

void GLAPIENTRY glLogicOp(GLenum opcode) {
  gl_call_outside_begin([&](Context& c) {
    if (opcode < GL_CLEAR || opcode > GL_SET) return c.set_error(GL_INVALID_ENUM);
    c.gl().logic_op(vc::pipeline::LogicOp(opcode - GL_CLEAR));  // GL's order
  });
}

void GLAPIENTRY glLineStipple(GLint factor, GLushort pattern) {
  gl_call_outside_begin(
      [&](Context& c) { c.gl().line_stipple(std::clamp(factor, 1, 256), pattern); });
}

void GLAPIENTRY glPolygonStipple(const GLubyte* mask) {
  gl_call_outside_begin([&](Context& c) {
    if (!mask) return c.set_error(GL_INVALID_VALUE);
    vc::pipeline::PolygonStipple p{};
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) {
        unsigned m;
        const std::size_t at = bitmap_bit(c.client.unpack, x, y, m);
        if (mask[at] & m) p[std::size_t(y)] |= 1u << x;
      }
    c.gl().polygon_stipple(p);
  });
}

void GLAPIENTRY glGetPolygonStipple(GLubyte* mask) {
  gl_call_outside_begin([&](Context& c) {
    if (!mask) return c.set_error(GL_INVALID_VALUE);
    const vc::pipeline::PolygonStipple& p = c.gl().state().polygon_stipple;
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) {
        unsigned m;
        const std::size_t at = bitmap_bit(c.client.pack, x, y, m);
        if (p[std::size_t(y)] >> x & 1u)
          mask[at] = GLubyte(mask[at] | m);
        else
          mask[at] = GLubyte(mask[at] & ~m);
      }
  });
}

void GLAPIENTRY glAccum(GLenum op, GLfloat value) {
  gl_call_outside_begin([&](Context& c) {
    using vc::gl::AccumOp;
    AccumOp o;
    switch (op) {
      case GL_ACCUM:
        o = AccumOp::Accum;
        break;
      case GL_LOAD:
        o = AccumOp::Load;
        break;
      case GL_RETURN:
        o = AccumOp::Return;
        break;
      case GL_MULT:
        o = AccumOp::Mult;
        break;
      case GL_ADD:
        o = AccumOp::Add;
        break;
      default:
        return c.set_error(GL_INVALID_ENUM);
    }
    if (!c.gl().has_accum()) return c.set_error(GL_INVALID_OPERATION);
    if (!std::isfinite(value)) return;  // nothing GL defines; Mesa's result is garbage
    c.gl().accum(o, value);
  });
}

void GLAPIENTRY glClearAccum(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) {
  gl_call_outside_begin([&](Context& c) { c.gl().clear_accum(Vec4(red, green, blue, alpha)); });
}

}  // extern "C"
