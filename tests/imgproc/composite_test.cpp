// Porter–Duff compositing held to pixman (the compositing library under Cairo and X) for
// premultiplied alpha, to the formula in double precision for straight alpha, and to OpenCV's
// premultiply/unpremultiply conversions.
#include "vc/imgproc/composite.hpp"

#include <gtest/gtest.h>
#include <pixman.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <random>
#include <tuple>

#include "../support/hwy_targets.hpp"
#include "imgproc/composite_kernels.hpp"
#include "vc/core/error.hpp"

namespace vc::imgproc {
namespace {

constexpr CompositeOp kAll[] = {CompositeOp::Clear, CompositeOp::Src,     CompositeOp::Dst,
                                CompositeOp::Over,  CompositeOp::DstOver, CompositeOp::In,
                                CompositeOp::DstIn, CompositeOp::Out,     CompositeOp::DstOut,
                                CompositeOp::Atop,  CompositeOp::DstAtop, CompositeOp::Xor,
                                CompositeOp::Plus};

pixman_op_t pixman_op(CompositeOp op) {
  switch (op) {
    case CompositeOp::Clear:
      return PIXMAN_OP_CLEAR;
    case CompositeOp::Src:
      return PIXMAN_OP_SRC;
    case CompositeOp::Dst:
      return PIXMAN_OP_DST;
    case CompositeOp::Over:
      return PIXMAN_OP_OVER;
    case CompositeOp::DstOver:
      return PIXMAN_OP_OVER_REVERSE;
    case CompositeOp::In:
      return PIXMAN_OP_IN;
    case CompositeOp::DstIn:
      return PIXMAN_OP_IN_REVERSE;
    case CompositeOp::Out:
      return PIXMAN_OP_OUT;
    case CompositeOp::DstOut:
      return PIXMAN_OP_OUT_REVERSE;
    case CompositeOp::Atop:
      return PIXMAN_OP_ATOP;
    case CompositeOp::DstAtop:
      return PIXMAN_OP_ATOP_REVERSE;
    case CompositeOp::Xor:
      return PIXMAN_OP_XOR;
    case CompositeOp::Plus:
      return PIXMAN_OP_ADD;
  }
  return PIXMAN_OP_CLEAR;
}

// Random RGBA; `premultiplied` keeps every colour at or below its alpha. A quarter of the
// pixels are fully transparent or fully opaque, the cases operators treat specially.
Image<u8> random_rgba(Index w, Index h, unsigned seed, bool premultiplied) {
  std::mt19937 rng(seed);
  Image<u8> im(w, h, 4);
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w; ++x) {
      const unsigned kind = rng() % 8;
      const int a = kind == 0 ? 0 : kind == 1 ? 255 : int(rng() % 256);
      im.at(x, y, 3) = u8(a);
      for (int c = 0; c < 3; ++c)
        im.at(x, y, c) = u8(premultiplied ? rng() % (a + 1) : rng() % 256);
    }
  return im;
}

// pixman's result of a OP b with a at `at` (repeat none: transparent outside a).
Image<u8> pixman_composite(const Image<u8>& a, const Image<u8>& b, CompositeOp op,
                           raster::Point at) {
  Image<u8> a_copy(a.width(), a.height(), 4), out(b.width(), b.height(), 4);
  std::vector<std::uint32_t> pa(std::size_t(a.width() * a.height())),
      pd(std::size_t(b.width() * b.height()));
  for (Index y = 0; y < a.height(); ++y)
    std::memcpy(pa.data() + y * a.width(), a.cview().row(y), std::size_t(4 * a.width()));
  for (Index y = 0; y < b.height(); ++y)
    std::memcpy(pd.data() + y * b.width(), b.cview().row(y), std::size_t(4 * b.width()));
  // a8b8g8r8 is R, G, B, A in memory on a little-endian machine; every operator treats the four
  // channels alike, so the order matters only for which one is alpha.
  pixman_image_t* src = pixman_image_create_bits(PIXMAN_a8b8g8r8, int(a.width()), int(a.height()),
                                                 pa.data(), int(4 * a.width()));
  pixman_image_t* dst = pixman_image_create_bits(PIXMAN_a8b8g8r8, int(b.width()), int(b.height()),
                                                 pd.data(), int(4 * b.width()));
  pixman_image_composite32(pixman_op(op), src, nullptr, dst, int(-at.x), int(-at.y), 0, 0, 0, 0,
                           int(b.width()), int(b.height()));
  pixman_image_unref(src);
  pixman_image_unref(dst);
  for (Index y = 0; y < b.height(); ++y)
    std::memcpy(out.view().row(y), pd.data() + y * b.width(), std::size_t(4 * b.width()));
  return out;
}

Index differences(const Image<u8>& x, const Image<u8>& y) {
  Index n = 0;
  for (Index r = 0; r < x.height(); ++r)
    for (Index i = 0; i < x.width() * 4; ++i) n += x.cview().row(r)[i] != y.cview().row(r)[i];
  return n;
}

TEST(Composite, PremultipliedU8EqualsPixmanForEveryOperatorAndPlacement) {
  const Image<u8> b = random_rgba(37, 23, 1, true);
  const Image<u8> a = random_rgba(19, 11, 2, true);
  // Inside, across each edge, covering nothing.
  const raster::Point places[] = {{5, 4}, {-7, -3}, {30, 17}, {0, 0}, {40, 2}};
  // On every SIMD target (and the scalar fallback): the SIMD kernel and its tail.
  test::for_each_target([&] {
    for (CompositeOp op : kAll)
      for (raster::Point at : places) {
        Image<u8> ours(b.width(), b.height(), 4);
        composite<u8>(a.cview(), b.cview(), ours.view(), op, at, AlphaMode::Premultiplied);
        EXPECT_EQ(differences(ours, pixman_composite(a, b, op, at)), 0)
            << composite_op_name(op) << " at " << at.x << "," << at.y;
      }
  });
  // Rows of 32 RGBA pixels have no padding: a covering whole rows takes the one-run path.
  const Image<u8> b32 = random_rgba(32, 9, 8, true), a32 = random_rgba(32, 5, 9, true);
  for (CompositeOp op : {CompositeOp::Over, CompositeOp::Plus, CompositeOp::In})
    for (raster::Point at : {raster::Point{0, 0}, raster::Point{0, 3}, raster::Point{0, -2}}) {
      Image<u8> ours(32, 9, 4);
      composite<u8>(a32.cview(), b32.cview(), ours.view(), op, at, AlphaMode::Premultiplied);
      EXPECT_EQ(differences(ours, pixman_composite(a32, b32, op, at)), 0)
          << composite_op_name(op) << " whole rows at " << at.y;
    }
  // Colours above their alpha (not valid premultiplied data) saturate as pixman's do.
  const Image<u8> wild = random_rgba(37, 23, 3, false);
  for (CompositeOp op : {CompositeOp::Over, CompositeOp::Plus, CompositeOp::Xor}) {
    Image<u8> ours(b.width(), b.height(), 4);
    composite<u8>(wild.cview(), b.cview(), ours.view(), op, {}, AlphaMode::Premultiplied);
    EXPECT_EQ(differences(ours, pixman_composite(wild, b, op, {})), 0) << composite_op_name(op);
  }
}

TEST(Composite, SimdKernelsEqualTheirScalarReferencesOnEveryTarget) {
  const Image<u8> a = random_rgba(67, 1, 11, false), b = random_rgba(67, 1, 12, false);
  const detail::Factors all[] = {{0, 0, 0, 0},  {1, 0, 0, 0},  {0, 0, 1, 0},  {1, 0, 1, -1},
                                 {1, -1, 1, 0}, {0, 1, 0, 0},  {0, 0, 0, 1},  {1, -1, 0, 0},
                                 {0, 0, 1, -1}, {0, 1, 1, -1}, {1, -1, 0, 1}, {1, -1, 1, -1},
                                 {1, 0, 1, 0}};
  test::for_each_target([&] {
    for (const detail::Factors& f : all)
      for (Index n : {Index(67), Index(1), Index(16), Index(33)}) {
        u8 want[4 * 67], got[4 * 67];
        detail::premultiplied_reference<u8>(a.cview().row(0), b.cview().row(0), want, n, f);
        detail::composite_premultiplied_u8(a.cview().row(0), b.cview().row(0), got, n, f);
        EXPECT_TRUE(std::equal(want, want + 4 * n, got)) << "premultiplied n " << n;
        for (bool over_black : {false, true}) {
          detail::straight_reference<u8>(a.cview().row(0), b.cview().row(0), want, n, f,
                                         over_black);
          detail::composite_straight_u8(a.cview().row(0), b.cview().row(0), got, n, f, over_black);
          EXPECT_TRUE(std::equal(want, want + 4 * n, got))
              << "straight n " << n << " over black " << over_black << " factors " << f.pa << f.qa
              << f.pb << f.qb;
        }
      }
  });
}

TEST(Composite, PremultipliedFloatIsTheFormula) {
  Image<f32> a(3, 1, 4), b(3, 1, 4);
  const float av[12] = {0.5f, 0.25f, 0, 0.5f, 0.2f, 0.2f, 0.2f, 1, 0, 0, 0, 0};
  const float bv[12] = {0, 0.3f, 0.6f, 0.75f, 0.9f, 0.9f, 0.9f, 0.9f, 0.1f, 0.2f, 0.3f, 0.4f};
  std::copy_n(av, 12, a.view().row(0));
  std::copy_n(bv, 12, b.view().row(0));
  for (CompositeOp op : kAll) {
    const Image<f32> r = composite<f32>(a.cview(), b.cview(), op, {}, AlphaMode::Premultiplied);
    ASSERT_EQ(r.channels(), 4);
    for (Index x = 0; x < 3; ++x) {
      const double aa = av[4 * x + 3], ab = bv[4 * x + 3];
      double fa = 0, fb = 0;
      switch (op) {
        case CompositeOp::Clear:
          break;
        case CompositeOp::Src:
          fa = 1;
          break;
        case CompositeOp::Dst:
          fb = 1;
          break;
        case CompositeOp::Over:
          fa = 1, fb = 1 - aa;
          break;
        case CompositeOp::DstOver:
          fa = 1 - ab, fb = 1;
          break;
        case CompositeOp::In:
          fa = ab;
          break;
        case CompositeOp::DstIn:
          fb = aa;
          break;
        case CompositeOp::Out:
          fa = 1 - ab;
          break;
        case CompositeOp::DstOut:
          fb = 1 - aa;
          break;
        case CompositeOp::Atop:
          fa = ab, fb = 1 - aa;
          break;
        case CompositeOp::DstAtop:
          fa = 1 - ab, fb = aa;
          break;
        case CompositeOp::Xor:
          fa = 1 - ab, fb = 1 - aa;
          break;
        case CompositeOp::Plus:
          fa = 1, fb = 1;
          break;
      }
      for (int c = 0; c < 4; ++c)
        // float against double: the inputs are floats, so only the last bits may differ.
        EXPECT_NEAR(r.at(x, 0, c), std::min(1.0, av[4 * x + c] * fa + bv[4 * x + c] * fb), 1e-6)
            << composite_op_name(op) << " pixel " << x << " channel " << c;
    }
  }
}

TEST(Composite, PremultipliedU16RoundsEachProductThenAdds) {
  std::mt19937 rng(9);
  Image<u16> a(7, 3, 4), b(7, 3, 4);
  for (Image<u16>* im : {&a, &b})
    for (Index y = 0; y < 3; ++y)
      for (Index x = 0; x < 7; ++x) {
        const unsigned al = x == 0 ? 0 : x == 1 ? 65535 : rng() % 65536;
        im->at(x, y, 3) = u16(al);
        for (int c = 0; c < 3; ++c) im->at(x, y, c) = u16(rng() % (al + 1));
      }
  for (CompositeOp op : {CompositeOp::Over, CompositeOp::Atop, CompositeOp::Xor, CompositeOp::In,
                         CompositeOp::DstOut}) {
    const Image<u16> r = composite<u16>(a.cview(), b.cview(), op, {}, AlphaMode::Premultiplied);
    for (Index y = 0; y < 3; ++y)
      for (Index x = 0; x < 7; ++x) {
        const double aa = a.at(x, y, 3), ab = b.at(x, y, 3), M = 65535;
        const double fa = op == CompositeOp::Over   ? M
                          : op == CompositeOp::Atop ? ab
                          : op == CompositeOp::Xor  ? M - ab
                          : op == CompositeOp::In   ? ab
                                                    : 0;
        const double fb = op == CompositeOp::Over || op == CompositeOp::Atop ||
                                  op == CompositeOp::Xor || op == CompositeOp::DstOut
                              ? M - aa
                              : 0;
        for (int c = 0; c < 4; ++c) {
          const double want = std::min(M, double(std::lround(a.at(x, y, c) * fa / M)) +
                                              double(std::lround(b.at(x, y, c) * fb / M)));
          EXPECT_EQ(r.at(x, y, c), want) << composite_op_name(op) << " " << x << "," << y;
        }
      }
  }
}

TEST(Composite, StraightU8IsTheFormulaRoundedOnce) {
  const Image<u8> b = random_rgba(29, 17, 4, false);
  const Image<u8> a = random_rgba(29, 17, 5, false);
  for (CompositeOp op : kAll) {
    const Image<u8> r = composite<u8>(a.cview(), b.cview(), op);
    for (Index y = 0; y < 17; ++y)
      for (Index x = 0; x < 29; ++x) {
        const double aa = a.at(x, y, 3) / 255.0, ab = b.at(x, y, 3) / 255.0;
        double fa = 0, fb = 0;
        const std::pair<double, double> f[] = {
            {0, 0},       {1, 0},           {0, 1},      {1, 1 - aa}, {1 - ab, 1},
            {ab, 0},      {0, aa},          {1 - ab, 0}, {0, 1 - aa}, {ab, 1 - aa},
            {1 - ab, aa}, {1 - ab, 1 - aa}, {1, 1}};
        std::tie(fa, fb) = f[int(op)];
        const double wa = aa * fa, wb = ab * fb, ar = std::min(1.0, wa + wb);
        double want[4];
        for (int c = 0; c < 3; ++c) {
          const double p = std::min(255.0, a.at(x, y, c) * wa + b.at(x, y, c) * wb);
          want[c] = ar > 0 ? std::min(255.0, p / ar) : 0;
        }
        want[3] = ar * 255;
        for (int c = 0; c < 4; ++c) {
          // Float and double agree on the rounding except within float's error of a tie.
          const double frac = want[c] - std::floor(want[c]);
          if (std::abs(frac - 0.5) < 1e-4) continue;
          EXPECT_EQ(r.at(x, y, c), std::lround(want[c]))
              << composite_op_name(op) << " at " << x << "," << y << " channel " << c;
        }
      }
  }
}

TEST(Composite, LayoutsPlacementAndInPlace) {
  // Grey b, RGBA a at (1, 0): over gives RGB (b stays opaque), src RGBA; outside a, over keeps
  // b and src clears.
  Image<u8> grey(3, 2, 1);
  for (Index y = 0; y < 2; ++y)
    for (Index x = 0; x < 3; ++x) grey.at(x, y) = u8(10 * (x + 3 * y));
  Image<u8> red(1, 1, 4);
  red.at(0, 0, 0) = 255, red.at(0, 0, 1) = 0, red.at(0, 0, 2) = 0, red.at(0, 0, 3) = 255;
  const Image<u8> over = composite<u8>(red.cview(), grey.cview(), CompositeOp::Over, {1, 0});
  ASSERT_EQ(over.channels(), 3);
  EXPECT_EQ(over.at(1, 0, 0), 255);
  EXPECT_EQ(over.at(1, 0, 1), 0);
  EXPECT_EQ(over.at(2, 1, 0), 50);
  EXPECT_EQ(over.at(2, 1, 2), 50);
  const Image<u8> src = composite<u8>(red.cview(), grey.cview(), CompositeOp::Src, {1, 0});
  ASSERT_EQ(src.channels(), 4);
  EXPECT_EQ(src.at(0, 0, 3), 0);
  EXPECT_EQ(src.at(1, 0, 3), 255);
  // Two opaque layouts under an operator that keeps b opaque: no alpha channel.
  EXPECT_EQ(composite_channels(3, 1, CompositeOp::Over), 3);
  EXPECT_EQ(composite_channels(1, 1, CompositeOp::Atop), 1);
  EXPECT_EQ(composite_channels(1, 1, CompositeOp::In), 2);
  EXPECT_EQ(composite_channels(2, 1, CompositeOp::Over), 1);
  EXPECT_EQ(composite_channels(1, 2, CompositeOp::Over), 2);
  // Without alpha in dst the result is over black: half-transparent white → 128.
  Image<u8> half(1, 1, 2);
  half.at(0, 0, 0) = 255, half.at(0, 0, 1) = 128;
  Image<u8> g(1, 1, 1);
  g.at(0, 0) = 0;
  Image<u8> d(1, 1, 1);
  composite<u8>(half.cview(), g.cview(), d.view(), CompositeOp::Src);
  EXPECT_EQ(d.at(0, 0), 128);
  // In place into b.
  Image<u8> b = random_rgba(9, 5, 6, false);
  const Image<u8> a = random_rgba(4, 4, 7, false);
  const Image<u8> copy = composite<u8>(a.cview(), b.cview(), CompositeOp::Xor, {3, 2});
  composite<u8>(a.cview(), b.cview(), b.view(), CompositeOp::Xor, {3, 2});
  EXPECT_EQ(differences(b, copy), 0);
  // u16 works in its own full scale: opaque white over anything is white.
  Image<u16> w(2, 2, 4), k(2, 2, 3);
  for (Index y = 0; y < 2; ++y)
    for (Index x = 0; x < 2; ++x) {
      for (int c = 0; c < 4; ++c) w.at(x, y, c) = 65535;
      for (int c = 0; c < 3; ++c) k.at(x, y, c) = 7;
    }
  const Image<u16> wk = composite<u16>(w.cview(), k.cview(), CompositeOp::Over);
  EXPECT_EQ(wk.channels(), 3);
  EXPECT_EQ(wk.at(1, 1, 0), 65535);
}

TEST(Composite, BadArgumentsAreErrorsNamingThem) {
  Image<u8> a(2, 2, 4), b(3, 3, 3), d(2, 2, 4), g(3, 3, 1);
  try {
    composite<u8>(a.cview(), b.cview(), d.view(), CompositeOp::Over);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("dst"), std::string::npos) << e.what();
  }
  EXPECT_THROW(composite<u8>(a.cview(), b.cview(), g.view(), CompositeOp::Over), Error);
  EXPECT_THROW(composite<u8>(Image<u8>().cview(), b.cview(), CompositeOp::Over), Error);
  EXPECT_THROW(premultiply<u8>(b.cview(), b.view()), Error);
  EXPECT_EQ(parse_composite_op("dst-atop"), CompositeOp::DstAtop);
  EXPECT_FALSE(parse_composite_op("multiply"));
  for (CompositeOp op : kAll) EXPECT_EQ(parse_composite_op(composite_op_name(op)), op);
}

TEST(Composite, PremultiplyIsExactRoundingAndUnpremultiplyIsOpenCVs) {
  // Every (colour, alpha) pair.
  Image<u8> im(256, 256, 4);
  for (Index y = 0; y < 256; ++y)
    for (Index x = 0; x < 256; ++x) {
      for (int c = 0; c < 3; ++c) im.at(x, y, c) = u8(x);
      im.at(x, y, 3) = u8(y);
    }
  Image<u8> p(256, 256, 4), u(256, 256, 4);
  premultiply<u8>(im.cview(), p.view());
  unpremultiply<u8>(im.cview(), u.view());
  cv::Mat m(256, 256, CV_8UC4), cv_p, cv_u;
  for (int y = 0; y < 256; ++y) std::memcpy(m.ptr(y), im.cview().row(y), 1024);
  cv::cvtColor(m, cv_p, cv::COLOR_RGBA2mRGBA);
  cv::cvtColor(m, cv_u, cv::COLOR_mRGBA2RGBA);
  int opencv_rounds_up = 0;
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x) {
      const int exact = (x * y + 127) / 255;  // c·α/255 to nearest (never a tie: 255 is odd)
      ASSERT_EQ(p.at(x, y, 0), exact) << x << "," << y;
      // OpenCV adds 128 before dividing by 255, one too many where c·α mod 255 is 127.
      if ((x * y) % 255 == 127) {
        EXPECT_EQ(cv_p.at<cv::Vec4b>(y, x)[0], exact + 1);
        ++opencv_rounds_up;
      } else {
        EXPECT_EQ(cv_p.at<cv::Vec4b>(y, x)[0], exact);
      }
      EXPECT_EQ(u.at(x, y, 1), cv_u.at<cv::Vec4b>(y, x)[1]) << x << "," << y;
      EXPECT_EQ(p.at(x, y, 3), y);
    }
  EXPECT_EQ(opencv_rounds_up, 128);
}

}  // namespace
}  // namespace vc::imgproc
