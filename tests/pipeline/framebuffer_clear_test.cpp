// Framebuffer clears against their definition, every element: RGBA8 (unorm8 of the clamped
// colour), RGBA32F (the colour clamped to [0, 1]) and depth (clamped, NaN -> 0), at sizes that
// are not multiples of the fill's 64-byte copies nor of its 256 KiB chunks, at 1 and 2 threads.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "vc/core/parallel.hpp"
#include "vc/pipeline/framebuffer.hpp"

namespace pipeline_test::framebuffer_clear {

using namespace vc::pipeline;

TEST(FramebufferClear, EveryElementAtOddSizesAndThreadCounts) {
  const int sizes[][2] = {{1, 1}, {3, 5}, {301, 203}, {1920, 37}};
  for (const int threads : {1, 2}) {
    vc::set_threads(threads);
    for (const auto& wh : sizes) {
      SCOPED_TRACE(testing::Message() << wh[0] << "x" << wh[1] << ", " << threads << " threads");
      FramebufferDesc desc{wh[0], wh[1]};
      desc.colour = {ColourFormat::RGBA8, ColourFormat::RGBA32F};
      Framebuffer fb(desc);
      fb.clear_colour({0.2f, -1.f, 7.f, 0.5f});
      fb.clear_depth(0.25f);
      const std::size_t n = std::size_t(wh[0]) * std::size_t(wh[1]);
      const vc::u8 want8[4] = {unorm8_from_float(0.2f), 0, 255, unorm8_from_float(0.5f)};
      const float want32[4] = {0.2f, 0.f, 1.f, 0.5f};
      for (std::size_t i = 0; i < n; ++i) {
        ASSERT_EQ(std::memcmp(fb.colour8(0) + 4 * i, want8, 4), 0) << i;
        ASSERT_EQ(std::memcmp(fb.colour32(1) + 4 * i, want32, sizeof want32), 0) << i;
        ASSERT_EQ(fb.depth()[i], 0.25f) << i;
      }
      fb.clear_depth(std::nanf(""));
      for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(fb.depth()[i], 0.f) << i;
    }
  }
  vc::set_threads(0);
}

}  // namespace pipeline_test::framebuffer_clear
