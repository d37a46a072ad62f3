// Display lists (GL 1.x §5.4): glNewList, glEndList, glCallList(s), glListBase, glGenLists,
// glDeleteLists, glIsList, over vc::gl's lists. While a list is compiled, vc::gl records the
// calls the C entry points make into it; checks that depend on state at execution time (the
// matrix stack depths, glBegin/glEnd pairing) are left to execution in GL_COMPILE mode.
#include <GL/gl.h>

#include <cstring>
#include <vector>

#include "context.hpp"

using vc::capi::Context;
using vc::capi::gl_call;
using vc::capi::gl_call_outside_begin;

namespace {

// glCallLists' names: n values of `type` from `lists` (the byte forms combine 2, 3 or 4
// unsigned bytes, most significant first).
bool list_names(GLsizei n, GLenum type, const void* lists, std::vector<unsigned>& out) {
  const auto* b = static_cast<const unsigned char*>(lists);
  out.resize(std::size_t(n));
  for (std::size_t i = 0; i < out.size(); ++i) {
    switch (type) {
      case GL_BYTE:
        out[i] = unsigned(int(static_cast<const GLbyte*>(lists)[i]));
        break;
      case GL_UNSIGNED_BYTE:
        out[i] = b[i];
        break;
      case GL_SHORT: {
        GLshort v;
        std::memcpy(&v, b + 2 * i, 2);
        out[i] = unsigned(int(v));
        break;
      }
      case GL_UNSIGNED_SHORT: {
        GLushort v;
        std::memcpy(&v, b + 2 * i, 2);
        out[i] = v;
        break;
      }
      case GL_INT:
      case GL_UNSIGNED_INT: {
        GLuint v;
        std::memcpy(&v, b + 4 * i, 4);
        out[i] = v;
        break;
      }
      case GL_FLOAT: {
        GLfloat v;
        std::memcpy(&v, b + 4 * i, 4);
        out[i] = unsigned(GLint(v));
        break;
      }
      case GL_2_BYTES:
        out[i] = unsigned(b[2 * i]) << 8 | b[2 * i + 1];
        break;
      case GL_3_BYTES:
        out[i] = unsigned(b[3 * i]) << 16 | unsigned(b[3 * i + 1]) << 8 | b[3 * i + 2];
        break;
      case GL_4_BYTES:
        out[i] = unsigned(b[4 * i]) << 24 | unsigned(b[4 * i + 1]) << 16 |
                 unsigned(b[4 * i + 2]) << 8 | b[4 * i + 3];
        break;
      default:
        return false;
    }
  }
  return true;
}

}  // namespace

extern "C" {

void GLAPIENTRY glNewList(GLuint list, GLenum mode) {
  gl_call_outside_begin([&](Context& c) {
    if (list == 0) return c.set_error(GL_INVALID_VALUE);
    if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) return c.set_error(GL_INVALID_ENUM);
    if (c.gl().compiling_list() != 0) return c.set_error(GL_INVALID_OPERATION);
    c.gl().new_list(list, mode == GL_COMPILE ? vc::gl::Context::ListMode::Compile
                                             : vc::gl::Context::ListMode::CompileAndExecute);
  });
}

void GLAPIENTRY glEndList(void) {
  gl_call_outside_begin([](Context& c) {
    if (c.gl().compiling_list() == 0) return c.set_error(GL_INVALID_OPERATION);
    c.gl().end_list();
  });
}

// glCallList is allowed between glBegin and glEnd.
void GLAPIENTRY glCallList(GLuint list) {
  gl_call([&](Context& c) { c.gl().call_list(list); });
}

void GLAPIENTRY glCallLists(GLsizei n, GLenum type, const void* lists) {
  gl_call([&](Context& c) {
    if (n < 0) return c.set_error(GL_INVALID_VALUE);
    std::vector<unsigned> names;
    if (n > 0 && !lists) return c.set_error(GL_INVALID_VALUE);
    if (!list_names(n, type, lists, names)) return c.set_error(GL_INVALID_ENUM);
    c.gl().call_lists(names);
  });
}

void GLAPIENTRY glListBase(GLuint base) {
  gl_call_outside_begin([&](Context& c) { c.gl().list_base(base); });
}

GLuint GLAPIENTRY glGenLists(GLsizei range) {
  GLuint first = 0;
  gl_call_outside_begin([&](Context& c) {
    if (range < 0) return c.set_error(GL_INVALID_VALUE);
    first = c.gl().gen_lists(unsigned(range));
  });
  return first;
}

void GLAPIENTRY glDeleteLists(GLuint list, GLsizei range) {
  gl_call_outside_begin([&](Context& c) {
    if (range < 0) return c.set_error(GL_INVALID_VALUE);
    c.gl().delete_lists(list, unsigned(range));
  });
}

GLboolean GLAPIENTRY glIsList(GLuint list) {
  GLboolean r = GL_FALSE;
  gl_call_outside_begin([&](Context& c) { r = c.gl().is_list(list) ? GL_TRUE : GL_FALSE; });
  return r;
}

}  // extern "C"
