#pragma once
// Lights, materials and the light model of fixed-function GL, with GL's defaults
// (OpenGL 2.1 spec, §2.14.1 and table 2.10), and the lighting equation itself as a plain
// function that reads like the spec. The same function runs per vertex (GL_FLAT/GL_SMOOTH)
// and per fragment (the Phong and Blinn–Phong extensions).
//
// The lighting equation (§2.14.1), for one face with normal n and eye-space point p:
//   c = e_cm + a_cm a_cs + Σ_i att_i spot_i [ a_cm a_cli + (n ⊙ VP_i) d_cm d_cli
//                                             + f_i (n ⊙ ĥ_i)^s_rm s_cm s_cli ]
// with x ⊙ y = max(x · y, 0); VP_i the unit vector from p to light i (its direction for w = 0);
// att_i = 1 / (k0 + k1 d + k2 d²) for positional lights, else 1; spot_i = (-VP_i ⊙ ŝ_i)^e_i
// inside the cone (-VP_i · ŝ_i >= cos cutoff), 0 outside, 1 when the cutoff is 180°;
// f_i = 1 when n · VP_i > 0, else 0; h_i = VP_i + (0, 0, 1), or VP_i + VP_e (the unit vector
// to the eye at the origin) with a local viewer. The alpha is the material's diffuse alpha.
// Colours are clamped to [0, 1] at the end (GL's colour clamp).

#include <cmath>

#include "vc/math/vec.hpp"

namespace vc::gl {

using math::Vec3;
using math::Vec4;

inline constexpr int kMaxLights = 8;

// One light's parameters (glLight). Positions and spot directions are stored in eye space,
// transformed by the modelview in force when they were set, as GL does.
struct Light {
  Vec4 ambient{0.f, 0.f, 0.f, 1.f};
  Vec4 diffuse{0.f, 0.f, 0.f, 1.f};   // light 0: (1, 1, 1, 1)
  Vec4 specular{0.f, 0.f, 0.f, 1.f};  // light 0: (1, 1, 1, 1)
  Vec4 position_eye{0.f, 0.f, 1.f, 0.f};
  Vec3 spot_direction_eye{0.f, 0.f, -1.f};
  float spot_exponent = 0.f;  // [0, 128]
  float spot_cutoff = 180.f;  // degrees, [0, 90] or 180
  float constant_attenuation = 1.f, linear_attenuation = 0.f, quadratic_attenuation = 0.f;
};

// One face's material (glMaterial).
struct Material {
  Vec4 ambient{0.2f, 0.2f, 0.2f, 1.f};
  Vec4 diffuse{0.8f, 0.8f, 0.8f, 1.f};
  Vec4 specular{0.f, 0.f, 0.f, 1.f};
  Vec4 emission{0.f, 0.f, 0.f, 1.f};
  float shininess = 0.f;  // [0, 128]
};

// A light ready for the equation: colour products with the material are not folded in (the
// colour material may change the material per vertex), the spot cutoff is a cosine.
struct LightTerms {
  Vec4 position;        // eye space
  Vec3 direction;       // a directional light's (w = 0) unit VP, normalize(position.xyz())
  Vec3 spot_direction;  // unit, eye space
  float spot_exponent;
  float spot_cos_cutoff;  // -2 when the cutoff is 180° (every direction is inside)
  float k0, k1, k2;
  Vec3 ambient, diffuse, specular;
};

struct LightModelTerms {
  Vec3 global_ambient{0.2f, 0.2f, 0.2f};
  bool local_viewer = false;
  int count = 0;  // enabled lights, in light-number order
  LightTerms lights[kMaxLights];
};

LightTerms light_terms(const Light& light);

// How specular highlights are computed: GL's half vector (also the per-pixel Blinn–Phong
// extension), or Phong's reflection vector (r · v)^s with r = reflect(-VP, n).
enum class Specular { BlinnHalfVector, PhongReflect };

// The lighting equation above for one face: material `m`, eye-space point `p`, unit normal `n`
// facing the side being lit. Returns the clamped RGBA colour.
template <Specular S = Specular::BlinnHalfVector>
inline Vec4 light_colour(const LightModelTerms& lm, const Material& m, const Vec3& p,
                         const Vec3& n) {
  using math::dot;
  using math::normalize;
  Vec3 c = m.emission.xyz() + m.ambient.xyz() * lm.global_ambient;
  const Vec3 to_eye = lm.local_viewer ? normalize(-p) : Vec3(0.f, 0.f, 1.f);
  for (int i = 0; i < lm.count; ++i) {
    const LightTerms& l = lm.lights[i];
    Vec3 vp;
    float att = 1.f;
    if (l.position.w != 0.f) {
      vp = l.position.xyz() / l.position.w - p;
      const float d = math::length(vp);
      vp = d > 0.f ? vp / d : Vec3(0.f, 0.f, 1.f);
      att = 1.f / (l.k0 + l.k1 * d + l.k2 * d * d);
    } else {
      vp = l.direction;  // the same for every point: normalised once per draw
    }
    float spot = 1.f;
    if (l.spot_cos_cutoff > -1.5f) {
      const float sd = -dot(vp, l.spot_direction);
      spot = sd >= l.spot_cos_cutoff ? std::pow(std::max(sd, 0.f), l.spot_exponent) : 0.f;
    }
    const float scale = att * spot;
    if (scale == 0.f) continue;
    const float n_dot_vp = dot(n, vp);
    Vec3 term = m.ambient.xyz() * l.ambient;
    // A zero specular product adds +0 (whenever the power is finite, which it is for unit
    // normals): skip its half vector and power, the dearest part of the equation (GL's default
    // material has no specular).
    const Vec3 specular = m.specular.xyz() * l.specular;
    const bool has_specular = specular.x != 0.f || specular.y != 0.f || specular.z != 0.f;
    if (n_dot_vp > 0.f) term += n_dot_vp * (m.diffuse.xyz() * l.diffuse);
    if (n_dot_vp > 0.f && has_specular) {
      float s_dot;
      if constexpr (S == Specular::BlinnHalfVector) {
        s_dot = dot(n, normalize(vp + to_eye));
      } else {
        const Vec3 r = 2.f * n_dot_vp * n - vp;
        s_dot = dot(r, to_eye);
      }
      // pow(x, 0) is 1 exactly.
      if (s_dot > 0.f) term += (m.shininess == 0.f ? 1.f : std::pow(s_dot, m.shininess)) * specular;
    }
    c += scale * term;
  }
  return math::clamp(Vec4(c, m.diffuse.w), 0.f, 1.f);
}

}  // namespace vc::gl
