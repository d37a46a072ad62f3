// Bresenham's line against its definition, the floating-point DDA reference and OpenCV's
// cv::line (LINE_8).
#include <gtest/gtest.h>

#include <cstdlib>
#include <opencv2/imgproc.hpp>

#include "raster_test_util.hpp"
#include "vc/core/error.hpp"
#include "vc/raster/line.hpp"

using namespace vc;
using namespace vc::raster;
using vc::raster::test::to_set;

namespace {

// Whether step k (counted from the left endpoint) of a line with the given extents is an
// exact tie: the exact minor offset minor * k / major has fractional part exactly 1/2.
bool is_tie(Index major, Index minor, Index k) {
  return major > 0 && (2 * minor * k) % (2 * major) == major;
}

std::vector<std::pair<Point, Point>> random_lines(int n, Index range, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<Index> d(0, range - 1);
  std::vector<std::pair<Point, Point>> v;
  for (int i = 0; i < n; ++i) v.push_back({{d(rng), d(rng)}, {d(rng), d(rng)}});
  return v;
}

}  // namespace

TEST(Bresenham, AxisAlignedAndDiagonalLinesAreExact) {
  EXPECT_EQ(bresenham_line({2, 3}, {5, 3}), (std::vector<Point>{{2, 3}, {3, 3}, {4, 3}, {5, 3}}));
  EXPECT_EQ(bresenham_line({4, 5}, {4, 2}), (std::vector<Point>{{4, 5}, {4, 4}, {4, 3}, {4, 2}}));
  EXPECT_EQ(bresenham_line({0, 0}, {-3, 3}),
            (std::vector<Point>{{0, 0}, {-1, 1}, {-2, 2}, {-3, 3}}));
  EXPECT_EQ(bresenham_line({7, 7}, {7, 7}), (std::vector<Point>{{7, 7}}));
  // Slope 2/5: offsets round(0.4 k) = 0, 0, 1, 1, 2, 2 with no tie.
  EXPECT_EQ(bresenham_line({0, 0}, {5, 2}),
            (std::vector<Point>{{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}, {5, 2}}));
}

TEST(Bresenham, EndpointsCountAndEightConnectivityInEveryOctant) {
  for (auto [a, b] : random_lines(3000, 201, 1)) {
    a.x -= 100, a.y -= 100, b.x -= 100, b.y -= 100;  // all octants around the origin
    const auto pts = bresenham_line(a, b);
    const Index dx = std::abs(b.x - a.x), dy = std::abs(b.y - a.y);
    ASSERT_EQ(Index(pts.size()), std::max(dx, dy) + 1);
    EXPECT_EQ(pts.front(), a);
    EXPECT_EQ(pts.back(), b);
    for (std::size_t i = 1; i < pts.size(); ++i) {
      const Index sx = std::abs(pts[i].x - pts[i - 1].x), sy = std::abs(pts[i].y - pts[i - 1].y);
      // The long axis steps every time, the short one at most once.
      if (dx >= dy) {
        ASSERT_EQ(sx, 1);
        ASSERT_LE(sy, 1);
      } else {
        ASSERT_EQ(sy, 1);
        ASSERT_LE(sx, 1);
      }
    }
  }
}

TEST(Bresenham, PixelSetDoesNotDependOnDirection) {
  for (const auto& [a, b] : random_lines(2000, 64, 2)) {
    auto fwd = bresenham_line(a, b), back = bresenham_line(b, a);
    std::reverse(back.begin(), back.end());
    ASSERT_EQ(fwd, back) << a.x << "," << a.y << " -> " << b.x << "," << b.y;
  }
}

TEST(Bresenham, MatchesTheFloatingPointDdaExceptAtExactTies) {
  int ties = 0, tie_disagreements = 0;
  for (const auto& [a, b] : random_lines(4000, 300, 3)) {
    const auto br = bresenham_line(a, b);
    const auto dda = dda_line(a, b);
    ASSERT_EQ(br.size(), dda.size());
    const Index dx = std::abs(b.x - a.x), dy = std::abs(b.y - a.y);
    const Index major = std::max(dx, dy), minor = std::min(dx, dy);
    const bool reversed = b.x < a.x || (b.x == a.x && b.y < a.y);
    for (std::size_t i = 0; i < br.size(); ++i) {
      const Index k = reversed ? major - Index(i) : Index(i);
      if (is_tie(major, minor, k)) {
        // A tie: the exact line is halfway; the DDA's float sum may round either way, so it
        // may differ by one pixel along the short axis only.
        ++ties;
        tie_disagreements += br[i] != dda[i];
        EXPECT_LE(std::abs(br[i].x - dda[i].x) + std::abs(br[i].y - dda[i].y), 1);
      } else {
        ASSERT_EQ(br[i], dda[i]) << "step " << i << " of " << a.x << "," << a.y << " -> " << b.x
                                 << "," << b.y;
      }
    }
  }
  // The comparison is not vacuous: ties occur and the DDA does sometimes differ at them.
  EXPECT_GT(ties, 100);
  EXPECT_GT(tie_disagreements, 0);
}

TEST(Bresenham, TiesKeepThePixelNearerTheLeftEndpoint) {
  // Slope 1/2 from the left: steps 1 and 3 are ties and stay on the row of the step before.
  EXPECT_EQ(bresenham_line({0, 0}, {4, 2}),
            (std::vector<Point>{{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}}));
  EXPECT_EQ(bresenham_line({4, 2}, {0, 0}),
            (std::vector<Point>{{4, 2}, {3, 1}, {2, 1}, {1, 0}, {0, 0}}));
  // Rising to the right (y decreasing) and steep.
  EXPECT_EQ(bresenham_line({0, 0}, {4, -2}),
            (std::vector<Point>{{0, 0}, {1, 0}, {2, -1}, {3, -1}, {4, -2}}));
  EXPECT_EQ(bresenham_line({0, 0}, {2, 4}),
            (std::vector<Point>{{0, 0}, {0, 1}, {1, 2}, {1, 3}, {2, 4}}));
}

TEST(Bresenham, PixelSetsEqualOpenCVLine8) {
  // cv::line with thickness 1 and LINE_8 walks a Bresenham line from its left endpoint with
  // the same tie rule, so for lines inside the canvas the pixel sets must be identical.
  for (const auto& [a, b] : random_lines(3000, 96, 4)) {
    cv::Mat m = cv::Mat::zeros(96, 96, CV_8U);
    cv::line(m, cv::Point(int(a.x), int(a.y)), cv::Point(int(b.x), int(b.y)), 255, 1, cv::LINE_8);
    ASSERT_EQ(to_set(bresenham_line(a, b)), to_set(m))
        << a.x << "," << a.y << " -> " << b.x << "," << b.y;
  }
}

TEST(Bresenham, RefusesHugeCoordinatesAndLines) {
  EXPECT_THROW(bresenham_line({0, 0}, {kMaxCoord + 1, 0}), Error);
  EXPECT_THROW(dda_line({-kMaxCoord - 1, 0}, {0, 0}), Error);
  try {
    bresenham_line({-kMaxCoord, 0}, {kMaxCoord, 1});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::LimitExceeded);
  }
}
