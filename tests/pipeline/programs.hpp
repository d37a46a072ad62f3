#pragma once
// Small programs and helpers shared by the pipeline tests.

#include <cstdint>
#include <vector>

#include "vc/math/mat.hpp"
#include "vc/math/vec.hpp"
#include "vc/pipeline/draw.hpp"
#include "vc/pipeline/sampler.hpp"

namespace vc::pipeline::test {

using math::Mat4;
using math::Vec2;
using math::Vec3;
using math::Vec4;

struct ColourVertex {
  Vec4 position;  // clip space
  Vec4 colour;
};

// Passes clip position and colour through (smooth colour).
struct ColourProgram {
  struct Uniforms {};
  struct Varyings {
    Vec4 colour;
  };
  static constexpr bool may_discard = false;
  static constexpr bool writes_depth = false;
  Vec4 vertex(const ColourVertex& v, Varyings& out, const Uniforms&) const {
    out.colour = v.colour;
    return v.position;
  }
  bool fragment(const Varyings& in, FragmentContext<Varyings>&, const Uniforms&,
                Vec4& colour) const {
    colour = in.colour;
    return true;
  }
};

// The same with flat colour (provoking vertex).
struct FlatColourProgram : ColourProgram {
  static constexpr std::uint64_t flat_mask = 0xf;
};

// Transforms object-space positions by a matrix; colour through.
struct MatrixProgram {
  struct Uniforms {
    Mat4 clip_from_object = Mat4::identity();
  };
  struct Varyings {
    Vec4 colour;
  };
  static constexpr bool may_discard = false;
  static constexpr bool writes_depth = false;
  Vec4 vertex(const ColourVertex& v, Varyings& out, const Uniforms& u) const {
    out.colour = v.colour;
    return u.clip_from_object * v.position;
  }
  bool fragment(const Varyings& in, FragmentContext<Varyings>&, const Uniforms&,
                Vec4& colour) const {
    colour = in.colour;
    return true;
  }
};

// GL's glFrustum / glOrtho matrices (written here so the tests do not depend on the math
// module's projection helpers).
inline Mat4 frustum(float l, float r, float b, float t, float n, float f) {
  Mat4 m;
  m(0, 0) = 2 * n / (r - l);
  m(0, 2) = (r + l) / (r - l);
  m(1, 1) = 2 * n / (t - b);
  m(1, 2) = (t + b) / (t - b);
  m(2, 2) = -(f + n) / (f - n);
  m(2, 3) = -2 * f * n / (f - n);
  m(3, 2) = -1;
  return m;
}
inline Mat4 ortho(float l, float r, float b, float t, float n, float f) {
  Mat4 m(1.f);
  m(0, 0) = 2 / (r - l);
  m(1, 1) = 2 / (t - b);
  m(2, 2) = -2 / (f - n);
  m(0, 3) = -(r + l) / (r - l);
  m(1, 3) = -(t + b) / (t - b);
  m(2, 3) = -(f + n) / (f - n);
  return m;
}

inline DrawState full_viewport(Index w, Index h) {
  DrawState s;
  s.viewport = {0.f, 0.f, float(w), float(h), 0.f, 1.f};
  return s;
}

// A window-space position (pixels, y up) as clip coordinates for a viewport of w × h at 0.
inline Vec4 clip_from_window(float x, float y, float z, float w_vp, float h_vp, float w = 1.f) {
  return {(2.f * x / w_vp - 1.f) * w, (2.f * y / h_vp - 1.f) * w, z * w, w};
}

template <class P, class V>
void draw_vec(Framebuffer& fb, const DrawState& s, const std::vector<V>& v,
              const typename P::Uniforms& u = {}) {
  draw(fb, s, P{}, std::span<const V>(v), u);
}

}  // namespace vc::pipeline::test
