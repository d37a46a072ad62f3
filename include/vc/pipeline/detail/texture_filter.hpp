#pragma once
// The sampler's SIMD kernel (src/pipeline/texture_filter_hwy.cpp, Highway with dynamic
// dispatch): the bilinear filter of the fragments of up to 16 2×2 quads at once, for an RGBA8
// texture. Every value is the one sampler.cpp's per-fragment filter computes, by the same float
// operations in the same order (no fused multiply-adds): tests/pipeline/texture_test.cpp holds
// the two to the same bits on every Highway target.

#include <cstdint>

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
  const u8* texels;
  int width, height;
};

// What a quad's λ chose: `count` (1 or 2) levels, blended as level 0 · (1 - frac) + level 1 ·
// frac (a linear mipmap); count 0 leaves the quad to the caller.
// No member initialisers: the sampler fills an array of them per block, field by field.
struct QuadLevels {
  Rgba8Level level[2];
  float frac;
  int count;
};

// The most quads one call filters (an 8×8 block's).
inline constexpr int kMaxFilterQuads = 16;

// Filters the quads q < n (n <= kMaxFilterQuads) bilinearly at the normalised coordinates of
// their four fragments, fragment k of quad q at st[(4q + k) · st_stride] (s, then t; lanes as
// QuadContext; st_stride >= 2, 2 for packed pairs): out[16q + 4k + c] is channel c of
// fragment k of quad q. Under Repeat
// (repeat_s, repeat_t) the footprint's first texel is wrapped first, as the scalar filter does.
// Returns the quads done (bit q); a quad is left alone when its count is 0, when some
// fragment's footprint is not inside its level (the caller filters it one fragment at a time
// then), and on targets without 4-lane vectors. Quads are filtered four at a time, so that
// their independent chains overlap.
std::uint32_t bilinear_quads_rgba8(const QuadLevels* quads, int n, bool repeat_s, bool repeat_t,
                                   const float* st, float* out, int st_stride = 2);

}  // namespace vc::pipeline::detail
