#pragma once
// The general fixed-function program: every state the common programs (programs.hpp) leave
// out, as run-time choices in one program, chosen by Context::draw only while one of those
// states is on (so the common programs, and their compile time, stay as they are):
//
//  - texturing of 1D and 2D textures in any base format with the five environments of GL 1.3's
//    table 3.22 (BLEND with GL_TEXTURE_ENV_COLOR, ADD), texture coordinates generated
//    (OBJECT_LINEAR, EYE_LINEAR, SPHERE_MAP; §2.11.4), through the texture matrix and divided
//    by q per fragment (projective texturing);
//  - the secondary colour of GL_SEPARATE_SPECULAR_COLOR, added after texturing (§3.9);
//  - fog (§3.10) per fragment of the eye distance |z_eye| per vertex, as Mesa's llvmpipe;
//  - the alpha test (§4.1.4);
//  - lighting per vertex (GL) or per fragment (the Phong and Blinn–Phong extensions).
//
// kFlat is GL_FLAT: the colours are the provoking vertex's.

#include <cmath>

#include "programs.hpp"
#include "vc/gl/state.hpp"
#include "vc/gl/texture.hpp"
#include "vc/pipeline/fragment_ops.hpp"

namespace vc::gl::detail {

struct GeneralUniforms : Uniforms {
  // Lighting: per vertex, or per fragment with `specular`; the secondary colour apart.
  bool per_pixel = false;
  Specular specular = Specular::BlinnHalfVector;
  bool separate_specular = false;
  // Texturing (texture_image and sampler of Uniforms).
  bool textured = false;
  bool one_d = false;
  BaseFormat base = BaseFormat::RGBA;
  TexEnv env = TexEnv::Modulate;
  Vec4 env_colour;
  bool gen[4] = {false, false, false, false};
  TexGen tex_gen[4];
  // Fog: f = c · scale + bias (linear), exp2(-c · k), exp2(-(c · k)²) (Mesa's constants).
  bool fog = false;
  FogMode fog_mode = FogMode::Exp;
  float fog_scale = 0.f, fog_bias = 0.f, fog_k = 0.f;
  Vec3 fog_colour;
  // Alpha test.
  bool alpha_test = false;
  pipeline::CompareFunc alpha_func = pipeline::CompareFunc::Always;
  float alpha_ref = 0.f;
};

struct GeneralVaryings {
  Vec4 front, back;            // 0..7: primary colours
  Vec3 spec_front, spec_back;  // 8..13: secondary colours
  Vec4 stq;                    // 14..17: texture coordinates
  Vec3 p, n;                   // 18..23: eye position and normal (per-fragment lighting)
  Vec4 colour;                 // 24..27: the vertex colour (per-fragment lighting)
  float fog;                   // 28: eye distance
};

// GL 1.3 table 3.22: the texture function of `env` for a texel t of base format `f` (as the
// fetch returns it) on the fragment colour c; Cc the environment colour.
inline Vec4 tex_function(TexEnv env, BaseFormat f, const Vec4& c, const Vec4& t, const Vec4& cc) {
  const bool rgb = has_colour(f), alpha = has_alpha(f);
  const bool intensity = f == BaseFormat::Intensity;
  Vec3 C = c.xyz();
  float A = c.w;
  switch (env) {
    case TexEnv::Replace:
      if (rgb) C = t.xyz();
      if (alpha) A = t.w;
      break;
    case TexEnv::Modulate:
      if (rgb) C = c.xyz() * t.xyz();
      if (alpha) A = c.w * t.w;
      break;
    case TexEnv::Decal:
      // RGB and RGBA only; the others leave the fragment as it is (as Mesa, after
      // NV_texture_shader: GL calls them undefined).
      if (f == BaseFormat::RGB) C = t.xyz();
      if (f == BaseFormat::RGBA) C = c.xyz() * (1.f - t.w) + t.xyz() * t.w;
      break;
    case TexEnv::Blend:
      if (rgb) C = c.xyz() * (Vec3(1.f) - t.xyz()) + cc.xyz() * t.xyz();
      if (intensity)
        A = c.w * (1.f - t.w) + cc.w * t.w;
      else if (alpha)
        A = c.w * t.w;
      break;
    case TexEnv::Add:
      if (rgb) C = math::min(c.xyz() + t.xyz(), Vec3(1.f));
      if (intensity)
        A = std::min(c.w + t.w, 1.f);
      else if (alpha)
        A = c.w * t.w;
      break;
  }
  return {C, A};
}

template <bool kFlat>
struct General {
  using Uniforms = GeneralUniforms;
  using Varyings = GeneralVaryings;
  static constexpr bool may_discard = true;  // the alpha test
  static constexpr bool writes_depth = false;
  static constexpr std::uint64_t flat_mask = kFlat ? 0x3fffu : 0u;  // floats 0..13

  Vec4 vertex(const Vertex& in, Varyings& out, const Uniforms& u) const {
    const Vec4 pe = u.modelview * in.position;
    const Vec3 p = pe.xyz();
    const Vec3 n = eye_normal(u, in.normal);
    out.spec_front = out.spec_back = Vec3(0.f);
    if (u.lighting && !u.per_pixel) {
      const Material mf = material_for(u, 0, in.colour);
      if (u.separate_specular) {
        out.front =
            light_colour<Specular::BlinnHalfVector, true>(u.light_model, mf, p, n, &out.spec_front);
        if (u.two_side)
          out.back = light_colour<Specular::BlinnHalfVector, true>(
              u.light_model, material_for(u, 1, in.colour), p, -n, &out.spec_back);
      } else {
        out.front = light_colour(u.light_model, mf, p, n);
        if (u.two_side)
          out.back = light_colour(u.light_model, material_for(u, 1, in.colour), p, -n);
      }
      if (!u.two_side) {
        out.back = out.front;
        out.spec_back = out.spec_front;
      }
    } else {
      out.front = out.back = math::clamp(in.colour, 0.f, 1.f);
    }
    out.p = p;
    out.n = u.normal_matrix * in.normal;
    out.colour = in.colour;
    if (u.textured) {
      Vec4 tc = in.texcoord;
      for (int i = 0; i < 4; ++i) {
        if (!u.gen[i]) continue;
        const TexGen& g = u.tex_gen[i];
        switch (g.mode) {
          case TexGenMode::ObjectLinear:
            tc[i] = math::dot(g.object_plane, in.position);
            break;
          case TexGenMode::EyeLinear:
            tc[i] = math::dot(g.eye_plane, pe);
            break;
          case TexGenMode::SphereMap: {
            // r = u - 2 n (n · u) for the unit vector u to the vertex; m = 2 |r + (0, 0, 1)|.
            const Vec3 uu = math::normalize(p);
            const Vec3 r = uu - 2.f * math::dot(n, uu) * n;
            const float m = 2.f * std::sqrt(r.x * r.x + r.y * r.y + (r.z + 1.f) * (r.z + 1.f));
            tc[i] = (i == 0 ? r.x : r.y) / m + 0.5f;
            break;
          }
        }
      }
      out.stq = u.texture_matrix_identity ? tc : u.texture * tc;
    }
    out.fog = std::fabs(pe.z);
    return u.mvp * in.position;
  }

  // Texture coordinates of a fragment after the division by q (t = 1/2 for 1D).
  static Vec2 st_of(const Varyings& v, const Uniforms& u) {
    return {v.stq.x / v.stq.w, u.one_d ? 0.5f : v.stq.y / v.stq.w};
  }

  bool fragment(const Varyings& in, pipeline::FragmentContext<Varyings>& ctx, const Uniforms& u,
                Vec4& colour) const {
    const bool back = u.two_side && !ctx.front_facing;
    Vec4 c;
    Vec3 spec(0.f);
    if (u.lighting && u.per_pixel) {
      const float len = math::length(in.n);
      const Vec3 nn = len > 0.f ? in.n / len : in.n;
      const Material m = material_for(u, back ? 1 : 0, in.colour);
      const Vec3 np = back ? -nn : nn;
      if (u.specular == Specular::PhongReflect)
        c = u.separate_specular
                ? light_colour<Specular::PhongReflect, true>(u.light_model, m, in.p, np, &spec)
                : light_colour<Specular::PhongReflect>(u.light_model, m, in.p, np);
      else
        c = u.separate_specular
                ? light_colour<Specular::BlinnHalfVector, true>(u.light_model, m, in.p, np, &spec)
                : light_colour(u.light_model, m, in.p, np);
    } else {
      c = back ? in.back : in.front;
      spec = back ? in.spec_back : in.spec_front;
    }
    if (u.textured) {
      const Vec2 s0 = st_of(ctx.quad[0], u), s1 = st_of(ctx.quad[1], u), s2 = st_of(ctx.quad[2], u);
      const Vec4 t = pipeline::sample(*u.texture_image, u.sampler, st_of(in, u), s1 - s0, s2 - s0);
      c = tex_function(u.env, u.base, c, t, u.env_colour);
    }
    if (u.separate_specular) c = Vec4(c.xyz() + spec, c.w);
    c = math::clamp(c, 0.f, 1.f);
    if (u.fog) {
      float f;
      switch (u.fog_mode) {
        case FogMode::Linear:
          f = in.fog * u.fog_scale + u.fog_bias;
          break;
        case FogMode::Exp:
          f = std::exp2(-(in.fog * u.fog_k));
          break;
        default: {
          const float x = in.fog * u.fog_k;
          f = std::exp2(-(x * x));
          break;
        }
      }
      f = std::clamp(f, 0.f, 1.f);
      c = Vec4(u.fog_colour + f * (c.xyz() - u.fog_colour), c.w);
    }
    if (u.alpha_test && !pipeline::compare(u.alpha_func, c.w, u.alpha_ref)) return false;
    colour = c;
    return true;
  }
};

void draw_general(const DrawCall& call, bool flat);

}  // namespace vc::gl::detail
