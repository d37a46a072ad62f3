// The u8 table look-up's row kernels (lut_hwy.cpp: AVX-512 VBMI byte permutes on Highway's
// AVX3_DL target, the scalar loop elsewhere) held to apply_lut_reference bit for bit, on
// every Highway target, at 1 and 2 threads, on odd widths, 1–4 channels with one table and
// with a table per channel, contiguous images (one long row cut into chunks) and strided
// sub-views, in place; and the u8 point operations that run through the table held to
// their definitions the same way.
//
// Highway 1.0.3 leaves AVX3_DL out of HWY_TARGETS unless a file asks for it; this file asks,
// so that for_each_target runs the tests on the target the VBMI kernels are compiled for.
#define HWY_WANT_AVX3_DL

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "imgproc/lut_kernels.hpp"
#include "imgproc1_util.hpp"
#include "vc/core/saturate.hpp"
#include "vc/imgproc/lut.hpp"
#include "vc/imgproc/point_ops.hpp"

using namespace vc::test1::simd_names;

namespace {

// Whole images (contiguous where width × channels is a multiple of 64, so there is no row
// padding; 1024 × 70 × 1 is longer than one 64 KiB chunk of the row driver) and sub-views
// whose rows are strided and start at odd offsets. Widths around one and two vectors.
struct Inputs {
  std::vector<Image<u8>> images;
  std::vector<ImageView<const u8>> views;
};
Inputs inputs(unsigned seed) {
  Inputs in;
  const Index widths[] = {1, 7, 63, 64, 65, 127, 128, 129, 131, 256, 1921};
  for (int ch = 1; ch <= 4; ++ch)
    for (Index w : widths) in.images.push_back(random_image<u8>(w, 9, ch, seed++));
  in.images.push_back(random_image<u8>(1024, 70, 1, seed++));
  for (auto& img : in.images) {
    in.views.push_back(img.cview());
    if (img.width() > 2) in.views.push_back(img.cview().sub({1, 2, img.width() - 2, 6}));
  }
  return in;
}

std::vector<u8> random_table(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<u8> t(n);
  for (auto& v : t) v = u8(rng());
  return t;
}

void expect_lut_equals_reference(ImageView<const u8> v, const std::vector<u8>& table) {
  Image<u8> got(v.width(), v.height(), v.channels()), want(v.width(), v.height(), v.channels());
  apply_lut(v, got.view(), std::span<const u8>(table));
  apply_lut_reference<u8>(v, want.view(), std::span<const u8>(table));
  EXPECT_TRUE(same_pixels<u8>(got.cview(), want.cview()))
      << v.width() << "x" << v.height() << "x" << v.channels() << ", " << table.size()
      << " entries";
}

}  // namespace

TEST(LutSimd, VectorLookUpExactlyOnTheVbmiTarget) {
  // The dispatch reaches the VBMI kernel when (and only when) the AVX3_DL target is chosen,
  // so the tests below do exercise it on a CPU that has it.
#if HWY_ARCH_X86
  static_assert((HWY_TARGETS & HWY_AVX3_DL) != 0, "HWY_WANT_AVX3_DL did not take effect");
#endif
  bool saw_vector = false;
  for_each_target([&] {
    const bool dl = hwy::SupportedTargets() == HWY_AVX3_DL;
    EXPECT_EQ(vc::imgproc::detail::lut_u8_is_vector(), dl);
    saw_vector = saw_vector || dl;
  });
  if (hwy::SupportedTargets() & HWY_AVX3_DL) {
    EXPECT_TRUE(saw_vector);
  }
}

TEST(LutSimd, OneTableEqualsReferenceOnEveryTarget) {
  const auto in = inputs(100);
  const auto table = random_table(256, 1);
  for_each_target([&] {
    for_each_thread_count([&] {
      for (auto v : in.views) expect_lut_equals_reference(v, table);
    });
  });
}

TEST(LutSimd, TablePerChannelEqualsReferenceOnEveryTarget) {
  const auto in = inputs(200);
  for_each_target([&] {
    for_each_thread_count([&] {
      for (auto v : in.views)
        expect_lut_equals_reference(v, random_table(256 * std::size_t(v.channels()), 2));
    });
  });
}

TEST(LutSimd, InPlaceEqualsOutOfPlace) {
  for_each_target([&] {
    for (int ch = 1; ch <= 4; ++ch) {
      for (std::size_t entries : {std::size_t(256), 256 * std::size_t(ch)}) {
        auto img = random_image<u8>(1921, 5, ch, unsigned(ch));
        const auto table = random_table(entries, 3);
        const auto want = apply_lut(img.cview(), std::span<const u8>(table));
        apply_lut(img.cview(), img.view(), std::span<const u8>(table));
        EXPECT_TRUE(same_pixels<u8>(img.cview(), want.cview())) << ch << " " << entries;
      }
    }
  });
}

// Gamma, solarise, quantise and brightness/contrast are their 256-entry tables (on the VBMI
// target contrast/brightness take the table instead of the float multiply-add); each table
// entry is the definition's value, so the image must equal the per-pixel definition.
TEST(LutSimd, PointOpsThroughTheTableEqualDefinitionsOnEveryTarget) {
  const auto in = inputs(300);
  for_each_target([&] {
    for_each_thread_count([&] {
      for (auto v : in.views) {
        auto check = [&](const Image<u8>& got, const std::function<double(double)>& f) {
          Image<u8> want(v.width(), v.height(), v.channels());
          vc::imgproc::detail::point_reference<u8>(v, want.view(), f);
          EXPECT_TRUE(same_pixels<u8>(got.cview(), want.cview()))
              << v.width() << "x" << v.height() << "x" << v.channels();
        };
        check(gamma<u8>(v, 0.45), [](double x) { return 255 * std::pow(x / 255, 0.45); });
        check(solarise<u8>(v, 100), [](double x) { return x > 100 ? 255 - x : x; });
        check(quantise<u8>(v, 5),
              [](double x) { return std::min(std::floor(x * 5 / 256), 4.0) * 255 / 4; });
        check(contrast<u8>(v, 0.1, 3.5), [](double x) { return 0.1 * x + 3.5; });
        check(contrast<u8>(v, 1.5, -20), [](double x) { return 1.5 * x - 20; });
        check(brightness<u8>(v, -41.5), [](double x) { return x - 41.5; });
      }
    });
  });
}

// stretch's limits per channel come from the threaded histogram; here from the definition
// (sort the channel's N values: the lower limit is the value at index floor(qN), the upper
// one at N - 1 - floor(qN)), then each value maps through (v - lo) × M / (hi - lo).
template <class T>
Image<T> stretch_by_definition(ImageView<const T> src, double percentile) {
  Image<T> out(src.width(), src.height(), src.channels());
  for (int c = 0; c < src.channels(); ++c) {
    std::vector<T> vals;
    for (Index y = 0; y < src.height(); ++y)
      for (Index x = 0; x < src.width(); ++x) vals.push_back(src.at(x, y, c));
    std::sort(vals.begin(), vals.end());
    const std::size_t k = std::size_t(std::floor(percentile / 100 * double(vals.size())));
    const double lo = vals[k], hi = vals[vals.size() - 1 - k], m = full_scale<T>();
    for (Index y = 0; y < src.height(); ++y)
      for (Index x = 0; x < src.width(); ++x) {
        const double v = src.at(x, y, c);
        out.at(x, y, c) = saturate<T>(hi > lo ? (v - lo) * m / (hi - lo) : v);
      }
  }
  return out;
}

TEST(LutSimd, StretchEqualsDefinitionOnEveryTarget) {
  std::vector<Image<u8>> u8s;
  std::vector<Image<u16>> u16s;
  for (int ch = 1; ch <= 4; ++ch)
    for (Index w : {29, 110, 131})
      for (int k = 0; k < 4; ++k) {
        // Values in a band, so the limits are inside the range and the stretch does
        // something; each channel's minimum and maximum once, at places that move between
        // the SIMD blocks, the single vectors after them and the scalar end of a row.
        auto a = random_image<u8>(w, 17, ch, unsigned(40 + ch + 7 * k + w));
        for (Index y = 0; y < a.height(); ++y)
          for (Index i = 0; i < a.row_elements(); ++i) a.row(y)[i] = u8(60 + a.row(y)[i] / 3);
        const Index at[] = {0, w / 2, w * 2 / 3 + 1, w - 1};
        for (int c = 0; c < ch; ++c) {
          a.at(at[(k + c) % 4], (3 * k + c) % 17, c) = u8(20 + c);
          a.at(at[(k + c + 1) % 4], (5 * k + c + 1) % 17, c) = u8(200 - c);
        }
        u8s.push_back(std::move(a));
      }
  for (int ch = 1; ch <= 4; ++ch) u16s.push_back(random_image<u16>(67, 11, ch, unsigned(50 + ch)));
  for_each_target([&] {
    for_each_thread_count([&] {
      for (double p : {0.0, 5.0, 25.7}) {
        for (const auto& img : u8s) {
          for (auto v : {img.cview(), img.cview().sub({3, 1, img.width() - 5, 15})}) {
            EXPECT_TRUE(
                same_pixels<u8>(stretch<u8>(v, p).cview(), stretch_by_definition<u8>(v, p).cview()))
                << v.channels() << " channels, " << p << " %";
          }
        }
        for (const auto& img : u16s)
          EXPECT_TRUE(same_pixels<u16>(stretch<u16>(img.cview(), p).cview(),
                                       stretch_by_definition<u16>(img.cview(), p).cview()))
              << img.channels() << " channels, " << p << " %";
      }
    });
  });
}

// The u16 look-up (lut.cpp, scalar, not per target): a contiguous image of 16 MiB or more
// takes the source-prefetching loop in 1 MiB chunks, a smaller one and a strided sub-view
// the plain loop; every element is its table entry, at 1 and 2 threads, 1–4 channels, odd
// widths, and one table for all channels or one per channel.
namespace imgproc_test::lut_simd_test {

// apply_lut of the view equals apply_lut_reference.
void expect_u16_lut_equals_reference(ImageView<const u16> v, std::span<const u16> tab,
                                     const std::string& what) {
  Image<u16> got(v.width(), v.height(), v.channels());
  Image<u16> want(v.width(), v.height(), v.channels());
  apply_lut(v, got.view(), tab);
  apply_lut_reference<u16>(v, want.view(), tab);
  EXPECT_TRUE(same_pixels<u16>(got.cview(), want.cview()))
      << v.width() << "x" << v.height() << "x" << v.channels() << " " << what;
}

}  // namespace imgproc_test::lut_simd_test

TEST(LutU16, EqualsReferenceSmallLargeAndStrided) {
  std::vector<Image<u16>> images;
  images.push_back(random_image<u16>(4096, 2049, 1, 71));  // 16 MiB + 8 KiB: prefetching
  images.push_back(random_image<u16>(1365, 2049, 3, 72));  // 16 MiB + with padded rows
  for (int ch = 1; ch <= 4; ++ch)
    for (Index w : {1, 3, 5, 31, 1021}) images.push_back(random_image<u16>(w, 7, ch, 73));
  std::mt19937 rng(74);
  std::vector<u16> one(65536), per_channel(65536 * 4);
  for (auto& v : one) v = u16(rng());
  for (auto& v : per_channel) v = u16(rng());
  for_each_thread_count([&] {
    for (const auto& img : images) {
      std::vector<ImageView<const u16>> views = {img.cview()};
      if (img.width() > 2) views.push_back(img.cview().sub({1, 2, img.width() - 2, 4}));
      for (auto v : views)
        for (bool shared : {true, false}) {
          const std::span<const u16> table(shared ? one.data() : per_channel.data(),
                                           shared ? 65536 : 65536 * std::size_t(v.channels()));
          imgproc_test::lut_simd_test::expect_u16_lut_equals_reference(
              v, table, shared ? "shared" : "per channel");
        }
    }
  });
}

namespace imgproc_test::lut_simd_test {

// An image whose elements are base + (a random value below `range`), with `outliers`
// elements (at random places) set to base + range, which makes their 1024-element block
// of the kernel too wide for the register look-up; values are clipped to 65535.
Image<u16> narrow_image(Index w, Index h, int ch, unsigned base, unsigned range, int outliers,
                        unsigned seed) {
  std::mt19937 rng(seed);
  Image<u16> img(w, h, ch);
  const auto value = [&](unsigned v) { return u16(std::min(v, 65535u)); };
  for (Index y = 0; y < h; ++y)
    for (Index i = 0; i < w * ch; ++i) img.row(y)[i] = value(base + unsigned(rng() % range));
  for (int k = 0; k < outliers; ++k)
    img.row(Index(rng() % unsigned(h)))[rng() % unsigned(w * ch)] = value(base + range);
  return img;
}

// A ramp: element i of row y is base + (i · slope + y · 5) mod 2000 + a random value below
// `noise`, clipped to 65535: blocks of 1024 span far more than 256, single vectors of 32
// less than 64 where slope · 31 + noise < 64 (and not across the ramp's wrap).
Image<u16> ramp_image(Index w, Index h, int ch, unsigned base, unsigned slope, unsigned noise,
                      unsigned seed) {
  std::mt19937 rng(seed);
  Image<u16> img(w, h, ch);
  for (Index y = 0; y < h; ++y)
    for (Index i = 0; i < w * ch; ++i)
      img.row(y)[i] = u16(std::min<unsigned>(
          65535u, base + unsigned(i * slope + unsigned(y) * 5) % 2000 + unsigned(rng() % noise)));
  return img;
}

std::vector<u16> random_table16(unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<u16> table(65536);
  for (auto& v : table) v = u16(rng());
  return table;
}

// apply_lut equals apply_lut_reference on the whole image and on a strided sub-view of it,
// and in place on the whole image.
void expect_u16_lut_exact(const Image<u16>& img, std::span<const u16> tab,
                          const std::string& what) {
  std::vector<ImageView<const u16>> views = {img.cview()};
  if (img.width() > 2 && img.height() > 1)
    views.push_back(img.cview().sub({1, 1, img.width() - 2, img.height() - 1}));
  for (auto v : views) expect_u16_lut_equals_reference(v, tab, what);
  Image<u16> in_place = img.clone();
  apply_lut(in_place.cview(), in_place.view(), tab);
  Image<u16> want(img.width(), img.height(), img.channels());
  apply_lut_reference<u16>(img.cview(), want.view(), tab);
  EXPECT_TRUE(same_pixels<u16>(in_place.cview(), want.cview())) << "in place " << what;
}

}  // namespace imgproc_test::lut_simd_test

// The u16 look-up's register path (AVX-512: a block of values within 256 of each other is
// looked up by vpermt2w in the 64, 128 or 256 entries from its minimum on) held to the
// reference on every target: ranges of 1..257 values (each side of 64, 128 and 256, the
// widths of the three register tables; 257 must fall back), bases at 0, mid-range and at
// the top of the table (where the entries start below the block's minimum), blocks made
// wide by one outlier, contiguous images (blocks across rows), odd widths and strided
// sub-views, 1–4 channels, in place, at 1 and 2 threads.
TEST(LutU16, NarrowRangesEqualReferenceOnEveryTarget) {
  using namespace imgproc_test::lut_simd_test;
  const std::vector<u16> table = random_table16(75);
  struct Case {
    Index w, h;
    int ch;
    unsigned base, range;
    int outliers;
  };
  std::vector<Case> cases;
  for (unsigned base : {0u, 1000u, 65279u, 65300u, 65535u - 255u, 65535u})
    for (unsigned range : {1u, 2u, 63u, 64u, 65u, 128u, 129u, 255u, 256u, 257u}) {
      cases.push_back({512, 6, 1, base, range, 0});  // contiguous: blocks span rows
      cases.push_back({333, 5, 3, base, range, 0});  // padded rows, odd width
    }
  for (int outliers : {1, 3, 40})
    for (int ch = 1; ch <= 4; ++ch) cases.push_back({1021, 9, ch, 4000, 200, outliers});
  for (Index w : {1, 2, 31, 32, 33, 1023, 1025}) cases.push_back({w, 3, 1, 777, 256, 0});
  unsigned seed = 76;
  for_each_target([&] {
    for_each_thread_count([&] {
      for (const Case& c : cases)
        expect_u16_lut_exact(
            narrow_image(c.w, c.h, c.ch, c.base, c.range, c.outliers, seed++), table,
            "base " + std::to_string(c.base) + " range " + std::to_string(c.range) + " outliers " +
                std::to_string(c.outliers));
    });
  });
}

// The u16 look-up's vector-by-vector path (AVX-512: in a block too wide as a whole, a vector
// of 32 values within 64 of each other is looked up in the 64 entries from its minimum on)
// held to the reference on every target: ramps whose vectors span less than 64, exactly
// about 64 and more (slopes 1–3, noise up to 40), ramps reaching the top of the table (the
// entries start below the vector's minimum there), odd widths (masked last vectors),
// strided sub-views, 1–4 channels, in place, at 1 and 2 threads.
TEST(LutU16, SmoothRampsEqualReferenceOnEveryTarget) {
  using namespace imgproc_test::lut_simd_test;
  const std::vector<u16> table = random_table16(77);
  unsigned seed = 78;
  for_each_target([&] {
    for_each_thread_count([&] {
      for (unsigned base : {0u, 30000u, 63600u})
        for (unsigned slope : {1u, 2u, 3u})
          for (unsigned noise : {1u, 20u, 33u, 40u})
            for (int ch : {1, 3})
              expect_u16_lut_exact(
                  ramp_image(ch == 1 ? 1536 : 517, 4, ch, base, slope, noise, seed++), table,
                  "base " + std::to_string(base) + " slope " + std::to_string(slope) + " noise " +
                      std::to_string(noise));
    });
  });
}
