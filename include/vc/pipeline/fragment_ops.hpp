#pragma once
// Per-fragment operations after the fragment shader, in GL's order (OpenGL 4.5 §17.3):
// scissor (done by the rasteriser's bounds), stencil test, depth test, stencil update,
// blending, colour write mask. Comparisons follow GL: a test passes when
// `incoming FUNC stored` (depth) or `(ref & mask) FUNC (stencil & mask)` (stencil).

#include <algorithm>

#include "vc/math/vec.hpp"
#include "vc/pipeline/state.hpp"

namespace vc::pipeline {

template <CompareFunc F, class T>
inline bool compare(T incoming, T stored) {
  if constexpr (F == CompareFunc::Never)
    return false;
  else if constexpr (F == CompareFunc::Less)
    return incoming < stored;
  else if constexpr (F == CompareFunc::Equal)
    return incoming == stored;
  else if constexpr (F == CompareFunc::LessEqual)
    return incoming <= stored;
  else if constexpr (F == CompareFunc::Greater)
    return incoming > stored;
  else if constexpr (F == CompareFunc::NotEqual)
    return incoming != stored;
  else if constexpr (F == CompareFunc::GreaterEqual)
    return incoming >= stored;
  else
    return true;
}

// The same with the function known only at run time (the stencil test; tests).
template <class T>
inline bool compare(CompareFunc f, T incoming, T stored) {
  switch (f) {
    case CompareFunc::Never:
      return false;
    case CompareFunc::Less:
      return incoming < stored;
    case CompareFunc::Equal:
      return incoming == stored;
    case CompareFunc::LessEqual:
      return incoming <= stored;
    case CompareFunc::Greater:
      return incoming > stored;
    case CompareFunc::NotEqual:
      return incoming != stored;
    case CompareFunc::GreaterEqual:
      return incoming >= stored;
    case CompareFunc::Always:
      return true;
  }
  return false;
}

inline bool stencil_test(const StencilState& s, u8 stored) {
  return compare(s.func, unsigned(s.ref & s.read_mask), unsigned(stored & s.read_mask));
}

// The new stencil value after `op`, honouring the write mask (glStencilOp, glStencilMask).
inline u8 stencil_update(const StencilState& s, StencilOp op, u8 stored) {
  unsigned v = stored;
  switch (op) {
    case StencilOp::Keep:
      return stored;
    case StencilOp::Zero:
      v = 0;
      break;
    case StencilOp::Replace:
      v = s.ref;
      break;
    case StencilOp::Increment:
      v = stored == 255 ? 255 : stored + 1u;
      break;
    case StencilOp::IncrementWrap:
      v = (stored + 1u) & 255u;
      break;
    case StencilOp::Decrement:
      v = stored == 0 ? 0 : stored - 1u;
      break;
    case StencilOp::DecrementWrap:
      v = (stored + 255u) & 255u;
      break;
    case StencilOp::Invert:
      v = ~unsigned(stored) & 255u;
      break;
  }
  return u8((v & s.write_mask) | (stored & ~unsigned(s.write_mask) & 255u));
}

// One blend factor (GL 1.4's table; SrcAlphaSaturate is (f, f, f, 1), f = min(As, 1 - Ad)).
inline math::Vec4 blend_factor(BlendFactor f, const math::Vec4& src, const math::Vec4& dst,
                               const math::Vec4& k) {
  using math::Vec4;
  switch (f) {
    case BlendFactor::Zero:
      return Vec4(0.f);
    case BlendFactor::One:
      return Vec4(1.f);
    case BlendFactor::SrcColour:
      return src;
    case BlendFactor::OneMinusSrcColour:
      return Vec4(1.f) - src;
    case BlendFactor::DstColour:
      return dst;
    case BlendFactor::OneMinusDstColour:
      return Vec4(1.f) - dst;
    case BlendFactor::SrcAlpha:
      return Vec4(src.w);
    case BlendFactor::OneMinusSrcAlpha:
      return Vec4(1.f - src.w);
    case BlendFactor::DstAlpha:
      return Vec4(dst.w);
    case BlendFactor::OneMinusDstAlpha:
      return Vec4(1.f - dst.w);
    case BlendFactor::ConstantColour:
      return k;
    case BlendFactor::OneMinusConstantColour:
      return Vec4(1.f) - k;
    case BlendFactor::ConstantAlpha:
      return Vec4(k.w);
    case BlendFactor::OneMinusConstantAlpha:
      return Vec4(1.f - k.w);
    case BlendFactor::SrcAlphaSaturate: {
      const float s = std::min(src.w, 1.f - dst.w);
      return {s, s, s, 1.f};
    }
  }
  return Vec4(0.f);
}

inline float blend_equation(BlendEquation e, float s, float d, float fs, float fd) {
  switch (e) {
    case BlendEquation::Add:
      return s * fs + d * fd;
    case BlendEquation::Subtract:
      return s * fs - d * fd;
    case BlendEquation::ReverseSubtract:
      return d * fd - s * fs;
    case BlendEquation::Min:
      return std::min(s, d);  // factors ignored, as GL
    case BlendEquation::Max:
      return std::max(s, d);
  }
  return s;
}

// Blends src (the fragment's colour) over dst (the stored colour), glBlendFuncSeparate +
// glBlendEquationSeparate.
inline math::Vec4 blend(const BlendState& b, const math::Vec4& src, const math::Vec4& dst) {
  const math::Vec4 fs_rgb = blend_factor(b.src_rgb, src, dst, b.constant);
  const math::Vec4 fd_rgb = blend_factor(b.dst_rgb, src, dst, b.constant);
  const float fs_a = blend_factor(b.src_alpha, src, dst, b.constant).w;
  const float fd_a = blend_factor(b.dst_alpha, src, dst, b.constant).w;
  return {blend_equation(b.equation_rgb, src.x, dst.x, fs_rgb.x, fd_rgb.x),
          blend_equation(b.equation_rgb, src.y, dst.y, fs_rgb.y, fd_rgb.y),
          blend_equation(b.equation_rgb, src.z, dst.z, fs_rgb.z, fd_rgb.z),
          blend_equation(b.equation_alpha, src.w, dst.w, fs_a, fd_a)};
}

// glLogicOp on one unorm8 channel: s the fragment's value, d the stored one.
inline u8 logic_op(LogicOp op, u8 s, u8 d) {
  unsigned r = 0;
  switch (op) {
    case LogicOp::Clear:
      r = 0;
      break;
    case LogicOp::And:
      r = s & d;
      break;
    case LogicOp::AndReverse:
      r = s & ~unsigned(d);
      break;
    case LogicOp::Copy:
      r = s;
      break;
    case LogicOp::AndInverted:
      r = ~unsigned(s) & d;
      break;
    case LogicOp::Noop:
      r = d;
      break;
    case LogicOp::Xor:
      r = s ^ d;
      break;
    case LogicOp::Or:
      r = s | d;
      break;
    case LogicOp::Nor:
      r = ~(unsigned(s) | d);
      break;
    case LogicOp::Equiv:
      r = ~(unsigned(s) ^ d);
      break;
    case LogicOp::Invert:
      r = ~unsigned(d);
      break;
    case LogicOp::OrReverse:
      r = s | ~unsigned(d);
      break;
    case LogicOp::CopyInverted:
      r = ~unsigned(s);
      break;
    case LogicOp::OrInverted:
      r = ~unsigned(s) | d;
      break;
    case LogicOp::Nand:
      r = ~(unsigned(s) & d);
      break;
    case LogicOp::Set:
      r = 0xffu;
      break;
  }
  return u8(r & 0xffu);
}

}  // namespace vc::pipeline
