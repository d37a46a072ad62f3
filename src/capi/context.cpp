#include "context.hpp"

#include <GL/osmesa.h>

#include <cstdio>
#include <cstring>
#include <mutex>
#include <set>
#include <string>

#include "vc/pipeline/framebuffer.hpp"

namespace vc::capi {

namespace {
thread_local Context* g_current = nullptr;
}

Context* current() {
  return g_current;
}
void set_current(Context* c) {
  g_current = c;
}

void Context::bind_framebuffer(GLsizei width, GLsizei height, bool depth, bool stencil) {
  const auto format =
      osmesa.type == GL_FLOAT ? pipeline::ColourFormat::RGBA32F : pipeline::ColourFormat::RGBA8;
  if (!gl_) {
    gl_ = std::make_unique<gl::Context>(width, height);
    gl_->resize(width, height, depth, stencil, format);
    return;
  }
  const pipeline::Framebuffer& fb = gl_->framebuffer();
  if (fb.width() != width || fb.height() != height || fb.has_depth() != depth ||
      fb.has_stencil() != stencil || fb.colour_format(0) != format)
    gl_->resize(width, height, depth, stencil, format);
}

namespace {

// The order of the four channels of a format in memory, as indices into RGBA; 3 for RGB.
struct Layout {
  int channels;
  int index[4];
};
Layout layout_of(GLenum format) {
  switch (format) {
    case OSMESA_BGRA:
      return {4, {2, 1, 0, 3}};
    case OSMESA_ARGB:
      return {4, {3, 0, 1, 2}};
    case OSMESA_RGB:
      return {3, {0, 1, 2, 0}};
    case OSMESA_BGR:
      return {3, {2, 1, 0, 0}};
    default:  // OSMESA_RGBA
      return {4, {0, 1, 2, 3}};
  }
}

}  // namespace

// An RGBA8 pixel as 5/6/5 bits, each the nearest of its range (c · 31 / 255 rounded).
static std::uint16_t rgb565(const u8* s) {
  const unsigned r = (s[0] * 31u + 127u) / 255u, g = (s[1] * 63u + 127u) / 255u,
                 b = (s[2] * 31u + 127u) / 255u;
  return std::uint16_t(r << 11 | g << 5 | b);
}

void Context::flush_to_user_buffer() {
  if (!gl_ || !osmesa.buffer) return;
  const pipeline::Framebuffer& fb = gl_->framebuffer();
  const Index w = fb.width(), h = fb.height();
  const Index row_pixels = osmesa.row_length > 0 ? osmesa.row_length : w;
  const Layout l = layout_of(osmesa.format);
  for (Index y = 0; y < h; ++y) {
    // The framebuffer's row 0 is the bottom; with Y_UP so is the user buffer's.
    const Index dst_row = osmesa.y_up ? y : h - 1 - y;
    if (osmesa.format == OSMESA_RGB_565) {
      auto* d = static_cast<std::uint16_t*>(osmesa.buffer) + dst_row * row_pixels;
      const u8* s = fb.colour8(0) + y * w * 4;
      for (Index x = 0; x < w; ++x, s += 4) d[x] = rgb565(s);
    } else if (osmesa.type == GL_FLOAT) {
      float* d = static_cast<float*>(osmesa.buffer) + dst_row * row_pixels * l.channels;
      const float* s = fb.colour32(0) + y * w * 4;
      for (Index x = 0; x < w; ++x, s += 4, d += l.channels)
        for (int c = 0; c < l.channels; ++c) d[c] = s[l.index[c]];
    } else {
      u8* d = static_cast<u8*>(osmesa.buffer) + dst_row * row_pixels * l.channels;
      const u8* s = fb.colour8(0) + y * w * 4;
      if (l.channels == 4 && l.index[0] == 0 && l.index[3] == 3) {
        std::memcpy(d, s, std::size_t(w) * 4);
        continue;
      }
      for (Index x = 0; x < w; ++x, s += 4, d += l.channels)
        for (int c = 0; c < l.channels; ++c) d[c] = s[l.index[c]];
    }
  }
}

std::vector<Flag> Context::initial_accepted_caps() {
  std::vector<Flag> f = {
      {GL_ALPHA_TEST, 0},
      {GL_AUTO_NORMAL, 0},
      {GL_COLOR_LOGIC_OP, 0},
      {GL_DITHER, 1},
      {GL_FOG, 0},
      {GL_INDEX_LOGIC_OP, 0},
      {GL_LINE_SMOOTH, 0},
      {GL_LINE_STIPPLE, 0},
      {GL_POINT_SMOOTH, 0},
      {GL_POLYGON_OFFSET_LINE, 0},
      {GL_POLYGON_OFFSET_POINT, 0},
      {GL_POLYGON_SMOOTH, 0},
      {GL_POLYGON_STIPPLE, 0},
      {GL_TEXTURE_1D, 0},
      {GL_TEXTURE_GEN_S, 0},
      {GL_TEXTURE_GEN_T, 0},
      {GL_TEXTURE_GEN_R, 0},
      {GL_TEXTURE_GEN_Q, 0},
      {GL_MULTISAMPLE, 1},
      {GL_SAMPLE_ALPHA_TO_COVERAGE, 0},
      {GL_SAMPLE_ALPHA_TO_ONE, 0},
      {GL_SAMPLE_COVERAGE, 0},
  };
  for (GLenum m = GL_MAP1_COLOR_4; m <= GL_MAP1_VERTEX_4; ++m) f.push_back({m, 0});
  for (GLenum m = GL_MAP2_COLOR_4; m <= GL_MAP2_VERTEX_4; ++m) f.push_back({m, 0});
  return f;
}

std::vector<Flag> Context::initial_hints() {
  return {{GL_PERSPECTIVE_CORRECTION_HINT, GL_DONT_CARE},
          {GL_POINT_SMOOTH_HINT, GL_DONT_CARE},
          {GL_LINE_SMOOTH_HINT, GL_DONT_CARE},
          {GL_POLYGON_SMOOTH_HINT, GL_DONT_CARE},
          {GL_FOG_HINT, GL_DONT_CARE},
          {GL_TEXTURE_COMPRESSION_HINT, GL_DONT_CARE}};
}

namespace {
Flag* find_flag(std::vector<Flag>& v, GLenum name) {
  for (Flag& f : v)
    if (f.name == name) return &f;
  return nullptr;
}
}  // namespace

bool set_accepted_cap(Context& c, GLenum cap, bool on) {
  Flag* f = find_flag(c.accepted_caps, cap);
  if (f) f->value = on;
  return f != nullptr;
}
bool get_accepted_cap(const Context& c, GLenum cap, bool& on) {
  for (const Flag& f : c.accepted_caps)
    if (f.name == cap) {
      on = f.value != 0;
      return true;
    }
  return false;
}
bool set_hint(Context& c, GLenum target, GLenum mode) {
  Flag* f = find_flag(c.hints, target);
  if (f) f->value = mode;
  return f != nullptr;
}

GLenum gl_error_of(const Error& e) {
  switch (e.code()) {
    case ErrorCode::LimitExceeded:
      return GL_OUT_OF_MEMORY;
    case ErrorCode::Unsupported:
      return GL_INVALID_OPERATION;
    default:
      return GL_INVALID_VALUE;
  }
}

bool to_mode(GLenum e, gl::Mode& out) {
  if (e > GL_POLYGON) return false;
  out = gl::Mode(int(e));  // GL_POINTS (0) ... GL_POLYGON (9) in Topology's order
  return true;
}

bool to_face(GLenum e, gl::Face& out) {
  switch (e) {
    case GL_FRONT:
      out = gl::Face::Front;
      return true;
    case GL_BACK:
      out = gl::Face::Back;
      return true;
    case GL_FRONT_AND_BACK:
      out = gl::Face::FrontAndBack;
      return true;
    default:
      return false;
  }
}

bool to_compare(GLenum e, pipeline::CompareFunc& out) {
  if (e < GL_NEVER || e > GL_ALWAYS) return false;
  out = pipeline::CompareFunc(int(e - GL_NEVER));  // GL_NEVER ... GL_ALWAYS in order
  return true;
}

bool to_cap(GLenum e, gl::Cap& out) {
  using gl::Cap;
  if (e >= GL_LIGHT0 && e < GL_LIGHT0 + gl::kMaxLights) {
    out = Cap(int(Cap::Light0) + int(e - GL_LIGHT0));
    return true;
  }
  if (e >= GL_CLIP_PLANE0 && e < GL_CLIP_PLANE0 + gl::kMaxClipPlanes) {
    out = Cap(int(Cap::ClipPlane0) + int(e - GL_CLIP_PLANE0));
    return true;
  }
  switch (e) {
    case GL_DEPTH_TEST:
      out = Cap::DepthTest;
      return true;
    case GL_CULL_FACE:
      out = Cap::CullFace;
      return true;
    case GL_LIGHTING:
      out = Cap::Lighting;
      return true;
    case GL_TEXTURE_2D:
      out = Cap::Texture2D;
      return true;
    case GL_BLEND:
      out = Cap::Blend;
      return true;
    case GL_POLYGON_OFFSET_FILL:
      out = Cap::PolygonOffsetFill;
      return true;
    case GL_NORMALIZE:
      out = Cap::Normalize;
      return true;
    case GL_COLOR_MATERIAL:
      out = Cap::ColourMaterial;
      return true;
    case GL_SCISSOR_TEST:
      out = Cap::ScissorTest;
      return true;
    case GL_RESCALE_NORMAL:
      out = Cap::RescaleNormal;
      return true;
    case GL_STENCIL_TEST:
      out = Cap::StencilTest;
      return true;
    default:
      return false;
  }
}

int type_bytes(GLenum type) {
  switch (type) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE:
      return 1;
    case GL_SHORT:
    case GL_UNSIGNED_SHORT:
      return 2;
    case GL_INT:
    case GL_UNSIGNED_INT:
    case GL_FLOAT:
      return 4;
    case GL_DOUBLE:
      return 8;
    default:
      return 0;
  }
}

void read_components(const void* base, GLenum type, GLint size, GLsizei stride, std::size_t i,
                     double* out) {
  const std::size_t bytes = std::size_t(type_bytes(type));
  const std::size_t step = stride > 0 ? std::size_t(stride) : bytes * std::size_t(size);
  const unsigned char* p = static_cast<const unsigned char*>(base) + i * step;
  for (GLint k = 0; k < size; ++k, p += bytes) {
    switch (type) {
      case GL_BYTE: {
        GLbyte v;
        std::memcpy(&v, p, 1);
        out[k] = v;
        break;
      }
      case GL_UNSIGNED_BYTE:
        out[k] = *p;
        break;
      case GL_SHORT: {
        GLshort v;
        std::memcpy(&v, p, 2);
        out[k] = v;
        break;
      }
      case GL_UNSIGNED_SHORT: {
        GLushort v;
        std::memcpy(&v, p, 2);
        out[k] = v;
        break;
      }
      case GL_INT: {
        GLint v;
        std::memcpy(&v, p, 4);
        out[k] = v;
        break;
      }
      case GL_UNSIGNED_INT: {
        GLuint v;
        std::memcpy(&v, p, 4);
        out[k] = v;
        break;
      }
      case GL_FLOAT: {
        GLfloat v;
        std::memcpy(&v, p, 4);
        out[k] = v;
        break;
      }
      default: {
        GLdouble v;
        std::memcpy(&v, p, 8);
        out[k] = v;
        break;
      }
    }
  }
}

void not_implemented(Context& c, const char* name) {
  static std::mutex m;
  static std::set<std::string> told;
  {
    const std::lock_guard<std::mutex> lock(m);
    if (told.insert(name).second)
      std::fprintf(stderr,
                   "viscomp-gl: %s is not implemented in this version (GL_INVALID_OPERATION)\n",
                   name);
  }
  c.set_error(GL_INVALID_OPERATION);
}

}  // namespace vc::capi
