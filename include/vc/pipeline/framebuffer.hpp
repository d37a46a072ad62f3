#pragma once
// Framebuffer: the render target of the pipeline. One or more colour attachments (RGBA8 or
// RGBA32F), an optional 32-bit float depth buffer and an optional 8-bit stencil buffer, plus an
// optional overdraw counter for the debug heat map.
//
// Coordinates are GL window coordinates: pixel (x, y) covers [x, x+1) × [y, y+1) with y
// pointing up, so row 0 is the BOTTOM row. Storage is tight and row-major in that order:
//     colour RGBA8   : u8   c8[(y * width + x) * 4 + channel]
//     colour RGBA32F : float c32[(y * width + x) * 4 + channel]
//     depth          : float depth[y * width + x]          (window z in [0, 1])
//     stencil        : u8   stencil[y * width + x]
// The read_* functions return a vc::Image with the usual top-left origin (rows flipped), as
// glReadPixels followed by a vertical flip.

#include <array>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "vc/core/image.hpp"

namespace vc::pipeline {

enum class ColourFormat { RGBA8, RGBA32F };

// The largest framebuffer side (as GL_MAX_VIEWPORT_DIMS on common GPUs); bounds allocation and
// keeps fixed-point window coordinates far from overflow.
inline constexpr Index kMaxFramebufferSide = 16384;
inline constexpr int kMaxColourAttachments = 4;

struct FramebufferDesc {
  Index width = 0;
  Index height = 0;
  std::vector<ColourFormat> colour = {ColourFormat::RGBA8};  // 0..kMaxColourAttachments
  bool depth = true;
  bool stencil = true;
};

class Framebuffer {
 public:
  Framebuffer() = default;
  // Throws vc::Error (InvalidArgument) for a size outside 1..kMaxFramebufferSide or too many
  // attachments. Contents after construction: colour 0, depth 1, stencil 0.
  explicit Framebuffer(const FramebufferDesc& desc);
  Framebuffer(Index width, Index height) : Framebuffer(FramebufferDesc{width, height}) {}

  Index width() const { return width_; }
  Index height() const { return height_; }
  int colour_count() const { return int(colour_.size()); }
  ColourFormat colour_format(int i) const { return colour_[std::size_t(i)].format; }
  bool has_depth() const { return !depth_.empty(); }
  bool has_stencil() const { return !stencil_.empty(); }

  // Clears. Colour values are clamped to [0, 1] and rounded for RGBA8 (GL's conversion);
  // depth is clamped to [0, 1]. `rect` limits the clear (as glScissor does); default all.
  void clear_colour(int attachment, std::array<float, 4> rgba);
  void clear_colour(std::array<float, 4> rgba);  // every attachment
  void clear_depth(float z = 1.f);
  void clear_stencil(u8 s = 0);

  // Overdraw counting (debug view): when enabled, every fragment that passes the scissor and
  // coverage adds one to its pixel's counter, before depth/stencil tests.
  void enable_overdraw(bool on);
  bool overdraw_enabled() const { return !overdraw_.empty(); }
  void clear_overdraw();

  // Read-back with a top-left origin. RGBA8 attachments read as u8 (4 channels); RGBA32F as
  // f32. read_colour_u8 converts RGBA32F with clamp and round; read_colour_f32 converts RGBA8
  // as c / 255. Depth and stencil must exist (else InvalidArgument).
  Image<u8> read_colour_u8(int attachment = 0) const;
  Image<f32> read_colour_f32(int attachment = 0) const;
  Image<f32> read_depth() const;
  Image<u8> read_stencil() const;
  Image<u16> read_overdraw() const;

  // Raw access for the rasteriser (row y in window coordinates, bottom-up).
  u8* colour8(int attachment) { return colour_[std::size_t(attachment)].c8.data(); }
  float* colour32(int attachment) { return colour_[std::size_t(attachment)].c32.data(); }
  const u8* colour8(int attachment) const { return colour_[std::size_t(attachment)].c8.data(); }
  const float* colour32(int attachment) const {
    return colour_[std::size_t(attachment)].c32.data();
  }
  float* depth() { return depth_.data(); }
  const float* depth() const { return depth_.data(); }
  u8* stencil() { return stencil_.data(); }
  const u8* stencil() const { return stencil_.data(); }
  u16* overdraw() { return overdraw_.data(); }

 private:
  struct Colour {
    ColourFormat format = ColourFormat::RGBA8;
    std::vector<u8> c8;
    std::vector<float> c32;
  };
  Index width_ = 0;
  Index height_ = 0;
  std::vector<Colour> colour_;
  std::vector<float> depth_;
  std::vector<u8> stencil_;
  std::vector<u16> overdraw_;
};

// GL's float -> unorm8 conversion: clamp to [0, 1], scale by 255, round to nearest.
inline u8 unorm8_from_float(float c) {
  if (!(c > 0.f)) return 0;  // also NaN
  if (c >= 1.f) return 255;
  return u8(c * 255.f + 0.5f);
}

// The same bytes without branches (for the fast paths): max/min instead of the early
// returns, NaN -> 0 as there.
inline u8 unorm8_branchless(float c) {
  const float x = c > 0.f ? c : 0.f;
  const float y = x < 1.f ? x : 1.f;
  return u8(int(y * 255.f + 0.5f));
}

}  // namespace vc::pipeline
