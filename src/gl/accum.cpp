// The accumulation buffer (OpenGL 2.1 §4.2.4): glAccum and glClearAccum. The buffer holds
// RGBA as 16-bit signed normalised values, as Mesa's does, and each operation is computed
// as Mesa's software path computes it (truncation towards zero when a value is stored, the
// returned colour rounded to the nearest byte), so that a program's frames are Mesa's.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "record.hpp"
#include "vc/core/error.hpp"
#include "vc/gl/context.hpp"

namespace vc::gl {

namespace {

// Mesa's FLOAT_TO_SHORT, the clear value's conversion: (trunc(65535 x) - 1) / 2.
std::int16_t clear_short(float x) {
  return std::int16_t((int(65535.f * x) - 1) / 2);
}

// GL's float -> unorm8 with round-half-even, as Mesa packs colours.
u8 unorm8_even(float c) {
  if (!(c > 0.f)) return 0;
  if (c >= 1.f) return 255;
  return u8(std::nearbyint(c * 255.f));
}

// C's (GLshort) of a float as Mesa's x86 build computes it: truncated to 32 bits, then the
// low 16 kept (a value out of range wraps, as it does there; here without undefined
// behaviour).
std::int16_t to_short(float v) {
  const double d = std::clamp(double(v), -2147483648.0, 2147483647.0);
  return std::int16_t(std::int32_t(d));
}

}  // namespace

void Context::clear_accum(const math::Vec4& c) {
  if (record([=](Context& ctx) { ctx.clear_accum(c); })) return;
  s_->accum_clear = math::clamp(c, -1.f, 1.f);
}

void Context::clear_accum_buffer() {
  const Rect r = scissored_bounds();
  const std::int16_t v[4] = {clear_short(s_->accum_clear.x), clear_short(s_->accum_clear.y),
                             clear_short(s_->accum_clear.z), clear_short(s_->accum_clear.w)};
  for (Index y = r.y; y < r.y + r.height; ++y)
    for (Index x = r.x; x < r.x + r.width; ++x)
      for (int c = 0; c < 4; ++c) accum_[std::size_t((y * fb_.width() + x) * 4 + c)] = v[c];
}

float Context::accum_value(Index x, Index y, int channel) const {
  check_arg(has_accum(), "gl::accum_value", "buffer", "the framebuffer has no accumulation buffer");
  check_arg(x >= 0 && y >= 0 && x < fb_.width() && y < fb_.height() && channel >= 0 && channel < 4,
            "gl::accum_value", "x/y/channel", "outside the buffer");
  return float(accum_[std::size_t((y * fb_.width() + x) * 4 + channel)]) / 32767.f;
}

void Context::accum(AccumOp op, float value) {
  if (record([=](Context& ctx) { ctx.accum(op, value); })) return;
  constexpr const char* op_name = "gl::accum";
  check_outside_begin(op_name);
  if (!has_accum())
    throw Error(ErrorCode::InvalidArgument, op_name, "buffer",
                "the framebuffer has no accumulation buffer");
  check_arg(std::isfinite(value), op_name, "value", "must be finite");
  flush();
  const Rect r = scissored_bounds();
  const Index w = fb_.width();
  const bool rgba8 = fb_.colour_format(0) == pipeline::ColourFormat::RGBA8;
  const auto& mask = s_->ds.colour_mask;
  auto colour = [&](Index p, int c) {
    return rgba8 ? float(fb_.colour8(0)[p * 4 + c]) / 255.f : fb_.colour32(0)[p * 4 + c];
  };
  // Mesa skips the no-op cases (adding 0, multiplying by 1), which matters only for the wrap of
  // a value already out of range.
  if ((op == AccumOp::Add || op == AccumOp::Accum) && value == 0.f) return;
  if (op == AccumOp::Mult && value == 1.f) return;
  const std::int16_t incr = to_short(value * 32767.f);
  const float scale = op == AccumOp::Return ? value / 32767.f : value * 32767.f;
  for (Index y = r.y; y < r.y + r.height; ++y)
    for (Index x = r.x; x < r.x + r.width; ++x) {
      const Index p = y * w + x;
      std::int16_t* a = &accum_[std::size_t(p * 4)];
      for (int c = 0; c < 4; ++c) {
        switch (op) {
          case AccumOp::Add:
            a[c] = std::int16_t(a[c] + incr);
            break;
          case AccumOp::Mult:
            a[c] = to_short(float(a[c]) * value);
            break;
          case AccumOp::Accum:
            a[c] = std::int16_t(a[c] + to_short(colour(p, c) * scale));
            break;
          case AccumOp::Load:
            a[c] = to_short(colour(p, c) * scale);
            break;
          case AccumOp::Return: {
            if (!mask[std::size_t(c)]) break;
            const float v = float(a[c]) * scale;
            if (rgba8)
              fb_.colour8(0)[p * 4 + c] = unorm8_even(v);
            else
              fb_.colour32(0)[p * 4 + c] = std::clamp(v, 0.f, 1.f);
            break;
          }
        }
      }
    }
}

}  // namespace vc::gl
