// Sutherland–Hodgman against analytic areas and against OpenCV's intersectConvexConvex.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "vc/core/error.hpp"
#include "vc/raster/polygon_clip.hpp"

using namespace vc;
using namespace vc::raster;

namespace {

std::vector<PointF> random_convex(std::mt19937& rng, double cx, double cy, double r) {
  // Points on a circle at sorted random angles form a convex polygon.
  std::uniform_real_distribution<double> ang(0, 2 * M_PI);
  std::vector<double> a(3 + rng() % 8);
  for (double& v : a) v = ang(rng);
  std::sort(a.begin(), a.end());
  std::vector<PointF> p;
  for (double v : a) p.push_back({cx + r * std::cos(v), cy + r * std::sin(v)});
  return p;
}

}  // namespace

TEST(PolygonClip, RectangleAndTriangleAreas) {
  const ClipWindow w{0, 0, 10, 10};
  const std::vector<PointF> square{{5, 5}, {15, 5}, {15, 15}, {5, 15}};
  EXPECT_DOUBLE_EQ(std::abs(signed_area(clip_polygon(square, w))), 25.0);
  // Right triangle (0,0), (20,0), (0,20) clipped to the window: the square minus nothing
  // (the hypotenuse x + y = 20 passes through the window corner (10, 10)).
  const std::vector<PointF> tri{{0, 0}, {20, 0}, {0, 20}};
  EXPECT_DOUBLE_EQ(std::abs(signed_area(clip_polygon(tri, w))), 100.0);
  // Triangle (0,0), (10,0), (0,10) shifted by (-5, 0): area 50 - 12.5 = 37.5 remains.
  const std::vector<PointF> t2{{-5, 0}, {5, 0}, {-5, 10}};
  EXPECT_DOUBLE_EQ(std::abs(signed_area(clip_polygon(t2, w))), 25.0 - 12.5);
  // Inside: unchanged; outside: empty.
  const std::vector<PointF> in{{1, 1}, {3, 1}, {2, 4}};
  EXPECT_EQ(clip_polygon(in, w), in);
  const std::vector<PointF> out{{11, 1}, {13, 1}, {12, 4}};
  EXPECT_TRUE(clip_polygon(out, w).empty());
}

TEST(PolygonClip, ConvexAreasMatchOpenCVIntersectConvexConvex) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> c(-20, 20);
  int overlapping = 0;
  for (int i = 0; i < 500; ++i) {
    const auto subject = random_convex(rng, c(rng), c(rng), 15);
    const auto clip = random_convex(rng, c(rng), c(rng), 15);
    const double ours = std::abs(signed_area(clip_polygon_convex(subject, clip)));
    std::vector<cv::Point2f> s, k, r;
    for (auto p : subject) s.push_back(cv::Point2f(float(p.x), float(p.y)));
    for (auto p : clip) k.push_back(cv::Point2f(float(p.x), float(p.y)));
    const double theirs = cv::intersectConvexConvex(s, k, r, true);
    // OpenCV computes in float (its inputs are Point2f): agreement to float precision of
    // coordinates of size ~35 on areas up to ~700, a relative 1e-4 with margin.
    EXPECT_NEAR(ours, theirs, 1e-4 * 700) << "case " << i;
    overlapping += ours > 0;
  }
  EXPECT_GT(overlapping, 100);
}

TEST(PolygonClip, ConcaveSubjectAreaEqualsTheSumOverItsFanTriangles) {
  // Signed area is additive over a fan triangulation (winding numbers add), and each fan
  // triangle is convex, so this checks the concave case against the simple one.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> d(-10, 20);
  const ClipWindow w{0, 0, 10, 10};
  for (int i = 0; i < 300; ++i) {
    // A star-shaped (generally concave) polygon: random radii at increasing angles.
    std::vector<PointF> star;
    const int n = 5 + int(rng() % 10);
    for (int k = 0; k < n; ++k) {
      const double a = 2 * M_PI * k / n, r = 2 + std::abs(d(rng)) * 0.5;
      star.push_back({5 + r * std::cos(a) + d(rng) * 0.1, 5 + r * std::sin(a)});
    }
    double fan = 0;
    for (int k = 1; k + 1 < n; ++k) {
      const std::vector<PointF> t{star[0], star[std::size_t(k)], star[std::size_t(k + 1)]};
      const double s = signed_area(t) > 0 ? 1 : -1;
      fan += s * std::abs(signed_area(clip_polygon(t, w)));
    }
    EXPECT_NEAR(signed_area(clip_polygon(star, w)), fan, 1e-9);
    // The window as a convex clip polygon gives the same.
    const std::vector<PointF> win{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    EXPECT_NEAR(signed_area(clip_polygon_convex(star, win)), fan, 1e-9);
  }
}

TEST(PolygonClip, RefusesBadClipPolygons) {
  const std::vector<PointF> tri{{0, 0}, {1, 0}, {0, 1}};
  const std::vector<PointF> line{{0, 0}, {1, 1}};
  const std::vector<PointF> flat{{0, 0}, {1, 1}, {2, 2}};
  EXPECT_THROW(clip_polygon_convex(tri, line), Error);
  EXPECT_THROW(clip_polygon_convex(tri, flat), Error);
  EXPECT_THROW(clip_polygon(tri, {0, 0, -1, 1}), Error);
  const std::vector<PointF> nan{{0, 0}, {NAN, 0}, {0, 1}};
  EXPECT_THROW(clip_polygon(nan, {0, 0, 1, 1}), Error);
}
