// The raster position and glBitmap (GL 1.x §2.13, §3.7.5; glWindowPos from GL 1.4): every
// suffix form of glRasterPos and glWindowPos, and glBitmap with glPixelStore's unpack modes.
#include <GL/gl.h>

#include <cstdint>
#include <vector>

#include "context.hpp"

using vc::capi::Context;
using vc::capi::gl_call;

namespace {

void raster_pos(double x, double y, double z, double w) {
  gl_call([&](Context& c) {
    if (c.gl().in_begin()) return c.set_error(GL_INVALID_OPERATION);
    c.gl().raster_pos(float(x), float(y), float(z), float(w));
  });
}
void window_pos(double x, double y, double z) {
  gl_call([&](Context& c) {
    if (c.gl().in_begin()) return c.set_error(GL_INVALID_OPERATION);
    c.gl().window_pos(float(x), float(y), float(z));
  });
}
template <class T>
bool present(const T* v) {
  if (v) return true;
  gl_call([](Context& c) { c.set_error(GL_INVALID_VALUE); });
  return false;
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glRasterPos2s(GLshort x, GLshort y) {
  raster_pos(x, y, 0, 1);
}
GLAPI void GLAPIENTRY glRasterPos2sv(const GLshort* v) {
  if (present(v)) raster_pos(v[0], v[1], 0, 1);
}
GLAPI void GLAPIENTRY glRasterPos2i(GLint x, GLint y) {
  raster_pos(x, y, 0, 1);
}
GLAPI void GLAPIENTRY glRasterPos2iv(const GLint* v) {
  if (present(v)) raster_pos(v[0], v[1], 0, 1);
}
GLAPI void GLAPIENTRY glRasterPos2f(GLfloat x, GLfloat y) {
  raster_pos(x, y, 0, 1);
}
GLAPI void GLAPIENTRY glRasterPos2fv(const GLfloat* v) {
  if (present(v)) raster_pos(v[0], v[1], 0, 1);
}
GLAPI void GLAPIENTRY glRasterPos2d(GLdouble x, GLdouble y) {
  raster_pos(x, y, 0, 1);
}
GLAPI void GLAPIENTRY glRasterPos2dv(const GLdouble* v) {
  if (present(v)) raster_pos(v[0], v[1], 0, 1);
}
GLAPI void GLAPIENTRY glRasterPos3s(GLshort x, GLshort y, GLshort z) {
  raster_pos(x, y, z, 1);
}
GLAPI void GLAPIENTRY glRasterPos3sv(const GLshort* v) {
  if (present(v)) raster_pos(v[0], v[1], v[2], 1);
}
GLAPI void GLAPIENTRY glRasterPos3i(GLint x, GLint y, GLint z) {
  raster_pos(x, y, z, 1);
}
GLAPI void GLAPIENTRY glRasterPos3iv(const GLint* v) {
  if (present(v)) raster_pos(v[0], v[1], v[2], 1);
}
GLAPI void GLAPIENTRY glRasterPos3f(GLfloat x, GLfloat y, GLfloat z) {
  raster_pos(x, y, z, 1);
}
GLAPI void GLAPIENTRY glRasterPos3fv(const GLfloat* v) {
  if (present(v)) raster_pos(v[0], v[1], v[2], 1);
}
GLAPI void GLAPIENTRY glRasterPos3d(GLdouble x, GLdouble y, GLdouble z) {
  raster_pos(x, y, z, 1);
}
GLAPI void GLAPIENTRY glRasterPos3dv(const GLdouble* v) {
  if (present(v)) raster_pos(v[0], v[1], v[2], 1);
}
GLAPI void GLAPIENTRY glRasterPos4s(GLshort x, GLshort y, GLshort z, GLshort w) {
  raster_pos(x, y, z, w);
}
GLAPI void GLAPIENTRY glRasterPos4sv(const GLshort* v) {
  if (present(v)) raster_pos(v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glRasterPos4i(GLint x, GLint y, GLint z, GLint w) {
  raster_pos(x, y, z, w);
}
GLAPI void GLAPIENTRY glRasterPos4iv(const GLint* v) {
  if (present(v)) raster_pos(v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glRasterPos4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
  raster_pos(x, y, z, w);
}
GLAPI void GLAPIENTRY glRasterPos4fv(const GLfloat* v) {
  if (present(v)) raster_pos(v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glRasterPos4d(GLdouble x, GLdouble y, GLdouble z, GLdouble w) {
  raster_pos(x, y, z, w);
}
GLAPI void GLAPIENTRY glRasterPos4dv(const GLdouble* v) {
  if (present(v)) raster_pos(v[0], v[1], v[2], v[3]);
}
GLAPI void GLAPIENTRY glWindowPos2s(GLshort x, GLshort y) {
  window_pos(x, y, 0);
}
GLAPI void GLAPIENTRY glWindowPos2sv(const GLshort* v) {
  if (present(v)) window_pos(v[0], v[1], 0);
}
GLAPI void GLAPIENTRY glWindowPos2i(GLint x, GLint y) {
  window_pos(x, y, 0);
}
GLAPI void GLAPIENTRY glWindowPos2iv(const GLint* v) {
  if (present(v)) window_pos(v[0], v[1], 0);
}
GLAPI void GLAPIENTRY glWindowPos2f(GLfloat x, GLfloat y) {
  window_pos(x, y, 0);
}
GLAPI void GLAPIENTRY glWindowPos2fv(const GLfloat* v) {
  if (present(v)) window_pos(v[0], v[1], 0);
}
GLAPI void GLAPIENTRY glWindowPos2d(GLdouble x, GLdouble y) {
  window_pos(x, y, 0);
}
GLAPI void GLAPIENTRY glWindowPos2dv(const GLdouble* v) {
  if (present(v)) window_pos(v[0], v[1], 0);
}
GLAPI void GLAPIENTRY glWindowPos3s(GLshort x, GLshort y, GLshort z) {
  window_pos(x, y, z);
}
GLAPI void GLAPIENTRY glWindowPos3sv(const GLshort* v) {
  if (present(v)) window_pos(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glWindowPos3i(GLint x, GLint y, GLint z) {
  window_pos(x, y, z);
}
GLAPI void GLAPIENTRY glWindowPos3iv(const GLint* v) {
  if (present(v)) window_pos(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glWindowPos3f(GLfloat x, GLfloat y, GLfloat z) {
  window_pos(x, y, z);
}
GLAPI void GLAPIENTRY glWindowPos3fv(const GLfloat* v) {
  if (present(v)) window_pos(v[0], v[1], v[2]);
}
GLAPI void GLAPIENTRY glWindowPos3d(GLdouble x, GLdouble y, GLdouble z) {
  window_pos(x, y, z);
}
GLAPI void GLAPIENTRY glWindowPos3dv(const GLdouble* v) {
  if (present(v)) window_pos(v[0], v[1], v[2]);
}

// The bits are read as glPixelStore's unpack modes say (row length, skipped rows and pixels,
// alignment, LSB first) into the bottom-row-first, MSB-first rows vc::gl takes.
GLAPI void GLAPIENTRY glBitmap(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig,
                               GLfloat xmove, GLfloat ymove, const GLubyte* bitmap) {
  gl_call([&](Context& c) {
    if (!vc::capi::check(c, width >= 0 && height >= 0, GL_INVALID_VALUE)) return;
    if (!vc::capi::check(c, !c.gl().in_begin(), GL_INVALID_OPERATION)) return;
    const std::size_t row_bytes = std::size_t(width + 7) / 8;
    std::vector<std::uint8_t> rows(row_bytes * std::size_t(height), 0);
    if (bitmap && width > 0 && height > 0) {
      const vc::capi::PixelStore& ps = c.client.unpack;
      const std::size_t row_bits = std::size_t(ps.row_length > 0 ? ps.row_length : width);
      const std::size_t a = std::size_t(ps.alignment);
      const std::size_t stride = (row_bits + 7) / 8 + a - 1 - ((row_bits + 7) / 8 + a - 1) % a;
      for (GLsizei j = 0; j < height; ++j) {
        const GLubyte* src = bitmap + std::size_t(ps.skip_rows + j) * stride;
        for (GLsizei i = 0; i < width; ++i) {
          const std::size_t bit = std::size_t(ps.skip_pixels + i);
          const int shift = ps.lsb_first ? int(bit % 8) : 7 - int(bit % 8);
          if ((src[bit / 8] >> shift) & 1)
            rows[std::size_t(j) * row_bytes + std::size_t(i) / 8] |= std::uint8_t(0x80u >> (i % 8));
        }
      }
    }
    c.gl().bitmap(width, height, xorig, yorig, xmove, ymove, rows);
  });
}

}  // extern "C"
