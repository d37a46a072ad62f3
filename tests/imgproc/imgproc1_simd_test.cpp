// The SIMD and restructured fast paths of flip, 2 × 2 halving (resize area / linear at half
// size), u8 RGB -> grey / YCrCb, the u8 histogram and the bilinear u8 warps and remap, held
// to their scalar references (or to the definition written out here) bit for bit: on every
// Highway target, at 1 and 2 threads, on odd widths, 1–4 channels, and sub-views with
// strided rows.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "imgproc1_util.hpp"
#include "vc/core/convert.hpp"
#include "vc/imgproc/clahe.hpp"
#include "vc/imgproc/colour.hpp"
#include "vc/imgproc/geometry.hpp"
#include "vc/imgproc/histogram.hpp"
#include "vc/imgproc/remap.hpp"
#include "vc/imgproc/resize.hpp"
#include "vc/imgproc/warp.hpp"

using namespace vc::test1::simd_names;

namespace {
const Index kWidths[] = {1, 2, 15, 33, 64, 130, 257};

// Every 24-bit colour once, one per pixel of a 4096 × 4096 RGB image.
Image<u8> all_colours() {
  Image<u8> all(4096, 4096, 3);
  for (Index y = 0; y < 4096; ++y)
    for (Index x = 0; x < 4096; ++x) {
      const std::uint32_t c = std::uint32_t(y * 4096 + x);
      u8* p = all.row(y) + 3 * x;
      p[0] = u8(c >> 16), p[1] = u8(c >> 8), p[2] = u8(c);
    }
  return all;
}

// The single-threaded reference, run on bands of rows at once to keep the test short.
Image<u8> reference_of(ImageView<const u8> src, ColourSpace to) {
  Image<u8> ref(src.width(), src.height(), to == ColourSpace::Grey ? 1 : 3);
  const Index band = 256;
  parallel_for(0, src.height() / band, 1, [&](Index b0, Index b1) {
    for (Index b = b0; b < b1; ++b)
      convert_colour_reference<u8>(src.sub({0, b * band, src.width(), band}),
                                   ref.view().sub({0, b * band, ref.width(), band}),
                                   ColourSpace::Rgb, to);
  });
  return ref;
}

template <class T>
void check_flip(int ch) {
  for (Index w : kWidths) {
    auto img = random_image<T>(w + 3, 12, ch, unsigned(w * 7 + ch));
    // A sub-view: odd start, strided rows.
    const auto src = img.cview().sub({1, 1, w, 10});
    for (auto mode : {FlipMode::Horizontal, FlipMode::Vertical, FlipMode::Both}) {
      Image<T> a(w, 10, ch), b(w, 10, ch);
      flip<T>(src, a.view(), mode);
      vc::imgproc::detail::flip_reference<T>(src, b.view(), mode);
      EXPECT_TRUE(same_pixels<T>(a.cview(), b.cview())) << w << " ch " << ch;
    }
  }
}
}  // namespace

TEST(FlipSimd, EqualsReferenceOnEveryTargetTypeAndChannelCount) {
  for_each_target([&] {
    for_each_thread_count([&] {
      for (int ch = 1; ch <= 4; ++ch) {
        check_flip<u8>(ch);
        check_flip<u16>(ch);
        check_flip<f32>(ch);
      }
    });
  });
}

TEST(ResizeSimd, HalvingIsTheRounded2x2MeanAndEqualsOpenCv) {
  for_each_target([&] {
    for_each_thread_count([&] {
      for (int ch = 1; ch <= 4; ++ch)
        for (Index dw : kWidths) {
          auto img = random_image<u8>(2 * dw + 3, 14, ch, unsigned(dw + 31 * ch));
          const auto src = img.cview().sub({1, 2, 2 * dw, 10});
          for (auto interp : {Interpolation::Area, Interpolation::Linear}) {
            Image<u8> out(dw, 5, ch);
            resize<u8>(src, out.view(), interp);
            // The definition: (a + b + c + d + 2) >> 2 over each 2 × 2 block.
            for (Index y = 0; y < 5; ++y)
              for (Index x = 0; x < dw; ++x)
                for (int c = 0; c < ch; ++c) {
                  const int sum = src.at(2 * x, 2 * y, c) + src.at(2 * x + 1, 2 * y, c) +
                                  src.at(2 * x, 2 * y + 1, c) + src.at(2 * x + 1, 2 * y + 1, c);
                  ASSERT_EQ(out.at(x, y, c), (sum + 2) >> 2)
                      << x << "," << y << "," << c << " dw " << dw << " ch " << ch;
                }
            // OpenCV 4.6 halves 2-channel images by another path whose rounding differs by
            // one on some pixels (the scalar code before the SIMD rows did too; the
            // definition above holds for every channel count), so it is the oracle for 1, 3
            // and 4 channels.
            if (ch == 2) continue;
            cv::Mat theirs;
            cv::resize(as_mat(src), theirs, cv::Size(int(dw), 5), 0, 0,
                       vc::test1::cv_interp(interp));
            EXPECT_EQ(cv::norm(as_mat(out), theirs, cv::NORM_INF), 0)
                << to_string(interp) << " dw " << dw << " ch " << ch;
          }
        }
    });
  });
}

TEST(ColourSimd, GreyYCrCbHsvAndLabEqualReferenceOnEveryTarget) {
  for_each_target([&] {
    for_each_thread_count([&] {
      for (Index w : kWidths)
        for (int ch : {3, 4}) {
          auto img = random_image<u8>(w + 2, 9, ch, unsigned(w * 3 + ch));
          const auto src = img.cview().sub({1, 1, w, 7});
          for (auto to :
               {ColourSpace::Grey, ColourSpace::YCrCb, ColourSpace::Hsv, ColourSpace::Lab}) {
            const int oc = to == ColourSpace::Grey ? 1 : 3;
            Image<u8> a(w, 7, oc), b(w, 7, oc);
            convert_colour<u8>(src, a.view(), ColourSpace::Rgb, to);
            convert_colour_reference<u8>(src, b.view(), ColourSpace::Rgb, to);
            EXPECT_TRUE(same_pixels<u8>(a.cview(), b.cview())) << w << " ch " << ch;
          }
        }
    });
  });
}

TEST(ColourSimd, GreyYCrCbAndHsvOfEveryColourEqualReferenceAndCvtColor) {
  // All 2^24 colours, one per pixel of a 4096 × 4096 image: a u8 conversion is a function
  // of the colour alone, so this proves the SIMD rows equal to the references (and the
  // fixed point to cvtColor) everywhere, not only on random samples.
  const Image<u8> all = all_colours();
  auto grey = rgb_to_grey<u8>(all.cview());
  cv::Mat cv_grey, cv_ycrcb;
  cv::cvtColor(as_mat(all), cv_grey, cv::COLOR_RGB2GRAY);
  EXPECT_EQ(cv::norm(as_mat(grey), cv_grey, cv::NORM_INF), 0);
  auto ycrcb = convert_colour<u8>(all.cview(), ColourSpace::Rgb, ColourSpace::YCrCb);
  cv::cvtColor(as_mat(all), cv_ycrcb, cv::COLOR_RGB2YCrCb);
  EXPECT_EQ(cv::norm(as_mat(ycrcb), cv_ycrcb, cv::NORM_INF), 0);
  auto hsv = convert_colour<u8>(all.cview(), ColourSpace::Rgb, ColourSpace::Hsv);
  const Image<u8> hsv_ref = reference_of(all.cview(), ColourSpace::Hsv);
  EXPECT_TRUE(same_pixels<u8>(hsv.cview(), hsv_ref.cview()));
  cv::Mat cv_hsv;
  cv::cvtColor(as_mat(all), cv_hsv, cv::COLOR_RGB2HSV);
  EXPECT_EQ(cv::norm(as_mat(hsv), cv_hsv, cv::NORM_INF), 0);
}

TEST(ColourSimd, LabOfEveryColourEqualsReferenceOnEveryTarget) {
  // The u8 Lab row computes the cube root from a float bit-pattern estimate and Halley steps
  // (float, then double) rather than std::cbrt; a u8 result can differ only where a value
  // falls within about 1e-11 of a rounding boundary. All 2^24 colours on every target show
  // that it never does.
  const Image<u8> all = all_colours();
  const Image<u8> ref = reference_of(all.cview(), ColourSpace::Lab);
  Image<u8> out(4096, 4096, 3);
  for_each_target([&] {
    convert_colour<u8>(all.cview(), out.view(), ColourSpace::Rgb, ColourSpace::Lab);
    EXPECT_TRUE(same_pixels<u8>(out.cview(), ref.cview()));
  });
}

TEST(HistogramLanes, U8EqualsReferenceForEveryChannelCountAndBinning) {
  for_each_thread_count([&] {
    for (int ch = 1; ch <= 4; ++ch)
      for (Index w : kWidths) {
        auto img = random_image<u8>(w + 1, 40, ch, unsigned(w + ch));
        const auto src = img.cview().sub({1, 3, w, 37});
        for (auto [bins, lo, hi] : {std::tuple{256, 0.0, 0.0}, {50, 0.0, 0.0}, {7, 10.0, 200.5}}) {
          const auto a = histogram<u8>(src, bins, lo, hi);
          const auto b = histogram_reference<u8>(src, bins, lo, hi);
          EXPECT_EQ(a.counts, b.counts) << "ch " << ch << " w " << w << " bins " << bins;
        }
      }
  });
}

TEST(ResizeSimd, OneChannelBlocksAndVerticalPassesEqualOpenCvOnEveryTarget) {
  // The u8 one-channel horizontal pass by shuffled blocks inside the row, the scalar pass
  // near the ends; the vertical passes are SIMD with scalar tails. Odd sizes up and down, on every
  // target, against cv::resize (bit-exact for u8).
  auto img = random_image<u8>(203, 61, 1, 91);
  const Size2 sizes[] = {{301, 90}, {97, 33}, {5, 7}, {406, 122}, {150, 61}};
  for_each_target([&] {
    for (auto interp : {Interpolation::Linear, Interpolation::Cubic})
      for (auto sz : sizes) {
        auto ours = resize<u8>(img.cview(), sz, interp);
        cv::Mat theirs;
        cv::resize(as_mat(img), theirs, cv::Size(int(sz.width), int(sz.height)), 0, 0,
                   vc::test1::cv_interp(interp));
        EXPECT_EQ(cv::norm(as_mat(ours), theirs, cv::NORM_INF), 0)
            << to_string(interp) << " " << sz.width << "x" << sz.height;
      }
  });
}

TEST(ResizeSimd, SeparablePassesEqualReferenceForEveryChannelCount) {
  // The u8 horizontal pass by shuffled blocks (2, 4 or 8 taps, 1–4 channels) inside the row
  // with scalar ends, and element by element where a shrink spreads a block's taps too far;
  // the vertical passes in SIMD (int16 sums for 2 taps, float lanes for cubic, int32 for
  // Lanczos, float for u16/f32); nearest by whole-pixel copies; area by column sums (integer
  // factors) and by fractional weights in float. All held to detail::resize_reference (the
  // passes as their definitions, one thread) bit for bit: up and down, odd sizes, shrinks
  // past 4, integer area factors (7 × 1, 29 × 61), x up with y down, strided sub-views,
  // every target, 1 and 2 threads; u16 and f32 as well.
  const Size2 sizes[] = {{301, 90}, {97, 33}, {5, 7}, {150, 61}, {1, 3},
                         {45, 13},  {29, 61}, {7, 1}, {406, 20}};
  auto check = [&](auto src, Interpolation interp, Size2 sz) {
    using T = std::remove_const_t<typename decltype(src)::value_type>;
    Image<T> a(sz.width, sz.height, src.channels()), b(sz.width, sz.height, src.channels());
    resize<T>(src, a.view(), interp);
    vc::imgproc::detail::resize_reference<T>(src, b.view(), interp);
    EXPECT_TRUE(same_pixels<T>(a.cview(), b.cview()))
        << sizeof(T) << "-byte " << to_string(interp) << " ch " << src.channels() << " " << sz.width
        << "x" << sz.height;
  };
  for (int ch = 1; ch <= 4; ++ch) {
    auto img = random_image<u8>(205, 63, ch, unsigned(91 + ch));
    auto img16 = random_image<u16>(205, 63, ch, unsigned(95 + ch));
    auto img32 = random_image<f32>(205, 63, ch, unsigned(99 + ch));
    for_each_target([&] {
      for_each_thread_count([&] {
        for (auto interp : {Interpolation::Nearest, Interpolation::Linear, Interpolation::Cubic,
                            Interpolation::Lanczos4, Interpolation::Area})
          for (auto sz : sizes) {
            check(img.cview().sub({1, 1, 203, 61}), interp, sz);
            check(img16.cview().sub({1, 1, 203, 61}), interp, sz);
            check(img32.cview().sub({1, 1, 203, 61}), interp, sz);
          }
      });
    });
  }
}

TEST(WarpSimd, BilinearU8EqualsReferenceOnEveryTarget) {
  // The SIMD bilinear u8 affine row (positions, gathers, exact 1/32-pixel weights) against
  // detail::warp_affine_reference (the position loop and the sampler's table weights), bit
  // for bit: 1–4 channels, odd sizes, strided and bottom-up (negative stride) sub-views,
  // rotations, an enlargement, a shrink and a shear reaching far outside, every border.
  std::vector<math::Mat3d> maps = {rotation_matrix(40.0, 30.0, 17.0),
                                   rotation_matrix(10.5, 60.25, -133.0)};
  math::Mat3d zoom = math::Mat3d::identity(), shrink = math::Mat3d::identity();
  zoom(0, 0) = 2.37, zoom(1, 1) = 1.61, zoom(0, 2) = -11.3, zoom(1, 2) = 4.9;
  shrink(0, 0) = 0.43, shrink(1, 1) = 0.29, shrink(0, 1) = 0.8, shrink(1, 2) = 300;
  maps.push_back(zoom);
  maps.push_back(shrink);
  for (int ch = 1; ch <= 4; ++ch) {
    auto img = random_image<u8>(83, 67, ch, unsigned(7 + ch));
    const auto sub = img.cview().sub({2, 1, 77, 63});
    const ImageView<const u8> views[] = {img.cview(), sub, sub.flipped_vertically()};
    for_each_target([&] {
      for_each_thread_count([&] {
        for (auto v : views)
          for (const auto& m : maps)
            for (auto border : {Border::Constant, Border::Replicate, Border::Reflect101,
                                Border::Wrap, Border::Reflect}) {
              WarpOptions o;
              o.border = border;
              o.border_value = {9, 99, 199, 250};
              o.size = {91, 53};
              Image<u8> a(91, 53, ch), b(91, 53, ch);
              warp_affine<u8>(v, a.view(), m, o);
              vc::imgproc::detail::warp_affine_reference<u8>(v, b.view(), m, o);
              ASSERT_TRUE(same_pixels<u8>(a.cview(), b.cview()))
                  << "ch " << ch << " w " << v.width() << " border " << int(border);
            }
      });
    });
  }
}

TEST(WarpSimd, BilinearU8IntoASubViewWritesOnlyItsPixels) {
  // The 3-channel kernel stores whole 16-byte blocks 12 bytes apart (the next block
  // overwrites each one's spare 4 bytes) and 12 bytes for a vector's last block: a
  // destination that is a sub-view of a larger canvas, every row ending on a whole vector
  // (widths of 16 and 48 pixels), must leave the canvas around it as it was.
  for (int ch = 1; ch <= 4; ++ch) {
    auto img = random_image<u8>(83, 67, ch, unsigned(37 + ch));
    for (Index w : {Index(16), Index(48), Index(51)}) {
      for_each_target([&] {
        for_each_thread_count([&] {
          Image<u8> canvas(w + 9, 40, ch), ref(w, 31, ch);
          fill<u8>(canvas.view(), 77.0);
          const auto view = canvas.view().sub({4, 5, w, 31});
          const auto m = rotation_matrix(40.0, 30.0, 5.0);
          warp_affine<u8>(img.cview(), view, m, {});
          vc::imgproc::detail::warp_affine_reference<u8>(img.cview(), ref.view(), m, {});
          ASSERT_TRUE(same_pixels<u8>(ImageView<const u8>(view), ref.cview())) << ch << " " << w;
          for (Index y = 0; y < 40; ++y)
            for (Index x = 0; x < (w + 9) * ch; ++x) {
              const bool inside = y >= 5 && y < 36 && x >= 4 * ch && x < (4 + w) * ch;
              if (!inside) {
                ASSERT_EQ(canvas.row(y)[x], 77) << ch << " " << w << " " << x << "," << y;
              }
            }
        });
      });
    }
  }
}

TEST(WarpSimd, BilinearU8WithPrefetchOnALargeSourceEqualsReference) {
  // A source above 4 MB turns on the row kernels' software prefetch (positions four vectors
  // ahead, clamped into the image): it must not change a result. A rotation reaching past
  // the edges, its bottom-up view (negative stride), and remap, 1 and 3 channels.
  for (int ch : {1, 3}) {
    auto img = random_image<u8>(2111 / ch, 2003, ch, unsigned(47 + ch));
    const ImageView<const u8> views[] = {img.cview(), img.cview().flipped_vertically()};
    Image<f32> mx(203, 61, 1), my(203, 61, 1);
    for (Index y = 0; y < 61; ++y)
      for (Index x = 0; x < 203; ++x) {
        mx.at(x, y) = float(x) * 3.7f - 20.f + float(y) * 0.3f;
        my.at(x, y) = float(y) * 33.1f + float(x) * 0.9f - 15.f;
      }
    for_each_target([&] {
      for_each_thread_count([&] {
        for (auto v : views) {
          WarpOptions o;
          o.size = {203, 61};
          const auto m = rotation_matrix(900.0, 1000.0, 23.0);
          Image<u8> a(203, 61, ch), b(203, 61, ch);
          warp_affine<u8>(v, a.view(), m, o);
          vc::imgproc::detail::warp_affine_reference<u8>(v, b.view(), m, o);
          ASSERT_TRUE(same_pixels<u8>(a.cview(), b.cview())) << "affine ch " << ch;
          remap<u8>(v, a.view(), mx.cview(), my.cview(), {});
          vc::imgproc::detail::remap_reference<u8>(v, b.view(), mx.cview(), my.cview(), {});
          ASSERT_TRUE(same_pixels<u8>(a.cview(), b.cview())) << "remap ch " << ch;
        }
      });
    });
  }
}

TEST(WarpSimd, PerspectiveBilinearU8EqualsReferenceOnEveryTarget) {
  // The SIMD bilinear u8 perspective row (positions in double lanes, the shared gathers and
  // blend) against detail::warp_perspective_reference (the scalar position formula and the
  // sampler), bit for bit: 1–4 channels, strided and bottom-up sub-views, every border, an
  // output 7 rows high (OpenCV's column blocks are then 146 wide: vectors end mid-block) and
  // one with blocks of 64, a keystone, a rotation in perspective, and inverse maps whose
  // w = 0 on a whole row and goes negative below it (the 1/w factor 0, mirrored positions).
  math::Mat3d keystone = math::Mat3d::identity(), tilt = math::Mat3d::identity();
  keystone(2, 1) = -0.2 / 60, keystone(2, 2) = 1.1;
  tilt = rotation_matrix(40.0, 30.0, 23.0);
  tilt(2, 0) = 0.0013, tilt(2, 1) = -0.0021;
  math::Mat3d horizon = math::Mat3d::identity();  // destination -> source: w = y - 20
  horizon(0, 0) = 30, horizon(0, 2) = 7, horizon(1, 1) = 25, horizon(2, 1) = 1, horizon(2, 2) = -20;
  struct Map {
    math::Mat3d m;
    bool inverse;
  };
  const Map maps[] = {{keystone, false}, {tilt, false}, {horizon, true}};
  for (int ch = 1; ch <= 4; ++ch) {
    auto img = random_image<u8>(83, 67, ch, unsigned(17 + ch));
    const auto sub = img.cview().sub({2, 1, 77, 63});
    const ImageView<const u8> views[] = {img.cview(), sub, sub.flipped_vertically()};
    for_each_target([&] {
      for_each_thread_count([&] {
        for (auto v : views)
          for (const auto& map : maps)
            for (Size2 size : {Size2{91, 7}, Size2{203, 41}})
              for (auto border : {Border::Constant, Border::Replicate, Border::Reflect101,
                                  Border::Wrap, Border::Reflect}) {
                WarpOptions o;
                o.border = border;
                o.border_value = {9, 99, 199, 250};
                o.size = size;
                o.inverse_map = map.inverse;
                Image<u8> a(size.width, size.height, ch), b(size.width, size.height, ch);
                warp_perspective<u8>(v, a.view(), map.m, o);
                vc::imgproc::detail::warp_perspective_reference<u8>(v, b.view(), map.m, o);
                ASSERT_TRUE(same_pixels<u8>(a.cview(), b.cview()))
                    << "ch " << ch << " w " << v.width() << " out " << size.width << " border "
                    << int(border);
              }
      });
    });
  }
}

TEST(RemapSimd, BilinearU8EqualsReferenceOnEveryTarget) {
  // The SIMD bilinear u8 remap row (map × 32 rounded in float lanes, the shared gathers and
  // blend) against detail::remap_reference, bit for bit: 1–4 channels, strided and
  // bottom-up source views, strided map views, every border; the maps reach outside the
  // source and hold the values whose rounding is special: NaN (INT_MIN), ±inf, ±1e10
  // (saturated), 67108860 (× 32 = 2147483520, the first float rounded to INT_MAX), ties at
  // 1/64 (× 32 = k + 0.5, to even) and negative ties.
  const Index mw = 95, mh = 37;
  Image<f32> mx(mw + 3, mh + 2, 1), my(mw + 3, mh + 2, 1);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> jitter(-0.7f, 0.7f);
  for (Index y = 0; y < mh + 2; ++y)
    for (Index x = 0; x < mw + 3; ++x) {
      // A smooth map over [-5, 85] × [-5, 69] (most vectors wholly inside, the edges not),
      // jittered so the fractions vary.
      mx.at(x, y) =
          -5.f + float(x) * 90.f / float(mw) + 2.f * std::sin(float(y) * 0.3f) + jitter(rng);
      my.at(x, y) = -5.f + float(y) * 74.f / float(mh) + jitter(rng);
      if ((x + y) % 5 == 0) {  // ties at 1/64 pixel
        mx.at(x, y) = std::floor(mx.at(x, y)) + 1.f / 64;
        my.at(x, y) = std::floor(my.at(x, y)) - 3.f / 64;
      }
    }
  const float special[] = {std::nanf(""), INFINITY,   -INFINITY,   1e10f,
                           -1e10f,        67108860.f, -67108864.f, -0.5f / 32};
  for (int i = 0; i < 8; ++i) {
    mx.at(5 + 7 * i, 3) = special[i];
    my.at(40 + i, 4 + i) = special[i];
    mx.at(60 + i, 10) = special[i], my.at(60 + i, 10) = special[(i + 3) % 8];
  }
  const auto sx = mx.cview().sub({1, 1, mw, mh}), sy = my.cview().sub({2, 0, mw, mh});
  for (int ch = 1; ch <= 4; ++ch) {
    auto img = random_image<u8>(83, 67, ch, unsigned(27 + ch));
    const auto sub = img.cview().sub({2, 1, 77, 63});
    const ImageView<const u8> views[] = {img.cview(), sub, sub.flipped_vertically()};
    for_each_target([&] {
      for_each_thread_count([&] {
        for (auto v : views)
          for (auto border : {Border::Constant, Border::Replicate, Border::Reflect101, Border::Wrap,
                              Border::Reflect}) {
            const RemapOptions o{Interpolation::Linear, border, {9, 99, 199, 250}};
            Image<u8> a(mw, mh, ch), b(mw, mh, ch);
            remap<u8>(v, a.view(), sx, sy, o);
            vc::imgproc::detail::remap_reference<u8>(v, b.view(), sx, sy, o);
            ASSERT_TRUE(same_pixels<u8>(a.cview(), b.cview()))
                << "ch " << ch << " w " << v.width() << " border " << int(border);
          }
      });
    });
  }
}

TEST(ClaheSimd, BlendEqualsReferenceOnEveryTarget) {
  // The blend by gathers of table pairs and float lanes (channel by channel), against
  // detail::clahe_reference (the scalar blend) bit for bit: 1–4 channels, sizes that are
  // and are not multiples of the tile counts, odd widths, a strided sub-view, several clip
  // limits and tile grids, every target, 1 and 2 threads.
  for (int ch = 1; ch <= 4; ++ch) {
    auto img = vc::test1::smooth_image(211, 97, ch, 5, 20.0);
    const ImageView<const u8> views[] = {img.cview(), img.cview().sub({3, 1, 160, 96}),
                                         img.cview().sub({0, 0, 37, 19})};
    const ClaheOptions opts[] = {{2.0, 8, 8}, {40.0, 3, 5}, {0.5, 1, 1}, {4.0, 16, 2}};
    for_each_target([&] {
      for_each_thread_count([&] {
        for (auto v : views)
          for (const auto& o : opts) {
            if (o.tiles_x > v.width() || o.tiles_y > v.height()) continue;
            Image<u8> a(v.width(), v.height(), ch), b(v.width(), v.height(), ch);
            clahe(v, a.view(), o);
            vc::imgproc::detail::clahe_reference(v, b.view(), o);
            EXPECT_TRUE(same_pixels<u8>(a.cview(), b.cview()))
                << v.width() << "x" << v.height() << "x" << ch << " clip " << o.clip_limit
                << " tiles " << o.tiles_x << "x" << o.tiles_y;
          }
      });
    });
  }
}
