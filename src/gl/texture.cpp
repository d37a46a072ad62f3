// Texture objects (include/vc/gl/texture.hpp) and the Context calls that make, fill and
// parameterise them (glGenTextures ... glTexParameter, glTexEnv, glTexGen).
#include "vc/gl/texture.hpp"

#include <algorithm>
#include <cmath>

#include "record.hpp"
#include "vc/core/error.hpp"
#include "vc/gl/context.hpp"
#include "vc/math/mat.hpp"

namespace vc::gl {

void store_texel(BaseFormat f, const u8* in, u8* out) {
  switch (f) {
    case BaseFormat::Alpha:
      out[0] = out[1] = out[2] = 0;
      out[3] = in[3];
      return;
    case BaseFormat::Luminance:
      out[0] = out[1] = out[2] = in[0];
      out[3] = 255;
      return;
    case BaseFormat::LuminanceAlpha:
      out[0] = out[1] = out[2] = in[0];
      out[3] = in[3];
      return;
    case BaseFormat::Intensity:
      out[0] = out[1] = out[2] = out[3] = in[0];
      return;
    case BaseFormat::RGB:
      out[0] = in[0], out[1] = in[1], out[2] = in[2];
      out[3] = 255;
      return;
    case BaseFormat::RGBA:
      out[0] = in[0], out[1] = in[1], out[2] = in[2], out[3] = in[3];
      return;
  }
}

void fetch_for_query(BaseFormat f, const u8* s, float* rgba) {
  constexpr float k = 1.f / 255.f;
  const bool grey =
      f == BaseFormat::Luminance || f == BaseFormat::LuminanceAlpha || f == BaseFormat::Intensity;
  rgba[0] = s[0] * k;
  rgba[1] = grey ? 0.f : s[1] * k;
  rgba[2] = grey ? 0.f : s[2] * k;
  rgba[3] = f == BaseFormat::Intensity ? 1.f : s[3] * k;
}

namespace {

bool is_mipmapped(MinFilter f) {
  return f != MinFilter::Nearest && f != MinFilter::Linear;
}

pipeline::Sampler sampler_of(const TexParams& p, TexTarget target) {
  using pipeline::Filter;
  using pipeline::MipmapMode;
  pipeline::Sampler s;
  s.wrap_s = p.wrap_s;
  // A 1D texture is one row sampled at its centre: t never leaves it.
  s.wrap_t = target == TexTarget::Tex1D ? pipeline::Wrap::ClampToEdge : p.wrap_t;
  s.mag_filter = p.mag_filter;
  switch (p.min_filter) {
    case MinFilter::Nearest:
      s.min_filter = Filter::Nearest, s.mipmap = MipmapMode::None;
      break;
    case MinFilter::Linear:
      s.min_filter = Filter::Linear, s.mipmap = MipmapMode::None;
      break;
    case MinFilter::NearestMipmapNearest:
      s.min_filter = Filter::Nearest, s.mipmap = MipmapMode::Nearest;
      break;
    case MinFilter::LinearMipmapNearest:
      s.min_filter = Filter::Linear, s.mipmap = MipmapMode::Nearest;
      break;
    case MinFilter::NearestMipmapLinear:
      s.min_filter = Filter::Nearest, s.mipmap = MipmapMode::Linear;
      break;
    case MinFilter::LinearMipmapLinear:
      s.min_filter = Filter::Linear, s.mipmap = MipmapMode::Linear;
      break;
  }
  s.border_colour = p.border;
  s.min_lod = p.min_lod;
  s.max_lod = p.max_lod;
  return s;
}

}  // namespace

const TextureObject::Sampled& TextureObject::sampled() const {
  if (sampled_valid_) return sampled_;
  sampled_valid_ = true;
  sampled_ = {};
  const TexParams& p = params;
  const TexImage* base = level(p.base_level);
  if (!base || p.base_level > p.max_level) return sampled_;
  // GL's completeness (§3.8.10): with a mipmap filter, every level from the base to
  // q = min(base + log2(largest side), max_level) halves the one before and has its format.
  int last = p.base_level;
  if (is_mipmapped(p.min_filter)) {
    const Index side = std::max(base->width, base->height);
    const int q = p.base_level + int(std::floor(std::log2(double(side))));
    last = std::min(q, p.max_level);
    for (int l = p.base_level + 1; l <= last; ++l) {
      const TexImage* im = level(l);
      const int k = l - p.base_level;
      if (!im || im->base != base->base || im->width != std::max<Index>(1, base->width >> k) ||
          im->height != std::max<Index>(1, base->height >> k))
        return sampled_;
    }
  }
  auto t = std::make_shared<pipeline::Texture2D>(pipeline::TextureFormat::RGBA8, base->width,
                                                 base->height);
  for (int l = p.base_level; l <= last; ++l) {
    const TexImage& im = *level(l);
    t->set_level(l - p.base_level, im.texels.data(), im.texels.size());
  }
  sampled_.texture = std::move(t);
  sampled_.sampler = sampler_of(p, target);
  sampled_.base = base->base;
  return sampled_;
}

// --- the Context calls ---

namespace {
constexpr unsigned kNoName = 0;

void check_rect(Index x, Index y, Index w, Index h, const TexImage& im, const char* op) {
  check_arg(w >= 0 && h >= 0 && x >= 0 && y >= 0 && x + w <= im.width && y + h <= im.height, op,
            "rectangle", "must lie inside the level's image");
}
}  // namespace

TextureObject& Context::bound_object(TexTarget target, const char* op) {
  check_outside_begin(op);
  return target == TexTarget::Tex1D ? *s_->bound_1d : *s_->bound_2d;
}

const TextureObject& Context::texture(TexTarget target) const {
  return target == TexTarget::Tex1D ? *s_->bound_1d : *s_->bound_2d;
}

unsigned Context::bound_texture(TexTarget target) const {
  return target == TexTarget::Tex1D ? s_->bound_1d_name : s_->bound_2d_name;
}

void Context::gen_textures(std::span<unsigned> names) {
  check_outside_begin("gl::gen_textures");
  unsigned next = 1;
  for (unsigned& n : names) {
    while (next != kNoName && s_->textures.count(next)) ++next;
    check_arg(next != kNoName, "gl::gen_textures", "names", "no unused texture names left");
    // Reserved: a name, not yet an object (glIsTexture is false until it is bound).
    s_->textures.emplace(next, nullptr);
    n = next++;
  }
}

void Context::delete_textures(std::span<const unsigned> names) {
  check_outside_begin("gl::delete_textures");
  flush();
  for (unsigned n : names) {
    if (n == kNoName) continue;
    if (s_->bound_1d_name == n) {
      s_->bound_1d = s_->default_1d;
      s_->bound_1d_name = 0;
    }
    if (s_->bound_2d_name == n) {
      s_->bound_2d = s_->default_2d;
      s_->bound_2d_name = 0;
    }
    s_->textures.erase(n);
  }
}

bool Context::is_texture(unsigned name) const {
  const auto it = s_->textures.find(name);
  return it != s_->textures.end() && it->second != nullptr;
}

const TextureObject* Context::texture_object(unsigned name) const {
  const auto it = s_->textures.find(name);
  return it == s_->textures.end() ? nullptr : it->second.get();
}

void Context::bind_texture(TexTarget target, unsigned name) {
  if (record([=](Context& ctx) { ctx.bind_texture(target, name); })) return;
  constexpr const char* op = "gl::bind_texture";
  check_outside_begin(op);
  std::shared_ptr<TextureObject> obj;
  if (name == kNoName) {
    obj = target == TexTarget::Tex1D ? s_->default_1d : s_->default_2d;
  } else {
    std::shared_ptr<TextureObject>& slot = s_->textures[name];
    if (!slot) slot = ContextState::make_texture(target);
    check_arg(slot->target == target, op, "name", "is a texture of the other target");
    obj = slot;
  }
  if (target == TexTarget::Tex1D) {
    s_->bound_1d = std::move(obj);
    s_->bound_1d_name = name;
  } else {
    s_->bound_2d = std::move(obj);
    s_->bound_2d_name = name;
  }
}

void Context::bind_texture(const pipeline::Texture2D& t, const pipeline::Sampler& s) {
  check_arg(!t.empty() && t.format() == pipeline::TextureFormat::RGBA8, "gl::bind_texture",
            "texture", "must be a non-empty RGBA8 texture");
  bind_texture(TexTarget::Tex2D, 0);
  constexpr int kGlRgba = 0x1908;  // GL_RGBA, the internal format the queries report
  for (int l = 0; l < t.levels() && l <= kMaxTextureLevel; ++l) {
    const std::size_t n = std::size_t(t.width(l)) * std::size_t(t.height(l)) * 4;
    tex_image(TexTarget::Tex2D, l, BaseFormat::RGBA, kGlRgba, t.width(l), t.height(l),
              {t.texels8(l), n});
  }
  for (int l = t.levels(); l <= kMaxTextureLevel; ++l)  // levels of an earlier image
    if (s_->default_2d->level(l))
      tex_image(TexTarget::Tex2D, l, BaseFormat::RGBA, kGlRgba, 0, 0, {});
  using pipeline::Filter;
  using pipeline::MipmapMode;
  const bool lin = s.min_filter == Filter::Linear;
  const MinFilter min =
      s.mipmap == MipmapMode::None ? (lin ? MinFilter::Linear : MinFilter::Nearest)
      : s.mipmap == MipmapMode::Nearest
          ? (lin ? MinFilter::LinearMipmapNearest : MinFilter::NearestMipmapNearest)
      : lin ? MinFilter::LinearMipmapLinear
            : MinFilter::NearestMipmapLinear;
  tex_wrap(TexTarget::Tex2D, s.wrap_s, s.wrap_t);
  tex_filter(TexTarget::Tex2D, min, s.mag_filter);
  tex_border_colour(TexTarget::Tex2D, s.border_colour);
  tex_lod(TexTarget::Tex2D, s.min_lod, s.max_lod);
}

TexImage& Context::level_image(TexTarget target, int level, const char* op) {
  TextureObject& t = bound_object(target, op);
  check_arg(level >= 0 && level <= kMaxTextureLevel, op, "level", "must be in [0, 14]");
  check_arg(level < int(t.levels.size()) && t.levels[std::size_t(level)].width > 0, op, "level",
            "has no image");
  return t.levels[std::size_t(level)];
}

void Context::tex_image(TexTarget target, int level, BaseFormat base, int internal_format,
                        Index width, Index height, std::span<const u8> rgba) {
  if (s_->list_name != 0 && s_->list_depth == 0) {
    std::vector<u8> data(rgba.begin(), rgba.end());
    if (record([=, data = std::move(data)](Context& ctx) {
          ctx.tex_image(target, level, base, internal_format, width, height, data);
        }))
      return;
  }
  constexpr const char* op = "gl::tex_image";
  TextureObject& t = bound_object(target, op);
  check_arg(level >= 0 && level <= kMaxTextureLevel, op, "level", "must be in [0, 14]");
  check_arg(width >= 0 && width <= pipeline::kMaxTextureSide && height >= 0 &&
                height <= pipeline::kMaxTextureSide && (width == 0) == (height == 0),
            op, "width/height", "must be in [1, 16384], or both 0");
  check_arg(target == TexTarget::Tex2D || height <= 1, op, "height", "must be 1 for 1D");
  const std::size_t n = std::size_t(width) * std::size_t(height);
  if (n * 4 > pipeline::kMaxTextureBytes)
    throw Error(ErrorCode::LimitExceeded, op, "width/height", "the image exceeds 1 GiB");
  check_arg(rgba.empty() || rgba.size() == n * 4, op, "rgba", "must hold width × height texels");
  flush();
  TexImage im;
  im.width = width;
  im.height = height;
  im.base = base;
  im.internal_format = internal_format;
  im.texels.assign(n * 4, 0);
  const u8 zero[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < n; ++i)
    store_texel(base, rgba.empty() ? zero : &rgba[i * 4], &im.texels[i * 4]);
  if (int(t.levels.size()) <= level) t.levels.resize(std::size_t(level) + 1);
  t.levels[std::size_t(level)] = std::move(im);
  t.changed();
}

void Context::tex_sub_image(TexTarget target, int level, Index x, Index y, Index width,
                            Index height, std::span<const u8> rgba) {
  if (s_->list_name != 0 && s_->list_depth == 0) {
    std::vector<u8> data(rgba.begin(), rgba.end());
    if (record([=, data = std::move(data)](Context& ctx) {
          ctx.tex_sub_image(target, level, x, y, width, height, data);
        }))
      return;
  }
  constexpr const char* op = "gl::tex_sub_image";
  TexImage& im = level_image(target, level, op);
  check_rect(x, y, width, height, im, op);
  check_arg(rgba.size() == std::size_t(width) * std::size_t(height) * 4, op, "rgba",
            "must hold width × height texels");
  flush();
  for (Index j = 0; j < height; ++j)
    for (Index i = 0; i < width; ++i)
      store_texel(im.base, &rgba[std::size_t(j * width + i) * 4],
                  &im.texels[std::size_t((y + j) * im.width + x + i) * 4]);
  bound_object(target, op).changed();
}

std::vector<u8> Context::read_colour_rect(Index x, Index y, Index width, Index height) {
  const pipeline::Framebuffer& fb = framebuffer();
  std::vector<u8> out(std::size_t(width) * std::size_t(height) * 4, 0);
  const bool rgba8 = fb.colour_format(0) == pipeline::ColourFormat::RGBA8;
  for (Index j = 0; j < height; ++j)
    for (Index i = 0; i < width; ++i) {
      const Index fx = x + i, fy = y + j;
      if (fx < 0 || fy < 0 || fx >= fb.width() || fy >= fb.height()) continue;
      const Index p = (fy * fb.width() + fx) * 4;
      u8* d = &out[std::size_t(j * width + i) * 4];
      for (int c = 0; c < 4; ++c)
        d[c] = rgba8 ? fb.colour8(0)[p + c] : pipeline::unorm8_from_float(fb.colour32(0)[p + c]);
    }
  return out;
}

void Context::copy_tex_image(TexTarget target, int level, BaseFormat base, int internal_format,
                             Index x, Index y, Index width, Index height) {
  if (record([=](Context& ctx) {
        ctx.copy_tex_image(target, level, base, internal_format, x, y, width, height);
      }))
    return;
  check_outside_begin("gl::copy_tex_image");
  check_arg(width >= 0 && height >= 0, "gl::copy_tex_image", "width/height", "must be >= 0");
  tex_image(target, level, base, internal_format, width, height,
            read_colour_rect(x, y, width, height));
}

void Context::copy_tex_sub_image(TexTarget target, int level, Index xoffset, Index yoffset, Index x,
                                 Index y, Index width, Index height) {
  if (record([=](Context& ctx) {
        ctx.copy_tex_sub_image(target, level, xoffset, yoffset, x, y, width, height);
      }))
    return;
  constexpr const char* op = "gl::copy_tex_sub_image";
  check_rect(xoffset, yoffset, width, height, level_image(target, level, op), op);
  tex_sub_image(target, level, xoffset, yoffset, width, height,
                read_colour_rect(x, y, width, height));
}

void Context::tex_wrap(TexTarget target, std::optional<pipeline::Wrap> s,
                       std::optional<pipeline::Wrap> t) {
  if (record([=](Context& ctx) { ctx.tex_wrap(target, s, t); })) return;
  TextureObject& o = bound_object(target, "gl::tex_wrap");
  o.params.wrap_s = s.value_or(o.params.wrap_s);
  o.params.wrap_t = t.value_or(o.params.wrap_t);
  o.changed();
}
void Context::tex_filter(TexTarget target, std::optional<MinFilter> min,
                         std::optional<pipeline::Filter> mag) {
  if (record([=](Context& ctx) { ctx.tex_filter(target, min, mag); })) return;
  TextureObject& o = bound_object(target, "gl::tex_filter");
  o.params.min_filter = min.value_or(o.params.min_filter);
  o.params.mag_filter = mag.value_or(o.params.mag_filter);
  o.changed();
}
void Context::tex_border_colour(TexTarget target, const math::Vec4& c) {
  if (record([=](Context& ctx) { ctx.tex_border_colour(target, c); })) return;
  TextureObject& o = bound_object(target, "gl::tex_border_colour");
  o.params.border = math::clamp(c, 0.f, 1.f);
  o.changed();
}
void Context::tex_lod(TexTarget target, std::optional<float> min_lod,
                      std::optional<float> max_lod) {
  if (record([=](Context& ctx) { ctx.tex_lod(target, min_lod, max_lod); })) return;
  constexpr const char* op = "gl::tex_lod";
  TextureObject& o = bound_object(target, op);
  check_arg(!std::isnan(min_lod.value_or(0.f)) && !std::isnan(max_lod.value_or(0.f)), op, "lod",
            "must not be NaN");
  o.params.min_lod = min_lod.value_or(o.params.min_lod);
  o.params.max_lod = max_lod.value_or(o.params.max_lod);
  o.changed();
}
void Context::tex_levels(TexTarget target, std::optional<int> base_level,
                         std::optional<int> max_level) {
  if (record([=](Context& ctx) { ctx.tex_levels(target, base_level, max_level); })) return;
  constexpr const char* op = "gl::tex_levels";
  TextureObject& o = bound_object(target, op);
  check_arg(base_level.value_or(0) >= 0 && max_level.value_or(0) >= 0, op, "levels",
            "must be >= 0");
  o.params.base_level = base_level.value_or(o.params.base_level);
  o.params.max_level = max_level.value_or(o.params.max_level);
  o.changed();
}
void Context::tex_priority(TexTarget target, float priority) {
  if (record([=](Context& ctx) { ctx.tex_priority(target, priority); })) return;
  bound_object(target, "gl::tex_priority").params.priority = std::clamp(priority, 0.f, 1.f);
}

void Context::tex_env(TexEnv mode) {
  if (record([=](Context& ctx) { ctx.tex_env(mode); })) return;
  s_->env = mode;
}
void Context::tex_env_colour(const math::Vec4& c) {
  if (record([=](Context& ctx) { ctx.tex_env_colour(c); })) return;
  s_->env_colour = math::clamp(c, 0.f, 1.f);
}

namespace {
void check_coord(int coord, const char* op) {
  check_arg(coord >= 0 && coord < 4, op, "coord", "must be in [0, 4) (s, t, r, q)");
}
}  // namespace

void Context::tex_gen_mode(int coord, TexGenMode mode) {
  if (record([=](Context& ctx) { ctx.tex_gen_mode(coord, mode); })) return;
  constexpr const char* op = "gl::tex_gen_mode";
  check_outside_begin(op);
  check_coord(coord, op);
  check_arg(mode != TexGenMode::SphereMap || coord < 2, op, "mode", "sphere map is for s and t");
  s_->tex_gen[std::size_t(coord)].mode = mode;
}
void Context::tex_gen_object_plane(int coord, const math::Vec4& plane) {
  if (record([=](Context& ctx) { ctx.tex_gen_object_plane(coord, plane); })) return;
  check_outside_begin("gl::tex_gen_object_plane");
  check_coord(coord, "gl::tex_gen_object_plane");
  s_->tex_gen[std::size_t(coord)].object_plane = plane;
}
void Context::tex_gen_eye_plane(int coord, const math::Vec4& plane) {
  if (record([=](Context& ctx) { ctx.tex_gen_eye_plane(coord, plane); })) return;
  check_outside_begin("gl::tex_gen_eye_plane");
  check_coord(coord, "gl::tex_gen_eye_plane");
  // p' = p M⁻¹ (§2.11.4), the plane as a row vector: (M⁻¹)ᵀ p. A singular modelview keeps 0.
  const Mat4& m = s_->modelview.top();
  s_->tex_gen[std::size_t(coord)].eye_plane =
      math::is_singular(m) ? math::Vec4(0.f) : math::transpose(math::inverse(m)) * plane;
}

}  // namespace vc::gl
