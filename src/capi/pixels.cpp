// Pixel storage and read-back (GL 1.x §3.6.1, §4.3.2): glPixelStore and glReadPixels.
// glReadPixels reads the framebuffer's colour, depth or stencil values in window coordinates
// (row 0 at the bottom) and packs them as glPixelStore's pack modes say: row length, skipped
// rows and pixels, row alignment. Colours convert to the asked type as GL's unsigned
// normalised values (c · (2^n - 1), rounded), or signed ((c (2^n - 1) - 1) / 2), or floats.
#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "context.hpp"
#include "pixel_unpack.hpp"
#include "vc/pipeline/framebuffer.hpp"

using vc::capi::Context;
using vc::capi::gl_call_outside_begin;
using vc::capi::PixelStore;

namespace {

// The components a format holds, as indices into (r, g, b, a) or -1 for depth/stencil/index.
int format_components(GLenum format, int (&idx)[4]) {
  if (const int n = vc::capi::colour_components(format, idx)) return n;
  switch (format) {
    case GL_DEPTH_COMPONENT:
    case GL_STENCIL_INDEX:
    case GL_COLOR_INDEX:
      idx[0] = -1;
      return 1;
    default:
      return 0;
  }
}

void pixel_store(GLenum pname, double value) {
  gl_call_outside_begin([&](Context& c) {
    PixelStore* ps = nullptr;
    GLenum name = pname;
    if (pname >= GL_UNPACK_SWAP_BYTES && pname <= GL_UNPACK_ALIGNMENT) {
      ps = &c.client.unpack;
    } else if (pname >= GL_PACK_SWAP_BYTES && pname <= GL_PACK_ALIGNMENT) {
      ps = &c.client.pack;
      name = pname - (GL_PACK_SWAP_BYTES - GL_UNPACK_SWAP_BYTES);
    } else {
      return c.set_error(GL_INVALID_ENUM);
    }
    const GLint v = GLint(std::nearbyint(value));
    switch (name) {
      case GL_UNPACK_SWAP_BYTES:
        ps->swap_bytes = value != 0.0;
        return;
      case GL_UNPACK_LSB_FIRST:
        ps->lsb_first = value != 0.0;
        return;
      case GL_UNPACK_ALIGNMENT:
        if (v != 1 && v != 2 && v != 4 && v != 8) return c.set_error(GL_INVALID_VALUE);
        ps->alignment = v;
        return;
    }
    if (v < 0) return c.set_error(GL_INVALID_VALUE);
    switch (name) {
      case GL_UNPACK_ROW_LENGTH:
        ps->row_length = v;
        return;
      case GL_UNPACK_SKIP_ROWS:
        ps->skip_rows = v;
        return;
      case GL_UNPACK_SKIP_PIXELS:
        ps->skip_pixels = v;
        return;
      default:
        return c.set_error(GL_INVALID_ENUM);
    }
  });
}

}  // namespace

extern "C" {

void GLAPIENTRY glPixelStorei(GLenum pname, GLint param) {
  pixel_store(pname, param);
}
void GLAPIENTRY glPixelStoref(GLenum pname, GLfloat param) {
  pixel_store(pname, param);
}

void GLAPIENTRY glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format,
                             GLenum type, void* pixels) {
  gl_call_outside_begin([&](Context& c) {
    int idx[4];
    const int n = format_components(format, idx);
    const int bytes = vc::capi::type_bytes(type);
    if (n == 0 || bytes == 0 || type == GL_DOUBLE) return c.set_error(GL_INVALID_ENUM);
    if (width < 0 || height < 0) return c.set_error(GL_INVALID_VALUE);
    const vc::pipeline::Framebuffer& fb = c.gl().framebuffer();
    if ((format == GL_DEPTH_COMPONENT && !fb.has_depth()) ||
        (format == GL_STENCIL_INDEX && !fb.has_stencil()) || format == GL_COLOR_INDEX)
      return c.set_error(GL_INVALID_OPERATION);
    if (width == 0 || height == 0) return;
    if (!pixels) return c.set_error(GL_INVALID_VALUE);
    const std::size_t group = std::size_t(n) * std::size_t(bytes);
    const vc::capi::PackLayout layout = vc::capi::pack_layout(c.client.pack, pixels, width, group);
    unsigned char* const base = layout.base;
    const std::size_t row_bytes = layout.row_bytes;
    const vc::Index w = fb.width(), h = fb.height();
    const bool rgba8 = fb.colour_format(0) == vc::pipeline::ColourFormat::RGBA8;
    for (GLsizei j = 0; j < height; ++j) {
      unsigned char* row = base + std::size_t(j) * row_bytes;
      const vc::Index fy = vc::Index(y) + j;
      for (GLsizei i = 0; i < width; ++i) {
        const vc::Index fx = vc::Index(x) + i;
        // Pixels outside the window are undefined in GL; left untouched here.
        if (fx < 0 || fy < 0 || fx >= w || fy >= h) continue;
        const vc::Index p = fy * w + fx;
        unsigned char* dst = row + std::size_t(i) * group;
        if (format == GL_DEPTH_COMPONENT) {
          vc::capi::pack_component(dst, type, fb.depth()[p], true);
          continue;
        }
        if (format == GL_STENCIL_INDEX) {
          vc::capi::pack_component(dst, type, fb.stencil()[p], false);
          continue;
        }
        double rgba[4];
        for (int k = 0; k < 4; ++k)
          rgba[k] = rgba8 ? fb.colour8(0)[p * 4 + k] / 255.0 : double(fb.colour32(0)[p * 4 + k]);
        // Exact bytes for the common case (GL_UNSIGNED_BYTE of an RGBA8 buffer).
        for (int k = 0; k < n; ++k) {
          if (type == GL_UNSIGNED_BYTE && rgba8)
            dst[k] = fb.colour8(0)[p * 4 + idx[k]];
          else
            vc::capi::pack_component(dst + k * bytes, type, rgba[idx[k]], true);
        }
      }
    }
  });
}

}  // extern "C"
