// The PNG row filters' fast path (png_filter_hwy.cpp) against their scalar reference, bit for
// bit, on every Highway target: every pixel width (1..8 bytes), row lengths around the vector
// widths, rows that make the adaptive choice tie, and the reference itself on a hand-worked row.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "io/png_filter.hpp"
#include "support/hwy_targets.hpp"

namespace vc::io::test::png_filter_test {
namespace {

using detail::PngFilterChoice;

// A row of n bytes behind 8 zero bytes (the filters read bpp bytes left of the row).
struct PaddedRow {
  std::vector<std::uint8_t> bytes;
  explicit PaddedRow(std::size_t n) : bytes(8 + n, 0) {}
  std::uint8_t* data() { return bytes.data() + 8; }
};

std::vector<std::uint8_t> filter(bool fast, PaddedRow& raw, PaddedRow& prev, std::size_t n, int bpp,
                                 PngFilterChoice choice) {
  std::vector<std::uint8_t> out(n + 1, 0xAA);
  (fast ? detail::filter_png_row : detail::filter_png_row_reference)(raw.data(), prev.data(), n,
                                                                     bpp, choice, out.data());
  return out;
}

// The spec's filters on one pixel-wide (bpp 1) row, worked by hand: raw 10 20 250 under
// above 5 30 3. Paeth: a=0 b=5 c=0 -> p=5, nearest b; a=10 b=30 c=5 -> p=35, nearest b;
// a=20 b=3 c=30 -> p=-7, pa=27 pb=10 pc=37, nearest b.
TEST(PngFilter, ReferenceFollowsTheSpec) {
  PaddedRow raw(3), prev(3);
  const std::uint8_t r[3] = {10, 20, 250}, p[3] = {5, 30, 3};
  std::copy(r, r + 3, raw.data());
  std::copy(p, p + 3, prev.data());
  using V = std::vector<std::uint8_t>;
  EXPECT_EQ(filter(false, raw, prev, 3, 1, PngFilterChoice::None), (V{0, 10, 20, 250}));
  EXPECT_EQ(filter(false, raw, prev, 3, 1, PngFilterChoice::Sub), (V{1, 10, 10, 230}));
  EXPECT_EQ(filter(false, raw, prev, 3, 1, PngFilterChoice::Up), (V{2, 5, 246, 247}));
  // 10 - 5/2, 20 - (10 + 30)/2, 250 - (20 + 3)/2.
  EXPECT_EQ(filter(false, raw, prev, 3, 1, PngFilterChoice::Average), (V{3, 8, 0, 239}));
  EXPECT_EQ(filter(false, raw, prev, 3, 1, PngFilterChoice::Paeth), (V{4, 5, 246, 247}));
  // Sums of |byte as signed|: None 36, Sub 46, Up 24, Average 25, Paeth 24: the tie between
  // Up and Paeth goes to the lower type.
  EXPECT_EQ(filter(false, raw, prev, 3, 1, PngFilterChoice::Adaptive), (V{2, 5, 246, 247}));
}

TEST(PngFilter, FastPathEqualsReferenceOnEveryTarget) {
  vc::test::for_each_target([&] {
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> byte(0, 255), small(0, 3);
    for (int bpp : {1, 2, 3, 4, 6, 8})
      for (std::size_t n : {std::size_t(1), std::size_t(7), std::size_t(31), std::size_t(64),
                            std::size_t(65), std::size_t(127), std::size_t(1000)}) {
        // Noise (every Paeth case and wrap-around), near-flat rows (Sub, Up and Paeth close)
        // and equal rows (ties between filters, which go to the lower type).
        for (int kind = 0; kind < 3; ++kind) {
          PaddedRow raw(n), prev(n);
          for (std::size_t i = 0; i < n; ++i) {
            if (kind == 0) {
              raw.data()[i] = std::uint8_t(byte(rng));
              prev.data()[i] = std::uint8_t(byte(rng));
            } else if (kind == 1) {
              prev.data()[i] = std::uint8_t(100 + int(i % 17) + small(rng));
              raw.data()[i] = std::uint8_t(prev.data()[i] + small(rng) - 1);
            } else {
              raw.data()[i] = prev.data()[i] = std::uint8_t(i / std::size_t(bpp));
            }
          }
          for (auto choice :
               {PngFilterChoice::None, PngFilterChoice::Sub, PngFilterChoice::Up,
                PngFilterChoice::Average, PngFilterChoice::Paeth, PngFilterChoice::Adaptive}) {
            SCOPED_TRACE("bpp " + std::to_string(bpp) + " n " + std::to_string(n) + " kind " +
                         std::to_string(kind) + " choice " + std::to_string(int(choice)));
            ASSERT_EQ(filter(true, raw, prev, n, bpp, choice),
                      filter(false, raw, prev, n, bpp, choice));
          }
        }
      }
  });
}

}  // namespace
}  // namespace vc::io::test::png_filter_test
