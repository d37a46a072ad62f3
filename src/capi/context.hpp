#pragma once
// The C API's context: what an OSMesaContext points to. It owns a vc::gl::Context (all GL
// state and the framebuffer), GL's error flag, the client state that GL keeps on the client
// side (vertex-array pointers, pixel-store modes), and the OSMesa binding (the user's buffer,
// its format and layout). One context is current per thread (current()), as GL has it.
//
// Every C entry point is a thin adapter: it finds the current context, checks what GL's
// specification names as errors (GL_INVALID_ENUM, GL_INVALID_VALUE, GL_INVALID_OPERATION ...),
// converts its arguments and calls vc::gl. Nothing throws across the C boundary: gl_call()
// turns any vc::Error or allocation failure into GL's error flag.

#include <GL/gl.h>

#include <array>
#include <cstdint>
#include <memory>
#include <new>
#include <vector>

#include "vc/core/error.hpp"
#include "vc/gl/context.hpp"

namespace vc::capi {

// One client-side array (glVertexPointer ...): GL's initial values.
struct ClientArray {
  bool enabled = false;
  GLint size = 4;
  GLenum type = GL_FLOAT;
  GLsizei stride = 0;  // 0: tightly packed
  const void* pointer = nullptr;
};

// glPixelStore's modes for one direction (unpack: data given to GL; pack: data GL returns).
struct PixelStore {
  GLint row_length = 0, skip_rows = 0, skip_pixels = 0, alignment = 4;
  GLboolean swap_bytes = GL_FALSE, lsb_first = GL_FALSE;
};

struct ClientState {
  ClientArray vertex, normal, colour, index, texcoord, edge_flag;
  PixelStore unpack, pack;
};

// OSMesa's colour-buffer formats (OSMESA_RGBA ...), kept here so that the context needs no
// OSMesa header.
struct OsmesaBinding {
  GLenum format = GL_RGBA;
  GLint depth_bits = 16, stencil_bits = 8, accum_bits = 16;
  void* buffer = nullptr;
  GLenum type = GL_UNSIGNED_BYTE;
  GLsizei width = 0, height = 0;
  GLint row_length = 0;  // pixels; 0 = width
  bool y_up = true;
  std::vector<std::uint32_t> depth_copy;  // OSMesaGetDepthBuffer's values
  std::vector<std::uint16_t> depth_copy16;
};

// A capability or hint kept by value: GL enum and its state.
struct Flag {
  GLenum name;
  GLenum value;
};

class Context {
 public:
  Context() = default;
  virtual ~Context() = default;
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  // The vc::gl context, made at the first bind (when the framebuffer size is known).
  gl::Context& gl() { return *gl_; }
  bool has_gl() const { return gl_ != nullptr; }
  // The window-system hook: (re)binds a framebuffer of width × height. The first bind sets
  // the viewport and scissor box to the whole buffer, as GL does at a context's first
  // MakeCurrent; later binds keep them.
  void bind_framebuffer(GLsizei width, GLsizei height, bool depth, bool stencil);

  // GL's error flag: the first error since the last glGetError is kept.
  void set_error(GLenum e) {
    if (error == GL_NO_ERROR) error = e;
  }
  GLenum error = GL_NO_ERROR;
  ClientState client;
  OsmesaBinding osmesa;
  // Capabilities GL 1.x names whose drawing this version does not do yet (docs/gl-c-api.md
  // lists them), or that have no effect by GL's rules here (dither, multisample without a
  // multisample buffer): glEnable and glIsEnabled keep their values. And the hints, which GL
  // lets an implementation ignore.
  std::vector<Flag> accepted_caps = initial_accepted_caps();
  std::vector<Flag> hints = initial_hints();

  // Writes the rendering into the bound user buffer (glFinish, glFlush, unbinding).
  void flush_to_user_buffer();

 private:
  static std::vector<Flag> initial_accepted_caps();
  static std::vector<Flag> initial_hints();
  std::unique_ptr<gl::Context> gl_;
};

// The calling thread's current context, or nullptr.
Context* current();
void set_current(Context* c);

// Sets / reads an accepted capability or a hint; false when GL has no such name.
bool set_accepted_cap(Context& c, GLenum cap, bool on);
bool get_accepted_cap(const Context& c, GLenum cap, bool& on);
bool set_hint(Context& c, GLenum target, GLenum mode);

// GL's error for a vc::Error that escaped the C++ layer (its argument checks are GL's
// INVALID_VALUE cases; limits are OUT_OF_MEMORY).
GLenum gl_error_of(const Error& e);

// Runs f(context) on the current context, if any (a GL call without a current context does
// nothing, as with Mesa), turning exceptions into GL errors.
template <class F>
inline void gl_call(F&& f) noexcept {
  Context* c = current();
  if (!c || !c->has_gl()) return;
  try {
    f(*c);
  } catch (const Error& e) {
    c->set_error(gl_error_of(e));
  } catch (const std::bad_alloc&) {
    c->set_error(GL_OUT_OF_MEMORY);
  } catch (...) {
    c->set_error(GL_INVALID_OPERATION);
  }
}

// The same for a call that GL forbids between glBegin and glEnd (GL_INVALID_OPERATION).
template <class F>
inline void gl_call_outside_begin(F&& f) noexcept {
  gl_call([&](Context& c) {
    if (c.gl().in_begin()) return c.set_error(GL_INVALID_OPERATION);
    f(c);
  });
}

// Records GL_INVALID_ENUM / GL_INVALID_VALUE / GL_INVALID_OPERATION and returns false when
// `ok` is false, for the checks at the top of entry points: if (!check(c, x > 0, ...)) return;
inline bool check(Context& c, bool ok, GLenum error) {
  if (!ok) c.set_error(error);
  return ok;
}

// GL enum -> vc::gl value, false for an enum GL does not accept there.
bool to_mode(GLenum e, gl::Mode& out);
bool to_face(GLenum e, gl::Face& out);
bool to_compare(GLenum e, pipeline::CompareFunc& out);
bool to_cap(GLenum e, gl::Cap& out);

// Reads element i of a client array of the given type as doubles (size components).
void read_components(const void* base, GLenum type, GLint size, GLsizei stride, std::size_t i,
                     double* out);
// Bytes of one component of a GL data type, 0 for a type that is not one.
int type_bytes(GLenum type);

// A one-time note on stderr for an entry point that links but whose work is not implemented
// in this version: the call sets GL_INVALID_OPERATION.
void not_implemented(Context& c, const char* name);

}  // namespace vc::capi

// The opaque OSMesaContext of GL/osmesa.h.
struct osmesa_context final : vc::capi::Context {};
