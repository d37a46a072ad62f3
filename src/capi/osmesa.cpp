// The OSMesa entry points (GL/osmesa.h) over vc::capi::Context.
#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <string_view>

#include "context.hpp"
#include "vc/pipeline/framebuffer.hpp"

using vc::capi::Context;

namespace {

bool valid_format(GLenum f) {
  return f == OSMESA_RGBA || f == OSMESA_BGRA || f == OSMESA_ARGB || f == OSMESA_RGB ||
         f == OSMESA_BGR || f == OSMESA_RGB_565;
}

OSMesaContext create(GLenum format, GLint depth, GLint stencil, GLint accum) {
  if (!valid_format(format) || depth < 0 || depth > 32 || stencil < 0 || stencil > 8 || accum < 0 ||
      accum > 64)
    return nullptr;
  auto* c = new (std::nothrow) osmesa_context;
  if (!c) return nullptr;
  c->osmesa.format = format;
  // Depth bits as asked (the buffer itself is float); stencil and accumulation as 0 or 8 / 16.
  c->osmesa.depth_bits = depth == 0 ? 0 : depth <= 16 ? 16 : depth <= 24 ? 24 : 32;
  c->osmesa.stencil_bits = stencil > 0 ? 8 : 0;
  c->osmesa.accum_bits = accum > 0 ? 16 : 0;
  return c;
}

}  // namespace

extern "C" {

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContext(GLenum format, OSMesaContext) {
  return create(format, 16, 8, 16);
}

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextExt(GLenum format, GLint depthBits,
                                                      GLint stencilBits, GLint accumBits,
                                                      OSMesaContext) {
  return create(format, depthBits, stencilBits, accumBits);
}

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextAttribs(const int* attribList, OSMesaContext) {
  GLenum format = OSMESA_RGBA;
  GLint depth = 24, stencil = 8, accum = 0, major = 1, minor = 0;
  for (int i = 0; attribList && attribList[i] != 0; i += 2) {
    const int v = attribList[i + 1];
    switch (attribList[i]) {
      case OSMESA_FORMAT:
        format = GLenum(v);
        break;
      case OSMESA_DEPTH_BITS:
        depth = v;
        break;
      case OSMESA_STENCIL_BITS:
        stencil = v;
        break;
      case OSMESA_ACCUM_BITS:
        accum = v;
        break;
      case OSMESA_PROFILE:
        if (v != OSMESA_COMPAT_PROFILE) return nullptr;  // GL 1.x has only one profile
        break;
      case OSMESA_CONTEXT_MAJOR_VERSION:
        major = v;
        break;
      case OSMESA_CONTEXT_MINOR_VERSION:
        minor = v;
        break;
      default:
        return nullptr;
    }
  }
  if (major > 1 || (major == 1 && minor > 3)) return nullptr;  // GL 1.3 at most
  return create(format, depth, stencil, accum);
}

GLAPI void GLAPIENTRY OSMesaDestroyContext(OSMesaContext ctx) {
  if (!ctx) return;
  if (vc::capi::current() == ctx) vc::capi::set_current(nullptr);
  delete ctx;
}

GLAPI GLboolean GLAPIENTRY OSMesaMakeCurrent(OSMesaContext ctx, void* buffer, GLenum type,
                                             GLsizei width, GLsizei height) {
  Context* old = vc::capi::current();
  if (!ctx && !buffer) {
    if (old) old->flush_to_user_buffer();
    vc::capi::set_current(nullptr);
    return GL_TRUE;
  }
  if (!ctx || !buffer || width < 1 || height < 1 || width > vc::pipeline::kMaxFramebufferSide ||
      height > vc::pipeline::kMaxFramebufferSide)
    return GL_FALSE;
  const bool type_ok = ctx->osmesa.format == OSMESA_RGB_565
                           ? type == GL_UNSIGNED_SHORT_5_6_5
                           : (type == GL_UNSIGNED_BYTE || type == GL_FLOAT);
  if (!type_ok) return GL_FALSE;
  if (old && old != ctx) old->flush_to_user_buffer();
  try {
    ctx->osmesa.type = type;
    ctx->bind_framebuffer(width, height, ctx->osmesa.depth_bits > 0, ctx->osmesa.stencil_bits > 0);
  } catch (...) {
    return GL_FALSE;
  }
  const bool first = ctx->osmesa.buffer == nullptr;
  ctx->osmesa.buffer = buffer;
  ctx->osmesa.width = width;
  ctx->osmesa.height = height;
  if (first) {
    // The first MakeCurrent of a context sets the viewport and scissor box to the buffer.
    ctx->gl().viewport(0, 0, width, height);
    ctx->gl().scissor(0, 0, width, height);
  }
  vc::capi::set_current(ctx);
  return GL_TRUE;
}

GLAPI OSMesaContext GLAPIENTRY OSMesaGetCurrentContext(void) {
  return static_cast<OSMesaContext>(vc::capi::current());
}

GLAPI void GLAPIENTRY OSMesaPixelStore(GLint pname, GLint value) {
  Context* c = vc::capi::current();
  if (!c) return;
  switch (pname) {
    case OSMESA_ROW_LENGTH:
      if (value < 0) return c->set_error(GL_INVALID_VALUE);
      c->osmesa.row_length = value;
      break;
    case OSMESA_Y_UP:
      c->osmesa.y_up = value != 0;
      break;
    default:
      c->set_error(GL_INVALID_ENUM);
  }
}

GLAPI void GLAPIENTRY OSMesaGetIntegerv(GLint pname, GLint* value) {
  Context* c = vc::capi::current();
  if (!value) return;
  switch (pname) {
    case OSMESA_WIDTH:
      *value = c ? c->osmesa.width : 0;
      break;
    case OSMESA_HEIGHT:
      *value = c ? c->osmesa.height : 0;
      break;
    case OSMESA_FORMAT:
      *value = c ? GLint(c->osmesa.format) : 0;
      break;
    case OSMESA_TYPE:
      *value = c ? GLint(c->osmesa.type) : 0;
      break;
    case OSMESA_ROW_LENGTH:
      *value = c ? c->osmesa.row_length : 0;
      break;
    case OSMESA_Y_UP:
      *value = c ? c->osmesa.y_up : 0;
      break;
    case OSMESA_MAX_WIDTH:
    case OSMESA_MAX_HEIGHT:
      *value = GLint(vc::pipeline::kMaxFramebufferSide);
      break;
    default:
      if (c) c->set_error(GL_INVALID_ENUM);
  }
}

GLAPI GLboolean GLAPIENTRY OSMesaGetDepthBuffer(OSMesaContext c, GLint* width, GLint* height,
                                                GLint* bytesPerValue, void** buffer) {
  auto none = [&] {
    if (width) *width = 0;
    if (height) *height = 0;
    if (bytesPerValue) *bytesPerValue = 0;
    if (buffer) *buffer = nullptr;
    return GL_FALSE;
  };
  if (!c || !c->has_gl() || !c->gl().framebuffer().has_depth()) return none();
  const vc::pipeline::Framebuffer& fb = c->gl().framebuffer();
  const std::size_t n = std::size_t(fb.width() * fb.height());
  const float* z = fb.depth();
  const int bits = c->osmesa.depth_bits;
  try {
    if (bits == 16) {
      c->osmesa.depth_copy16.resize(n);
      for (std::size_t i = 0; i < n; ++i)
        c->osmesa.depth_copy16[i] = std::uint16_t(std::lround(double(z[i]) * 65535.0));
      if (buffer) *buffer = c->osmesa.depth_copy16.data();
      if (bytesPerValue) *bytesPerValue = 2;
    } else {
      // 24 bits: Mesa's packed Z24_S8 (z in the low 24 bits, the stencil value above); 32 bits:
      // z scaled to the full unsigned range.
      c->osmesa.depth_copy.resize(n);
      const vc::u8* s = fb.has_stencil() ? fb.stencil() : nullptr;
      for (std::size_t i = 0; i < n; ++i) {
        if (bits == 24)
          c->osmesa.depth_copy[i] = std::uint32_t(std::lround(double(z[i]) * 16777215.0)) |
                                    (s ? std::uint32_t(s[i]) << 24 : 0u);
        else
          c->osmesa.depth_copy[i] = std::uint32_t(std::llround(double(z[i]) * 4294967295.0));
      }
      if (buffer) *buffer = c->osmesa.depth_copy.data();
      if (bytesPerValue) *bytesPerValue = 4;
    }
  } catch (...) {
    return none();
  }
  if (width) *width = GLint(fb.width());
  if (height) *height = GLint(fb.height());
  return GL_TRUE;
}

GLAPI GLboolean GLAPIENTRY OSMesaGetColorBuffer(OSMesaContext c, GLint* width, GLint* height,
                                                GLint* format, void** buffer) {
  if (!c || !c->osmesa.buffer) {
    if (width) *width = 0;
    if (height) *height = 0;
    if (format) *format = 0;
    if (buffer) *buffer = nullptr;
    return GL_FALSE;
  }
  c->flush_to_user_buffer();
  if (width) *width = c->osmesa.width;
  if (height) *height = c->osmesa.height;
  if (format) *format = GLint(c->osmesa.format);
  if (buffer) *buffer = c->osmesa.buffer;
  return GL_TRUE;
}

GLAPI void GLAPIENTRY OSMesaColorClamp(GLboolean) {}

}  // extern "C"

namespace {

using ProcAddress = OSMESAproc;
struct Proc {
  const char* name;
  ProcAddress address;
};

// Every GL command (generated from gl.xml) and the OSMesa functions.
const Proc kGlProcs[] = {
#include "gl_proc_table.inc"
};
const Proc kOsmesaProcs[] = {
    {"OSMesaColorClamp", reinterpret_cast<ProcAddress>(&OSMesaColorClamp)},
    {"OSMesaCreateContext", reinterpret_cast<ProcAddress>(&OSMesaCreateContext)},
    {"OSMesaCreateContextAttribs", reinterpret_cast<ProcAddress>(&OSMesaCreateContextAttribs)},
    {"OSMesaCreateContextExt", reinterpret_cast<ProcAddress>(&OSMesaCreateContextExt)},
    {"OSMesaDestroyContext", reinterpret_cast<ProcAddress>(&OSMesaDestroyContext)},
    {"OSMesaGetColorBuffer", reinterpret_cast<ProcAddress>(&OSMesaGetColorBuffer)},
    {"OSMesaGetCurrentContext", reinterpret_cast<ProcAddress>(&OSMesaGetCurrentContext)},
    {"OSMesaGetDepthBuffer", reinterpret_cast<ProcAddress>(&OSMesaGetDepthBuffer)},
    {"OSMesaGetIntegerv", reinterpret_cast<ProcAddress>(&OSMesaGetIntegerv)},
    {"OSMesaGetProcAddress", reinterpret_cast<ProcAddress>(&OSMesaGetProcAddress)},
    {"OSMesaMakeCurrent", reinterpret_cast<ProcAddress>(&OSMesaMakeCurrent)},
    {"OSMesaPixelStore", reinterpret_cast<ProcAddress>(&OSMesaPixelStore)},
};

template <std::size_t N>
ProcAddress find(const Proc (&table)[N], std::string_view name) {
  const Proc* p = std::lower_bound(
      std::begin(table), std::end(table), name,
      [](const Proc& a, std::string_view n) { return std::string_view(a.name) < n; });
  return p != std::end(table) && p->name == name ? p->address : nullptr;
}

}  // namespace

extern "C" GLAPI OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char* funcName) {
  if (!funcName) return nullptr;
  if (ProcAddress p = find(kGlProcs, funcName)) return p;
  return find(kOsmesaProcs, funcName);
}
