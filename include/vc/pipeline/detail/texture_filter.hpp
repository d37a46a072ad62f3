#pragma once
// The sampler's SIMD kernel (src/pipeline/texture_filter_hwy.cpp, Highway with dynamic
// dispatch): the bilinear filter of the four fragments of a 2×2 quad at once, for an RGBA8
// level. Every value is the one sampler.cpp's per-fragment filter computes, by the same float
// operations in the same order (no fused multiply-adds): tests/pipeline/texture_test.cpp holds
// the two to the same bits on every Highway target.

#include "vc/core/pixel.hpp"

namespace vc::pipeline::detail {

// i mod n in [0, n) (the Repeat wrap): a mask when n is a power of two (two's complement makes
// that right for negative i too), else the remainder made non-negative.
inline int repeat_index(int i, int n) {
  if ((n & (n - 1)) == 0) return i & (n - 1);
  const int r = i % n;
  return r < 0 ? r + n : r;
}

// One level of an RGBA8 texture: width × height texels, rows tightly packed.
struct Rgba8Level {
  const u8* texels = nullptr;
  int width = 0, height = 0;
};

// Filters `count` (1 or 2) levels bilinearly at the normalised coordinates of the quad's four
// fragments, st = s0, t0, s1, t1, s2, t2, s3, t3: out[4k + c] is channel c of fragment k,
// and with two levels it is level 0's value · (1 - frac) + level 1's · frac (a linear mipmap
// blend). Under Repeat (repeat_s, repeat_t) the footprint's first texel is wrapped first, as
// the scalar filter does. Returns false, leaving `out` alone, when some fragment's footprint
// is not inside its level (the caller filters the quad one fragment at a time then), and on
// targets without 4-lane vectors.
bool bilinear_quad_rgba8(const Rgba8Level* levels, int count, float frac, bool repeat_s,
                         bool repeat_t, const float* st, float* out);

}  // namespace vc::pipeline::detail
