// Moore tracing with Jacob's criterion, chain codes (course convention), the differential
// code, normalisation, perimeter and area; the traced boundaries against the outer contours of
// cv::findContours (RETR_EXTERNAL, CHAIN_APPROX_NONE) on thresholded photographs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "../../support/cv_mat_util.hpp"
#include "regions_test_util.hpp"
#include "vc/imgproc/boundary_trace.hpp"
#include "vc/imgproc/chain_code.hpp"
#include "vc/imgproc/connected_components.hpp"

namespace vc::test::chain_code_test {
namespace {

using raster::Point;
using namespace imgproc;

Image<u8> from_rows(const std::vector<std::string>& rows) {
  Image<u8> img = Image<u8>::zeros(Index(rows[0].size()), Index(rows.size()), 1);
  for (std::size_t y = 0; y < rows.size(); ++y)
    for (std::size_t x = 0; x < rows[y].size(); ++x) img.at(Index(x), Index(y)) = rows[y][x] == '#';
  return img;
}

TEST(MooreTrace, JacobsCriterionVisitsACutPixelTwice) {
  // The start pixel joins two branches: stopping at its first return would miss (1, 1).
  const Image<u8> img = from_rows({"..#..", ".#.#."});
  const auto b = trace_boundary(img.view(), {2, 0});
  const std::vector<Point> want{{2, 0}, {3, 1}, {2, 0}, {1, 1}};
  EXPECT_EQ(b, want);
  const ChainCode c = chain_code(b);
  EXPECT_EQ(to_string(c), "3751");
  EXPECT_DOUBLE_EQ(chain_perimeter(c), 4 * std::sqrt(2.0));
}

TEST(MooreTrace, SquareSinglePixelAndPair) {
  const Image<u8> sq = from_rows({"....", ".##.", ".##.", "...."});
  const auto b = trace_boundary(sq.view(), {1, 1});
  EXPECT_EQ(b, (std::vector<Point>{{1, 1}, {2, 1}, {2, 2}, {1, 2}}));  // clockwise on screen
  EXPECT_EQ(to_string(chain_code(b)), "2460");
  EXPECT_DOUBLE_EQ(chain_area(chain_code(b)), 1.0);
  const Image<u8> one = from_rows({"#"});
  EXPECT_EQ(trace_boundary(one.view(), {0, 0}), (std::vector<Point>{{0, 0}}));
  EXPECT_TRUE(chain_code(trace_boundary(one.view(), {0, 0})).empty());
  const Image<u8> pair = from_rows({"##"});
  EXPECT_EQ(to_string(chain_code(trace_boundary(pair.view(), {0, 0}))), "26");
  EXPECT_THROW((void)trace_boundary(sq.view(), {0, 0}), Error);  // background
  EXPECT_THROW((void)trace_boundary(sq.view(), {2, 1}), Error);  // west neighbour is foreground
  EXPECT_THROW((void)trace_boundary(sq.view(), {9, 1}), Error);  // outside
}

// Every blob's Moore boundary is the pixel sequence of OpenCV's outer contour of it: the same
// cycle from the same first pixel, OpenCV's running the other way round (counter-clockwise on
// the screen).
TEST(MooreTrace, OuterBoundariesAreOpenCVsExternalContours) {
  for (const char* name : {"coins.png", "horse.png", "camera.png", "hubble_deep_field.jpg"}) {
    SCOPED_TRACE(name);
    const Image<u8> bin = regions::skimage_otsu(name);
    std::vector<std::vector<cv::Point>> contours;
    cv::Mat copy = as_mat(bin.view()).clone();
    cv::findContours(copy, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    ASSERT_GE(contours.size(), 1u);
    for (const auto& c : contours) {
      const auto b = trace_boundary(bin.view(), {c[0].x, c[0].y});
      ASSERT_EQ(b.size(), c.size());
      for (std::size_t i = 0; i < b.size(); ++i) {
        const cv::Point q = c[(c.size() - i) % c.size()];
        ASSERT_EQ(b[i], (Point{q.x, q.y})) << "point " << i;
      }
    }
  }
}

TEST(ChainCode, DifferentialNormalisedAndComparison) {
  const ChainCode c{2, 2, 4, 4, 6, 6, 0, 0};  // a 3 × 3 square's outline from its top-left
  EXPECT_EQ(to_string(differential_chain_code(c)), "20202020");
  const ChainCode rotated{4, 4, 6, 6, 0, 0, 2, 2};  // the same outline from another corner
  EXPECT_TRUE(same_chain(c, rotated));
  const ChainCode turned{3, 3, 5, 5, 7, 7, 1, 1};  // the square turned by 45°
  EXPECT_FALSE(same_chain(c, turned));
  EXPECT_TRUE(same_chain(c, turned, true));
  EXPECT_EQ(to_string(normalise_chain_code({6, 0, 0, 2, 4, 1})), "002416");
  EXPECT_DOUBLE_EQ(chain_area(c), 4.0);
  EXPECT_DOUBLE_EQ(chain_perimeter(c), 8.0);
  const auto pts = chain_points({5, 5}, c);
  ASSERT_EQ(pts.size(), 8u);
  EXPECT_EQ(chain_code(pts), c);
  // OpenCV 1.x's Freeman codes: 0 = right, counter-clockwise on the screen.
  EXPECT_EQ(to_opencv_freeman(0), 2);  // up
  EXPECT_EQ(to_opencv_freeman(2), 0);  // right
  EXPECT_EQ(to_opencv_freeman(3), 7);  // down-right
  for (std::uint8_t k = 0; k < 8; ++k) {
    EXPECT_EQ(from_opencv_freeman(to_opencv_freeman(k)), k);
    const Point s = chain_step(k);
    const double a = std::atan2(double(-s.y), double(s.x));  // counter-clockwise from right
    EXPECT_NEAR(a, std::remainder(to_opencv_freeman(k) * M_PI / 4, 2 * M_PI), 1e-12);
  }
  EXPECT_THROW((void)chain_code(std::vector<Point>{{0, 0}, {2, 0}}), Error);
}

}  // namespace
}  // namespace vc::test::chain_code_test
