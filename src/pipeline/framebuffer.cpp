#include "vc/pipeline/framebuffer.hpp"

#include <algorithm>
#include <cstring>
#include <string>

#include "vc/core/parallel.hpp"

namespace vc::pipeline {

namespace {

// Sets `bytes` bytes at dst to copies of the 64-byte `block`, the last one cut short: whole
// 64-byte copies become vector stores, and chunks of 256 KiB (multiples of 64, so every chunk
// starts a copy) go to the threads, which add bandwidth to a memory-bound fill. A clear's
// bytes do not depend on the thread count.
void fill_blocks(void* dst, std::size_t bytes, const unsigned char (&block)[64]) {
  constexpr std::size_t kChunk = std::size_t(1) << 18;
  unsigned char* d = static_cast<unsigned char*>(dst);
  parallel_for(0, Index((bytes + kChunk - 1) / kChunk), 1, [&](Index b, Index e) {
    for (Index c = b; c < e; ++c) {
      const std::size_t lo = std::size_t(c) * kChunk, hi = std::min(bytes, lo + kChunk);
      std::size_t i = lo;
      for (; i + 64 <= hi; i += 64) std::memcpy(d + i, block, 64);
      std::memcpy(d + i, block, hi - i);
    }
  });
}

// The 64-byte block of copies of the `size`-byte value at v (size divides 64).
void repeat_into(unsigned char (&block)[64], const void* v, std::size_t size) {
  for (std::size_t i = 0; i < 64; i += size) std::memcpy(block + i, v, size);
}

}  // namespace

Framebuffer::Framebuffer(const FramebufferDesc& desc) {
  constexpr const char* op = "Framebuffer";
  check_arg(desc.width >= 1 && desc.width <= kMaxFramebufferSide, op, "width",
            "must be in 1.." + std::to_string(kMaxFramebufferSide));
  check_arg(desc.height >= 1 && desc.height <= kMaxFramebufferSide, op, "height",
            "must be in 1.." + std::to_string(kMaxFramebufferSide));
  check_arg(desc.colour.size() <= std::size_t(kMaxColourAttachments), op, "colour",
            "at most " + std::to_string(kMaxColourAttachments) + " colour attachments");
  width_ = desc.width;
  height_ = desc.height;
  const std::size_t n = std::size_t(width_ * height_);
  for (ColourFormat f : desc.colour) {
    Colour c;
    c.format = f;
    if (f == ColourFormat::RGBA8)
      c.c8.assign(n * 4, 0);
    else
      c.c32.assign(n * 4, 0.f);
    colour_.push_back(std::move(c));
  }
  if (desc.depth) depth_.assign(n, 1.f);
  if (desc.stencil) stencil_.assign(n, 0);
}

void Framebuffer::clear_colour(int attachment, std::array<float, 4> rgba) {
  check_arg(attachment >= 0 && attachment < colour_count(), "Framebuffer::clear_colour",
            "attachment", "no such colour attachment");
  Colour& c = colour_[std::size_t(attachment)];
  unsigned char block[64];
  if (c.format == ColourFormat::RGBA8) {
    const u8 v[4] = {unorm8_from_float(rgba[0]), unorm8_from_float(rgba[1]),
                     unorm8_from_float(rgba[2]), unorm8_from_float(rgba[3])};
    repeat_into(block, v, sizeof v);
    fill_blocks(c.c8.data(), c.c8.size(), block);
  } else {
    for (float& x : rgba) x = std::clamp(x, 0.f, 1.f);  // GL clamps clear colours too
    repeat_into(block, rgba.data(), sizeof(float) * 4);
    fill_blocks(c.c32.data(), c.c32.size() * sizeof(float), block);
  }
}

void Framebuffer::clear_colour(std::array<float, 4> rgba) {
  for (int i = 0; i < colour_count(); ++i) clear_colour(i, rgba);
}

void Framebuffer::clear_depth(float z) {
  check_arg(has_depth(), "Framebuffer::clear_depth", "framebuffer", "has no depth buffer");
  z = z != z ? 0.f : std::clamp(z, 0.f, 1.f);
  unsigned char block[64];
  repeat_into(block, &z, sizeof z);
  fill_blocks(depth_.data(), depth_.size() * sizeof(float), block);
}

void Framebuffer::clear_stencil(u8 s) {
  check_arg(has_stencil(), "Framebuffer::clear_stencil", "framebuffer", "has no stencil buffer");
  std::fill(stencil_.begin(), stencil_.end(), s);
}

void Framebuffer::enable_overdraw(bool on) {
  if (on)
    overdraw_.assign(std::size_t(width_ * height_), 0);
  else
    overdraw_.clear();
}

void Framebuffer::clear_overdraw() {
  std::fill(overdraw_.begin(), overdraw_.end(), u16(0));
}

namespace {
// Copies bottom-up tight rows into a top-left-origin image.
template <class T, class S, class F>
Image<T> read_flipped(Index w, Index h, int channels, const S* src, F&& convert) {
  Image<T> out(w, h, channels);
  for (Index y = 0; y < h; ++y) {
    const S* s = src + (h - 1 - y) * w * channels;
    T* d = out.row(y);
    for (Index i = 0; i < w * channels; ++i) d[i] = convert(s[i]);
  }
  return out;
}
}  // namespace

Image<u8> Framebuffer::read_colour_u8(int attachment) const {
  check_arg(attachment >= 0 && attachment < colour_count(), "Framebuffer::read_colour_u8",
            "attachment", "no such colour attachment");
  const Colour& c = colour_[std::size_t(attachment)];
  if (c.format == ColourFormat::RGBA8)
    return read_flipped<u8>(width_, height_, 4, c.c8.data(), [](u8 v) { return v; });
  return read_flipped<u8>(width_, height_, 4, c.c32.data(), unorm8_from_float);
}

Image<f32> Framebuffer::read_colour_f32(int attachment) const {
  check_arg(attachment >= 0 && attachment < colour_count(), "Framebuffer::read_colour_f32",
            "attachment", "no such colour attachment");
  const Colour& c = colour_[std::size_t(attachment)];
  if (c.format == ColourFormat::RGBA8)
    return read_flipped<f32>(width_, height_, 4, c.c8.data(),
                             [](u8 v) { return float(v) / 255.f; });
  return read_flipped<f32>(width_, height_, 4, c.c32.data(), [](float v) { return v; });
}

Image<f32> Framebuffer::read_depth() const {
  check_arg(has_depth(), "Framebuffer::read_depth", "framebuffer", "has no depth buffer");
  return read_flipped<f32>(width_, height_, 1, depth_.data(), [](float v) { return v; });
}

Image<u8> Framebuffer::read_stencil() const {
  check_arg(has_stencil(), "Framebuffer::read_stencil", "framebuffer", "has no stencil buffer");
  return read_flipped<u8>(width_, height_, 1, stencil_.data(), [](u8 v) { return v; });
}

Image<u16> Framebuffer::read_overdraw() const {
  check_arg(overdraw_enabled(), "Framebuffer::read_overdraw", "framebuffer",
            "overdraw counting is not enabled");
  return read_flipped<u16>(width_, height_, 1, overdraw_.data(), [](u16 v) { return v; });
}

}  // namespace vc::pipeline
