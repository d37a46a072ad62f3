#include "vc/gl/lighting.hpp"

#include <numbers>

namespace vc::gl {

LightTerms light_terms(const Light& l) {
  LightTerms t{};
  t.position = l.position_eye;
  t.direction = math::normalize(l.position_eye.xyz());
  const float len = math::length(l.spot_direction_eye);
  t.spot_direction = len > 0.f ? l.spot_direction_eye / len : Vec3(0.f, 0.f, -1.f);
  t.spot_exponent = l.spot_exponent;
  t.spot_cos_cutoff =
      l.spot_cutoff == 180.f ? -2.f : std::cos(l.spot_cutoff * std::numbers::pi_v<float> / 180.f);
  t.k0 = l.constant_attenuation;
  t.k1 = l.linear_attenuation;
  t.k2 = l.quadratic_attenuation;
  t.ambient = l.ambient.xyz();
  t.diffuse = l.diffuse.xyz();
  t.specular = l.specular.xyz();
  return t;
}

}  // namespace vc::gl
