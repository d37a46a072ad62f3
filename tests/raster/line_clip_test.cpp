// Cohen–Sutherland and Liang–Barsky against known cases, against each other, and against
// OpenCV's cv::clipLine for the visible/invisible decision.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "vc/core/error.hpp"
#include "vc/raster/line_clip.hpp"

using namespace vc;
using namespace vc::raster;

namespace {

using ClipFn = std::optional<Segment> (*)(PointF, PointF, const ClipWindow&);
const ClipFn kClippers[] = {clip_line_cohen_sutherland, clip_line_liang_barsky};
const ClipWindow kWindow{0, 0, 10, 10};

void expect_point(PointF p, double x, double y) {
  EXPECT_NEAR(p.x, x, 1e-12);
  EXPECT_NEAR(p.y, y, 1e-12);
}

}  // namespace

TEST(LineClip, KnownCases) {
  for (ClipFn clip : kClippers) {
    auto s = clip({-5, 5}, {15, 5}, kWindow);  // through, horizontal
    ASSERT_TRUE(s);
    expect_point(s->a, 0, 5);
    expect_point(s->b, 10, 5);
    s = clip({2, 3}, {7, 8}, kWindow);  // inside: unchanged
    ASSERT_TRUE(s);
    expect_point(s->a, 2, 3);
    expect_point(s->b, 7, 8);
    s = clip({-5, -5}, {15, 15}, kWindow);  // diagonal through two corners
    ASSERT_TRUE(s);
    expect_point(s->a, 0, 0);
    expect_point(s->b, 10, 10);
    s = clip({5, 20}, {5, -20}, kWindow);  // vertical, direction kept
    ASSERT_TRUE(s);
    expect_point(s->a, 5, 10);
    expect_point(s->b, 5, 0);
    EXPECT_FALSE(clip({-5, -1}, {15, -1}, kWindow));  // above, parallel
    EXPECT_FALSE(clip({11, -5}, {20, 5}, kWindow));   // right
    EXPECT_FALSE(clip({-1, 10}, {3, 14}, kWindow));   // passes outside the corner (0, 10)
  }
  EXPECT_EQ(outcode({-1, -1}, kWindow), unsigned(kLeft | kTop));
  EXPECT_EQ(outcode({11, 12}, kWindow), unsigned(kRight | kBottom));
  EXPECT_EQ(outcode({10, 0}, kWindow), unsigned(kInside));
}

TEST(LineClip, CohenSutherlandAndLiangBarskyAgree) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> d(-30, 40);
  const ClipWindow w{-3.5, 2.25, 17, 21};
  int visible = 0;
  for (int i = 0; i < 20000; ++i) {
    const PointF a{d(rng), d(rng)}, b{d(rng), d(rng)};
    const auto cs = clip_line_cohen_sutherland(a, b, w);
    const auto lb = clip_line_liang_barsky(a, b, w);
    ASSERT_EQ(bool(cs), bool(lb));
    if (!cs) continue;
    ++visible;
    for (const Segment& s : {*cs, *lb}) {
      for (PointF p : {s.a, s.b}) {
        EXPECT_GE(p.x, w.xmin - 1e-9);
        EXPECT_LE(p.x, w.xmax + 1e-9);
        EXPECT_GE(p.y, w.ymin - 1e-9);
        EXPECT_LE(p.y, w.ymax + 1e-9);
        // On the original line.
        EXPECT_NEAR((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x), 0, 1e-9);
      }
      // Same direction as a -> b.
      EXPECT_GE((s.b.x - s.a.x) * (b.x - a.x) + (s.b.y - s.a.y) * (b.y - a.y), -1e-9);
    }
    EXPECT_NEAR(cs->a.x, lb->a.x, 1e-9);
    EXPECT_NEAR(cs->a.y, lb->a.y, 1e-9);
    EXPECT_NEAR(cs->b.x, lb->b.x, 1e-9);
    EXPECT_NEAR(cs->b.y, lb->b.y, 1e-9);
  }
  EXPECT_GT(visible, 3000);
  EXPECT_LT(visible, 19000);
}

TEST(LineClip, VisibilityComparedWithOpenCVClipLine) {
  // cv::clipLine(Size(w, h), p1, p2) clips integer segments to the pixel rectangle
  // [0, w-1] x [0, h-1] in integer arithmetic: the intersections it computes are truncated
  // by integer division (an error below one pixel), so it also reports segments that pass
  // just outside the rectangle as visible (e.g. 39,62 -> 40,17 crosses y = 29 at x = 39.73,
  // which it truncates to 39). Rule checked: whatever we find visible OpenCV does too, and
  // every segment only OpenCV calls visible touches the rectangle grown by one pixel.
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> d(-40, 80);
  int visible = 0, only_opencv = 0;
  for (int i = 0; i < 20000; ++i) {
    cv::Point p1(d(rng), d(rng)), p2(d(rng), d(rng));
    const PointF a{double(p1.x), double(p1.y)}, b{double(p2.x), double(p2.y)};
    const bool ours = bool(clip_line_liang_barsky(a, b, {0, 0, 39, 29}));
    const bool cv_visible = cv::clipLine(cv::Size(40, 30), p1, p2);
    visible += ours;
    if (ours) {
      ASSERT_TRUE(cv_visible) << a.x << "," << a.y << " -> " << b.x << "," << b.y;
    } else if (cv_visible) {
      ++only_opencv;
      ASSERT_TRUE(clip_line_liang_barsky(a, b, {-1, -1, 40, 30}))
          << a.x << "," << a.y << " -> " << b.x << "," << b.y;
    }
  }
  EXPECT_GT(visible, 2000);
  EXPECT_LT(only_opencv, visible / 20);  // the grazing cases are rare
}

TEST(LineClip, RefusesBadWindowsAndPoints) {
  for (ClipFn clip : kClippers) {
    EXPECT_THROW(clip({0, 0}, {1, 1}, {5, 0, 4, 10}), Error);
    EXPECT_THROW(clip({0, 0}, {1, 1}, {0, 0, NAN, 10}), Error);
    EXPECT_THROW(clip({NAN, 0}, {1, 1}, kWindow), Error);
  }
}
