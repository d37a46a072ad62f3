// Texturing (GL 1.x §3.8): texture objects (glGenTextures, glBindTexture ...), 1D and 2D
// images (glTexImage, glTexSubImage, glCopyTexImage, glCopyTexSubImage), glTexParameter,
// glTexEnv, glTexGen and their queries, over vc::gl's texture objects. Images are unpacked as
// glPixelStore says (pixel_unpack.hpp). A border (border = 1) is stripped, as Mesa's gallium
// drivers do: the inner image is kept and GL_TEXTURE_BORDER reads 0. Every internal format
// keeps 8 bits per component.
#include <GL/gl.h>

#include <cmath>
#include <optional>

#include "context.hpp"
#include "int_colour.hpp"
#include "pixel_unpack.hpp"

using vc::capi::Context;
using vc::capi::gl_call;
using vc::capi::gl_call_outside_begin;
using vc::gl::BaseFormat;
using vc::gl::MinFilter;
using vc::gl::TexTarget;
using vc::math::Vec4;
using vc::pipeline::Filter;
using vc::pipeline::Wrap;

namespace {

bool to_target(GLenum e, TexTarget& out) {
  if (e == GL_TEXTURE_1D) return out = TexTarget::Tex1D, true;
  if (e == GL_TEXTURE_2D) return out = TexTarget::Tex2D, true;
  return false;
}

// GL 1.x's internal formats (table 3.16) and their base formats; the GL 1.3 generic
// compressed ones are stored uncompressed.
bool to_base_format(GLint f, BaseFormat& out) {
  switch (f) {
    case GL_ALPHA:
    case GL_ALPHA4:
    case GL_ALPHA8:
    case GL_ALPHA12:
    case GL_ALPHA16:
    case GL_COMPRESSED_ALPHA:
      return out = BaseFormat::Alpha, true;
    case 1:
    case GL_LUMINANCE:
    case GL_LUMINANCE4:
    case GL_LUMINANCE8:
    case GL_LUMINANCE12:
    case GL_LUMINANCE16:
    case GL_COMPRESSED_LUMINANCE:
      return out = BaseFormat::Luminance, true;
    case 2:
    case GL_LUMINANCE_ALPHA:
    case GL_LUMINANCE4_ALPHA4:
    case GL_LUMINANCE6_ALPHA2:
    case GL_LUMINANCE8_ALPHA8:
    case GL_LUMINANCE12_ALPHA4:
    case GL_LUMINANCE12_ALPHA12:
    case GL_LUMINANCE16_ALPHA16:
    case GL_COMPRESSED_LUMINANCE_ALPHA:
      return out = BaseFormat::LuminanceAlpha, true;
    case GL_INTENSITY:
    case GL_INTENSITY4:
    case GL_INTENSITY8:
    case GL_INTENSITY12:
    case GL_INTENSITY16:
    case GL_COMPRESSED_INTENSITY:
      return out = BaseFormat::Intensity, true;
    case 3:
    case GL_RGB:
    case GL_R3_G3_B2:
    case GL_RGB4:
    case GL_RGB5:
    case GL_RGB8:
    case GL_RGB10:
    case GL_RGB12:
    case GL_RGB16:
    case GL_COMPRESSED_RGB:
      return out = BaseFormat::RGB, true;
    case 4:
    case GL_RGBA:
    case GL_RGBA2:
    case GL_RGBA4:
    case GL_RGB5_A1:
    case GL_RGBA8:
    case GL_RGB10_A2:
    case GL_RGBA12:
    case GL_RGBA16:
    case GL_COMPRESSED_RGBA:
      return out = BaseFormat::RGBA, true;
    default:
      return false;
  }
}

constexpr GLint kMaxLevel = vc::gl::kMaxTextureLevel;
constexpr GLsizei kMaxSide = GLsizei(vc::pipeline::kMaxTextureSide);

// The checks glTexImage and glCopyTexImage share (GL 1.x §3.8.1); the error, or GL_NO_ERROR.
GLenum check_image(TexTarget target, GLint level, GLint internal_format, GLsizei width,
                   GLsizei height, GLint border, BaseFormat& base) {
  if (level < 0 || level > kMaxLevel) return GL_INVALID_VALUE;
  if (!to_base_format(internal_format, base)) return GL_INVALID_VALUE;
  if (border != 0 && border != 1) return GL_INVALID_VALUE;
  const GLsizei w = width - 2 * border, h = target == TexTarget::Tex1D ? 1 : height - 2 * border;
  if (width < 0 || w < 0 || w > kMaxSide || (target == TexTarget::Tex2D && (h < 0 || h > kMaxSide)))
    return GL_INVALID_VALUE;
  if (std::size_t(w) * std::size_t(h) * 4 > vc::pipeline::kMaxTextureBytes) return GL_OUT_OF_MEMORY;
  return GL_NO_ERROR;
}

// The unpacked image without its border: the unpack skips move past it.
std::vector<std::uint8_t> unpack_inner(const Context& c, const void* pixels, GLsizei width,
                                       GLsizei height, GLint border, bool one_d, GLenum format,
                                       GLenum type) {
  vc::capi::PixelStore store = c.client.unpack;
  const GLsizei w = width - 2 * border, h = one_d ? 1 : height - 2 * border;
  if (w == 0 || h == 0 || !pixels) return {};
  if (border) {
    if (store.row_length == 0) store.row_length = width;
    store.skip_pixels += border;
    if (!one_d) store.skip_rows += border;
  }
  return vc::capi::unpack_rgba8(store, pixels, w, h, format, type);
}

void tex_image(GLenum target_enum, GLint level, GLint internal_format, GLsizei width,
               GLsizei height, GLint border, GLenum format, GLenum type, const void* pixels,
               bool one_d) {
  gl_call_outside_begin([&](Context& c) {
    TexTarget target;
    if (!to_target(target_enum, target) || (target == TexTarget::Tex1D) != one_d)
      return c.set_error(GL_INVALID_ENUM);
    const GLenum fe = vc::capi::check_colour_format_type(format, type);
    if (fe == GL_INVALID_ENUM) return c.set_error(fe);
    BaseFormat base;
    if (const GLenum e =
            check_image(target, level, internal_format, width, one_d ? 1 : height, border, base))
      return c.set_error(e);
    if (fe != GL_NO_ERROR) return c.set_error(fe);
    const GLsizei w = width - 2 * border, h = one_d ? 1 : height - 2 * border;
    const auto rgba = unpack_inner(c, pixels, width, height, border, one_d, format, type);
    c.gl().tex_image(target, level, base, internal_format, w, w == 0 ? 0 : h, rgba);
  });
}

// The level an update writes, or GL's error for it.
GLenum check_sub_image(Context& c, TexTarget target, GLint level, GLint x, GLint y, GLsizei w,
                       GLsizei h) {
  if (level < 0 || level > kMaxLevel) return GL_INVALID_VALUE;
  const vc::gl::TexImage* im = c.gl().texture(target).level(level);
  if (!im) return GL_INVALID_OPERATION;
  if (w < 0 || h < 0 || x < 0 || y < 0 || vc::Index(x) + w > im->width ||
      vc::Index(y) + h > im->height)
    return GL_INVALID_VALUE;
  return GL_NO_ERROR;
}

void tex_sub_image(GLenum target_enum, GLint level, GLint x, GLint y, GLsizei w, GLsizei h,
                   GLenum format, GLenum type, const void* pixels, bool one_d) {
  gl_call_outside_begin([&](Context& c) {
    TexTarget target;
    if (!to_target(target_enum, target) || (target == TexTarget::Tex1D) != one_d)
      return c.set_error(GL_INVALID_ENUM);
    if (const GLenum e = vc::capi::check_colour_format_type(format, type)) return c.set_error(e);
    if (const GLenum e = check_sub_image(c, target, level, x, y, w, h)) return c.set_error(e);
    if (w == 0 || h == 0) return;
    if (!pixels) return c.set_error(GL_INVALID_VALUE);
    c.gl().tex_sub_image(target, level, x, y, w, h,
                         vc::capi::unpack_rgba8(c.client.unpack, pixels, w, h, format, type));
  });
}

void copy_tex_image(GLenum target_enum, GLint level, GLenum internal_format, GLint x, GLint y,
                    GLsizei width, GLsizei height, GLint border, bool one_d) {
  gl_call_outside_begin([&](Context& c) {
    TexTarget target;
    if (!to_target(target_enum, target) || (target == TexTarget::Tex1D) != one_d)
      return c.set_error(GL_INVALID_ENUM);
    BaseFormat base;
    if (const GLenum e = check_image(target, level, GLint(internal_format), width,
                                     one_d ? 1 : height, border, base))
      return c.set_error(e);
    // The border's pixels are read and dropped, as a stripped border is.
    const GLsizei w = width - 2 * border, h = one_d ? 1 : height - 2 * border;
    c.gl().copy_tex_image(target, level, base, GLint(internal_format), x + border,
                          one_d ? y : y + border, w, w == 0 ? 0 : h);
  });
}

void copy_tex_sub_image(GLenum target_enum, GLint level, GLint xoffset, GLint yoffset, GLint x,
                        GLint y, GLsizei w, GLsizei h, bool one_d) {
  gl_call_outside_begin([&](Context& c) {
    TexTarget target;
    if (!to_target(target_enum, target) || (target == TexTarget::Tex1D) != one_d)
      return c.set_error(GL_INVALID_ENUM);
    if (const GLenum e = check_sub_image(c, target, level, xoffset, yoffset, w, h))
      return c.set_error(e);
    if (w == 0 || h == 0) return;
    c.gl().copy_tex_sub_image(target, level, xoffset, yoffset, x, y, w, h);
  });
}

// --- glTexParameter ---

bool to_wrap(GLenum e, Wrap& out) {
  switch (e) {
    case GL_REPEAT:
      return out = Wrap::Repeat, true;
    case GL_CLAMP:
      return out = Wrap::Clamp, true;
    case GL_CLAMP_TO_EDGE:
      return out = Wrap::ClampToEdge, true;
    case GL_CLAMP_TO_BORDER:
      return out = Wrap::ClampToBorder, true;
    case 0x8370:  // GL_MIRRORED_REPEAT (GL 1.4; Mesa takes it in every version)
      return out = Wrap::MirroredRepeat, true;
    default:
      return false;
  }
}
GLenum wrap_enum(Wrap w) {
  constexpr GLenum kEnums[] = {GL_REPEAT, GL_CLAMP_TO_EDGE, 0x8370, GL_CLAMP_TO_BORDER, GL_CLAMP};
  return kEnums[int(w)];
}
bool to_min_filter(GLenum e, MinFilter& out) {
  if (e == GL_NEAREST || e == GL_LINEAR) return out = MinFilter(e - GL_NEAREST), true;
  if (e >= GL_NEAREST_MIPMAP_NEAREST && e <= GL_LINEAR_MIPMAP_LINEAR) {
    // GL orders them NEAREST_MIPMAP_NEAREST, LINEAR_MIPMAP_NEAREST, NEAREST_MIPMAP_LINEAR,
    // LINEAR_MIPMAP_LINEAR, as MinFilter does.
    out = MinFilter(2 + int(e - GL_NEAREST_MIPMAP_NEAREST));
    return true;
  }
  return false;
}
GLenum min_filter_enum(MinFilter f) {
  return int(f) < 2 ? GLenum(GL_NEAREST + int(f)) : GLenum(GL_NEAREST_MIPMAP_NEAREST + int(f) - 2);
}

// p: the parameter's values as doubles (4 for GL_TEXTURE_BORDER_COLOR); vector: the call was
// a v form (the border colour is only settable through those).
void tex_parameter(GLenum target_enum, GLenum pname, const double* p, bool vector) {
  gl_call_outside_begin([&](Context& c) {
    TexTarget t;
    if (!to_target(target_enum, t)) return c.set_error(GL_INVALID_ENUM);
    if (!p) return c.set_error(GL_INVALID_VALUE);
    vc::gl::Context& g = c.gl();
    const GLenum e = GLenum(GLint(p[0]));
    switch (pname) {
      case GL_TEXTURE_WRAP_S:
      case GL_TEXTURE_WRAP_T: {
        Wrap w;
        if (double(GLint(p[0])) != p[0] || !to_wrap(e, w)) return c.set_error(GL_INVALID_ENUM);
        if (pname == GL_TEXTURE_WRAP_S) return g.tex_wrap(t, w, std::nullopt);
        return g.tex_wrap(t, std::nullopt, w);
      }
      case GL_TEXTURE_MIN_FILTER: {
        MinFilter f;
        if (double(GLint(p[0])) != p[0] || !to_min_filter(e, f))
          return c.set_error(GL_INVALID_ENUM);
        return g.tex_filter(t, f, std::nullopt);
      }
      case GL_TEXTURE_MAG_FILTER:
        if (e != GL_NEAREST && e != GL_LINEAR) return c.set_error(GL_INVALID_ENUM);
        return g.tex_filter(t, std::nullopt, e == GL_NEAREST ? Filter::Nearest : Filter::Linear);
      case GL_TEXTURE_BORDER_COLOR:
        if (!vector) return c.set_error(GL_INVALID_ENUM);
        return g.tex_border_colour(t, Vec4(float(p[0]), float(p[1]), float(p[2]), float(p[3])));
      case GL_TEXTURE_PRIORITY:
        return g.tex_priority(t, float(p[0]));
      case GL_TEXTURE_MIN_LOD:
        return g.tex_lod(t, float(p[0]), std::nullopt);
      case GL_TEXTURE_MAX_LOD:
        return g.tex_lod(t, std::nullopt, float(p[0]));
      case GL_TEXTURE_BASE_LEVEL:
      case GL_TEXTURE_MAX_LEVEL: {
        if (!(p[0] >= 0.0)) return c.set_error(GL_INVALID_VALUE);
        const int v = int(std::min(p[0], 1e6));
        if (pname == GL_TEXTURE_BASE_LEVEL) return g.tex_levels(t, v, std::nullopt);
        return g.tex_levels(t, std::nullopt, v);
      }
      default:
        return c.set_error(GL_INVALID_ENUM);
    }
  });
}

// glGetTexParameter's values as doubles into out; the count, 0 after an error.
int get_tex_parameter(Context& c, GLenum target_enum, GLenum pname, double* out) {
  TexTarget t;
  if (!to_target(target_enum, t)) {
    c.set_error(GL_INVALID_ENUM);
    return 0;
  }
  const vc::gl::TexParams& p = c.gl().texture(t).params;
  switch (pname) {
    case GL_TEXTURE_WRAP_S:
      return out[0] = wrap_enum(p.wrap_s), 1;
    case GL_TEXTURE_WRAP_T:
      return out[0] = wrap_enum(p.wrap_t), 1;
    case GL_TEXTURE_MIN_FILTER:
      return out[0] = min_filter_enum(p.min_filter), 1;
    case GL_TEXTURE_MAG_FILTER:
      return out[0] = p.mag_filter == Filter::Nearest ? GL_NEAREST : GL_LINEAR, 1;
    case GL_TEXTURE_BORDER_COLOR:
      for (int k = 0; k < 4; ++k) out[k] = p.border[k];
      return 4;
    case GL_TEXTURE_PRIORITY:
      return out[0] = p.priority, 1;
    case GL_TEXTURE_RESIDENT:
      return out[0] = 1.0, 1;
    case GL_TEXTURE_MIN_LOD:
      return out[0] = p.min_lod, 1;
    case GL_TEXTURE_MAX_LOD:
      return out[0] = p.max_lod, 1;
    case GL_TEXTURE_BASE_LEVEL:
      return out[0] = p.base_level, 1;
    case GL_TEXTURE_MAX_LEVEL:
      return out[0] = p.max_level, 1;
    default:
      c.set_error(GL_INVALID_ENUM);
      return 0;
  }
}

// glGetTexLevelParameter (§6.1.3): a level without an image reads 0 everywhere (and its
// internal format 1, GL's initial value).
int get_level_parameter(Context& c, GLenum target_enum, GLint level, GLenum pname, double* out) {
  TexTarget t;
  if (!to_target(target_enum, t)) {
    c.set_error(GL_INVALID_ENUM);
    return 0;
  }
  if (level < 0 || level > kMaxLevel) {
    c.set_error(GL_INVALID_VALUE);
    return 0;
  }
  const vc::gl::TexImage* im = c.gl().texture(t).level(level);
  const bool colour = im && vc::gl::has_colour(im->base);
  const BaseFormat base = im ? im->base : BaseFormat::RGBA;
  const bool grey = base == BaseFormat::Luminance || base == BaseFormat::LuminanceAlpha;
  const bool rgb = base == BaseFormat::RGB || base == BaseFormat::RGBA;
  switch (pname) {
    case GL_TEXTURE_WIDTH:
      return out[0] = im ? double(im->width) : 0.0, 1;
    case GL_TEXTURE_HEIGHT:
      return out[0] = im ? double(im->height) : 0.0, 1;
    case GL_TEXTURE_BORDER:
      return out[0] = 0.0, 1;
    case GL_TEXTURE_INTERNAL_FORMAT:
      return out[0] = im ? double(im->internal_format) : 1.0, 1;
    case GL_TEXTURE_RED_SIZE:
    case GL_TEXTURE_GREEN_SIZE:
    case GL_TEXTURE_BLUE_SIZE:
      return out[0] = colour && rgb ? 8.0 : 0.0, 1;
    case GL_TEXTURE_ALPHA_SIZE:
      return out[0] = im && vc::gl::has_alpha(base) && base != BaseFormat::Intensity ? 8.0 : 0.0, 1;
    case GL_TEXTURE_LUMINANCE_SIZE:
      return out[0] = im && grey ? 8.0 : 0.0, 1;
    case GL_TEXTURE_INTENSITY_SIZE:
      return out[0] = im && base == BaseFormat::Intensity ? 8.0 : 0.0, 1;
    case GL_TEXTURE_COMPRESSED:
      return out[0] = 0.0, 1;
    default:
      c.set_error(GL_INVALID_ENUM);
      return 0;
  }
}

// --- glTexEnv ---

void tex_env(GLenum target, GLenum pname, const double* p, bool vector) {
  gl_call_outside_begin([&](Context& c) {
    if (target != GL_TEXTURE_ENV) return c.set_error(GL_INVALID_ENUM);
    if (!p) return c.set_error(GL_INVALID_VALUE);
    using vc::gl::TexEnv;
    switch (pname) {
      case GL_TEXTURE_ENV_MODE:
        switch (GLenum(GLint(p[0]))) {
          case GL_MODULATE:
            return c.gl().tex_env(TexEnv::Modulate);
          case GL_REPLACE:
            return c.gl().tex_env(TexEnv::Replace);
          case GL_DECAL:
            return c.gl().tex_env(TexEnv::Decal);
          case GL_BLEND:
            return c.gl().tex_env(TexEnv::Blend);
          case GL_ADD:
            return c.gl().tex_env(TexEnv::Add);
          default:
            return c.set_error(GL_INVALID_ENUM);
        }
      case GL_TEXTURE_ENV_COLOR:
        if (!vector) return c.set_error(GL_INVALID_ENUM);
        return c.gl().tex_env_colour(Vec4(float(p[0]), float(p[1]), float(p[2]), float(p[3])));
      default:
        return c.set_error(GL_INVALID_ENUM);
    }
  });
}

int get_tex_env(Context& c, GLenum target, GLenum pname, double* out) {
  if (target != GL_TEXTURE_ENV) {
    c.set_error(GL_INVALID_ENUM);
    return 0;
  }
  const vc::gl::ContextState& s = c.gl().state();
  switch (pname) {
    case GL_TEXTURE_ENV_MODE: {
      constexpr GLenum kEnums[] = {GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND, GL_ADD};
      return out[0] = kEnums[int(s.env)], 1;
    }
    case GL_TEXTURE_ENV_COLOR:
      for (int k = 0; k < 4; ++k) out[k] = s.env_colour[k];
      return 4;
    default:
      c.set_error(GL_INVALID_ENUM);
      return 0;
  }
}

// --- glTexGen ---

void tex_gen(GLenum coord, GLenum pname, const double* p, bool vector) {
  gl_call_outside_begin([&](Context& c) {
    if (coord < GL_S || coord > GL_Q) return c.set_error(GL_INVALID_ENUM);
    if (!p) return c.set_error(GL_INVALID_VALUE);
    const int i = int(coord - GL_S);
    using vc::gl::TexGenMode;
    switch (pname) {
      case GL_TEXTURE_GEN_MODE:
        switch (GLenum(GLint(p[0]))) {
          case GL_OBJECT_LINEAR:
            return c.gl().tex_gen_mode(i, TexGenMode::ObjectLinear);
          case GL_EYE_LINEAR:
            return c.gl().tex_gen_mode(i, TexGenMode::EyeLinear);
          case GL_SPHERE_MAP:
            if (i >= 2) return c.set_error(GL_INVALID_ENUM);
            return c.gl().tex_gen_mode(i, TexGenMode::SphereMap);
          default:
            return c.set_error(GL_INVALID_ENUM);
        }
      case GL_OBJECT_PLANE:
      case GL_EYE_PLANE: {
        if (!vector) return c.set_error(GL_INVALID_ENUM);
        const Vec4 plane{float(p[0]), float(p[1]), float(p[2]), float(p[3])};
        if (pname == GL_OBJECT_PLANE) return c.gl().tex_gen_object_plane(i, plane);
        return c.gl().tex_gen_eye_plane(i, plane);
      }
      default:
        return c.set_error(GL_INVALID_ENUM);
    }
  });
}

int get_tex_gen(Context& c, GLenum coord, GLenum pname, double* out) {
  if (coord < GL_S || coord > GL_Q) {
    c.set_error(GL_INVALID_ENUM);
    return 0;
  }
  const vc::gl::TexGen& g = c.gl().state().tex_gen[std::size_t(coord - GL_S)];
  switch (pname) {
    case GL_TEXTURE_GEN_MODE: {
      constexpr GLenum kEnums[] = {GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP};
      return out[0] = kEnums[int(g.mode)], 1;
    }
    case GL_OBJECT_PLANE:
      for (int k = 0; k < 4; ++k) out[k] = g.object_plane[k];
      return 4;
    case GL_EYE_PLANE:
      for (int k = 0; k < 4; ++k) out[k] = g.eye_plane[k];
      return 4;
    default:
      c.set_error(GL_INVALID_ENUM);
      return 0;
  }
}

// Runs a getter outside glBegin/glEnd and writes what it returned as T: enums and integers
// as they are, colours (is_colour) for integer queries mapped from [-1, 1] (GL 2.1 §6.1.2).
template <class T, class Get>
void get_as(T* out, bool is_colour, Get get) {
  gl_call_outside_begin([&](Context& c) {
    if (!out) return c.set_error(GL_INVALID_VALUE);
    double v[4];
    const int n = get(c, v);
    for (int k = 0; k < n; ++k) {
      if constexpr (std::is_integral_v<T>)
        out[k] = is_colour ? T(std::nearbyint(std::clamp(v[k], -1.0, 1.0) * 2147483647.0))
                           : T(std::nearbyint(std::clamp(v[k], -2147483648.0, 2147483647.0)));
      else
        out[k] = T(v[k]);
    }
  });
}

template <class T>
void fill(double* d, const T* v, int n) {
  for (int k = 0; k < n; ++k) d[k] = double(v[k]);
}

// An integer parameter vector of glTexParameteriv / glTexEnviv: a colour's four components
// converted as GL converts integer colours, any other parameter's one value as it is.
void int_params(double* d, const GLint* v, bool colour) {
  if (colour)
    for (int k = 0; k < 4; ++k) d[k] = vc::capi::int_colour(v[k]);
  else
    d[0] = double(v[0]);
}

}  // namespace

extern "C" {

// --- texture objects ---

void GLAPIENTRY glGenTextures(GLsizei n, GLuint* textures) {
  gl_call_outside_begin([&](Context& c) {
    if (n < 0) return c.set_error(GL_INVALID_VALUE);
    if (n == 0) return;
    if (!textures) return c.set_error(GL_INVALID_VALUE);
    std::vector<unsigned> names(std::size_t(n), 0u);
    c.gl().gen_textures(names);
    for (GLsizei i = 0; i < n; ++i) textures[i] = names[std::size_t(i)];
  });
}

void GLAPIENTRY glDeleteTextures(GLsizei n, const GLuint* textures) {
  gl_call_outside_begin([&](Context& c) {
    if (n < 0) return c.set_error(GL_INVALID_VALUE);
    if (n == 0 || !textures) return;
    c.gl().delete_textures({textures, std::size_t(n)});
  });
}

GLboolean GLAPIENTRY glIsTexture(GLuint texture) {
  GLboolean r = GL_FALSE;
  gl_call_outside_begin([&](Context& c) { r = c.gl().is_texture(texture) ? GL_TRUE : GL_FALSE; });
  return r;
}

void GLAPIENTRY glBindTexture(GLenum target, GLuint texture) {
  gl_call_outside_begin([&](Context& c) {
    TexTarget t;
    if (!to_target(target, t)) return c.set_error(GL_INVALID_ENUM);
    // A name that is already a texture of the other target (§3.8.12).
    if (const vc::gl::TextureObject* o = c.gl().texture_object(texture); o && o->target != t)
      return c.set_error(GL_INVALID_OPERATION);
    c.gl().bind_texture(t, texture);
  });
}

void GLAPIENTRY glPrioritizeTextures(GLsizei n, const GLuint* textures,
                                     const GLclampf* priorities) {
  gl_call_outside_begin([&](Context& c) {
    if (n < 0) return c.set_error(GL_INVALID_VALUE);
    if (n == 0 || !textures || !priorities) return;
    // Every texture is resident: priorities are kept for the queries only. Name 0 and names
    // that are no texture are skipped, as GL says.
    vc::gl::Context& g = c.gl();
    for (GLsizei i = 0; i < n; ++i) {
      const vc::gl::TextureObject* o = g.texture_object(textures[i]);
      if (!o || textures[i] == 0) continue;
      const TexTarget t = o->target;
      const unsigned was = g.bound_texture(t);
      g.bind_texture(t, textures[i]);
      g.tex_priority(t, priorities[i]);
      g.bind_texture(t, was);
    }
  });
}

GLboolean GLAPIENTRY glAreTexturesResident(GLsizei n, const GLuint* textures, GLboolean*) {
  GLboolean r = GL_TRUE;
  gl_call_outside_begin([&](Context& c) {
    if (n < 0) return c.set_error(GL_INVALID_VALUE);
    for (GLsizei i = 0; textures && i < n; ++i)
      if (textures[i] == 0 || !c.gl().is_texture(textures[i])) {
        r = GL_FALSE;
        return c.set_error(GL_INVALID_VALUE);
      }
    // All resident: GL leaves `residences` alone then.
  });
  return r;
}

// --- images ---

void GLAPIENTRY glTexImage1D(GLenum target, GLint level, GLint internalformat, GLsizei width,
                             GLint border, GLenum format, GLenum type, const void* pixels) {
  tex_image(target, level, internalformat, width, 1, border, format, type, pixels, true);
}
void GLAPIENTRY glTexImage2D(GLenum target, GLint level, GLint internalformat, GLsizei width,
                             GLsizei height, GLint border, GLenum format, GLenum type,
                             const void* pixels) {
  tex_image(target, level, internalformat, width, height, border, format, type, pixels, false);
}
void GLAPIENTRY glTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLsizei width,
                                GLenum format, GLenum type, const void* pixels) {
  tex_sub_image(target, level, xoffset, 0, width, 1, format, type, pixels, true);
}
void GLAPIENTRY glTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset,
                                GLsizei width, GLsizei height, GLenum format, GLenum type,
                                const void* pixels) {
  tex_sub_image(target, level, xoffset, yoffset, width, height, format, type, pixels, false);
}
void GLAPIENTRY glCopyTexImage1D(GLenum target, GLint level, GLenum internalformat, GLint x,
                                 GLint y, GLsizei width, GLint border) {
  copy_tex_image(target, level, internalformat, x, y, width, 1, border, true);
}
void GLAPIENTRY glCopyTexImage2D(GLenum target, GLint level, GLenum internalformat, GLint x,
                                 GLint y, GLsizei width, GLsizei height, GLint border) {
  copy_tex_image(target, level, internalformat, x, y, width, height, border, false);
}
void GLAPIENTRY glCopyTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLint x, GLint y,
                                    GLsizei width) {
  copy_tex_sub_image(target, level, xoffset, 0, x, y, width, 1, true);
}
void GLAPIENTRY glCopyTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset,
                                    GLint x, GLint y, GLsizei width, GLsizei height) {
  copy_tex_sub_image(target, level, xoffset, yoffset, x, y, width, height, false);
}

// --- parameters ---

void GLAPIENTRY glTexParameterf(GLenum target, GLenum pname, GLfloat param) {
  const double p[4] = {param, 0, 0, 0};
  tex_parameter(target, pname, p, false);
}
void GLAPIENTRY glTexParameteri(GLenum target, GLenum pname, GLint param) {
  const double p[4] = {double(param), 0, 0, 0};
  tex_parameter(target, pname, p, false);
}
void GLAPIENTRY glTexParameterfv(GLenum target, GLenum pname, const GLfloat* params) {
  double p[4] = {};
  if (params) fill(p, params, pname == GL_TEXTURE_BORDER_COLOR ? 4 : 1);
  tex_parameter(target, pname, params ? p : nullptr, true);
}
void GLAPIENTRY glTexParameteriv(GLenum target, GLenum pname, const GLint* params) {
  double p[4] = {};
  if (params) int_params(p, params, pname == GL_TEXTURE_BORDER_COLOR);
  tex_parameter(target, pname, params ? p : nullptr, true);
}
void GLAPIENTRY glGetTexParameterfv(GLenum target, GLenum pname, GLfloat* params) {
  get_as(params, false,
         [&](Context& c, double* v) { return get_tex_parameter(c, target, pname, v); });
}
void GLAPIENTRY glGetTexParameteriv(GLenum target, GLenum pname, GLint* params) {
  get_as(params, pname == GL_TEXTURE_BORDER_COLOR,
         [&](Context& c, double* v) { return get_tex_parameter(c, target, pname, v); });
}
void GLAPIENTRY glGetTexLevelParameterfv(GLenum target, GLint level, GLenum pname,
                                         GLfloat* params) {
  get_as(params, false,
         [&](Context& c, double* v) { return get_level_parameter(c, target, level, pname, v); });
}
void GLAPIENTRY glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint* params) {
  get_as(params, false,
         [&](Context& c, double* v) { return get_level_parameter(c, target, level, pname, v); });
}

// --- environment ---

void GLAPIENTRY glTexEnvf(GLenum target, GLenum pname, GLfloat param) {
  const double p[4] = {param, 0, 0, 0};
  tex_env(target, pname, p, false);
}
void GLAPIENTRY glTexEnvi(GLenum target, GLenum pname, GLint param) {
  const double p[4] = {double(param), 0, 0, 0};
  tex_env(target, pname, p, false);
}
void GLAPIENTRY glTexEnvfv(GLenum target, GLenum pname, const GLfloat* params) {
  double p[4] = {};
  if (params) fill(p, params, pname == GL_TEXTURE_ENV_COLOR ? 4 : 1);
  tex_env(target, pname, params ? p : nullptr, true);
}
void GLAPIENTRY glTexEnviv(GLenum target, GLenum pname, const GLint* params) {
  double p[4] = {};
  if (params) int_params(p, params, pname == GL_TEXTURE_ENV_COLOR);
  tex_env(target, pname, params ? p : nullptr, true);
}
void GLAPIENTRY glGetTexEnvfv(GLenum target, GLenum pname, GLfloat* params) {
  get_as(params, false, [&](Context& c, double* v) { return get_tex_env(c, target, pname, v); });
}
void GLAPIENTRY glGetTexEnviv(GLenum target, GLenum pname, GLint* params) {
  get_as(params, pname == GL_TEXTURE_ENV_COLOR,
         [&](Context& c, double* v) { return get_tex_env(c, target, pname, v); });
}

// --- coordinate generation ---

void GLAPIENTRY glTexGend(GLenum coord, GLenum pname, GLdouble param) {
  const double p[4] = {param, 0, 0, 0};
  tex_gen(coord, pname, p, false);
}
void GLAPIENTRY glTexGenf(GLenum coord, GLenum pname, GLfloat param) {
  const double p[4] = {param, 0, 0, 0};
  tex_gen(coord, pname, p, false);
}
void GLAPIENTRY glTexGeni(GLenum coord, GLenum pname, GLint param) {
  const double p[4] = {double(param), 0, 0, 0};
  tex_gen(coord, pname, p, false);
}
void GLAPIENTRY glTexGendv(GLenum coord, GLenum pname, const GLdouble* params) {
  double p[4] = {};
  if (params) fill(p, params, pname == GL_TEXTURE_GEN_MODE ? 1 : 4);
  tex_gen(coord, pname, params ? p : nullptr, true);
}
void GLAPIENTRY glTexGenfv(GLenum coord, GLenum pname, const GLfloat* params) {
  double p[4] = {};
  if (params) fill(p, params, pname == GL_TEXTURE_GEN_MODE ? 1 : 4);
  tex_gen(coord, pname, params ? p : nullptr, true);
}
void GLAPIENTRY glTexGeniv(GLenum coord, GLenum pname, const GLint* params) {
  double p[4] = {};
  if (params) fill(p, params, pname == GL_TEXTURE_GEN_MODE ? 1 : 4);
  tex_gen(coord, pname, params ? p : nullptr, true);
}
void GLAPIENTRY glGetTexGendv(GLenum coord, GLenum pname, GLdouble* params) {
  get_as(params, false, [&](Context& c, double* v) { return get_tex_gen(c, coord, pname, v); });
}
void GLAPIENTRY glGetTexGenfv(GLenum coord, GLenum pname, GLfloat* params) {
  get_as(params, false, [&](Context& c, double* v) { return get_tex_gen(c, coord, pname, v); });
}
void GLAPIENTRY glGetTexGeniv(GLenum coord, GLenum pname, GLint* params) {
  get_as(params, false, [&](Context& c, double* v) { return get_tex_gen(c, coord, pname, v); });
}

}  // extern "C"
