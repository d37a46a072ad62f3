// The u8 <-> f32 SIMD kernels held to convert_reference() bit for bit, on every Highway target
// this binary has code for and this CPU can run (hwy::SetSupportedTargetsForTest), on odd
// widths, strided and flipped views, and NaN, infinities and huge values.
#include <gtest/gtest.h>
#include <hwy/targets.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "vc/core/convert.hpp"
#include "vc/core/parallel.hpp"

using namespace vc;

namespace {

// The targets to test: compiled into the binary (HWY_TARGETS) and runnable here.
std::vector<int64_t> targets_to_test() {
  std::vector<int64_t> out;
  const int64_t all = HWY_TARGETS & hwy::SupportedTargets();
  for (int64_t bits = all; bits != 0; bits &= bits - 1) out.push_back(bits & -bits);
  return out;
}

// Runs body once per target, with dispatch restricted to that target.
template <class F>
void for_each_target(F&& body) {
  const auto targets = targets_to_test();
  ASSERT_FALSE(targets.empty());
  for (int64_t t : targets) {
    hwy::SetSupportedTargetsForTest(t);
    SCOPED_TRACE(std::string("Highway target ") + hwy::TargetName(t));
    EXPECT_STREQ(simd_target_name(), hwy::TargetName(t));  // the mock is in force
    body();
  }
  hwy::SetSupportedTargetsForTest(0);
}

bool same_bits(float a, float b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

template <PixelType T>
void expect_identical(ImageView<const T> a, ImageView<const T> b) {
  ASSERT_EQ(a.size(), b.size());
  for (Index y = 0; y < a.height(); ++y)
    for (Index i = 0; i < a.row_elements(); ++i) {
      if constexpr (std::is_same_v<T, f32>) {
        ASSERT_TRUE(same_bits(a.row(y)[i], b.row(y)[i]))
            << "at row " << y << " element " << i << ": " << a.row(y)[i] << " vs " << b.row(y)[i];
      } else {
        ASSERT_EQ(int(a.row(y)[i]), int(b.row(y)[i])) << "at row " << y << " element " << i;
      }
    }
}

const Index kWidths[] = {1, 2, 3, 7, 8, 15, 16, 17, 31, 32, 33, 63, 64, 65, 100, 257};
const float kScaleOffset[][2] = {{1, 0},    {1.f / 255, 0}, {255, 0},    {2.5f, -3.25f},
                                 {-1, 255}, {0.1f, 0.5f},   {1e-30f, 0}, {3e38f, 0}};

std::vector<float> special_floats() {
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  return {nan,
          -nan,
          inf,
          -inf,
          1e30f,
          -1e30f,
          3e9f,
          -3e9f,
          2147483648.f,
          255.5f,
          254.5f,
          253.5f,
          0.5f,
          1.5f,
          2.5f,
          -0.5f,
          -0.0f,
          0.49999997f,
          255.49998f,
          256.f,
          -1.f,
          std::numeric_limits<float>::denorm_min(),
          std::numeric_limits<float>::max()};
}

}  // namespace

TEST(ConvertSimd, TargetsAreTested) {
  // At least the baseline target and, on x86 machines like the CI's, an AVX2 one.
  const auto t = targets_to_test();
  std::string names;
  for (int64_t x : t) names += std::string(hwy::TargetName(x)) + " ";
  std::cout << "[          ] testing Highway targets: " << names << "\n";
  EXPECT_GE(t.size(), 1u);
}

TEST(ConvertSimd, U8ToF32MatchesReferenceOnEveryTarget) {
  std::mt19937 rng(1);
  for_each_target([&] {
    for (Index w : kWidths)
      for (int ch = 1; ch <= 4; ++ch) {
        Image<u8> src(w, 5, ch);
        for (Index y = 0; y < 5; ++y)
          for (Index i = 0; i < src.row_elements(); ++i) src.row(y)[i] = u8(rng());
        for (const auto& so : kScaleOffset) {
          Image<f32> fast(w, 5, ch), ref(w, 5, ch);
          convert<u8, f32>(src.cview(), fast.view(), so[0], so[1]);
          convert_reference<u8, f32>(src.cview(), ref.view(), so[0], so[1]);
          expect_identical<f32>(fast.cview(), ref.cview());
        }
      }
  });
}

TEST(ConvertSimd, F32ToU8MatchesReferenceOnEveryTarget) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> d(-100, 400);
  const auto special = special_floats();
  for_each_target([&] {
    for (Index w : kWidths)
      for (int ch = 1; ch <= 4; ++ch) {
        Image<f32> src(w, 6, ch);
        for (Index y = 0; y < 6; ++y)
          for (Index i = 0; i < src.row_elements(); ++i) {
            // Rows: random reals, exact halves (rounding ties), and the special values.
            float v = d(rng);
            if (y == 1) v = std::floor(v) + 0.5f;
            if (y >= 2) v = special[std::size_t(rng() % special.size())];
            src.row(y)[i] = v;
          }
        for (const auto& so : kScaleOffset) {
          Image<u8> fast(w, 6, ch), ref(w, 6, ch);
          convert<f32, u8>(src.cview(), fast.view(), so[0], so[1]);
          convert_reference<f32, u8>(src.cview(), ref.view(), so[0], so[1]);
          expect_identical<u8>(fast.cview(), ref.cview());
        }
      }
  });
}

TEST(ConvertSimd, SpecialValuesSaturateAsDefined) {
  // saturate<u8>: round half to even, clamp to 0..255, NaN -> 0.
  const float inf = std::numeric_limits<float>::infinity();
  const float in[] = {NAN, inf, -inf, 1e30f, -1e30f, 255.5f, 254.5f, 0.5f, 1.5f, -0.5f, 127.4f};
  const u8 want[] = {0, 255, 0, 255, 0, 255, 254, 0, 2, 0, 127};
  const Index n = Index(std::size(in));
  for_each_target([&] {
    // Repeat the values so that both the vector body and the scalar tail see them.
    Image<f32> src(n * 9, 1, 1);
    for (Index i = 0; i < src.width(); ++i) src.at(i, 0) = in[i % n];
    Image<u8> dst(n * 9, 1, 1);
    convert<f32, u8>(src.cview(), dst.view());
    for (Index i = 0; i < dst.width(); ++i)
      ASSERT_EQ(int(dst.at(i, 0)), int(want[i % n])) << "input " << in[i % n];
  });
}

TEST(ConvertSimd, StridedSubAndFlippedViews) {
  std::mt19937 rng(3);
  Image<u8> big(101, 37, 3);
  for (Index y = 0; y < big.height(); ++y)
    for (Index i = 0; i < big.row_elements(); ++i) big.row(y)[i] = u8(rng());
  for_each_target([&] {
    // A sub-view starting at an odd column (unaligned), written into a flipped view.
    const auto src = big.cview().sub({3, 2, 71, 30});
    Image<f32> fdst(71, 30, 3), fref(71, 30, 3);
    convert<u8, f32>(src, fdst.view().flipped_vertically(), 0.5f, 1.f);
    convert_reference<u8, f32>(src, fref.view().flipped_vertically(), 0.5f, 1.f);
    expect_identical<f32>(fdst.cview(), fref.cview());
    EXPECT_EQ(fdst.at(0, 29, 0), float(big.at(3, 2, 0)) * 0.5f + 1.f);  // flipped: last row

    Image<u8> back(71, 30, 3), bref(71, 30, 3);
    convert<f32, u8>(fdst.cview().flipped_vertically().sub({0, 0, 71, 30}), back.view(), 2.f, -2.f);
    convert_reference<f32, u8>(fdst.cview().flipped_vertically(), bref.view(), 2.f, -2.f);
    expect_identical<u8>(back.cview(), bref.cview());
    for (Index y = 0; y < 30; ++y)
      for (Index i = 0; i < 71 * 3; ++i) ASSERT_EQ(back.row(y)[i], src.row(y)[i]);
  });
}

TEST(ConvertSimd, RoundTripIsExactForEveryByte) {
  // k / 255 * 255 must round back to k for all 256 values (the gallery's round trip).
  Image<u8> all(256, 1, 1);
  for (Index i = 0; i < 256; ++i) all.at(i, 0) = u8(i);
  for_each_target([&] {
    const auto f = convert_to<f32, u8>(all.cview(), 1.f / 255.f);
    const auto back = convert_to<u8, f32>(f.cview(), 255.f);
    for (Index i = 0; i < 256; ++i) ASSERT_EQ(int(back.at(i, 0)), int(i));
  });
}

TEST(ConvertSimd, ResultsDoNotDependOnThreadCount) {
  std::mt19937 rng(4);
  Image<f32> src(1920, 200, 3);
  std::uniform_real_distribution<float> d(-10, 300);
  for (Index y = 0; y < src.height(); ++y)
    for (Index i = 0; i < src.row_elements(); ++i) src.row(y)[i] = d(rng);
  std::vector<Image<u8>> out;
  for (int n : {1, 2, 7}) {
    set_threads(n);
    out.push_back(convert_to<u8, f32>(src.cview(), 0.9f, 3.f));
  }
  set_threads(0);
  expect_identical<u8>(out[0].cview(), out[1].cview());
  expect_identical<u8>(out[0].cview(), out[2].cview());
}

TEST(ConvertSimd, MismatchedShapesAreRefused) {
  Image<u8> a(4, 4, 3);
  Image<f32> b(4, 4, 1), c(5, 4, 3);
  EXPECT_THROW((convert<u8, f32>(a.cview(), b.view())), Error);
  EXPECT_THROW((convert<u8, f32>(a.cview(), c.view())), Error);
  EXPECT_THROW((convert_reference<u8, f32>(a.cview(), c.view())), Error);
}
