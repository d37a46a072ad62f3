// The midpoint circle against its definition (y = round(sqrt(r^2 - x^2)) in the first octant,
// 8-fold symmetry) and against OpenCV's cv::circle.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "raster_test_util.hpp"
#include "vc/core/error.hpp"
#include "vc/raster/circle.hpp"

using namespace vc;
using namespace vc::raster;
using vc::raster::test::PixelSet;
using vc::raster::test::to_set;

TEST(Circle, RadiusZeroAndOne) {
  EXPECT_EQ(circle_outline({5, 6}, 0), (std::vector<Point>{{5, 6}}));
  EXPECT_EQ(circle_outline({0, 0}, 1), (std::vector<Point>{{0, -1}, {-1, 0}, {1, 0}, {0, 1}}));
  EXPECT_EQ(circle_spans({5, 6}, 0), (std::vector<Span>{{6, 5, 6}}));
}

TEST(Circle, OutlineIsTheRoundedCircleWithEightfoldSymmetry) {
  for (Index r = 1; r <= 120; ++r) {
    const auto pts = circle_outline({0, 0}, r);
    const PixelSet s = to_set(pts);
    ASSERT_EQ(s.size(), pts.size());  // each pixel once
    // First octant (0 <= x <= y, y measured upwards): y is the rounded exact circle.
    PixelSet expected;
    for (Index x = 0;; ++x) {
      const Index y = Index(std::lround(std::sqrt(double(r * r - x * x))));
      if (x > y) break;
      for (auto [u, v] : {std::pair{x, y}, {y, x}})
        for (Index sx : {-1, 1})
          for (Index sy : {-1, 1}) expected.insert({sx * u, sy * v});
    }
    ASSERT_EQ(s, expected) << "r = " << r;
    for (const auto& [x, y] : s) {
      EXPECT_LE(std::abs(std::hypot(double(x), double(y)) - double(r)), 0.5);
      // Closed 8-connected curve: every pixel has at least two 8-neighbours on it.
      int nb = 0;
      for (Index dy = -1; dy <= 1; ++dy)
        for (Index dx = -1; dx <= 1; ++dx) nb += (dx || dy) && s.count({x + dx, y + dy});
      EXPECT_GE(nb, 2);
    }
  }
}

TEST(Circle, DiscRowsRunBetweenTheOutlinePixels) {
  for (Index r = 0; r <= 60; ++r) {
    const Point c{7, -3};
    const auto spans = circle_spans(c, r);
    ASSERT_EQ(Index(spans.size()), 2 * r + 1);
    const PixelSet outline = to_set(circle_outline(c, r));
    const PixelSet disc = to_set(spans);
    for (const auto& p : outline) EXPECT_TRUE(disc.count(p));
    for (const Span& s : spans) {
      EXPECT_TRUE(outline.count({s.x0, s.y}));
      EXPECT_TRUE(outline.count({s.x1 - 1, s.y}));
      EXPECT_EQ(s.x0 + s.x1 - 1, 2 * c.x);  // symmetric about the centre
    }
  }
}

TEST(Circle, ComparedWithOpenCVCircle) {
  // OpenCV 4.6's cv::circle (thickness 1, LINE_8) traces the inscribed integer circle: in
  // the first octant y = floor(sqrt(r^2 - x^2)), where the midpoint circle takes the nearest
  // pixel, round(sqrt(r^2 - x^2)). Its FILLED disc is exactly x^2 + y^2 <= r^2. Both facts are
  // checked exactly here, and then how ours relates: our disc contains OpenCV's, and the
  // extra pixels are those with r < |p| <= r + 1/2.
  for (int r = 1; r <= 60; ++r) {
    cv::Mat m = cv::Mat::zeros(200, 200, CV_8U);
    cv::circle(m, cv::Point(100, 100), r, 255, 1, cv::LINE_8);
    PixelSet floor_circle;
    for (Index x = 0;; ++x) {
      const Index y = Index(std::floor(std::sqrt(double(r * r - x * x))));
      if (x > y) break;
      for (auto [u, v] : {std::pair{x, y}, {y, x}})
        for (Index sx : {-1, 1})
          for (Index sy : {-1, 1}) floor_circle.insert({100 + sx * u, 100 + sy * v});
    }
    ASSERT_EQ(to_set(m), floor_circle) << "r = " << r;

    cv::Mat f = cv::Mat::zeros(200, 200, CV_8U);
    cv::circle(f, cv::Point(100, 100), r, 255, cv::FILLED, cv::LINE_8);
    const PixelSet theirs = to_set(f);
    const PixelSet ours = to_set(circle_spans({100, 100}, r));
    std::size_t extra = 0;
    for (const auto& [x, y] : theirs) {
      const Index dx = x - 100, dy = y - 100;
      ASSERT_LE(dx * dx + dy * dy, Index(r) * r);
      ASSERT_TRUE(ours.count({x, y})) << "r = " << r;
    }
    for (const auto& [x, y] : ours) {
      if (theirs.count({x, y})) continue;
      ++extra;
      const double d = std::hypot(double(x - 100), double(y - 100));
      ASSERT_GT(d, double(r));
      ASSERT_LE(d, double(r) + 0.5) << "r = " << r;
    }
    if (r >= 2) {
      EXPECT_GT(extra, 0u);  // the rules really differ
    }
  }
}

TEST(Circle, RefusesBadRadius) {
  EXPECT_THROW(circle_outline({0, 0}, -1), Error);
  EXPECT_THROW(circle_spans({0, 0}, kMaxCoord + 1), Error);
  EXPECT_THROW(circle_outline({0, 0}, kMaxCoord), Error);  // pixel limit
}
