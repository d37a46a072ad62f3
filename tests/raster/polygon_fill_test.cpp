// Scanline fill against its per-pixel definition (polygon_contains), analytic pixel counts,
// the fill rules on a pentagram and nested contours, and OpenCV's cv::fillPoly.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "raster_test_util.hpp"
#include "vc/core/error.hpp"
#include "vc/raster/polygon_fill.hpp"

using namespace vc;
using namespace vc::raster;
using vc::raster::test::PixelSet;
using vc::raster::test::to_set;

namespace {

const Rect kClip{0, 0, 64, 64};

PixelSet filled(const std::vector<Contour>& c, FillRule rule, Rect clip = kClip) {
  return to_set(polygon_spans(c, rule, clip));
}

PixelSet by_definition(const std::vector<Contour>& c, FillRule rule, Rect clip = kClip) {
  PixelSet s;
  for (Index y = clip.y; y < clip.y + clip.height; ++y)
    for (Index x = clip.x; x < clip.x + clip.width; ++x)
      if (polygon_contains(c, rule, x, y)) s.insert({x, y});
  return s;
}

Contour pentagram(double cx, double cy, double r) {
  Contour c;
  for (int k = 0; k < 5; ++k) {
    const double a = -M_PI / 2 + 2 * M_PI * (2 * k % 5) / 5;
    c.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  return c;
}

// Distance from point p to segment a-b.
double segment_distance(PointF p, PointF a, PointF b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  double t = ((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy);
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

}  // namespace

TEST(PolygonFill, AxisAlignedRectangleFillsExactlyItsArea) {
  const std::vector<Contour> rect{{{3, 4}, {13, 4}, {13, 9}, {3, 9}}};
  const auto spans = polygon_spans(rect, FillRule::EvenOdd, kClip);
  ASSERT_EQ(spans.size(), 5u);
  for (Index i = 0; i < 5; ++i) EXPECT_EQ(spans[std::size_t(i)], (Span{4 + i, 3, 13}));
  // Same rectangle, other orientation and rule.
  const std::vector<Contour> ccw{{{3, 4}, {3, 9}, {13, 9}, {13, 4}}};
  EXPECT_EQ(polygon_spans(ccw, FillRule::NonZero, kClip), spans);
}

TEST(PolygonFill, ScanlineEqualsThePerPixelDefinition) {
  std::mt19937 rng(10);
  std::uniform_real_distribution<double> d(-8, 72);
  for (int i = 0; i < 200; ++i) {
    std::vector<Contour> c(1 + rng() % 2);
    for (Contour& k : c) {
      const int n = 3 + int(rng() % 9);  // random, usually self-intersecting
      for (int j = 0; j < n; ++j) k.push_back({d(rng), d(rng)});
    }
    for (FillRule rule : {FillRule::EvenOdd, FillRule::NonZero})
      ASSERT_EQ(filled(c, rule), by_definition(c, rule)) << "case " << i;
  }
  // Integer vertices put pixel centres exactly on edges and vertices: the half-open rule.
  std::uniform_int_distribution<int> di(0, 63);
  for (int i = 0; i < 200; ++i) {
    std::vector<Contour> c(1);
    for (int j = 0; j < 6; ++j) c[0].push_back({double(di(rng)), double(di(rng))});
    for (FillRule rule : {FillRule::EvenOdd, FillRule::NonZero})
      ASSERT_EQ(filled(c, rule), by_definition(c, rule)) << "integer case " << i;
  }
}

TEST(PolygonFill, PentagramCentreDependsOnTheRule) {
  const std::vector<Contour> star{pentagram(32, 32, 28)};
  const auto eo = filled(star, FillRule::EvenOdd), nz = filled(star, FillRule::NonZero);
  EXPECT_FALSE(eo.count({32, 32}));  // winding number 2 in the centre pentagon
  EXPECT_TRUE(nz.count({32, 32}));
  EXPECT_TRUE(eo.count({32, 10}) && nz.count({32, 10}));  // inside the top point
  // Even-odd is non-zero minus the centre pentagon.
  for (const auto& p : eo) EXPECT_TRUE(nz.count(p));
  EXPECT_GT(nz.size(), eo.size() + 100);
}

TEST(PolygonFill, HolesByOrientationAndRule) {
  const Contour outer{{8, 8}, {56, 8}, {56, 56}, {8, 56}};
  const Contour inner_same{{20, 20}, {44, 20}, {44, 44}, {20, 44}};
  const Contour inner_reversed{{20, 20}, {20, 44}, {44, 44}, {44, 20}};
  const std::size_t ring = 48 * 48 - 24 * 24;
  EXPECT_EQ(filled({outer, inner_same}, FillRule::EvenOdd).size(), ring);
  EXPECT_EQ(filled({outer, inner_reversed}, FillRule::EvenOdd).size(), ring);
  EXPECT_EQ(filled({outer, inner_reversed}, FillRule::NonZero).size(), ring);
  EXPECT_EQ(filled({outer, inner_same}, FillRule::NonZero).size(), 48u * 48u);
}

TEST(PolygonFill, SharedEdgesNeitherOverlapNorLeaveGaps) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(0, 64);
  auto side = [](PointF a, PointF c, PointF p) {
    return (c.x - a.x) * (p.y - a.y) - (c.y - a.y) * (p.x - a.x);
  };
  int tested = 0;
  for (int i = 0; i < 300; ++i) {
    const PointF a{d(rng), d(rng)}, b{d(rng), d(rng)}, c{d(rng), d(rng)}, e{d(rng), d(rng)};
    if (side(a, c, b) * side(a, c, e) >= 0) continue;  // b and e must lie on opposite sides
    ++tested;
    // Triangles abc and ace share the diagonal a-c of the quad abce.
    const auto t1 = filled({{a, b, c}}, FillRule::NonZero);
    const auto t2 = filled({{a, c, e}}, FillRule::NonZero);
    const auto quad = filled({{a, b, c, e}}, FillRule::NonZero);
    PixelSet both = t1;
    for (const auto& p : t2) {
      ASSERT_FALSE(t1.count(p)) << "overlap in case " << i;
      both.insert(p);
    }
    ASSERT_EQ(both, quad) << "gap in case " << i;
  }
  EXPECT_GT(tested, 100);
}

TEST(PolygonFill, ClipRestrictsSpansToTheWindow) {
  const std::vector<Contour> c{pentagram(10, 10, 30)};
  const Rect clip{5, 7, 20, 11};
  const auto clipped = filled(c, FillRule::NonZero, clip);
  PixelSet expected;
  for (const auto& p : filled(c, FillRule::NonZero, {-40, -40, 120, 120}))
    if (p.first >= 5 && p.first < 25 && p.second >= 7 && p.second < 18) expected.insert(p);
  EXPECT_EQ(clipped, expected);
  EXPECT_FALSE(clipped.empty());
}

TEST(PolygonFill, OpenCVFillPolyPaintsASupersetWithinOnePixelOfTheBoundary) {
  // cv::fillPoly fills the interior and also draws the boundary lines, so it paints every
  // pixel we fill plus pixels whose centre lies outside the polygon but near an edge (or on a
  // right/bottom edge, which our half-open rule leaves to the neighbour). Rule checked: ours is
  // a subset, and every extra pixel's centre is within one pixel of the boundary.
  std::mt19937 rng(12);
  std::uniform_int_distribution<int> d(2, 61);
  for (int i = 0; i < 300; ++i) {
    std::vector<cv::Point> pts;
    Contour c;
    // Convex polygons (sorted angles on an ellipse, integer-rounded) avoid self-intersection,
    // where OpenCV's fill rule is not documented.
    const int n = 3 + int(rng() % 6);
    std::vector<double> ang(static_cast<std::size_t>(n));
    for (double& a : ang) a = std::uniform_real_distribution<double>(0, 2 * M_PI)(rng);
    std::sort(ang.begin(), ang.end());
    const double cx = d(rng), cy = d(rng), r = 4 + rng() % 30;
    for (double a : ang) {
      const int x = int(std::lround(std::clamp(cx + r * std::cos(a), 0.0, 63.0)));
      const int y = int(std::lround(std::clamp(cy + r * std::sin(a), 0.0, 63.0)));
      pts.push_back({x, y});
      c.push_back({double(x), double(y)});
    }
    cv::Mat m = cv::Mat::zeros(64, 64, CV_8U);
    cv::fillPoly(m, std::vector<std::vector<cv::Point>>{pts}, 255, cv::LINE_8);
    const auto theirs = to_set(m);
    const auto ours = filled({c}, FillRule::EvenOdd);
    for (const auto& p : ours) ASSERT_TRUE(theirs.count(p)) << "case " << i;
    for (const auto& p : theirs) {
      if (ours.count(p)) continue;
      double dist = 1e9;
      for (std::size_t k = 0; k < c.size(); ++k)
        dist = std::min(dist, segment_distance({double(p.first), double(p.second)}, c[k],
                                               c[(k + 1) % c.size()]));
      ASSERT_LE(dist, 1.0) << "case " << i << " pixel " << p.first << "," << p.second;
    }
  }
}

TEST(PolygonFill, RefusesNonFiniteVertices) {
  const std::vector<Contour> c{{{0, 0}, {NAN, 3}, {5, 5}}};
  EXPECT_THROW(polygon_spans(c, FillRule::EvenOdd, kClip), Error);
  const std::vector<Contour> huge{{{0, 0}, {1e12, 3}, {5, 5}}};
  EXPECT_THROW(polygon_spans(huge, FillRule::EvenOdd, kClip), Error);
  EXPECT_THROW(polygon_spans({}, FillRule::EvenOdd, {0, 0, -1, 3}), Error);
  EXPECT_TRUE(polygon_spans({}, FillRule::EvenOdd, kClip).empty());
}
