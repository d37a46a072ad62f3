#include "vc/pipeline/texture.hpp"

#include <cstring>
#include <string>

namespace vc::pipeline {
namespace {
bool is_float(TextureFormat f) {
  return f == TextureFormat::R32F || f == TextureFormat::RGBA32F;
}
}  // namespace

void Texture2D::allocate_level(Level& l, Index w, Index h) {
  l.width = w;
  l.height = h;
  const std::size_t n = std::size_t(w * h * texture_channels(format_));
  if (is_float(format_))
    l.f32.assign(n, 0.f);
  else
    l.bytes.assign(n, 0);
}

Texture2D::Texture2D(TextureFormat format, Index width, Index height) : format_(format) {
  constexpr const char* op = "Texture2D";
  check_arg(width >= 1 && width <= kMaxTextureSide, op, "width",
            "must be in 1.." + std::to_string(kMaxTextureSide));
  check_arg(height >= 1 && height <= kMaxTextureSide, op, "height",
            "must be in 1.." + std::to_string(kMaxTextureSide));
  checked_image_bytes(op, "size", width, height, texture_channels(format),
                      std::size_t(texture_texel_bytes(format) / texture_channels(format)),
                      kMaxTextureBytes);
  levels_.resize(1);
  allocate_level(levels_[0], width, height);
}

Texture2D Texture2D::from_image(ImageView<const u8> image) {
  const int c = image.channels();
  check_arg(!image.empty(), "Texture2D::from_image", "image", "is empty");
  check_arg(c >= 1 && c <= 4, "Texture2D::from_image", "image", "needs 1 to 4 channels");
  const TextureFormat f = c == 1   ? TextureFormat::R8
                          : c == 2 ? TextureFormat::RG8
                                   : TextureFormat::RGBA8;
  Texture2D t(f, image.width(), image.height());
  const int tc = texture_channels(f);
  u8* dst = t.levels_[0].bytes.data();
  for (Index y = 0; y < image.height(); ++y) {
    const u8* s = image.row(y);
    for (Index x = 0; x < image.width(); ++x) {
      u8* d = dst + (y * image.width() + x) * tc;
      for (int k = 0; k < c; ++k) d[k] = s[x * c + k];
      if (c == 3) d[3] = 255;
    }
  }
  return t;
}

Texture2D Texture2D::from_image(ImageView<const f32> image) {
  const int c = image.channels();
  check_arg(!image.empty(), "Texture2D::from_image", "image", "is empty");
  check_arg(c == 1 || c == 4, "Texture2D::from_image", "image", "f32 needs 1 or 4 channels");
  Texture2D t(c == 1 ? TextureFormat::R32F : TextureFormat::RGBA32F, image.width(), image.height());
  for (Index y = 0; y < image.height(); ++y)
    std::memcpy(t.levels_[0].f32.data() + y * image.width() * c, image.row(y),
                std::size_t(image.width() * c) * sizeof(float));
  return t;
}

void Texture2D::set_level(int level, const void* texels, std::size_t bytes) {
  constexpr const char* op = "Texture2D::set_level";
  check_arg(!levels_.empty(), op, "texture", "is empty");
  const Index w0 = levels_[0].width, h0 = levels_[0].height;
  check_arg(level >= 0 && (w0 >> level > 0 || h0 >> level > 0) && level < 31, op, "level",
            "beyond the 1×1 level");
  while (int(levels_.size()) <= level) {
    const int l = int(levels_.size());
    levels_.emplace_back();
    allocate_level(levels_.back(), std::max<Index>(1, w0 >> l), std::max<Index>(1, h0 >> l));
  }
  Level& l = levels_[std::size_t(level)];
  const std::size_t need =
      std::size_t(l.width * l.height) * std::size_t(texture_texel_bytes(format_));
  check_arg(texels != nullptr && bytes == need, op, "texels",
            "must hold exactly " + std::to_string(need) + " bytes for this level");
  if (is_float(format_))
    std::memcpy(l.f32.data(), texels, bytes);
  else
    std::memcpy(l.bytes.data(), texels, bytes);
}

void Texture2D::generate_mipmaps() {
  check_arg(!levels_.empty(), "Texture2D::generate_mipmaps", "texture", "is empty");
  levels_.resize(1);
  const int c = texture_channels(format_);
  while (levels_.back().width > 1 || levels_.back().height > 1) {
    const int src_level = int(levels_.size()) - 1;
    const Index sw = levels_.back().width, sh = levels_.back().height;
    Level next;
    allocate_level(next, std::max<Index>(1, sw / 2), std::max<Index>(1, sh / 2));
    for (Index y = 0; y < next.height; ++y)
      for (Index x = 0; x < next.width; ++x) {
        // Source footprint: 2×2 texels, or 1 along a side that is already 1.
        const Index x0 = std::min(2 * x, sw - 1), x1 = std::min(2 * x + 1, sw - 1);
        const Index y0 = std::min(2 * y, sh - 1), y1 = std::min(2 * y + 1, sh - 1);
        const math::Vec4 s = fetch(src_level, x0, y0) + fetch(src_level, x1, y0) +
                             fetch(src_level, x0, y1) + fetch(src_level, x1, y1);
        const math::Vec4 avg = s * 0.25f;
        const std::size_t i = std::size_t((y * next.width + x) * c);
        for (int k = 0; k < c; ++k) {
          if (is_float(format_))
            next.f32[i + k] = avg[k];
          else
            next.bytes[i + k] = u8(avg[k] * 255.f + 0.5f);
        }
      }
    levels_.push_back(std::move(next));
  }
}

}  // namespace vc::pipeline
