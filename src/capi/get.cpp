// State queries (GL 1.x §6.1): glGetBooleanv, glGetIntegerv, glGetFloatv, glGetDoublev over
// one table, query(), that reads vc::gl's state (and the client state kept here). The four
// calls convert as GL 2.1 §6.1.2 says: to boolean, non-zero is GL_TRUE; to integer, colours,
// normals, the depth range and the depth clear value map [-1, 1] linearly onto the integer
// range and other floats round to the nearest integer.
#include <GL/gl.h>

#include <cmath>

#include "context.hpp"
#include "vc/pipeline/framebuffer.hpp"
#include "vc/pipeline/texture.hpp"

using vc::capi::Context;
using vc::capi::gl_call_outside_begin;

namespace {

enum class Kind { Integer, Boolean, Float, Normalised };

struct Values {
  Kind kind = Kind::Integer;
  int n = 0;
  double v[16] = {};
  void set(Kind k, std::initializer_list<double> values) {
    kind = k;
    n = 0;
    for (double x : values) v[n++] = x;
  }
  void set_vec(Kind k, const float* p, int count) {
    kind = k;
    n = count;
    for (int i = 0; i < count; ++i) v[i] = p[i];
  }
};

GLenum face_enum(vc::gl::Face f) {
  return f == vc::gl::Face::Front  ? GL_FRONT
         : f == vc::gl::Face::Back ? GL_BACK
                                   : GL_FRONT_AND_BACK;
}
GLenum polygon_mode_enum(vc::pipeline::PolygonMode m) {
  return m == vc::pipeline::PolygonMode::Fill   ? GL_FILL
         : m == vc::pipeline::PolygonMode::Line ? GL_LINE
                                                : GL_POINT;
}
GLenum blend_factor_enum(vc::pipeline::BlendFactor f) {
  constexpr GLenum kEnums[] = {GL_ZERO,
                               GL_ONE,
                               GL_SRC_COLOR,
                               GL_ONE_MINUS_SRC_COLOR,
                               GL_DST_COLOR,
                               GL_ONE_MINUS_DST_COLOR,
                               GL_SRC_ALPHA,
                               GL_ONE_MINUS_SRC_ALPHA,
                               GL_DST_ALPHA,
                               GL_ONE_MINUS_DST_ALPHA,
                               GL_CONSTANT_COLOR,
                               GL_ONE_MINUS_CONSTANT_COLOR,
                               GL_CONSTANT_ALPHA,
                               GL_ONE_MINUS_CONSTANT_ALPHA,
                               GL_SRC_ALPHA_SATURATE};
  return kEnums[int(f)];
}
GLenum blend_equation_enum(vc::pipeline::BlendEquation e) {
  constexpr GLenum kEnums[] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN,
                               GL_MAX};
  return kEnums[int(e)];
}
// StencilOp's order: Keep, Zero, Replace, Increment, IncrementWrap, Decrement, DecrementWrap,
// Invert (the wrapping ones are GL 1.4's GL_INCR_WRAP, GL_DECR_WRAP).
GLenum stencil_op_enum(vc::pipeline::StencilOp op) {
  constexpr GLenum kEnums[] = {GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR,
                               0x8507,  GL_DECR, 0x8508,     GL_INVERT};
  return kEnums[int(op)];
}
GLenum colour_material_enum(vc::gl::ColourMaterial m) {
  constexpr GLenum kEnums[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION,
                               GL_AMBIENT_AND_DIFFUSE};
  return kEnums[int(m)];
}

void matrix(Values& out, const vc::math::Mat4& m) {
  out.set_vec(Kind::Float, m.data(), 16);
}

void client_array(Values& out, const vc::capi::ClientArray& a) {
  out.set(Kind::Boolean, {double(a.enabled)});
}

// The value(s) of pname, false for a name that is not state.
bool query(Context& c, GLenum pname, Values& out) {
  const vc::gl::Context& g = c.gl();
  const vc::gl::ContextState& s = g.state();
  const vc::pipeline::DrawState& ds = s.ds;
  const vc::pipeline::Framebuffer& fb = g.framebuffer();
  const vc::capi::ClientState& cs = c.client;
  using K = Kind;
  vc::gl::Cap cap;
  bool on = false;
  if (vc::capi::to_cap(pname, cap)) {
    out.set(K::Boolean, {double(g.is_enabled(cap))});
    return true;
  }
  if (vc::capi::get_accepted_cap(c, pname, on)) {
    out.set(K::Boolean, {double(on)});
    return true;
  }
  for (const vc::capi::Flag& h : c.hints)
    if (h.name == pname) {
      out.set(K::Integer, {double(h.value)});
      return true;
    }
  const bool rgba8 = fb.colour_format(0) == vc::pipeline::ColourFormat::RGBA8;
  switch (pname) {
    // --- transformation ---
    case GL_MATRIX_MODE:
      out.set(K::Integer, {double(s.mode == vc::gl::MatrixMode::Modelview    ? GL_MODELVIEW
                                  : s.mode == vc::gl::MatrixMode::Projection ? GL_PROJECTION
                                                                             : GL_TEXTURE)});
      return true;
    case GL_MODELVIEW_MATRIX:
      matrix(out, s.modelview.top());
      return true;
    case GL_PROJECTION_MATRIX:
      matrix(out, s.projection.top());
      return true;
    case GL_TEXTURE_MATRIX:
      matrix(out, s.texture.top());
      return true;
    case GL_TRANSPOSE_MODELVIEW_MATRIX:
      matrix(out, vc::math::transpose(s.modelview.top()));
      return true;
    case GL_TRANSPOSE_PROJECTION_MATRIX:
      matrix(out, vc::math::transpose(s.projection.top()));
      return true;
    case GL_TRANSPOSE_TEXTURE_MATRIX:
      matrix(out, vc::math::transpose(s.texture.top()));
      return true;
    case GL_MODELVIEW_STACK_DEPTH:
      out.set(K::Integer, {double(s.modelview.depth())});
      return true;
    case GL_PROJECTION_STACK_DEPTH:
      out.set(K::Integer, {double(s.projection.depth())});
      return true;
    case GL_TEXTURE_STACK_DEPTH:
      out.set(K::Integer, {double(s.texture.depth())});
      return true;
    case GL_MAX_MODELVIEW_STACK_DEPTH:
      out.set(K::Integer, {double(vc::gl::kMaxModelviewStackDepth)});
      return true;
    case GL_MAX_PROJECTION_STACK_DEPTH:
      out.set(K::Integer, {double(vc::gl::kMaxProjectionStackDepth)});
      return true;
    case GL_MAX_TEXTURE_STACK_DEPTH:
      out.set(K::Integer, {double(vc::gl::kMaxTextureStackDepth)});
      return true;
    case GL_VIEWPORT:
      out.set(K::Integer, {ds.viewport.x, ds.viewport.y, ds.viewport.width, ds.viewport.height});
      return true;
    case GL_DEPTH_RANGE:
      out.set(K::Normalised, {ds.viewport.near, ds.viewport.far});
      return true;
    case GL_MAX_VIEWPORT_DIMS:
      out.set(K::Integer, {double(vc::pipeline::kMaxFramebufferSide),
                           double(vc::pipeline::kMaxFramebufferSide)});
      return true;
    case GL_MAX_CLIP_PLANES:
      out.set(K::Integer, {double(vc::gl::kMaxClipPlanes)});
      return true;
    // --- current values ---
    case GL_CURRENT_COLOR:
      out.set_vec(K::Normalised, &s.current.colour.x, 4);
      return true;
    case GL_CURRENT_NORMAL:
      out.set_vec(K::Normalised, &s.current.normal.x, 3);
      return true;
    case GL_CURRENT_TEXTURE_COORDS:
      out.set_vec(K::Float, &s.current.texcoord.x, 4);
      return true;
    case GL_CURRENT_INDEX:
      out.set(K::Float, {s.current_index});
      return true;
    case GL_CURRENT_RASTER_POSITION:
      out.set_vec(K::Float, &s.raster.window.x, 4);
      return true;
    case GL_CURRENT_RASTER_POSITION_VALID:
      out.set(K::Boolean, {double(s.raster.valid)});
      return true;
    case GL_CURRENT_RASTER_COLOR:
      out.set_vec(K::Normalised, &s.raster.colour.x, 4);
      return true;
    case GL_CURRENT_RASTER_TEXTURE_COORDS:
      out.set_vec(K::Float, &s.raster.tex_coord.x, 4);
      return true;
    case GL_CURRENT_RASTER_DISTANCE:
      out.set(K::Float, {s.raster.distance});
      return true;
    case GL_EDGE_FLAG:
      out.set(K::Boolean, {double(s.current_edge_flag)});
      return true;
    // --- lighting ---
    case GL_SHADE_MODEL:
      out.set(K::Integer, {double(s.shade == vc::gl::ShadeModel::Flat ? GL_FLAT : GL_SMOOTH)});
      return true;
    case GL_LIGHT_MODEL_AMBIENT:
      out.set_vec(K::Normalised, &s.global_ambient.x, 4);
      return true;
    case GL_LIGHT_MODEL_LOCAL_VIEWER:
      out.set(K::Boolean, {double(s.local_viewer)});
      return true;
    case GL_LIGHT_MODEL_TWO_SIDE:
      out.set(K::Boolean, {double(s.two_side)});
      return true;
    case GL_LIGHT_MODEL_COLOR_CONTROL:
      out.set(K::Integer,
              {double(s.separate_specular ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR)});
      return true;
    case GL_COLOR_MATERIAL_FACE:
      out.set(K::Integer, {double(face_enum(s.cm_face))});
      return true;
    case GL_COLOR_MATERIAL_PARAMETER:
      out.set(K::Integer, {double(colour_material_enum(s.cm_mode))});
      return true;
    case GL_MAX_LIGHTS:
      out.set(K::Integer, {double(vc::gl::kMaxLights)});
      return true;
    // --- rasterisation ---
    case GL_POINT_SIZE:
      out.set(K::Float, {ds.point_size});
      return true;
    case GL_POINT_SIZE_RANGE:
    case GL_LINE_WIDTH_RANGE:
      out.set(K::Float, {1.0, 256.0});
      return true;
    case GL_POINT_SIZE_GRANULARITY:
    case GL_LINE_WIDTH_GRANULARITY:
      out.set(K::Float, {1.0});
      return true;
    case GL_LINE_WIDTH:
      out.set(K::Float, {ds.line_width});
      return true;
    case GL_CULL_FACE_MODE:
      out.set(K::Integer, {double(face_enum(s.cull))});
      return true;
    case GL_FRONT_FACE:
      out.set(
          K::Integer,
          {double(ds.front_face == vc::pipeline::FrontFace::CounterClockwise ? GL_CCW : GL_CW)});
      return true;
    case GL_POLYGON_MODE:
      out.set(K::Integer, {double(polygon_mode_enum(ds.polygon_mode)),
                           double(polygon_mode_enum(s.polygon_mode_back))});
      return true;
    case GL_POLYGON_OFFSET_FACTOR:
      out.set(K::Float, {ds.offset_factor});
      return true;
    case GL_POLYGON_OFFSET_UNITS:
      out.set(K::Float, {ds.offset_units});
      return true;
    case GL_SUBPIXEL_BITS:
      out.set(K::Integer, {8.0});
      return true;
    // --- fragments and framebuffer ---
    case GL_SCISSOR_BOX:
      out.set(K::Integer, {double(s.scissor_rect.x), double(s.scissor_rect.y),
                           double(s.scissor_rect.width), double(s.scissor_rect.height)});
      return true;
    case GL_DEPTH_FUNC:
      out.set(K::Integer, {double(GL_NEVER + int(ds.depth_func))});
      return true;
    case GL_DEPTH_WRITEMASK:
      out.set(K::Boolean, {double(ds.depth_write)});
      return true;
    case GL_DEPTH_CLEAR_VALUE:
      out.set(K::Normalised, {s.clear_z});
      return true;
    case GL_COLOR_CLEAR_VALUE:
      out.set_vec(K::Normalised, s.clear_rgba.data(), 4);
      return true;
    case GL_STENCIL_CLEAR_VALUE:
      out.set(K::Integer, {double(s.clear_stencil)});
      return true;
    case GL_STENCIL_FUNC:
      out.set(K::Integer, {double(GL_NEVER + int(ds.stencil.func))});
      return true;
    case GL_STENCIL_REF:
      out.set(K::Integer, {double(ds.stencil.ref)});
      return true;
    case GL_STENCIL_VALUE_MASK:
      out.set(K::Integer, {double(GLint(s.stencil_value_mask))});
      return true;
    case GL_STENCIL_WRITEMASK:
      out.set(K::Integer, {double(GLint(s.stencil_write_mask))});
      return true;
    case GL_STENCIL_FAIL:
      out.set(K::Integer, {double(stencil_op_enum(ds.stencil.fail))});
      return true;
    case GL_STENCIL_PASS_DEPTH_FAIL:
      out.set(K::Integer, {double(stencil_op_enum(ds.stencil.depth_fail))});
      return true;
    case GL_STENCIL_PASS_DEPTH_PASS:
      out.set(K::Integer, {double(stencil_op_enum(ds.stencil.pass))});
      return true;
    case GL_COLOR_WRITEMASK:
      out.set(K::Boolean, {double(ds.colour_mask[0]), double(ds.colour_mask[1]),
                           double(ds.colour_mask[2]), double(ds.colour_mask[3])});
      return true;
    case GL_BLEND_SRC:
      out.set(K::Integer, {double(blend_factor_enum(ds.blend.src_rgb))});
      return true;
    case GL_BLEND_DST:
      out.set(K::Integer, {double(blend_factor_enum(ds.blend.dst_rgb))});
      return true;
    case GL_BLEND_EQUATION:
      out.set(K::Integer, {double(blend_equation_enum(ds.blend.equation_rgb))});
      return true;
    case GL_BLEND_COLOR:
      out.set_vec(K::Normalised, &ds.blend.constant.x, 4);
      return true;
    case GL_RED_BITS:
    case GL_GREEN_BITS:
    case GL_BLUE_BITS:
    case GL_ALPHA_BITS:
      // The framebuffer is RGBA8 (RGBA32F for GL_FLOAT buffers), alpha kept for RGB buffers too.
      out.set(K::Integer, {rgba8 ? 8.0 : 32.0});
      return true;
    case GL_DEPTH_BITS:
      out.set(K::Integer, {fb.has_depth() ? double(c.osmesa.depth_bits) : 0.0});
      return true;
    case GL_STENCIL_BITS:
      out.set(K::Integer, {fb.has_stencil() ? 8.0 : 0.0});
      return true;
    case GL_ACCUM_RED_BITS:
    case GL_ACCUM_GREEN_BITS:
    case GL_ACCUM_BLUE_BITS:
    case GL_ACCUM_ALPHA_BITS:
      out.set(K::Integer, {double(c.osmesa.accum_bits)});
      return true;
    case GL_INDEX_BITS:
    case GL_AUX_BUFFERS:
      out.set(K::Integer, {0.0});
      return true;
    case GL_RGBA_MODE:
      out.set(K::Boolean, {1.0});
      return true;
    case GL_INDEX_MODE:
    case GL_DOUBLEBUFFER:
    case GL_STEREO:
      out.set(K::Boolean, {0.0});
      return true;
    case GL_RENDER_MODE:
      out.set(K::Integer, {double(GL_RENDER)});
      return true;
    // --- display lists ---
    case GL_LIST_INDEX:
      out.set(K::Integer, {double(s.list_name)});
      return true;
    case GL_LIST_MODE:
      out.set(K::Integer, {s.list_name == 0 ? 0.0
                           : s.list_execute ? double(GL_COMPILE_AND_EXECUTE)
                                            : double(GL_COMPILE)});
      return true;
    case GL_LIST_BASE:
      out.set(K::Integer, {double(s.list_base)});
      return true;
    case GL_MAX_LIST_NESTING:
      out.set(K::Integer, {double(vc::gl::kMaxListNesting)});
      return true;
    // --- textures ---
    case GL_MAX_TEXTURE_SIZE:
      out.set(K::Integer, {double(vc::pipeline::kMaxTextureSide)});
      return true;
    case GL_MAX_TEXTURE_UNITS:
      out.set(K::Integer, {1.0});
      return true;
    case GL_ACTIVE_TEXTURE:
    case GL_CLIENT_ACTIVE_TEXTURE:
      out.set(K::Integer, {double(GL_TEXTURE0)});
      return true;
    case GL_TEXTURE_BINDING_1D:
      out.set(K::Integer, {double(g.bound_texture(vc::gl::TexTarget::Tex1D))});
      return true;
    case GL_TEXTURE_BINDING_2D:
      out.set(K::Integer, {double(g.bound_texture(vc::gl::TexTarget::Tex2D))});
      return true;
    // --- fog, alpha test, logic op, stipple, accumulation ---
    case GL_FOG_MODE: {
      constexpr GLenum kEnums[] = {GL_LINEAR, GL_EXP, GL_EXP2};
      out.set(K::Integer, {double(kEnums[int(s.fog.mode)])});
      return true;
    }
    case GL_FOG_DENSITY:
      out.set(K::Float, {s.fog.density});
      return true;
    case GL_FOG_START:
      out.set(K::Float, {s.fog.start});
      return true;
    case GL_FOG_END:
      out.set(K::Float, {s.fog.end});
      return true;
    case GL_FOG_INDEX:
      out.set(K::Float, {s.fog.index});
      return true;
    case GL_FOG_COLOR:
      out.set_vec(K::Normalised, &s.fog.colour.x, 4);
      return true;
    case GL_ALPHA_TEST_FUNC:
      out.set(K::Integer, {double(GL_NEVER + int(s.alpha_func))});
      return true;
    case GL_ALPHA_TEST_REF:
      out.set(K::Normalised, {s.alpha_ref});
      return true;
    case GL_LOGIC_OP_MODE:
      out.set(K::Integer, {double(GL_CLEAR + int(s.logic_op))});
      return true;
    case GL_LINE_STIPPLE_PATTERN:
      out.set(K::Integer, {double(s.line_stipple_pattern)});
      return true;
    case GL_LINE_STIPPLE_REPEAT:
      out.set(K::Integer, {double(s.line_stipple_factor)});
      return true;
    case GL_ACCUM_CLEAR_VALUE:
      out.set_vec(K::Normalised, &s.accum_clear.x, 4);
      return true;
    // --- vertex arrays (client state) ---
    case GL_VERTEX_ARRAY:
      client_array(out, cs.vertex);
      return true;
    case GL_NORMAL_ARRAY:
      client_array(out, cs.normal);
      return true;
    case GL_COLOR_ARRAY:
      client_array(out, cs.colour);
      return true;
    case GL_INDEX_ARRAY:
      client_array(out, cs.index);
      return true;
    case GL_TEXTURE_COORD_ARRAY:
      client_array(out, cs.texcoord);
      return true;
    case GL_EDGE_FLAG_ARRAY:
      client_array(out, cs.edge_flag);
      return true;
    case GL_VERTEX_ARRAY_SIZE:
      out.set(K::Integer, {double(cs.vertex.size)});
      return true;
    case GL_VERTEX_ARRAY_TYPE:
      out.set(K::Integer, {double(cs.vertex.type)});
      return true;
    case GL_VERTEX_ARRAY_STRIDE:
      out.set(K::Integer, {double(cs.vertex.stride)});
      return true;
    case GL_NORMAL_ARRAY_TYPE:
      out.set(K::Integer, {double(cs.normal.type)});
      return true;
    case GL_NORMAL_ARRAY_STRIDE:
      out.set(K::Integer, {double(cs.normal.stride)});
      return true;
    case GL_COLOR_ARRAY_SIZE:
      out.set(K::Integer, {double(cs.colour.size)});
      return true;
    case GL_COLOR_ARRAY_TYPE:
      out.set(K::Integer, {double(cs.colour.type)});
      return true;
    case GL_COLOR_ARRAY_STRIDE:
      out.set(K::Integer, {double(cs.colour.stride)});
      return true;
    case GL_INDEX_ARRAY_TYPE:
      out.set(K::Integer, {double(cs.index.type)});
      return true;
    case GL_INDEX_ARRAY_STRIDE:
      out.set(K::Integer, {double(cs.index.stride)});
      return true;
    case GL_TEXTURE_COORD_ARRAY_SIZE:
      out.set(K::Integer, {double(cs.texcoord.size)});
      return true;
    case GL_TEXTURE_COORD_ARRAY_TYPE:
      out.set(K::Integer, {double(cs.texcoord.type)});
      return true;
    case GL_TEXTURE_COORD_ARRAY_STRIDE:
      out.set(K::Integer, {double(cs.texcoord.stride)});
      return true;
    case GL_EDGE_FLAG_ARRAY_STRIDE:
      out.set(K::Integer, {double(cs.edge_flag.stride)});
      return true;
    case GL_MAX_ELEMENTS_VERTICES:
    case GL_MAX_ELEMENTS_INDICES:
      out.set(K::Integer, {double(1 << 28)});
      return true;
    // --- pixel store ---
    case GL_UNPACK_ROW_LENGTH:
      out.set(K::Integer, {double(cs.unpack.row_length)});
      return true;
    case GL_UNPACK_SKIP_ROWS:
      out.set(K::Integer, {double(cs.unpack.skip_rows)});
      return true;
    case GL_UNPACK_SKIP_PIXELS:
      out.set(K::Integer, {double(cs.unpack.skip_pixels)});
      return true;
    case GL_UNPACK_ALIGNMENT:
      out.set(K::Integer, {double(cs.unpack.alignment)});
      return true;
    case GL_UNPACK_SWAP_BYTES:
      out.set(K::Boolean, {double(cs.unpack.swap_bytes)});
      return true;
    case GL_UNPACK_LSB_FIRST:
      out.set(K::Boolean, {double(cs.unpack.lsb_first)});
      return true;
    case GL_PACK_ROW_LENGTH:
      out.set(K::Integer, {double(cs.pack.row_length)});
      return true;
    case GL_PACK_SKIP_ROWS:
      out.set(K::Integer, {double(cs.pack.skip_rows)});
      return true;
    case GL_PACK_SKIP_PIXELS:
      out.set(K::Integer, {double(cs.pack.skip_pixels)});
      return true;
    case GL_PACK_ALIGNMENT:
      out.set(K::Integer, {double(cs.pack.alignment)});
      return true;
    case GL_PACK_SWAP_BYTES:
      out.set(K::Boolean, {double(cs.pack.swap_bytes)});
      return true;
    case GL_PACK_LSB_FIRST:
      out.set(K::Boolean, {double(cs.pack.lsb_first)});
      return true;
    default:
      return false;
  }
}

GLint normalised_to_int(double f) {
  const double v = (f * 4294967295.0 - 1.0) / 2.0;
  return v >= 2147483647.0 ? 2147483647 : v <= -2147483648.0 ? GLint(-2147483647 - 1) : GLint(v);
}

template <class T, class Convert>
void get(GLenum pname, T* params, Convert convert) {
  gl_call_outside_begin([&](Context& c) {
    Values v;
    if (!query(c, pname, v)) return c.set_error(GL_INVALID_ENUM);
    if (!params) return c.set_error(GL_INVALID_VALUE);
    for (int i = 0; i < v.n; ++i) params[i] = convert(v.kind, v.v[i]);
  });
}

}  // namespace

extern "C" {

void GLAPIENTRY glGetBooleanv(GLenum pname, GLboolean* params) {
  get(pname, params,
      [](Kind, double x) { return x != 0.0 ? GLboolean(GL_TRUE) : GLboolean(GL_FALSE); });
}
void GLAPIENTRY glGetIntegerv(GLenum pname, GLint* params) {
  get(pname, params, [](Kind k, double x) {
    if (k == Kind::Normalised) return normalised_to_int(x);
    const double r = std::nearbyint(x);
    return r >= 2147483647.0 ? 2147483647 : r <= -2147483648.0 ? GLint(-2147483647 - 1) : GLint(r);
  });
}
void GLAPIENTRY glGetFloatv(GLenum pname, GLfloat* params) {
  get(pname, params, [](Kind, double x) { return GLfloat(x); });
}
void GLAPIENTRY glGetDoublev(GLenum pname, GLdouble* params) {
  get(pname, params, [](Kind, double x) { return x; });
}

}  // extern "C"
