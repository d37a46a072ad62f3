// The SIMD fast paths of the point operations and fixed thresholds held to their scalar
// references bit for bit, on every Highway target, at 1 and 2 threads, on odd widths, 1–4
// channels, contiguous images (one long row) and sub-views (strided rows); and the u8
// multiply-add against cv::Mat::convertTo where both define the same rounding.
// AVX3_DL is asked for so that for_each_target includes it: there u8 brightness/contrast run
// as their table through the VBMI look-up (lut_hwy.cpp).
#define HWY_WANT_AVX3_DL

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <vector>

#include "imgproc/point_rows.hpp"
#include "imgproc1_util.hpp"
#include "vc/imgproc/box.hpp"
#include "vc/imgproc/lut.hpp"
#include "vc/imgproc/point_ops.hpp"
#include "vc/imgproc/threshold.hpp"

using namespace vc::test1::simd_names;

namespace {

// Views to run each kernel on: whole images (contiguous when the padding is zero), and
// sub-views whose rows are strided and start at odd offsets.
template <class T>
struct Inputs {
  std::vector<Image<T>> images;
  std::vector<ImageView<const T>> views;
};
template <class T>
Inputs<T> inputs(unsigned seed) {
  Inputs<T> in;
  const Index widths[] = {1, 7, 64, 131, 256};
  for (int ch = 1; ch <= 4; ++ch)
    for (Index w : widths) in.images.push_back(random_image<T>(w, 13, ch, seed++));
  for (auto& img : in.images) {
    in.views.push_back(img.cview());
    if (img.width() > 2) in.views.push_back(img.cview().sub({1, 2, img.width() - 2, 9}));
  }
  return in;
}

template <class T, class Fast, class Ref>
void expect_same(ImageView<const T> src, const Fast& fast, const Ref& ref) {
  Image<T> a(src.width(), src.height(), src.channels()),
      b(src.width(), src.height(), src.channels());
  fast(src, a.view());
  ref(src, b.view());
  EXPECT_TRUE(same_pixels<T>(a.cview(), b.cview()))
      << src.width() << "x" << src.height() << "x" << src.channels();
}

}  // namespace

TEST(PointSimd, NegateEqualsReferenceOnEveryTarget) {
  const auto u8s = inputs<u8>(10);
  const auto u16s = inputs<u16>(20);
  for_each_target([&] {
    for_each_thread_count([&] {
      for (auto v : u8s.views)
        expect_same<u8>(
            v, [](auto s, auto d) { negate<u8>(s, d); },
            [](auto s, auto d) {
              vc::imgproc::detail::point_reference<u8>(s, d, [](double x) { return 255 - x; });
            });
      for (auto v : u16s.views)
        expect_same<u16>(
            v, [](auto s, auto d) { negate<u16>(s, d); },
            [](auto s, auto d) {
              vc::imgproc::detail::point_reference<u16>(s, d, [](double x) { return 65535 - x; });
            });
    });
  });
}

TEST(PointSimd, ContrastAndBrightnessEqualReferenceOnEveryTarget) {
  const auto u8s = inputs<u8>(30);
  // Gains and biases exact in float, ones that are not (0.1, 1/3: the float formula is then
  // checked against the exact table and the table used where they differ), ties (0.5),
  // negative gains, a huge gain (1e31: beyond the float path), a large one (1e9: the float
  // path with its clamp) and zero.
  const std::pair<double, double> params[] = {{1.5, -20}, {0.5, 0},      {0.1, 0},   {1.0 / 3, 0.5},
                                              {2, -10},   {1.7, 12},     {0, 77.5},  {1e31, 0},
                                              {1, -37.5}, {0.999, 0.25}, {1e9, -3e9}};
  for_each_target([&] {
    for_each_thread_count([&] {
      for (auto v : u8s.views)
        for (auto [g, b] : params)
          expect_same<u8>(
              v, [=](auto s, auto d) { contrast<u8>(s, d, g, b); },
              [=](auto s, auto d) {
                vc::imgproc::detail::point_reference<u8>(s, d, [=](double x) { return g * x + b; });
              });
      for (auto v : u8s.views)
        expect_same<u8>(
            v, [](auto s, auto d) { brightness<u8>(s, d, 41.5); },
            [](auto s, auto d) {
              vc::imgproc::detail::point_reference<u8>(s, d, [](double x) { return x + 41.5; });
            });
    });
  });
}

TEST(PointSimd, ContrastEqualsOpenCvConvertTo) {
  // convertTo rounds float(alpha) v + float(beta); with alpha and beta exact in float and
  // alpha v exact too (few mantissa bits) that is our exact definition, so the results
  // must be equal. (For alpha = 0.1 they differ at v = 5: OpenCV's 0.1f × 5 is above 0.5.)
  auto img = random_image<u8>(1921, 37, 3, 5);
  for (auto [g, b] : {std::pair{1.5, -20.0}, {0.75, 10.25}, {2.0, 0.0}, {0.5, 0.0}}) {
    for_each_target([&] {
      auto ours = contrast<u8>(img.cview(), g, b);
      cv::Mat theirs;
      as_mat(img).convertTo(theirs, CV_8U, g, b);
      EXPECT_EQ(cv::norm(as_mat(ours), theirs, cv::NORM_INF), 0) << g << " " << b;
    });
  }
}

TEST(PointSimd, ThresholdEqualsReferenceOnEveryTarget) {
  const auto u8s = inputs<u8>(40);
  const auto u16s = inputs<u16>(50);
  const auto f32s = inputs<f32>(60);
  const ThresholdMode modes[] = {ThresholdMode::Binary, ThresholdMode::BinaryInverse,
                                 ThresholdMode::Truncate, ThresholdMode::ToZero,
                                 ThresholdMode::ToZeroInverse};
  for_each_target([&] {
    for_each_thread_count([&] {
      for (auto mode : modes) {
        // Thresholds inside the range, at its ends (t = -1 and t = M: constant compare)
        // and beyond them.
        for (double t : {-5.0, -1.0, 0.0, 127.5, 128.0, 254.0, 255.0, 300.0})
          for (auto v : u8s.views)
            expect_same<u8>(
                v, [=](auto s, auto d) { threshold<u8>(s, d, t, 200, mode); },
                [=](auto s, auto d) {
                  vc::imgproc::detail::threshold_reference<u8>(s, d, t, 200, mode);
                });
        for (double t : {-1.0, 0.0, 1000.0, 65534.0, 65535.0})
          for (auto v : u16s.views)
            expect_same<u16>(
                v, [=](auto s, auto d) { threshold<u16>(s, d, t, 60000, mode); },
                [=](auto s, auto d) {
                  vc::imgproc::detail::threshold_reference<u16>(s, d, t, 60000, mode);
                });
        for (double t : {-0.5, 0.0, 0.25, 0.5, 1.0})
          for (auto v : f32s.views)
            expect_same<f32>(
                v, [=](auto s, auto d) { threshold<f32>(s, d, t, 0.75, mode); },
                [=](auto s, auto d) {
                  vc::imgproc::detail::threshold_reference<f32>(s, d, t, 0.75, mode);
                });
      }
    });
  });
}

TEST(PointSimd, ThresholdF32NanIsNeverAbove) {
  Image<f32> img(37, 1, 1);
  for (Index x = 0; x < 37; ++x) img.at(x, 0) = x % 3 == 0 ? std::nanf("") : f32(x) / 37;
  Image<f32> out(37, 1, 1), ref(37, 1, 1);
  for_each_target([&] {
    threshold<f32>(img.cview(), out.view(), 0.5, 1, ThresholdMode::Binary);
    vc::imgproc::detail::threshold_reference<f32>(img.cview(), ref.view(), 0.5, 1,
                                                  ThresholdMode::Binary);
    EXPECT_TRUE(same_pixels<f32>(out.cview(), ref.cview()));
    EXPECT_EQ(out.at(0, 0), 0.f);
  });
}

TEST(PointSimd, InPlaceOnOneLongRow) {
  auto img = random_image<u8>(1920, 20, 1, 70);
  auto ref = threshold<u8>(img.cview(), 100, 255, ThresholdMode::ToZero);
  threshold<u8>(img.cview(), img.view(), 100, 255, ThresholdMode::ToZero);
  EXPECT_TRUE(same_pixels<u8>(img.cview(), ref.cview()));
  auto c = contrast<u8>(img.cview(), 1.5, -20);
  contrast<u8>(img.cview(), img.view(), 1.5, -20);
  EXPECT_TRUE(same_pixels<u8>(img.cview(), c.cview()));
}

TEST(PointSimd, StreamingStoresOnLargeDestinationsEqualReference) {
  // Destinations of kStreamBytes (16 MiB) and more are written by streaming stores after a
  // head of elements up to the first vector-aligned one, fenced per chunk. Held to the
  // references on every target at 1 and 2 threads: a contiguous image (one long row in
  // chunks), a destination sub-view starting one element in (every row's head unaligned,
  // rows strided), two channels, and in place; negate, threshold (u8, u16, f32) and the u8
  // table look-up.
  const auto u8_one = random_image<u8>(4099, 4097, 1, 90);
  const auto u8_two = random_image<u8>(2051, 4097, 2, 91);
  const auto u16_one = random_image<u16>(2899, 2897, 1, 92);
  const auto f32_one = random_image<f32>(2053, 2049, 1, 93);
  std::vector<u8> table(256);
  for (int i = 0; i < 256; ++i) table[std::size_t(i)] = u8(i * 37 + 11);
  // ref once, then fast on every target and thread count into a whole image and into a
  // sub-view of a larger one.
  auto check = [](auto src, const auto& fast, const auto& ref) {
    using T = std::remove_const_t<typename decltype(src)::value_type>;
    const Index w = src.width(), h = src.height();
    const int ch = src.channels();
    Image<T> want(w, h, ch), a(w, h, ch), big(w + 3, h + 1, ch);
    ref(src, want.view());
    const auto sub = big.view().sub({1, 1, w, h});
    ASSERT_TRUE(vc::imgproc::detail::use_stream_stores(a.view()));
    ASSERT_TRUE(vc::imgproc::detail::use_stream_stores(sub));
    for_each_target([&] {
      for_each_thread_count([&] {
        fast(src, a.view());
        fast(src, sub);
        EXPECT_TRUE(same_pixels<T>(a.cview(), want.cview())) << w << "x" << h << "x" << ch;
        EXPECT_TRUE(same_pixels<T>(ImageView<const T>(sub), want.cview()))
            << w << "x" << h << "x" << ch << " sub-view";
      });
    });
  };
  for (auto v : {u8_one.cview(), u8_two.cview()}) {
    check(
        v, [](auto s, auto d) { negate<u8>(s, d); },
        [](auto s, auto d) {
          vc::imgproc::detail::point_reference<u8>(s, d, [](double x) { return 255 - x; });
        });
    check(
        v, [](auto s, auto d) { threshold<u8>(s, d, 100, 200, ThresholdMode::Truncate); },
        [](auto s, auto d) {
          vc::imgproc::detail::threshold_reference<u8>(s, d, 100, 200, ThresholdMode::Truncate);
        });
    check(
        v, [&](auto s, auto d) { apply_lut(s, d, std::span<const u8>(table)); },
        [&](auto s, auto d) { apply_lut_reference<u8>(s, d, std::span<const u8>(table)); });
  }
  check(
      u16_one.cview(), [](auto s, auto d) { negate<u16>(s, d); },
      [](auto s, auto d) {
        vc::imgproc::detail::point_reference<u16>(s, d, [](double x) { return 65535 - x; });
      });
  check(
      u16_one.cview(),
      [](auto s, auto d) { threshold<u16>(s, d, 30000, 60000, ThresholdMode::Binary); },
      [](auto s, auto d) {
        vc::imgproc::detail::threshold_reference<u16>(s, d, 30000, 60000, ThresholdMode::Binary);
      });
  check(
      f32_one.cview(),
      [](auto s, auto d) { threshold<f32>(s, d, 0.5, 0.75, ThresholdMode::ToZero); },
      [](auto s, auto d) {
        vc::imgproc::detail::threshold_reference<f32>(s, d, 0.5, 0.75, ThresholdMode::ToZero);
      });
  // In place: each vector's source is read before the vector is streamed over it.
  Image<u8> want(u8_one.width(), u8_one.height(), 1);
  vc::imgproc::detail::point_reference<u8>(u8_one.cview(), want.view(),
                                           [](double x) { return 255 - x; });
  for_each_target([&] {
    auto img = u8_one.clone();
    negate<u8>(img.cview(), img.view());
    EXPECT_TRUE(same_pixels<u8>(img.cview(), want.cview()));
  });
}

// adaptive_threshold's mean method is box_filter (Replicate) then a SIMD compare: held to
// the definition written out here on the box filter's direct reference, on odd widths and
// strided sub-views, for c across the range (including beyond ±255, where the result is
// constant, and huge values), on every target at 1 and 2 threads.
TEST(PointSimd, AdaptiveMeanEqualsDefinitionOnEveryTarget) {
  std::vector<Image<u8>> images;
  for (Index w : {1, 7, 64, 131, 257}) images.push_back(random_image<u8>(w, 23, 1, unsigned(w)));
  std::vector<ImageView<const u8>> views;
  for (auto& img : images) {
    views.push_back(img.cview());
    if (img.width() > 2) views.push_back(img.cview().sub({1, 2, img.width() - 2, 19}));
  }
  for_each_target([&] {
    for_each_thread_count([&] {
      for (auto v : views)
        for (int block : {3, 11})
          for (double c : {-300.0, -7.5, -1.0, 0.0, 2.0, 3.25, 254.0, 256.0, 1e30})
            for (auto mode : {ThresholdMode::Binary, ThresholdMode::BinaryInverse}) {
              Image<u8> mean(v.width(), v.height(), 1), want(v.width(), v.height(), 1);
              box_filter_reference<u8, u8>(v, mean.view(), block, block, true, Border::Replicate);
              const bool binary = mode == ThresholdMode::Binary;
              for (Index y = 0; y < v.height(); ++y)
                for (Index x = 0; x < v.width(); ++x) {
                  // src > mean - c, with OpenCV's integer rounding of c for each mode.
                  const double t = double(mean.at(x, y)) - (binary ? std::ceil(c) : std::floor(c));
                  want.at(x, y) = (double(v.at(x, y)) > t) == binary ? 200 : 0;
                }
              const auto got = adaptive_threshold(v, 200, AdaptiveMethod::Mean, mode, block, c);
              ASSERT_TRUE(same_pixels<u8>(got.cview(), want.cview()))
                  << v.width() << " block " << block << " c " << c << " " << to_string(mode);
            }
    });
  });
}
