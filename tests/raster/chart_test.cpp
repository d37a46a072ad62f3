// Charts (chart.hpp): the tick choice, the labels, and that series land where their data say.
#include <gtest/gtest.h>

#include "vc/core/error.hpp"
#include "vc/raster/chart.hpp"

using namespace vc;
using namespace vc::raster;

TEST(Chart, NiceTicksAreOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_EQ(nice_ticks(0, 1, 6), (std::vector<double>{0, 0.2, 0.4, 0.6, 0.8, 1.0}));
  EXPECT_EQ(nice_ticks(0, 255, 6), (std::vector<double>{0, 50, 100, 150, 200, 250}));
  EXPECT_EQ(nice_ticks(-3, 7, 3), (std::vector<double>{0, 5}));
  EXPECT_EQ(nice_ticks(0.013, 0.021, 5), (std::vector<double>{0.014, 0.016, 0.018, 0.02}));
  // As many as fit: 0..100 with at most 11 is a step of 10, not 20.
  EXPECT_EQ(nice_ticks(0, 100, 11).size(), 11u);
  EXPECT_THROW(nice_ticks(1, 1, 5), Error);
  EXPECT_THROW(nice_ticks(0, INFINITY, 5), Error);
}

TEST(Chart, TickLabelsShowTheDecimalsTheStepNeeds) {
  EXPECT_EQ(tick_label(0.25, 0.05), "0.25");
  EXPECT_EQ(tick_label(0.4, 0.2), "0.4");
  EXPECT_EQ(tick_label(150, 50), "150");
  EXPECT_EQ(tick_label(12000, 2000), "12k");
  EXPECT_EQ(tick_label(2500000, 500000), "2.5M");
  EXPECT_EQ(tick_label(-5, 5), "-5");
}

// The darkest column of each row band, to find where a line was drawn.
static int dark_pixels(const Image<u8>& img, Index x0, Index y0, Index x1, Index y1) {
  int n = 0;
  for (Index y = y0; y < y1; ++y)
    for (Index x = x0; x < x1; ++x) n += img.at(x, y, 0) < 100 && img.at(x, y, 2) > 150;
  return n;
}

TEST(Chart, ALineRisesFromBottomLeftToTopRight) {
  ChartSeries s;
  s.points = {{0, 0}, {10, 10}};
  s.colour = {0, 0, 255, 255};
  s.thickness = 2;
  ChartOptions o;
  o.size = {400, 300};
  o.title = "a title";
  o.x_label = "x";
  o.y_label = "y";
  const Image<u8> img = draw_chart(std::span(&s, 1), o);
  EXPECT_EQ(img.width(), 400);
  EXPECT_EQ(img.height(), 300);
  EXPECT_EQ(img.channels(), 3);
  // Blue ink in the lower-left and upper-right quarters of the picture, none in the other two.
  EXPECT_GT(dark_pixels(img, 0, 150, 200, 300), 50);
  EXPECT_GT(dark_pixels(img, 200, 0, 400, 150), 50);
  EXPECT_EQ(dark_pixels(img, 0, 0, 150, 120), 0);
  EXPECT_EQ(dark_pixels(img, 250, 180, 400, 300), 0);
}

TEST(Chart, BarsStandOnZeroAndTile) {
  ChartSeries s;
  s.style = SeriesStyle::Bars;
  s.colour = {0, 0, 200, 255};
  for (int i = 0; i < 8; ++i) s.points.push_back({i + 0.5, 4.0});  // one flat block
  ChartOptions o;
  o.grid = false;
  o.size = {320, 240};
  const Image<u8> img = draw_chart(std::span(&s, 1), o);
  // Within the block every pixel of a row is bar-coloured: the bars leave no gaps.
  Index row_with_bar = -1;
  for (Index y = 0; y < img.height() && row_with_bar < 0; ++y)
    for (Index x = 0; x < img.width(); ++x)
      if (img.at(x, y, 2) == 200 && img.at(x, y, 0) == 0) {
        row_with_bar = y;
        break;
      }
  ASSERT_GE(row_with_bar, 0);
  const Index y = row_with_bar + 5;
  Index first = -1, last = -1;
  for (Index x = 0; x < img.width(); ++x)
    if (img.at(x, y, 2) == 200 && img.at(x, y, 0) == 0) (first < 0 ? first : last) = x, last = x;
  ASSERT_GT(last, first);
  for (Index x = first; x <= last; ++x) EXPECT_EQ(img.at(x, y, 2), 200) << x;
}

TEST(Chart, BadArgumentsThrow) {
  ChartSeries s;
  s.points = {{0, 0}, {1, 1}};
  ChartOptions o;
  EXPECT_THROW(draw_chart({}, o), Error);  // nothing to draw
  o.size = {100, 100};
  EXPECT_THROW(draw_chart(std::span(&s, 1), o), Error);
  o.size = {400, 300};
  o.x_min = 2;
  o.x_max = 1;
  EXPECT_THROW(draw_chart(std::span(&s, 1), o), Error);
  o = {};
  s.points.push_back({NAN, 0});
  EXPECT_THROW(draw_chart(std::span(&s, 1), o), Error);
  s.points.pop_back();
  s.thickness = 0;
  EXPECT_THROW(draw_chart(std::span(&s, 1), o), Error);
}
