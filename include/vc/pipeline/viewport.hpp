#pragma once
// Perspective division and the viewport transform (OpenGL 4.5 §13.6.1):
//   ndc = clip.xyz / clip.w
//   window.x = viewport.x + (ndc.x + 1) · width / 2, window.y likewise,
//   window.z = near + (ndc.z + 1) · (far - near) / 2.
// 1/w is kept for perspective-correct interpolation (gl_FragCoord.w).

#include "vc/pipeline/state.hpp"

namespace vc::pipeline {

struct WindowVertex {
  float x, y, z, iw;
};

inline WindowVertex to_window(const float* clip, const Viewport& v) {
  const float iw = 1.f / clip[3];
  const float near = v.near < 0.f ? 0.f : v.near > 1.f ? 1.f : v.near;
  const float far = v.far < 0.f ? 0.f : v.far > 1.f ? 1.f : v.far;
  return {v.x + (clip[0] * iw + 1.f) * 0.5f * v.width, v.y + (clip[1] * iw + 1.f) * 0.5f * v.height,
          near + (clip[2] * iw + 1.f) * 0.5f * (far - near), iw};
}

}  // namespace vc::pipeline
