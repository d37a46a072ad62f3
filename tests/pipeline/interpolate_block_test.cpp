// detail::interpolate_block_quads (the SIMD interpolation of a block's quad varyings) against
// the rasteriser's scalar expression, bit for bit, on every Highway target: every varying
// count 1..64 (the packed two-float layout and the general one), full and partial rows of
// quads, and weights outside [0, 1] (helper lanes extrapolate).

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "../support/hwy_targets.hpp"
#include "vc/pipeline/detail/interpolate_block.hpp"
#include "vc/pipeline/program.hpp"

namespace pipeline_test::interpolate_block {

using vc::pipeline::kMaxVaryingFloats;
using vc::pipeline::detail::BlockFragments;

// The scalar definition: slot s's lane k at block pixel 2 (s % 4) + (k & 1), 2 (s / 4) + (k >> 1).
std::vector<float> expected(const float* vv, int n, const BlockFragments& f, unsigned quads) {
  std::vector<float> out;
  for (int s = 0; s < 16; ++s) {
    if (!(quads >> s & 1u)) continue;
    const int base = (s / 4) * 16 + (s % 4) * 2;
    for (int k = 0; k < 4; ++k) {
      const int pix = base + (k & 1) + (k >> 1) * 8;
      for (int i = 0; i < n; ++i)
        out.push_back(vv[i] + f.p1[pix] * vv[n + i] + f.p2[pix] * vv[2 * n + i]);
    }
  }
  return out;
}

TEST(InterpolateBlock, SameBitsAsScalarForEveryCountAndMask) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> w(-0.5f, 1.5f), v(-100.f, 100.f);
  const unsigned masks[] = {0xffffu, 0x0001u, 0x8000u, 0x00f0u, 0x1248u, 0xfff7u, 0x5a5au, 0u};
  vc::test::for_each_target([&] {
    for (int n = 1; n <= kMaxVaryingFloats; ++n) {
      BlockFragments f;
      for (int k = 0; k < 64; ++k) {
        f.p1[k] = w(rng);
        f.p2[k] = w(rng);
      }
      std::vector<float> vv(std::size_t(3 * n));
      for (float& x : vv) x = v(rng);
      for (const unsigned quads : masks) {
        SCOPED_TRACE(testing::Message() << "floats " << n << ", quads " << quads);
        const std::vector<float> want = expected(vv.data(), n, f, quads);
        // One float past the end, to see that nothing beyond the live quads is written.
        std::vector<float> got(want.size() + 1, -7.f);
        vc::pipeline::detail::interpolate_block_quads(vv.data(), n, f, quads, got.data());
        // (memcmp of an empty vector's data() would pass it a null pointer.)
        ASSERT_TRUE(want.empty() ||
                    std::memcmp(got.data(), want.data(), want.size() * sizeof(float)) == 0);
        ASSERT_EQ(got.back(), -7.f);
      }
    }
  });
}

}  // namespace pipeline_test::interpolate_block
