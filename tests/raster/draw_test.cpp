// Drawing onto images: the pixels are exactly those of the shape functions, clipped to the
// image, for every element type and channel count.
#include <gtest/gtest.h>

#include <random>

#include "raster_test_util.hpp"
#include "vc/core/convert.hpp"
#include "vc/core/error.hpp"
#include "vc/raster/circle.hpp"
#include "vc/raster/draw.hpp"
#include "vc/raster/line.hpp"

using namespace vc;
using namespace vc::raster;
using vc::raster::test::PixelSet;
using vc::raster::test::to_set;

namespace {

template <PixelType T>
PixelSet painted(const Image<T>& img) {
  PixelSet s;
  for (Index y = 0; y < img.height(); ++y)
    for (Index x = 0; x < img.width(); ++x)
      for (int c = 0; c < img.channels(); ++c)
        if (img.at(x, y, c) != T(0)) {
          s.insert({x, y});
          break;
        }
  return s;
}

PixelSet inside(const PixelSet& s, Index w, Index h) {
  PixelSet out;
  for (const auto& p : s)
    if (p.first >= 0 && p.second >= 0 && p.first < w && p.second < h) out.insert(p);
  return out;
}

}  // namespace

template <class T>
class DrawTyped : public ::testing::Test {};
using PixelTypes = ::testing::Types<u8, u16, s16, f32>;
TYPED_TEST_SUITE(DrawTyped, PixelTypes);

TYPED_TEST(DrawTyped, LinesAreBresenhamClippedToTheImage) {
  using T = TypeParam;
  std::mt19937 rng(13);
  std::uniform_int_distribution<Index> d(-30, 70);
  for (int ch = 1; ch <= 4; ++ch) {
    for (int i = 0; i < 100; ++i) {
      const Point a{d(rng), d(rng)}, b{d(rng), d(rng)};
      auto img = Image<T>::zeros(41, 33, ch);
      draw_line(img.view(), a, b, {1, 2, 3, 4});
      ASSERT_EQ(painted(img), inside(to_set(bresenham_line(a, b)), 41, 33));
      for (const auto& [x, y] : painted(img))
        for (int c = 0; c < ch; ++c) ASSERT_EQ(img.at(x, y, c), T(c + 1));
    }
  }
}

TEST(Draw, VeryLongLinesCostOnlyTheirVisiblePart) {
  // A line across +-2^29 must be drawn by visiting only the steps inside the image; the
  // pixels are those of the exact Bresenham line (checked on the visible long-axis range).
  auto img = Image<u8>::zeros(50, 40, 1);
  const Point a{-kMaxCoord, -kMaxCoord / 3}, b{kMaxCoord, kMaxCoord / 3 + 7};
  draw_line(img.view(), a, b, {255});
  const auto s = painted(img);
  EXPECT_FALSE(s.empty());
  // One pixel per visible column, each within half a pixel of the exact line (integer test:
  // |2 dx (y - ay) - 2 dy (x - ax)| <= dx, no overflow for these magnitudes).
  const Index dx = b.x - a.x, dy = b.y - a.y;
  for (const auto& [x, y] : s) EXPECT_LE(std::abs(2 * dx * (y - a.y) - 2 * dy * (x - a.x)), dx);
  std::set<Index> columns;
  for (const auto& p : s) EXPECT_TRUE(columns.insert(p.first).second);
  EXPECT_EQ(columns.size(), 50u);
  draw_line_aa(img.view(), PointF{-1e8, 20.5}, PointF{1e8, 20.5}, {255});
  EXPECT_EQ(img.at(25, 20), 255 / 2 + 1);  // coverage 0.5 on rows 20 and 21 -> 127.5 -> 128
  EXPECT_EQ(img.at(25, 21), 128);
}

TEST(Draw, AntiAliasedLineBlendsByCoverage) {
  auto img = Image<f32>::zeros(20, 10, 2);
  fill(img.view(), 0.5);
  draw_line_aa(img.view(), PointF{2, 3.25}, PointF{15, 3.25}, {1.0, 0.0});
  // Row 3 is covered 0.75, row 4 is covered 0.25 (interior columns).
  EXPECT_FLOAT_EQ(img.at(8, 3, 0), 0.25f * 0.5f + 0.75f);
  EXPECT_FLOAT_EQ(img.at(8, 3, 1), 0.25f * 0.5f);
  EXPECT_FLOAT_EQ(img.at(8, 4, 0), 0.75f * 0.5f + 0.25f);
  EXPECT_FLOAT_EQ(img.at(8, 5, 0), 0.5f);
}

TEST(Draw, CirclesAndPolygonsPaintTheirPixels) {
  auto img = Image<u16>::zeros(64, 48, 3);
  draw_circle(img.view(), {60, 20}, 15, {1000, 0, 0});
  EXPECT_EQ(painted(img), inside(to_set(circle_outline({60, 20}, 15)), 64, 48));
  auto disc = Image<u16>::zeros(64, 48, 1);
  fill_circle(disc.view(), {5, 5}, 9, {7});
  EXPECT_EQ(painted(disc), inside(to_set(circle_spans({5, 5}, 9)), 64, 48));
  auto poly = Image<s16>::zeros(64, 48, 1);
  const std::vector<Contour> c{{{-10, 5}, {70, 10}, {30, 60}}};
  fill_polygon(poly.view(), c, FillRule::EvenOdd, {-5});
  EXPECT_EQ(painted(poly), to_set(polygon_spans(c, FillRule::EvenOdd, {0, 0, 64, 48})));
  EXPECT_EQ(poly.at(30, 20), -5);
  auto rect = Image<u8>::zeros(10, 10, 1);
  draw_rect(rect.view(), {2, 3, 4, 5}, {9});
  EXPECT_EQ(painted(rect).size(), std::size_t(2 * 4 + 2 * 5 - 4));
  EXPECT_EQ(rect.at(5, 7), 9);
  EXPECT_EQ(rect.at(3, 4), 0);
}

TEST(Draw, ColoursSaturateAndStridedViewsWork) {
  auto img = Image<u8>::zeros(16, 16, 1);
  auto sub = img.view().sub({4, 4, 8, 8}).flipped_vertically();
  draw_line(sub, {0, 0}, {7, 0}, {300});  // row 0 of the flipped view is row 11 of the image
  for (Index x = 4; x < 12; ++x) EXPECT_EQ(img.at(x, 11), 255);
  EXPECT_EQ(painted(img).size(), 8u);
  plot(img.view(), {3, 3}, {-4});
  EXPECT_EQ(img.at(3, 3), 0);
  plot(img.view(), {-1, 3}, {9});  // outside: ignored
  EXPECT_THROW(draw_line(img.view(), {0, 0}, {kMaxCoord + 1, 0}, {1}), Error);
}
