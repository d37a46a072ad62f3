#pragma once
// Triangle setup: from three window-space vertices to edge functions in fixed point with
// 8 sub-pixel bits (Pineda 1988, "A parallel algorithm for polygon rasterization"), the fill
// rule, the pixel bounding box, and the interpolation set-up for depth and varyings.
//
// Fill rule: a pixel centre exactly on an edge belongs to the triangle when the edge is a left
// edge or a bottom edge (in GL's y-up window space; the image of D3D's top-left rule under a
// vertical flip), so two triangles that share an edge never both cover, nor both miss, a pixel
// centre on it. Coordinates are snapped to 1/256 pixel first, which makes the test exact.

#include <cmath>

#include "vc/pipeline/detail/frame.hpp"
#include "vc/pipeline/viewport.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace vc::pipeline {

// Snaps a window coordinate to fixed point (round to nearest 1/256 pixel, ties to even).
// v · 256 is exact in double; cvtsd2si rounds it in the default rounding mode exactly as
// llrint does, without the call llrint costs when errno semantics keep it out of line.
inline std::int64_t to_fixed(float v) {
  const double f = double(v) * double(detail::kSubPixel);
#if defined(__SSE2__) && defined(__x86_64__)
  return _mm_cvtsd_si64(_mm_set_sd(f));
#else
  return std::llrint(f);
#endif
}

// Twice the signed area of the snapped triangle (positive = counter-clockwise, y up).
std::int64_t fixed_area2(const WindowVertex& v0, const WindowVertex& v1, const WindowVertex& v2);
// The same from snapped coordinates.
inline std::int64_t fixed_area2(const std::int64_t X[3], const std::int64_t Y[3]) {
  return (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
}

// Sets up `out` for the triangle v (counter-clockwise order required: area2 > 0) clipped to
// `clip`. z_offset is added to the depth (polygon offset, already computed). Returns false when
// no pixel centre can be covered (empty box).
bool setup_triangle(const WindowVertex v[3], float z_offset, const detail::PixelRect& clip,
                    detail::TriangleSetup& out);
// The same when the vertices are already snapped: X[i] = to_fixed(v[i].x), Y[i] likewise.
bool setup_triangle(const WindowVertex v[3], const std::int64_t X[3], const std::int64_t Y[3],
                    float z_offset, const detail::PixelRect& clip, detail::TriangleSetup& out);

// glPolygonOffset: factor · max(|∂z/∂x|, |∂z/∂y|) + units · r, r = the resolution of a 32-bit
// float depth buffer at the largest depth of the triangle (2^(e - 23) for exponent e).
float polygon_offset(const WindowVertex v[3], float factor, float units);

}  // namespace vc::pipeline
