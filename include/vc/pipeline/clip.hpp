#pragma once
// Clipping in homogeneous clip space (before the division by w), Sutherland & Hodgman 1974:
// the polygon is clipped against one plane at a time; a new vertex where an edge crosses a
// plane gets every varying interpolated linearly in clip space (which is what perspective-
// correct interpolation needs).
//
// Planes: near z >= -w and far z <= w exactly; x and y against a guard band |x|, |y| <= g w
// much wider than the viewport (g from guard_band()), so x/y clipping is rarely needed — the
// rasteriser's bounding box does the rest; w >= kMinClipW so that the division by w is safe;
// and the user clip planes dot(plane, position) >= 0.

#include <span>

#include "vc/math/vec.hpp"
#include "vc/pipeline/state.hpp"

namespace vc::pipeline {

inline constexpr float kMinClipW = 1e-6f;
// Window coordinates stay within ±kGuardBandPixels of the viewport centre after clipping.
inline constexpr float kGuardBandPixels = 32768.f;
inline constexpr int kMaxClipVertices = 3 + 7 + kMaxClipPlanes;

struct ClipPlanes {
  // Each plane is dist(p) = dot(eq, p) where p = (x, y, z, w); inside when dist >= 0.
  math::Vec4 eq[7 + kMaxClipPlanes];
  int count = 0;
};

// The guard band factors (gx, gy) for a viewport: |x| <= gx w keeps window x within
// kGuardBandPixels of the viewport centre.
math::Vec2 guard_band(const Viewport& viewport);

// The clip planes of a draw: frustum z, guard-band x/y, w > 0, then the user planes.
ClipPlanes make_clip_planes(const DrawState& state);

inline constexpr int kWClipPlane = 6;  // the w >= kMinClipW plane

// The signed distance of clip-space position v from plane i (>= 0 inside).
inline float clip_distance(const ClipPlanes& p, int i, const float* v) {
  const math::Vec4& e = p.eq[i];
  const float d = e.x * v[0] + e.y * v[1] + e.z * v[2] + e.w * v[3];
  return i == kWClipPlane ? d - kMinClipW : d;
}

// Bit i set when vertex `clip_pos` is outside plane i (NaN counts as outside).
inline unsigned outcode(const ClipPlanes& planes, const float* clip_pos) {
  unsigned code = 0;
  for (int i = 0; i < planes.count; ++i)
    if (!(clip_distance(planes, i, clip_pos) >= 0.f)) code |= 1u << i;
  return code;
}

// Clips the convex polygon `in` (n vertices of `stride` floats, position first) against the
// planes in `mask`, writing at most kMaxClipVertices vertices to `out` (room for
// kMaxClipVertices × stride floats) and returning their count (0 if all clipped away).
// `scratch` needs the same room as `out`.
int clip_polygon(const ClipPlanes& planes, unsigned mask, const float* in, int n, int stride,
                 float* out, float* scratch);

// Clips the segment a-b: on return t0 <= t1 are the kept parameters along a -> b (a point is
// a + t (b - a)); returns false when nothing remains.
bool clip_line(const ClipPlanes& planes, unsigned mask, const float* a, const float* b, float& t0,
               float& t1);

}  // namespace vc::pipeline
