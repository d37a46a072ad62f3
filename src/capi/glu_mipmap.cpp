// GLU's image scaling and mipmap building (GLU 1.3 spec, chapter 3) on vc::glu's filters (the
// area-weighted box of libGLU's gluScaleImage, its rounded 2×2 halving): the client image is
// read with GL's unpack modes (glPixelStore) in any colour format and type the C API unpacks
// (pixel_unpack.hpp), filtered as RGBA8, and each level handed to glTexImage1D/2D as tight
// GL_RGBA / GL_UNSIGNED_BYTE rows with the program's internal format. gluScaleImage writes its
// result with GL's pack modes in the format asked, in any non-packed type.
#include <GL/glu.h>

#include <algorithm>
#include <cstring>

#include "context.hpp"
#include "pixel_unpack.hpp"
#include "vc/glu/mipmap.hpp"

namespace {

using vc::capi::Context;
using vc::capi::PixelStore;

// GL's pixel-store modes of the current context (GL's defaults without one).
PixelStore store(bool unpack) {
  const Context* c = vc::capi::current();
  return c ? (unpack ? c->client.unpack : c->client.pack) : PixelStore{};
}

// GLU's error for a format and type (0 when they are a colour format and type GL unpacks).
GLint check_format_type(GLenum format, GLenum type) {
  const GLenum e = vc::capi::check_colour_format_type(format, type);
  if (e == GL_INVALID_ENUM) return GLU_INVALID_ENUM;
  if (e == GL_INVALID_OPERATION) return GLU_INVALID_OPERATION;
  return 0;
}

vc::Image<vc::u8> unpack_image(const void* data, GLsizei w, GLsizei h, GLenum format, GLenum type) {
  const std::vector<std::uint8_t> rgba =
      vc::capi::unpack_rgba8(store(true), data, w, h, format, type);
  vc::Image<vc::u8> im(w, h, 4);
  for (GLsizei y = 0; y < h; ++y)
    std::memcpy(im.row(y), rgba.data() + std::size_t(y) * std::size_t(w) * 4, std::size_t(w) * 4);
  return im;
}

// glTexImage of one level from a tight RGBA8 image, the program's unpack modes set aside.
void upload(GLenum target, GLint level, GLint internal_format, const vc::Image<vc::u8>& im,
            bool one_d) {
  Context* c = vc::capi::current();
  if (!c) return;
  const PixelStore saved = c->client.unpack;
  c->client.unpack = PixelStore{};
  c->client.unpack.alignment = 1;
  std::vector<vc::u8> tight(std::size_t(im.width() * im.height() * 4));
  for (vc::Index y = 0; y < im.height(); ++y)
    std::memcpy(tight.data() + std::size_t(y * im.width() * 4), im.row(y),
                std::size_t(im.width() * 4));
  if (one_d)
    glTexImage1D(target, level, internal_format, GLsizei(im.width()), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 tight.data());
  else
    glTexImage2D(target, level, internal_format, GLsizei(im.width()), GLsizei(im.height()), 0,
                 GL_RGBA, GL_UNSIGNED_BYTE, tight.data());
  c->client.unpack = saved;
}

// gluScaleImage's filter, as SGI's and Mesa's libGLU compute it: components as 16 bits (a byte
// b as b · 257), each output pixel the box average of the input area it covers — one input
// pixel wide where the image grows, the area wrapping round the image's edges — rounded as
// (sum + 0.5) / area and truncated; exactly half the size in both directions is the rounded
// 2×2 average. Coordinates in single precision, as there.
std::vector<std::uint16_t> scale_u16(const std::vector<std::uint16_t>& in, int win, int hin,
                                     int wout, int hout) {
  constexpr int c = 4;
  std::vector<std::uint16_t> out(std::size_t(wout) * std::size_t(hout) * c);
  auto at = [&](int x, int y, int k) {
    return in[(std::size_t(y) * std::size_t(win) + std::size_t(x)) * c + std::size_t(k)];
  };
  if (win == wout * 2 && hin == hout * 2) {
    for (int y = 0; y < hout; ++y)
      for (int x = 0; x < wout; ++x)
        for (int k = 0; k < c; ++k)
          out[(std::size_t(y) * std::size_t(wout) + std::size_t(x)) * c + std::size_t(k)] =
              std::uint16_t((unsigned(at(2 * x, 2 * y, k)) + at(2 * x + 1, 2 * y, k) +
                             at(2 * x, 2 * y + 1, k) + at(2 * x + 1, 2 * y + 1, k) + 2) /
                            4);
    return out;
  }
  const float convy = float(hin) / float(hout), convx = float(win) / float(wout);
  const float halfx = convx / 2, halfy = convy / 2;
  for (int i = 0; i < hout; ++i) {
    const float yc = float(convy * (i + 0.5));
    const float highy = hin > hout ? yc + halfy : float(yc + 0.5);
    const float lowy = hin > hout ? yc - halfy : float(yc - 0.5);
    for (int j = 0; j < wout; ++j) {
      const float xc = float(convx * (j + 0.5));
      const float highx = win > wout ? xc + halfx : float(xc + 0.5);
      const float lowx = win > wout ? xc - halfx : float(xc - 0.5);
      float totals[c] = {0, 0, 0, 0}, area = 0;
      float y = lowy;
      int yint = int(std::floor(y));
      while (y < highy) {
        const int yindex = (yint + hin) % hin;
        const float ypercent = highy < float(yint + 1) ? highy - y : float(yint + 1) - y;
        float x = lowx;
        int xint = int(std::floor(x));
        while (x < highx) {
          const int xindex = (xint + win) % win;
          const float xpercent = highx < float(xint + 1) ? highx - x : float(xint + 1) - x;
          const float percent = xpercent * ypercent;
          area += percent;
          for (int k = 0; k < c; ++k) totals[k] += float(at(xindex, yindex, k)) * percent;
          ++xint;
          x = float(xint);
        }
        ++yint;
        y = float(yint);
      }
      for (int k = 0; k < c; ++k)
        out[(std::size_t(i) * std::size_t(wout) + std::size_t(j)) * c + std::size_t(k)] =
            std::uint16_t((totals[k] + 0.5f) / area);
    }
  }
  return out;
}

bool power_of_two(GLsizei n) {
  return n > 0 && (n & (n - 1)) == 0;
}

// The chain from an image (rescaled to GLU's power of two unless `exact`), levels
// user_level + k for k = 0 .. uploaded when in [base, max].
GLint build(GLenum target, GLint internal_format, GLsizei w, GLsizei h, GLenum format, GLenum type,
            const void* data, bool one_d, bool exact, GLint user_level, GLint base, GLint max) {
  if (w < 1 || h < 1) return GLU_INVALID_VALUE;
  if (const GLint e = check_format_type(format, type)) return e;
  if (format == GL_DEPTH_COMPONENT || format == GL_STENCIL_INDEX) return GLU_INVALID_ENUM;
  if (!data) return GLU_INVALID_VALUE;
  if (exact && (!power_of_two(w) || !power_of_two(h))) return GLU_INVALID_VALUE;
  if (exact && (user_level < 0 || base < user_level || max < base)) return GLU_INVALID_VALUE;
  try {
    const std::vector<vc::Image<vc::u8>> levels =
        vc::glu::build_2d_mipmap_levels(unpack_image(data, w, h, format, type).cview());
    for (std::size_t k = 0; k < levels.size(); ++k) {
      const GLint level = user_level + GLint(k);
      if (level >= base && level <= max) upload(target, level, internal_format, levels[k], one_d);
    }
  } catch (const std::bad_alloc&) {
    return GLU_OUT_OF_MEMORY;
  } catch (const vc::Error&) {
    return GLU_INVALID_VALUE;
  }
  return 0;
}

constexpr GLint kAll = 1 << 30;

}  // namespace

extern "C" {

GLint GLAPIENTRY gluScaleImage(GLenum format, GLsizei w_in, GLsizei h_in, GLenum type_in,
                               const void* data_in, GLsizei w_out, GLsizei h_out, GLenum type_out,
                               GLvoid* data_out) {
  if (w_in < 0 || h_in < 0 || w_out < 0 || h_out < 0) return GLU_INVALID_VALUE;
  if (const GLint e = check_format_type(format, type_in)) return e;
  if (const GLint e = check_format_type(format, type_out)) return e;
  int idx[4];
  const int n = vc::capi::colour_components(format, idx);
  const int bytes = vc::capi::type_bytes(type_out);
  // The packed types (one value holding every component) are not written here.
  const bool plain = type_out == GL_UNSIGNED_BYTE || type_out == GL_BYTE ||
                     type_out == GL_UNSIGNED_SHORT || type_out == GL_SHORT ||
                     type_out == GL_UNSIGNED_INT || type_out == GL_INT || type_out == GL_FLOAT;
  if (n == 0 || bytes == 0 || !plain) return GLU_INVALID_ENUM;
  if (w_in == 0 || h_in == 0 || w_out == 0 || h_out == 0) return 0;
  if (!data_in || !data_out) return GLU_INVALID_VALUE;
  try {
    const std::vector<std::uint8_t> rgba =
        vc::capi::unpack_rgba8(store(true), data_in, w_in, h_in, format, type_in);
    std::vector<std::uint16_t> wide(rgba.size());
    for (std::size_t i = 0; i < rgba.size(); ++i) wide[i] = std::uint16_t(rgba[i] * 257);
    const std::vector<std::uint16_t> out = scale_u16(wide, w_in, h_in, w_out, h_out);
    const std::size_t group = std::size_t(n) * std::size_t(bytes);
    const vc::capi::PackLayout layout = vc::capi::pack_layout(store(false), data_out, w_out, group);
    unsigned char* const base = layout.base;
    const std::size_t row_bytes = layout.row_bytes;
    for (GLsizei y = 0; y < h_out; ++y)
      for (GLsizei x = 0; x < w_out; ++x)
        for (int k = 0; k < n; ++k) {
          unsigned char* dst =
              base + std::size_t(y) * row_bytes + std::size_t(x) * group + std::size_t(k * bytes);
          const std::uint16_t v =
              out[(std::size_t(y) * std::size_t(w_out) + std::size_t(x)) * 4 + std::size_t(idx[k])];
          // As libGLU writes its 16-bit values: bytes keep the high 8 bits, floats v / 65535.
          if (type_out == GL_UNSIGNED_BYTE)
            *dst = vc::u8(v >> 8);
          else if (type_out == GL_FLOAT)
            vc::capi::pack_component(dst, type_out, double(float(v) / 65535.0f), false);
          else
            vc::capi::pack_component(dst, type_out, v / 65535.0, true);
        }
  } catch (const std::bad_alloc&) {
    return GLU_OUT_OF_MEMORY;
  } catch (const vc::Error&) {
    return GLU_INVALID_VALUE;
  }
  return 0;
}

GLint GLAPIENTRY gluBuild1DMipmaps(GLenum target, GLint internal_format, GLsizei width,
                                   GLenum format, GLenum type, const void* data) {
  return build(target, internal_format, width, 1, format, type, data, true, false, 0, 0, kAll);
}

GLint GLAPIENTRY gluBuild1DMipmapLevels(GLenum target, GLint internal_format, GLsizei width,
                                        GLenum format, GLenum type, GLint level, GLint base,
                                        GLint max, const void* data) {
  return build(target, internal_format, width, 1, format, type, data, true, true, level, base, max);
}

GLint GLAPIENTRY gluBuild2DMipmaps(GLenum target, GLint internal_format, GLsizei width,
                                   GLsizei height, GLenum format, GLenum type, const void* data) {
  return build(target, internal_format, width, height, format, type, data, false, false, 0, 0,
               kAll);
}

GLint GLAPIENTRY gluBuild2DMipmapLevels(GLenum target, GLint internal_format, GLsizei width,
                                        GLsizei height, GLenum format, GLenum type, GLint level,
                                        GLint base, GLint max, const void* data) {
  return build(target, internal_format, width, height, format, type, data, false, true, level, base,
               max);
}

// 3D textures are GL 1.2's, which the C API does not draw: GLU's error for a GL that lacks them.
GLint GLAPIENTRY gluBuild3DMipmaps(GLenum, GLint, GLsizei, GLsizei, GLsizei, GLenum, GLenum,
                                   const void*) {
  return GLU_INCOMPATIBLE_GL_VERSION;
}
GLint GLAPIENTRY gluBuild3DMipmapLevels(GLenum, GLint, GLsizei, GLsizei, GLsizei, GLenum, GLenum,
                                        GLint, GLint, GLint, const void*) {
  return GLU_INCOMPATIBLE_GL_VERSION;
}

}  // extern "C"
