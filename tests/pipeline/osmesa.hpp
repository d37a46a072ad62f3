#pragma once
// A small OSMesa harness for oracle tests: an off-screen RGBA8 context with 24-bit depth and
// 8-bit stencil, rendering into a buffer whose row 0 is the bottom row (OSMesa's default), the
// same layout as vc::pipeline::Framebuffer's storage.

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <vector>

#include "vc/core/pixel.hpp"

namespace vc::pipeline::test {

class OsMesa {
 public:
  OsMesa(int w, int h) : w_(w), h_(h), buf_(std::size_t(w) * std::size_t(h) * 4) {
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (ctx_) ok_ = OSMesaMakeCurrent(ctx_, buf_.data(), GL_UNSIGNED_BYTE, w, h);
  }
  ~OsMesa() {
    if (ctx_) OSMesaDestroyContext(ctx_);
  }
  OsMesa(const OsMesa&) = delete;
  OsMesa& operator=(const OsMesa&) = delete;
  bool ok() const { return ok_; }
  // Finishes rendering and returns the pixels (bottom row first, RGBA8).
  const std::vector<u8>& pixels() {
    glFinish();
    return buf_;
  }

 private:
  int w_, h_;
  std::vector<u8> buf_;
  OSMesaContext ctx_ = nullptr;
  bool ok_ = false;
};

}  // namespace vc::pipeline::test
