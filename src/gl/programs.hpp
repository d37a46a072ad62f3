#pragma once
// The built-in programs of the fixed-function layer (as Mesa's ffvertex_prog.c turns GL state
// into a vertex program): GL state becomes Uniforms, and the few choices that would otherwise
// be per-fragment branches are template arguments, picked once per draw by a DrawKey.
//
//   VertexLit<kFlat, kTwoSided, kTex>: GL_FLAT / GL_SMOOTH. Lighting (or the current colour
//     when lighting is off) per vertex; colours interpolated, or taken from the provoking
//     vertex when flat (the pipeline's flat_mask); the fragment picks the front or back colour
//     and applies the texture environment.
//   PixelLit<kSpecular, kTex>: the Phong and Blinn–Phong extensions. The vertex shader passes
//     eye-space position and normal; the fragment shader runs the same lighting equation.
//     Only used with lighting on (unlit Phong is unlit Smooth, and is drawn as such).

#include <cstdint>
#include <span>

#include "vc/gl/context.hpp"
#include "vc/gl/lighting.hpp"
#include "vc/gl/vertex.hpp"
#include "vc/math/mat.hpp"
#include "vc/pipeline/draw.hpp"
#include "vc/pipeline/framebuffer.hpp"
#include "vc/pipeline/program.hpp"
#include "vc/pipeline/sampler.hpp"
#include "vc/pipeline/state.hpp"

namespace vc::gl::detail {

using math::Mat3;
using math::Vec2;

enum class TexMode { None, Modulate, Replace, Decal };

struct Uniforms {
  Mat4 modelview, mvp, texture;
  Mat3 normal_matrix;
  bool normalize = false;
  bool lighting = false;
  bool two_side = false;
  bool texture_matrix_identity = true;
  LightModelTerms light_model;
  Material material[2];  // front, back
  // Colour material as a per-component mix (1 = take the vertex colour), so that it costs no
  // branch: ambient' = mix(ambient, colour, cm_ambient) ...
  float cm_ambient[2] = {0.f, 0.f}, cm_diffuse[2] = {0.f, 0.f}, cm_specular[2] = {0.f, 0.f},
        cm_emission[2] = {0.f, 0.f};
  bool colour_material[2] = {false, false};  // the face takes a component from the colour
  const pipeline::Texture2D* texture_image = nullptr;
  pipeline::Sampler sampler;
};

inline Material material_for(const Uniforms& u, int face, const Vec4& colour) {
  // Without colour material the vertex colour plays no part (GL ignores it, NaN or not).
  if (!u.colour_material[face]) return u.material[face];
  Material m = u.material[face];
  // mix(a, b, 0) is a exactly and mix(a, b, 1) is b exactly: a·(1 - t) + b·t.
  auto mix = [](const Vec4& a, const Vec4& b, float t) { return a * (1.f - t) + b * t; };
  m.ambient = mix(m.ambient, colour, u.cm_ambient[face]);
  m.diffuse = mix(m.diffuse, colour, u.cm_diffuse[face]);
  m.specular = mix(m.specular, colour, u.cm_specular[face]);
  m.emission = mix(m.emission, colour, u.cm_emission[face]);
  return m;
}

inline Vec3 eye_normal(const Uniforms& u, const Vec3& n) {
  const Vec3 e = u.normal_matrix * n;
  if (!u.normalize) return e;
  const float len = math::length(e);
  return len > 0.f ? e / len : e;
}

inline Vec2 tex_st(const Uniforms& u, const Vec4& tc) {
  if (u.texture_matrix_identity) return {tc.x / tc.w, tc.y / tc.w};
  const Vec4 t = u.texture * tc;
  return {t.x / t.w, t.y / t.w};
}

// GL 1.x texture environment for an RGBA texture (§3.13, table 3.22): cf fragment colour,
// ct texel.
template <TexMode kTex>
inline Vec4 tex_env(const Vec4& cf, const Vec4& ct) {
  if constexpr (kTex == TexMode::Modulate) {
    return cf * ct;
  } else if constexpr (kTex == TexMode::Replace) {
    return ct;
  } else if constexpr (kTex == TexMode::Decal) {
    return Vec4(cf.xyz() * (1.f - ct.w) + ct.xyz() * ct.w, cf.w);
  } else {
    return cf;
  }
}

template <bool kTwoSided, bool kTex>
struct LitVaryings {
  Vec4 front;
};
template <>
struct LitVaryings<true, false> {
  Vec4 front, back;
};
template <>
struct LitVaryings<false, true> {
  Vec4 front;
  Vec2 st;
};
template <>
struct LitVaryings<true, true> {
  Vec4 front, back;
  Vec2 st;
};

// A textured program's fragment_quad: the texture of the quad's four fragments (their `st`
// varyings) in one sample_quad, combined with each fragment's own colour, base(varyings).
template <TexMode kTex, class V, class Base>
inline unsigned textured_quad(const pipeline::QuadContext<V>& ctx, const Uniforms& u,
                              Vec4 (&colour)[4], Base&& base) {
  const Vec2 st[4] = {ctx.quad[0].st, ctx.quad[1].st, ctx.quad[2].st, ctx.quad[3].st};
  Vec4 t[4];
  pipeline::sample_quad(*u.texture_image, u.sampler, st, t);
  for (int k = 0; k < 4; ++k) colour[k] = tex_env<kTex>(base(ctx.quad[k]), t[k]);
  return 0xfu;
}

// The same for a block's live quads (fragment_quads): their texels in one sample_quads, which
// filters four quads at a time, reading st in place from the batch.
template <TexMode kTex, class V, class Base>
inline void textured_quads(pipeline::QuadBatch<V>& b, const Uniforms& u, Base&& base) {
  constexpr int kMax = pipeline::QuadBatch<V>::kMaxQuads;
  Vec4 t[kMax][4];
  pipeline::sample_quads(*u.texture_image, u.sampler, b, &V::st, t);
  for (int q = 0; q < b.count; ++q)
    for (int k = 0; k < 4; ++k) b.colour[q][k] = tex_env<kTex>(base(b.quad[q][k]), t[q][k]);
}

template <bool kFlat, bool kTwoSided, TexMode kTex>
struct VertexLit {
  using Uniforms = detail::Uniforms;
  using Varyings = LitVaryings<kTwoSided, kTex != TexMode::None>;
  static constexpr bool may_discard = false;
  static constexpr bool writes_depth = false;
  // The colours are floats 0..3 (front) and 4..7 (back).
  static constexpr std::uint64_t flat_mask = kFlat ? (kTwoSided ? 0xffu : 0xfu) : 0u;
  // Untextured, the fragment's colour is the face's colour varying unchanged: the rasteriser
  // interpolates and writes it in SIMD without calling fragment() (-1: not so).
  static constexpr int colour_varying = kTex == TexMode::None ? 0 : -1;
  static constexpr int back_colour_varying = kTex != TexMode::None ? -1 : kTwoSided ? 4 : 0;

  Vec4 vertex(const Vertex& in, Varyings& out, const Uniforms& u) const {
    if (u.lighting) {
      const Vec3 p = (u.modelview * in.position).xyz();  // GL divides by w; w = 1 in practice
      const Vec3 n = eye_normal(u, in.normal);
      out.front = light_colour(u.light_model, material_for(u, 0, in.colour), p, n);
      if constexpr (kTwoSided)
        out.back = light_colour(u.light_model, material_for(u, 1, in.colour), p, -n);
    } else {
      out.front = math::clamp(in.colour, 0.f, 1.f);
      if constexpr (kTwoSided) out.back = out.front;
    }
    if constexpr (kTex != TexMode::None) out.st = tex_st(u, in.texcoord);
    return u.mvp * in.position;
  }

  static Vec4 primary(const Varyings& in, bool front_facing) {
    if constexpr (kTwoSided) return front_facing ? in.front : in.back;
    return in.front;
  }

  bool fragment(const Varyings& in, pipeline::FragmentContext<Varyings>& ctx, const Uniforms& u,
                Vec4& colour) const {
    Vec4 c = primary(in, ctx.front_facing);
    if constexpr (kTex != TexMode::None) {
      const Vec4 t = pipeline::sample(*u.texture_image, u.sampler, in.st, ctx.dx(&Varyings::st),
                                      ctx.dy(&Varyings::st));
      c = tex_env<kTex>(c, t);
    }
    colour = c;
    return true;
  }

  // Textured: the quad's four texels at once (the same values as fragment() per lane).
  unsigned fragment_quad(pipeline::QuadContext<Varyings>& ctx, const Uniforms& u,
                         Vec4 (&colour)[4]) const requires(kTex != TexMode::None) {
    return textured_quad<kTex>(ctx, u, colour,
                               [&](const Varyings& in) { return primary(in, ctx.front_facing); });
  }
  void fragment_quads(pipeline::QuadBatch<Varyings>& b, const Uniforms& u) const
      requires(kTex != TexMode::None) {
    textured_quads<kTex>(b, u, [&](const Varyings& in) { return primary(in, b.front_facing); });
  }
};

template <bool kTex>
struct PixelVaryings {
  Vec3 p, n;
  Vec4 colour;
};
template <>
struct PixelVaryings<true> {
  Vec3 p, n;
  Vec4 colour;
  Vec2 st;
};

template <Specular kSpecular, TexMode kTex>
struct PixelLit {
  using Uniforms = detail::Uniforms;
  using Varyings = PixelVaryings<kTex != TexMode::None>;
  static constexpr bool may_discard = false;
  static constexpr bool writes_depth = false;

  Vec4 vertex(const Vertex& in, Varyings& out, const Uniforms& u) const {
    out.p = (u.modelview * in.position).xyz();
    out.n = u.normal_matrix * in.normal;
    out.colour = in.colour;
    if constexpr (kTex != TexMode::None) out.st = tex_st(u, in.texcoord);
    return u.mvp * in.position;
  }

  static Vec4 lit(const Varyings& in, bool front_facing, const Uniforms& u) {
    // Interpolated normals lose their length: per-pixel lighting always renormalises.
    const float len = math::length(in.n);
    const Vec3 n = len > 0.f ? in.n / len : in.n;
    // Two-sided lighting lights back faces with the back material and the reversed normal.
    const bool back = u.two_side && !front_facing;
    return light_colour<kSpecular>(u.light_model, material_for(u, back ? 1 : 0, in.colour), in.p,
                                   back ? -n : n);
  }

  bool fragment(const Varyings& in, pipeline::FragmentContext<Varyings>& ctx, const Uniforms& u,
                Vec4& colour) const {
    Vec4 c = lit(in, ctx.front_facing, u);
    if constexpr (kTex != TexMode::None) {
      const Vec4 t = pipeline::sample(*u.texture_image, u.sampler, in.st, ctx.dx(&Varyings::st),
                                      ctx.dy(&Varyings::st));
      c = tex_env<kTex>(c, t);
    }
    colour = c;
    return true;
  }

  // Textured: the quad's four texels at once (the same values as fragment() per lane).
  unsigned fragment_quad(pipeline::QuadContext<Varyings>& ctx, const Uniforms& u,
                         Vec4 (&colour)[4]) const requires(kTex != TexMode::None) {
    return textured_quad<kTex>(ctx, u, colour,
                               [&](const Varyings& in) { return lit(in, ctx.front_facing, u); });
  }
  void fragment_quads(pipeline::QuadBatch<Varyings>& b, const Uniforms& u) const
      requires(kTex != TexMode::None) {
    textured_quads<kTex>(b, u, [&](const Varyings& in) { return lit(in, b.front_facing, u); });
  }
};

// One draw, handed from Context to the file that instantiates the program.
struct DrawCall {
  pipeline::Framebuffer& fb;
  const pipeline::DrawState& state;
  std::span<const Vertex> vertices;
  std::span<const std::uint32_t> indices;
  bool indexed;
  const Uniforms& uniforms;
};

// Each is defined in its own file so that the program instantiations compile in parallel.
void draw_vertex_lit(const DrawCall& call, bool flat, TexMode tex);
void draw_vertex_lit_two_sided(const DrawCall& call, bool flat, TexMode tex);
void draw_pixel_lit(const DrawCall& call, Specular specular, TexMode tex);

template <class P>
void run_program(const DrawCall& c) {
  const P program{};
  if (c.indexed)
    pipeline::draw_indexed(c.fb, c.state, program, c.vertices, c.indices, c.uniforms);
  else
    pipeline::draw(c.fb, c.state, program, c.vertices, c.uniforms);
}

}  // namespace vc::gl::detail
