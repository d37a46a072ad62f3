#include "vc/pipeline/clip.hpp"

#include <algorithm>
#include <cstring>

namespace vc::pipeline {

using math::Vec4;

math::Vec2 guard_band(const Viewport& v) {
  return {std::max(1.f, kGuardBandPixels / (0.5f * v.width)),
          std::max(1.f, kGuardBandPixels / (0.5f * v.height))};
}

ClipPlanes make_clip_planes(const DrawState& s) {
  ClipPlanes p;
  const math::Vec2 g = guard_band(s.viewport);
  p.eq[p.count++] = Vec4(0, 0, 1, 1);     // near: z + w >= 0
  p.eq[p.count++] = Vec4(0, 0, -1, 1);    // far: w - z >= 0
  p.eq[p.count++] = Vec4(1, 0, 0, g.x);   // x >= -gx w
  p.eq[p.count++] = Vec4(-1, 0, 0, g.x);  // x <= gx w
  p.eq[p.count++] = Vec4(0, 1, 0, g.y);
  p.eq[p.count++] = Vec4(0, -1, 0, g.y);
  p.eq[p.count++] = Vec4(0, 0, 0, 1);  // w >= kMinClipW (distance offset below)
  for (const Vec4& u : s.clip_planes) p.eq[p.count++] = u;
  return p;
}

int clip_polygon(const ClipPlanes& planes, unsigned mask, const float* in, int n, int stride,
                 float* out, float* scratch) {
  // Ping-pong between out and scratch so the result ends in `out`.
  const int passes = __builtin_popcount(mask);
  float* bufs[2] = {passes % 2 ? out : scratch, passes % 2 ? scratch : out};
  const float* src = in;
  int count = n;
  int pass = 0;
  for (int i = 0; i < planes.count && count > 0; ++i) {
    if (!(mask & (1u << i))) continue;
    float* dst = bufs[pass % 2];
    int m = 0;
    for (int k = 0; k < count; ++k) {
      const float* a = src + k * stride;
      const float* b = src + ((k + 1) % count) * stride;
      const float da = clip_distance(planes, i, a), db = clip_distance(planes, i, b);
      const bool ina = da >= 0.f, inb = db >= 0.f;
      if (ina) {
        if (m >= kMaxClipVertices) return 0;
        std::memcpy(dst + m++ * stride, a, sizeof(float) * std::size_t(stride));
      }
      if (ina != inb) {
        if (m >= kMaxClipVertices) return 0;
        // Interpolate from the inside vertex, so an edge shared by two polygons gets the
        // same new vertex whichever polygon it belongs to.
        const float* p = ina ? a : b;
        const float* q = ina ? b : a;
        const float dp = ina ? da : db, dq = ina ? db : da;
        const float t = dp / (dp - dq);
        float* o = dst + m++ * stride;
        for (int c = 0; c < stride; ++c) o[c] = p[c] + t * (q[c] - p[c]);
      }
    }
    src = dst;
    count = m;
    ++pass;
  }
  if (count < 3) return 0;
  if (src != out) std::memcpy(out, src, sizeof(float) * std::size_t(count * stride));
  return count;
}

bool clip_line(const ClipPlanes& planes, unsigned mask, const float* a, const float* b, float& t0,
               float& t1) {
  t0 = 0.f;
  t1 = 1.f;
  for (int i = 0; i < planes.count; ++i) {
    if (!(mask & (1u << i))) continue;
    const float da = clip_distance(planes, i, a), db = clip_distance(planes, i, b);
    if (da < 0.f && db < 0.f) return false;
    if (da >= 0.f && db >= 0.f) continue;
    const float t = da / (da - db);
    if (da < 0.f)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace vc::pipeline
