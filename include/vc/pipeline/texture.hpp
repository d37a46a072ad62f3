#pragma once
// Texture2D: a 2D texture with a mipmap chain, in one of five formats. Texel (x, y) of level
// L is stored row-major, tightly packed, row 0 first; (x, y) = (0, 0) is texture coordinate
// (0, 0), i.e. the first row of an Image is t = 0 (as glTexImage2D with the image's rows in
// memory order).
//
// Level L has size max(1, w >> L) × max(1, h >> L), as GL. A fetch returns RGBA floats the way
// GL expands formats: R -> (r, 0, 0, 1), RG -> (r, g, 0, 1); unorm8 values become c / 255.

#include <cstdint>
#include <vector>

#include "vc/core/image.hpp"
#include "vc/math/vec.hpp"

namespace vc::pipeline {

enum class TextureFormat { R8, RG8, RGBA8, R32F, RGBA32F };

// Channels and bytes per texel of a format.
constexpr int texture_channels(TextureFormat f) {
  return f == TextureFormat::R8 || f == TextureFormat::R32F ? 1 : f == TextureFormat::RG8 ? 2 : 4;
}
constexpr int texture_texel_bytes(TextureFormat f) {
  return texture_channels(f) * (f == TextureFormat::R32F || f == TextureFormat::RGBA32F ? 4 : 1);
}

// The largest texture side (as GL_MAX_TEXTURE_SIZE) and the largest level 0 in bytes.
inline constexpr Index kMaxTextureSide = 16384;
inline constexpr std::size_t kMaxTextureBytes = std::size_t(1) << 30;

class Texture2D {
 public:
  Texture2D() = default;
  // A texture of one level filled with zeros. Throws vc::Error (InvalidArgument) for a side
  // outside 1..kMaxTextureSide, LimitExceeded above kMaxTextureBytes.
  Texture2D(TextureFormat format, Index width, Index height);

  // From an image: u8 with 1, 2 or 4 channels (R8, RG8, RGBA8; 3 channels become RGBA8 with
  // alpha 255) or f32 with 1 or 4 channels (R32F, RGBA32F). Image row 0 becomes t = 0.
  static Texture2D from_image(ImageView<const u8> image);
  static Texture2D from_image(ImageView<const f32> image);

  // Replaces level `level` (0 <= level < levels after allocate_levels) with tightly packed
  // texels of this format; the level must have the size GL gives it.
  void set_level(int level, const void* texels, std::size_t bytes);
  // Builds levels 1.. by averaging 2×2 texels (a box filter, as glGenerateMipmap commonly
  // does) down to 1×1. An odd side drops its last row/column; a side of 1 averages 1×2.
  void generate_mipmaps();

  TextureFormat format() const { return format_; }
  int levels() const { return int(levels_.size()); }
  Index width(int level = 0) const { return levels_[std::size_t(level)].width; }
  Index height(int level = 0) const { return levels_[std::size_t(level)].height; }
  bool empty() const { return levels_.empty(); }
  // The texels of a level of an unorm8 format, rows of width(level) texels, tightly packed.
  const u8* texels8(int level) const { return levels_[std::size_t(level)].bytes.data(); }

  // Texel (x, y) of a level, 0 <= x < width(level), 0 <= y < height(level) (not checked:
  // the sampler wraps first).
  math::Vec4 fetch(int level, Index x, Index y) const {
    const Level& l = levels_[std::size_t(level)];
    const std::size_t i = std::size_t(y * l.width + x);
    switch (format_) {
      case TextureFormat::RGBA8: {
        const u8* p = l.bytes.data() + i * 4;
        return {p[0] * kInv255, p[1] * kInv255, p[2] * kInv255, p[3] * kInv255};
      }
      case TextureFormat::R8:
        return {l.bytes[i] * kInv255, 0.f, 0.f, 1.f};
      case TextureFormat::RG8: {
        const u8* p = l.bytes.data() + i * 2;
        return {p[0] * kInv255, p[1] * kInv255, 0.f, 1.f};
      }
      case TextureFormat::R32F:
        return {l.f32[i], 0.f, 0.f, 1.f};
      case TextureFormat::RGBA32F: {
        const float* p = l.f32.data() + i * 4;
        return {p[0], p[1], p[2], p[3]};
      }
    }
    return {};
  }

 private:
  static constexpr float kInv255 = 1.f / 255.f;
  struct Level {
    Index width = 0, height = 0;
    std::vector<u8> bytes;   // unorm8 formats
    std::vector<float> f32;  // float formats
  };
  void allocate_level(Level& l, Index w, Index h);

  TextureFormat format_ = TextureFormat::RGBA8;
  std::vector<Level> levels_;
};

}  // namespace vc::pipeline
