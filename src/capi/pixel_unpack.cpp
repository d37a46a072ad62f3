// GL 1.x §3.6.4 unpacking (pixel_unpack.hpp).
#include "pixel_unpack.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace vc::capi {

namespace {

// A packed type (GL 1.2, table 3.8): its element size, and the bits of its components in
// the order the format lists them. Non-REV types hold the first component in the most
// significant bits, REV types in the least.
struct Packed {
  int bytes = 0;
  int count = 0;
  int bits[4] = {};
  bool rev = false;
};

Packed packed_of(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE_3_3_2:
      return {1, 3, {3, 3, 2}, false};
    case GL_UNSIGNED_BYTE_2_3_3_REV:
      return {1, 3, {3, 3, 2}, true};
    case GL_UNSIGNED_SHORT_5_6_5:
      return {2, 3, {5, 6, 5}, false};
    case GL_UNSIGNED_SHORT_5_6_5_REV:
      return {2, 3, {5, 6, 5}, true};
    case GL_UNSIGNED_SHORT_4_4_4_4:
      return {2, 4, {4, 4, 4, 4}, false};
    case GL_UNSIGNED_SHORT_4_4_4_4_REV:
      return {2, 4, {4, 4, 4, 4}, true};
    case GL_UNSIGNED_SHORT_5_5_5_1:
      return {2, 4, {5, 5, 5, 1}, false};
    case GL_UNSIGNED_SHORT_1_5_5_5_REV:
      return {2, 4, {5, 5, 5, 1}, true};
    case GL_UNSIGNED_INT_8_8_8_8:
      return {4, 4, {8, 8, 8, 8}, false};
    case GL_UNSIGNED_INT_8_8_8_8_REV:
      return {4, 4, {8, 8, 8, 8}, true};
    case GL_UNSIGNED_INT_10_10_10_2:
      return {4, 4, {10, 10, 10, 2}, false};
    case GL_UNSIGNED_INT_2_10_10_10_REV:
      return {4, 4, {10, 10, 10, 2}, true};
    default:
      return {};
  }
}

int plain_type_bytes(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
    case GL_BYTE:
      return 1;
    case GL_UNSIGNED_SHORT:
    case GL_SHORT:
      return 2;
    case GL_UNSIGNED_INT:
    case GL_INT:
    case GL_FLOAT:
      return 4;
    default:
      return 0;
  }
}

// One element of `bytes` bytes at p, byte-swapped when asked, as an unsigned integer.
std::uint32_t load(const unsigned char* p, int bytes, bool swap) {
  unsigned char b[4] = {};
  for (int k = 0; k < bytes; ++k) b[k] = p[swap ? bytes - 1 - k : k];
  if (bytes == 1) return b[0];
  if (bytes == 2) {
    std::uint16_t v;
    std::memcpy(&v, b, 2);
    return v;
  }
  std::uint32_t v;
  std::memcpy(&v, b, 4);
  return v;
}

// An element of a plain type as GL's normalised value (§2.1.2, table 2.9; signed values as
// c / (2^(n-1) - 1), which Mesa uses for textures), before clamping.
double normalised(std::uint32_t raw, GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
      return raw / 255.0;
    case GL_BYTE:
      return std::max(-1.0, double(std::int8_t(raw)) / 127.0);
    case GL_UNSIGNED_SHORT:
      return raw / 65535.0;
    case GL_SHORT:
      return std::max(-1.0, double(std::int16_t(raw)) / 32767.0);
    case GL_UNSIGNED_INT:
      return raw / 4294967295.0;
    case GL_INT:
      return std::max(-1.0, double(std::int32_t(raw)) / 2147483647.0);
    default: {  // GL_FLOAT
      float f;
      std::memcpy(&f, &raw, 4);
      return double(f);
    }
  }
}

std::uint8_t to_unorm8(double v) {
  if (!(v > 0.0)) return 0;  // NaN too
  if (v >= 1.0) return 255;
  return std::uint8_t(std::nearbyint(v * 255.0));
}

}  // namespace

// The RGBA channel each of a colour format's components goes to; 0 for a format that is not
// a colour format. Luminance goes to R (and is copied to G and B afterwards).
int colour_components(GLenum format, int (&idx)[4]) {
  switch (format) {
    case GL_RGBA:
      idx[0] = 0, idx[1] = 1, idx[2] = 2, idx[3] = 3;
      return 4;
    case GL_BGRA:
      idx[0] = 2, idx[1] = 1, idx[2] = 0, idx[3] = 3;
      return 4;
    case GL_RGB:
      idx[0] = 0, idx[1] = 1, idx[2] = 2;
      return 3;
    case GL_BGR:
      idx[0] = 2, idx[1] = 1, idx[2] = 0;
      return 3;
    case GL_RED:
    case GL_LUMINANCE:
      idx[0] = 0;
      return 1;
    case GL_GREEN:
      idx[0] = 1;
      return 1;
    case GL_BLUE:
      idx[0] = 2;
      return 1;
    case GL_ALPHA:
      idx[0] = 3;
      return 1;
    case GL_LUMINANCE_ALPHA:
      idx[0] = 0, idx[1] = 3;
      return 2;
    default:
      return 0;
  }
}

GLenum check_colour_format_type(GLenum format, GLenum type) {
  int idx[4];
  const int n = colour_components(format, idx);
  const Packed pk = packed_of(type);
  if (n == 0 || (pk.bytes == 0 && plain_type_bytes(type) == 0)) return GL_INVALID_ENUM;
  if (pk.bytes != 0) {
    // 3-component packed types take RGB only, 4-component ones RGBA or BGRA (GL 1.2).
    if (pk.count == 3 && format != GL_RGB) return GL_INVALID_OPERATION;
    if (pk.count == 4 && format != GL_RGBA && format != GL_BGRA) return GL_INVALID_OPERATION;
  }
  return GL_NO_ERROR;
}

std::vector<std::uint8_t> unpack_rgba8(const PixelStore& store, const void* pixels, GLsizei width,
                                       GLsizei height, GLenum format, GLenum type) {
  int idx[4];
  const int n = colour_components(format, idx);
  const Packed pk = packed_of(type);
  const int elem = pk.bytes != 0 ? pk.bytes : plain_type_bytes(type);
  const int per_group = pk.bytes != 0 ? 1 : n;
  const std::size_t group = std::size_t(per_group) * std::size_t(elem);
  const std::size_t row_pixels = std::size_t(store.row_length > 0 ? store.row_length : width);
  const std::size_t a = std::size_t(store.alignment);
  // §3.6.4: rows start at multiples of the alignment (elements of at least that size are
  // aligned by themselves).
  const std::size_t row_bytes =
      std::size_t(elem) >= a ? row_pixels * group : (row_pixels * group + a - 1) / a * a;
  const auto* base = static_cast<const unsigned char*>(pixels) +
                     std::size_t(store.skip_rows) * row_bytes +
                     std::size_t(store.skip_pixels) * group;
  const bool swap = store.swap_bytes && elem > 1;
  std::vector<std::uint8_t> out(std::size_t(width) * std::size_t(height) * 4);
  for (GLsizei j = 0; j < height; ++j) {
    const unsigned char* row = base + std::size_t(j) * row_bytes;
    for (GLsizei i = 0; i < width; ++i) {
      const unsigned char* src = row + std::size_t(i) * group;
      double rgba[4] = {0.0, 0.0, 0.0, 1.0};
      if (pk.bytes != 0) {
        const std::uint32_t v = load(src, elem, swap);
        int used = 0;
        const int total = elem * 8;
        for (int k = 0; k < pk.count; ++k) {
          const int b = pk.bits[k];
          const int shift = pk.rev ? used : total - used - b;
          used += b;
          const std::uint32_t mask = (1u << b) - 1u;
          rgba[idx[k]] = double((v >> shift) & mask) / double(mask);
        }
      } else {
        for (int k = 0; k < n; ++k)
          rgba[idx[k]] = normalised(load(src + k * elem, elem, swap), type);
        if (format == GL_LUMINANCE || format == GL_LUMINANCE_ALPHA) rgba[1] = rgba[2] = rgba[0];
      }
      std::uint8_t* d = &out[(std::size_t(j) * std::size_t(width) + std::size_t(i)) * 4];
      if (type == GL_UNSIGNED_BYTE && pk.bytes == 0) {
        // Bytes stay bytes exactly.
        for (int c = 0; c < 4; ++c) d[c] = to_unorm8(rgba[c]);
        for (int k = 0; k < n; ++k) d[idx[k]] = src[k];
        if (format == GL_LUMINANCE || format == GL_LUMINANCE_ALPHA) d[1] = d[2] = d[0];
      } else {
        for (int c = 0; c < 4; ++c) d[c] = to_unorm8(rgba[c]);
      }
    }
  }
  return out;
}

// Writes value v (a normalised colour or depth in [0, 1], or a stencil value) as `type`.
void pack_component(unsigned char* dst, GLenum type, double v, bool normalised) {
  auto unorm = [&](double max) {
    return normalised ? std::nearbyint(std::clamp(v, 0.0, 1.0) * max) : v;
  };
  auto snorm = [&](double max) {
    return normalised ? std::nearbyint((std::clamp(v, 0.0, 1.0) * (2.0 * max + 1.0) - 1.0) / 2.0)
                      : v;
  };
  switch (type) {
    case GL_UNSIGNED_BYTE: {
      const GLubyte x = GLubyte(unorm(255.0));
      std::memcpy(dst, &x, 1);
      break;
    }
    case GL_BYTE: {
      const GLbyte x = GLbyte(snorm(127.0));
      std::memcpy(dst, &x, 1);
      break;
    }
    case GL_UNSIGNED_SHORT: {
      const GLushort x = GLushort(unorm(65535.0));
      std::memcpy(dst, &x, 2);
      break;
    }
    case GL_SHORT: {
      const GLshort x = GLshort(snorm(32767.0));
      std::memcpy(dst, &x, 2);
      break;
    }
    case GL_UNSIGNED_INT: {
      const GLuint x = GLuint(unorm(4294967295.0));
      std::memcpy(dst, &x, 4);
      break;
    }
    case GL_INT: {
      const GLint x = GLint(snorm(2147483647.0));
      std::memcpy(dst, &x, 4);
      break;
    }
    default: {  // GL_FLOAT
      const GLfloat x = GLfloat(v);
      std::memcpy(dst, &x, 4);
      break;
    }
  }
}

PackLayout pack_layout(const PixelStore& ps, void* pixels, GLsizei width, std::size_t group) {
  const std::size_t row_pixels = std::size_t(ps.row_length > 0 ? ps.row_length : width);
  const std::size_t a = std::size_t(ps.alignment);
  const std::size_t row_bytes = (row_pixels * group + a - 1) / a * a;
  return {static_cast<unsigned char*>(pixels) + std::size_t(ps.skip_rows) * row_bytes +
              std::size_t(ps.skip_pixels) * group,
          row_bytes};
}

}  // namespace vc::capi
