// The RGBA8 block write kernels (write_block_rgba8, write_block_quads_rgba8,
// write_block_interpolated_rgba8) without blending, against unorm8_branchless pixel by pixel on
// every Highway target: NaN, ±0, ±infinity, negatives, values above 1, subnormals and values
// either side of the rounding steps, under full and partial masks (pixels outside the mask
// keep their bytes).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "../support/hwy_targets.hpp"
#include "vc/pipeline/detail/rasterise_block.hpp"
#include "vc/pipeline/framebuffer.hpp"

namespace pipeline_test::block_write {

using vc::u8;
using vc::pipeline::unorm8_branchless;
using vc::pipeline::detail::BlockFragments;

constexpr int kRowBytes = 40;  // wider than the block's 32 bytes: rows are strided

// Channel values that probe every branch and rounding of unorm8.
std::vector<float> specials() {
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float> v = {std::nanf(""),
                          -std::nanf(""),
                          0.f,
                          -0.f,
                          inf,
                          -inf,
                          -1.f,
                          -1e-30f,
                          1.f,
                          1.0000001f,
                          2.f,
                          1e30f,
                          std::numeric_limits<float>::denorm_min(),
                          0.5f / 255.f,
                          std::nextafter(0.5f / 255.f, 0.f),
                          254.5f / 255.f,
                          std::nextafter(254.5f / 255.f, 1.f),
                          0.999f};
  for (int i = 0; v.size() < 256; ++i) v.push_back(float(i % 300) / 283.f - 0.05f);
  return v;
}

const std::uint64_t kMasks[] = {~std::uint64_t(0), 0x5555aaaa5555aaaaull, 0x00000000ff0000ffull,
                                0x8000000000000001ull, 0x0123456789abcdefull};

// The block at dst after writing `want(k, c)` to the pixels of mask over a pattern.
template <class Want>
std::vector<u8> expected(std::uint64_t mask, const Want& want) {
  std::vector<u8> out(8 * kRowBytes);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = u8(i * 7 + 3);
  for (int k = 0; k < 64; ++k)
    if (mask >> k & 1u)
      for (int c = 0; c < 4; ++c)
        out[std::size_t((k / 8) * kRowBytes + (k % 8) * 4 + c)] = want(k, c);
  return out;
}

std::vector<u8> pattern() {
  return expected(0, [](int, int) { return u8(0); });
}

TEST(BlockWrite, ReplaceKernelsMatchScalarUnorm8) {
  const std::vector<float> v = specials();
  // Pixel k, channel c: v[4 k + c] (a pixel-order colour array).
  const auto want = [&](int k, int c) { return unorm8_branchless(v[std::size_t(4 * k + c)]); };
  // The same colours per quad slot: slot s, lane j at block pixel 2 (s % 4) + (j & 1),
  // 2 (s / 4) + (j >> 1).
  alignas(64) float quads[16][16];
  for (int s = 0; s < 16; ++s)
    for (int j = 0; j < 4; ++j) {
      const int k = (2 * (s / 4) + (j >> 1)) * 8 + 2 * (s % 4) + (j & 1);
      std::memcpy(quads[s] + 4 * j, v.data() + 4 * k, 4 * sizeof(float));
    }
  const float* slots[16];
  for (int s = 0; s < 16; ++s) slots[s] = quads[s];
  vc::test::for_each_target([&] {
    for (const std::uint64_t mask : kMasks) {
      SCOPED_TRACE(testing::Message() << "mask " << std::hex << mask);
      const std::vector<u8> ref = expected(mask, want);
      std::vector<u8> got = pattern();
      vc::pipeline::detail::write_block_rgba8(v.data(), mask, got.data(), kRowBytes, false);
      EXPECT_EQ(got, ref);
      got = pattern();
      vc::pipeline::detail::write_block_quads_rgba8(slots, mask, got.data(), kRowBytes, false);
      EXPECT_EQ(got, ref);
    }
  });
}

TEST(BlockWrite, InterpolatedReplaceMatchesScalarUnorm8) {
  // Channel c of pixel k is v0[c] + p1[k] d1[c] + p2[k] d2[c]: with d1 = 1 and d2 = 0 it is
  // the special value p1[k] itself, and with d2 = 0.5 an interpolation.
  const std::vector<float> v = specials();
  BlockFragments f;
  for (int k = 0; k < 64; ++k) {
    f.p1[k] = v[std::size_t(k * 3 % 256)];
    f.p2[k] = float(k) / 63.f;
  }
  const float v0[4] = {0.f, 0.25f, -0.f, 1.f}, d1[4] = {1.f, -1.f, 0.5f, 1.f},
              d2[4] = {0.f, 0.5f, 0.75f, -1.f};
  const auto want = [&](int k, int c) {
    return unorm8_branchless(v0[c] + f.p1[k] * d1[c] + f.p2[k] * d2[c]);
  };
  vc::test::for_each_target([&] {
    for (const std::uint64_t mask : kMasks) {
      SCOPED_TRACE(testing::Message() << "mask " << std::hex << mask);
      std::vector<u8> got = pattern();
      vc::pipeline::detail::write_block_interpolated_rgba8(f, mask, v0, d1, d2, got.data(),
                                                           kRowBytes, false);
      EXPECT_EQ(got, expected(mask, want));
    }
  });
}

TEST(BlockWrite, InterpolatedBlendMatchesScalarBlend) {
  // As above, blended over the stored pattern with SrcAlpha, OneMinusSrcAlpha, Add as
  // rasterise.hpp's write_colour_fast: the source clamped to [0, 1] (NaN stays NaN there, and
  // unorm8 makes it 0), the stored byte as c / 255.
  const std::vector<float> v = specials();
  BlockFragments f;
  for (int k = 0; k < 64; ++k) {
    f.p1[k] = v[std::size_t(k * 5 % 256)];
    f.p2[k] = v[std::size_t(k * 7 % 256)];
  }
  const float v0[4] = {0.f, 0.25f, -0.f, 0.5f}, d1[4] = {1.f, -1.f, 0.5f, 0.5f},
              d2[4] = {0.f, 0.5f, 0.75f, 0.f};
  const std::vector<u8> before = pattern();
  const auto want = [&](int k, int c) {
    const auto clamp01 = [](float x) { return std::min(std::max(x, 0.f), 1.f); };
    const auto src = [&](int ch) { return clamp01(v0[ch] + f.p1[k] * d1[ch] + f.p2[k] * d2[ch]); };
    const float fs = src(3);
    const float stored = float(before[std::size_t((k / 8) * kRowBytes + (k % 8) * 4 + c)]) / 255.f;
    return unorm8_branchless(src(c) * fs + stored * (1.f - fs));
  };
  vc::test::for_each_target([&] {
    for (const std::uint64_t mask : kMasks) {
      SCOPED_TRACE(testing::Message() << "mask " << std::hex << mask);
      std::vector<u8> got = before;
      vc::pipeline::detail::write_block_interpolated_rgba8(f, mask, v0, d1, d2, got.data(),
                                                           kRowBytes, true);
      EXPECT_EQ(got, expected(mask, want));
    }
  });
}

}  // namespace pipeline_test::block_write
