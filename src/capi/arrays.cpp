// Vertex arrays (GL 1.x §2.8): the client-side pointers, glDrawArrays, glDrawElements,
// glDrawRangeElements, glArrayElement and glInterleavedArrays. The arrays are GL's client
// state; a draw gathers the enabled ones into vc::gl::Vertex records (the current values for
// the disabled ones) and hands them to vc::gl in one draw.
#include <GL/gl.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <vector>

#include "context.hpp"

using vc::capi::ClientArray;
using vc::capi::Context;
using vc::capi::gl_call;
using vc::capi::gl_call_outside_begin;

namespace {

bool one_of(GLenum t, std::initializer_list<GLenum> types) {
  return std::find(types.begin(), types.end(), t) != types.end();
}

void set_array(ClientArray vc::capi::ClientState::*which, GLint size, GLenum type, GLsizei stride,
               const void* pointer, std::initializer_list<GLint> sizes,
               std::initializer_list<GLenum> types) {
  gl_call_outside_begin([&](Context& c) {
    if (std::find(sizes.begin(), sizes.end(), size) == sizes.end() || stride < 0)
      return c.set_error(GL_INVALID_VALUE);
    if (!one_of(type, types)) return c.set_error(GL_INVALID_ENUM);
    ClientArray& a = c.client.*which;
    a.size = size;
    a.type = type;
    a.stride = stride;
    a.pointer = pointer;
  });
}

ClientArray* client_array(Context& c, GLenum array) {
  switch (array) {
    case GL_VERTEX_ARRAY:
      return &c.client.vertex;
    case GL_NORMAL_ARRAY:
      return &c.client.normal;
    case GL_COLOR_ARRAY:
      return &c.client.colour;
    case GL_INDEX_ARRAY:
      return &c.client.index;
    case GL_TEXTURE_COORD_ARRAY:
      return &c.client.texcoord;
    case GL_EDGE_FLAG_ARRAY:
      return &c.client.edge_flag;
    default:
      return nullptr;
  }
}

// Integer colours and normals are normalised (as glColor*/glNormal* with those types).
float normalised(double v, GLenum type) {
  switch (type) {
    case GL_BYTE:
      return float((2.0 * v + 1.0) / 255.0);
    case GL_UNSIGNED_BYTE:
      return float(v / 255.0);
    case GL_SHORT:
      return float((2.0 * v + 1.0) / 65535.0);
    case GL_UNSIGNED_SHORT:
      return float(v / 65535.0);
    case GL_INT:
      return float((2.0 * v + 1.0) / 4294967295.0);
    case GL_UNSIGNED_INT:
      return float(v / 4294967295.0);
    default:
      return float(v);
  }
}

// Element i of the enabled arrays, over the current values.
struct Gatherer {
  const vc::capi::ClientState& cs;
  vc::gl::Vertex current;

  void read(const ClientArray& a, std::size_t i, double* out) const {
    if (a.type == GL_FLOAT) {  // the common case without the per-component switch
      const std::size_t step = a.stride > 0 ? std::size_t(a.stride) : 4 * std::size_t(a.size);
      float f[4];
      std::memcpy(f, static_cast<const unsigned char*>(a.pointer) + i * step,
                  4 * std::size_t(a.size));
      for (GLint k = 0; k < a.size; ++k) out[k] = f[k];
      return;
    }
    vc::capi::read_components(a.pointer, a.type, a.size, a.stride, i, out);
  }

  vc::gl::Vertex at(std::size_t i) const {
    vc::gl::Vertex v = current;
    double d[4];
    if (cs.normal.enabled && cs.normal.pointer) {
      read(cs.normal, i, d);
      for (int k = 0; k < 3; ++k) v.normal[k] = normalised(d[k], cs.normal.type);
    }
    if (cs.colour.enabled && cs.colour.pointer) {
      read(cs.colour, i, d);
      v.colour.w = 1.f;
      for (int k = 0; k < cs.colour.size; ++k) v.colour[k] = normalised(d[k], cs.colour.type);
    }
    if (cs.texcoord.enabled && cs.texcoord.pointer) {
      read(cs.texcoord, i, d);
      v.texcoord = vc::math::Vec4(0.f, 0.f, 0.f, 1.f);
      for (int k = 0; k < cs.texcoord.size; ++k) v.texcoord[k] = float(d[k]);
    }
    read(cs.vertex, i, d);
    v.position = vc::math::Vec4(0.f, 0.f, 0.f, 1.f);
    for (int k = 0; k < cs.vertex.size; ++k) v.position[k] = float(d[k]);
    return v;
  }
};

// Which attributes come from arrays (the others are the current values when the draw runs).
unsigned array_attribs(const vc::capi::ClientState& cs) {
  using G = vc::gl::Context;
  return (cs.normal.enabled && cs.normal.pointer ? G::kNormalArray : 0u) |
         (cs.colour.enabled && cs.colour.pointer ? G::kColourArray : 0u) |
         (cs.texcoord.enabled && cs.texcoord.pointer ? G::kTexCoordArray : 0u);
}

bool drawable(Context& c) {
  return c.client.vertex.enabled && c.client.vertex.pointer;
}

std::size_t index_at(const void* indices, GLenum type, std::size_t k) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
      return static_cast<const GLubyte*>(indices)[k];
    case GL_UNSIGNED_SHORT: {
      GLushort v;
      std::memcpy(&v, static_cast<const unsigned char*>(indices) + 2 * k, 2);
      return v;
    }
    default: {
      GLuint v;
      std::memcpy(&v, static_cast<const unsigned char*>(indices) + 4 * k, 4);
      return v;
    }
  }
}

void draw_elements(GLenum mode, GLsizei count, GLenum type, const void* indices, bool ranged,
                   GLuint start, GLuint end) {
  gl_call_outside_begin([&](Context& c) {
    vc::gl::Mode m;
    if (!vc::capi::to_mode(mode, m)) return c.set_error(GL_INVALID_ENUM);
    if (count < 0 || (ranged && end < start)) return c.set_error(GL_INVALID_VALUE);
    if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT && type != GL_UNSIGNED_INT)
      return c.set_error(GL_INVALID_ENUM);
    if (count == 0 || !drawable(c)) return;
    if (!indices) return c.set_error(GL_INVALID_VALUE);  // no element buffers in GL 1.x
    std::size_t lo = std::numeric_limits<std::size_t>::max(), hi = 0;
    for (std::size_t k = 0; k < std::size_t(count); ++k) {
      const std::size_t i = index_at(indices, type, k);
      lo = std::min(lo, i);
      hi = std::max(hi, i);
    }
    // Only the vertices the indices name are gathered, renumbered from the lowest.
    const Gatherer g{c.client, c.gl().state().current};
    std::vector<vc::gl::Vertex> v(hi - lo + 1);
    for (std::size_t i = lo; i <= hi; ++i) v[i - lo] = g.at(i);
    std::vector<std::uint32_t> ix(static_cast<std::size_t>(count));
    for (std::size_t k = 0; k < ix.size(); ++k)
      ix[k] = std::uint32_t(index_at(indices, type, k) - lo);
    c.gl().draw_array_vertices(m, v, ix, true, array_attribs(c.client));
  });
}

// One interleaved format (GL 2.1 table 2.5): which arrays, their sizes and offsets in bytes.
struct Interleaved {
  GLenum format;
  int tc, cc, nc, vc;  // components; 0 = array not used
  GLenum ctype;        // GL_UNSIGNED_BYTE or GL_FLOAT
  int pc, pn, pv, stride;
};
constexpr Interleaved kInterleaved[] = {
    {GL_V2F, 0, 0, 0, 2, 0, 0, 0, 0, 8},
    {GL_V3F, 0, 0, 0, 3, 0, 0, 0, 0, 12},
    {GL_C4UB_V2F, 0, 4, 0, 2, GL_UNSIGNED_BYTE, 0, 0, 4, 12},
    {GL_C4UB_V3F, 0, 4, 0, 3, GL_UNSIGNED_BYTE, 0, 0, 4, 16},
    {GL_C3F_V3F, 0, 3, 0, 3, GL_FLOAT, 0, 0, 12, 24},
    {GL_N3F_V3F, 0, 0, 3, 3, 0, 0, 0, 12, 24},
    {GL_C4F_N3F_V3F, 0, 4, 3, 3, GL_FLOAT, 0, 16, 28, 40},
    {GL_T2F_V3F, 2, 0, 0, 3, 0, 0, 0, 8, 20},
    {GL_T4F_V4F, 4, 0, 0, 4, 0, 0, 0, 16, 32},
    {GL_T2F_C4UB_V3F, 2, 4, 0, 3, GL_UNSIGNED_BYTE, 8, 0, 12, 24},
    {GL_T2F_C3F_V3F, 2, 3, 0, 3, GL_FLOAT, 8, 0, 20, 32},
    {GL_T2F_N3F_V3F, 2, 0, 3, 3, 0, 0, 8, 20, 32},
    {GL_T2F_C4F_N3F_V3F, 2, 4, 3, 3, GL_FLOAT, 8, 24, 36, 48},
    {GL_T4F_C4F_N3F_V4F, 4, 4, 3, 4, GL_FLOAT, 16, 32, 44, 60},
};

}  // namespace

extern "C" {

void GLAPIENTRY glVertexPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
  set_array(&vc::capi::ClientState::vertex, size, type, stride, pointer, {2, 3, 4},
            {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE});
}
void GLAPIENTRY glNormalPointer(GLenum type, GLsizei stride, const void* pointer) {
  set_array(&vc::capi::ClientState::normal, 3, type, stride, pointer, {3},
            {GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE});
}
void GLAPIENTRY glColorPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
  set_array(&vc::capi::ClientState::colour, size, type, stride, pointer, {3, 4},
            {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT,
             GL_FLOAT, GL_DOUBLE});
}
void GLAPIENTRY glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
  set_array(&vc::capi::ClientState::texcoord, size, type, stride, pointer, {1, 2, 3, 4},
            {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE});
}
void GLAPIENTRY glIndexPointer(GLenum type, GLsizei stride, const void* pointer) {
  set_array(&vc::capi::ClientState::index, 1, type, stride, pointer, {1},
            {GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE});
}
void GLAPIENTRY glEdgeFlagPointer(GLsizei stride, const void* pointer) {
  gl_call_outside_begin([&](Context& c) {
    if (stride < 0) return c.set_error(GL_INVALID_VALUE);
    c.client.edge_flag.size = 1;
    c.client.edge_flag.type = GL_UNSIGNED_BYTE;
    c.client.edge_flag.stride = stride;
    c.client.edge_flag.pointer = pointer;
  });
}

void GLAPIENTRY glEnableClientState(GLenum array) {
  gl_call_outside_begin([&](Context& c) {
    ClientArray* a = client_array(c, array);
    if (!a) return c.set_error(GL_INVALID_ENUM);
    a->enabled = true;
  });
}
void GLAPIENTRY glDisableClientState(GLenum array) {
  gl_call_outside_begin([&](Context& c) {
    ClientArray* a = client_array(c, array);
    if (!a) return c.set_error(GL_INVALID_ENUM);
    a->enabled = false;
  });
}

void GLAPIENTRY glGetPointerv(GLenum pname, void** params) {
  gl_call_outside_begin([&](Context& c) {
    if (!params) return c.set_error(GL_INVALID_VALUE);
    const ClientArray* a = nullptr;
    switch (pname) {
      case GL_VERTEX_ARRAY_POINTER:
        a = &c.client.vertex;
        break;
      case GL_NORMAL_ARRAY_POINTER:
        a = &c.client.normal;
        break;
      case GL_COLOR_ARRAY_POINTER:
        a = &c.client.colour;
        break;
      case GL_INDEX_ARRAY_POINTER:
        a = &c.client.index;
        break;
      case GL_TEXTURE_COORD_ARRAY_POINTER:
        a = &c.client.texcoord;
        break;
      case GL_EDGE_FLAG_ARRAY_POINTER:
        a = &c.client.edge_flag;
        break;
      default:
        return c.set_error(GL_INVALID_ENUM);
    }
    *params = const_cast<void*>(a->pointer);
  });
}

void GLAPIENTRY glClientActiveTexture(GLenum texture) {
  gl_call_outside_begin([&](Context& c) {
    if (texture != GL_TEXTURE0) c.set_error(GL_INVALID_ENUM);  // one texture unit
  });
}
void GLAPIENTRY glClientActiveTextureARB(GLenum texture) {
  glClientActiveTexture(texture);
}

void GLAPIENTRY glDrawArrays(GLenum mode, GLint first, GLsizei count) {
  gl_call_outside_begin([&](Context& c) {
    vc::gl::Mode m;
    if (!vc::capi::to_mode(mode, m)) return c.set_error(GL_INVALID_ENUM);
    if (count < 0 || first < 0) return c.set_error(GL_INVALID_VALUE);
    if (count == 0 || !drawable(c)) return;
    const Gatherer g{c.client, c.gl().state().current};
    std::vector<vc::gl::Vertex> v(static_cast<std::size_t>(count));
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = g.at(std::size_t(first) + i);
    c.gl().draw_array_vertices(m, v, {}, false, array_attribs(c.client));
  });
}

void GLAPIENTRY glDrawElements(GLenum mode, GLsizei count, GLenum type, const void* indices) {
  draw_elements(mode, count, type, indices, false, 0, 0);
}
void GLAPIENTRY glDrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count,
                                    GLenum type, const void* indices) {
  draw_elements(mode, count, type, indices, true, start, end);
}

// Inside glBegin/glEnd: the element's attributes become current and its vertex is sent, as
// the glColor/glNormal/glTexCoord/glVertex calls would.
void GLAPIENTRY glArrayElement(GLint i) {
  gl_call([&](Context& c) {
    if (i < 0) return c.set_error(GL_INVALID_VALUE);
    const vc::capi::ClientState& cs = c.client;
    const Gatherer g{cs, c.gl().state().current};
    const vc::gl::Vertex v = g.at(std::size_t(i));
    vc::gl::Context& gl = c.gl();
    if (cs.normal.enabled && cs.normal.pointer) gl.normal(v.normal.x, v.normal.y, v.normal.z);
    if (cs.colour.enabled && cs.colour.pointer)
      gl.colour(v.colour.x, v.colour.y, v.colour.z, v.colour.w);
    if (cs.texcoord.enabled && cs.texcoord.pointer)
      gl.tex_coord(v.texcoord.x, v.texcoord.y, v.texcoord.z, v.texcoord.w);
    if (drawable(c) && (gl.in_begin() || gl.compile_only()))
      gl.vertex(v.position.x, v.position.y, v.position.z, v.position.w);
  });
}

void GLAPIENTRY glInterleavedArrays(GLenum format, GLsizei stride, const void* pointer) {
  gl_call_outside_begin([&](Context& c) {
    if (stride < 0) return c.set_error(GL_INVALID_VALUE);
    const Interleaved* f = nullptr;
    for (const Interleaved& k : kInterleaved)
      if (k.format == format) f = &k;
    if (!f) return c.set_error(GL_INVALID_ENUM);
    const GLsizei s = stride > 0 ? stride : f->stride;
    const auto* base = static_cast<const unsigned char*>(pointer);
    vc::capi::ClientState& cs = c.client;
    cs.edge_flag.enabled = cs.index.enabled = false;
    cs.texcoord = {f->tc > 0, f->tc > 0 ? f->tc : cs.texcoord.size, GL_FLOAT, s, base};
    if (f->tc == 0) cs.texcoord.enabled = false;
    cs.colour = {f->cc > 0, f->cc > 0 ? f->cc : cs.colour.size,
                 f->cc > 0 ? f->ctype : cs.colour.type, s, base + f->pc};
    cs.normal = {f->nc > 0, 3, GL_FLOAT, s, base + f->pn};
    cs.vertex = {true, f->vc, GL_FLOAT, s, base + f->pv};
  });
}

}  // extern "C"
