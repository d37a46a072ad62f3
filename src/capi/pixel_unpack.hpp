#pragma once
// Unpacking of pixel data a program gives GL (GL 1.x §3.6.3–3.6.4): glTexImage's and
// glTexSubImage's images read from client memory as glPixelStore's unpack modes say (row
// length, skipped rows and pixels, row alignment, byte swapping), every colour format and
// type of GL 1.2 (the packed ones too), converted to RGBA as GL's final expansion leaves them
// (missing G and B are 0, missing alpha 1, luminance copied into R, G and B), then to 8 bits
// per channel as Mesa stores 8-bit textures (rounded to nearest; signed types as c / (2^(n-1)
// - 1), clamped).

#include <GL/gl.h>

#include <cstdint>
#include <vector>

#include "context.hpp"

namespace vc::capi {

// GL_NO_ERROR when format and type are a colour format and type GL accepts for an image;
// GL_INVALID_ENUM for an unknown one, GL_INVALID_OPERATION for a packed type that does not
// fit the format.
GLenum check_colour_format_type(GLenum format, GLenum type);

// The RGBA channel (0..3) each of a colour format's components goes to, in `idx`; returns the
// number of components, 0 for a format that is not a colour format. Luminance goes to R.
int colour_components(GLenum format, int (&idx)[4]);

// The image as RGBA8, row 0 first (format and type checked before).
std::vector<std::uint8_t> unpack_rgba8(const PixelStore& store, const void* pixels, GLsizei width,
                                       GLsizei height, GLenum format, GLenum type);

// Writes value v (a normalised colour or depth in [0, 1], or a stencil value) as one component
// of `type` (a non-packed type): unsigned as v (2^n - 1) rounded, signed as GL's
// ((v (2^n - 1) - 1) / 2), floats as they are (glReadPixels, gluScaleImage).
void pack_component(unsigned char* dst, GLenum type, double v, bool normalised);

// Where an image written with glPixelStore's pack modes lies in client memory: its first
// group (after the skipped rows and pixels) and the bytes from one row to the next (the row
// length or width, in groups of `group` bytes, rounded up to the alignment).
struct PackLayout {
  unsigned char* base;
  std::size_t row_bytes;
};
PackLayout pack_layout(const PixelStore& ps, void* pixels, GLsizei width, std::size_t group);

}  // namespace vc::capi
