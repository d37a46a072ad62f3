// contour_area, arc_length, bounding_rect and contour_moments against cv::contourArea,
// cv::arcLength, cv::boundingRect and cv::moments on the contours of random images (both
// orientations: outer borders and holes) and on hand-made polygons.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "regions_test_util.hpp"
#include "vc/imgproc/contour_measures.hpp"
#include "vc/imgproc/find_contours.hpp"

namespace vc::test::contour_measures_test {
namespace {

using namespace imgproc;

std::vector<cv::Point> to_cv(const std::vector<raster::Point>& c) {
  std::vector<cv::Point> v;
  for (const raster::Point& p : c) v.emplace_back(int(p.x), int(p.y));
  return v;
}

// The spatial moments to 1e-12 relative; the central ones to 1e-9 of their scale plus 16 ulps
// of the spatial moment of the same order (both sides derive them from the spatial moments by
// differences that cancel: OpenCV's m30 of a blob at x = 100 is 10^6 times its μ30); the
// normalised ones to that divided by m00^(1 + order / 2).
void expect_moments(const Moments& got, const cv::Moments& want, const std::string& ctx) {
  const double gm[] = {got.m00, got.m10, got.m01, got.m20, got.m11,
                       got.m02, got.m30, got.m21, got.m12, got.m03};
  const double wm[] = {want.m00, want.m10, want.m01, want.m20, want.m11,
                       want.m02, want.m30, want.m21, want.m12, want.m03};
  for (int i = 0; i < 10; ++i)
    EXPECT_NEAR(gm[i], wm[i], 1e-12 * std::fabs(wm[i])) << ctx << " spatial " << i;
  const double gmu[] = {got.mu20, got.mu11, got.mu02, got.mu30, got.mu21, got.mu12, got.mu03};
  const double wmu[] = {want.mu20, want.mu11, want.mu02, want.mu30,
                        want.mu21, want.mu12, want.mu03};
  const double gnu[] = {got.nu20, got.nu11, got.nu02, got.nu30, got.nu21, got.nu12, got.nu03};
  const double wnu[] = {want.nu20, want.nu11, want.nu02, want.nu30,
                        want.nu21, want.nu12, want.nu03};
  const double m00 = std::fabs(want.m00);
  const double spread2 = (std::fabs(want.mu20) + std::fabs(want.mu02)) / std::max(m00, 1e-300);
  for (int i = 0; i < 7; ++i) {
    const double order = i < 3 ? 2 : 3;
    const double tol =
        1e-9 * m00 * std::pow(spread2, order / 2) + 16 * DBL_EPSILON * std::fabs(wm[i + 3]);
    EXPECT_NEAR(gmu[i], wmu[i], tol) << ctx << " central " << i;
    if (m00 > 0) {
      EXPECT_NEAR(gnu[i], wnu[i], tol / std::pow(m00, 1 + order / 2) + 1e-12)
          << ctx << " normalised " << i;
    }
  }
}

void expect_as_opencv(const std::vector<raster::Point>& c, const std::string& ctx) {
  const std::vector<cv::Point> v = to_cv(c);
  EXPECT_EQ(contour_area(c, true), cv::contourArea(v, true)) << ctx;
  EXPECT_EQ(contour_area(c), cv::contourArea(v)) << ctx;
  EXPECT_EQ(arc_length(c, true), cv::arcLength(v, true)) << ctx;
  EXPECT_EQ(arc_length(c, false), cv::arcLength(v, false)) << ctx;
  const cv::Rect r = cv::boundingRect(v);
  EXPECT_EQ(bounding_rect(c), (Rect{r.x, r.y, r.width, r.height})) << ctx;
  expect_moments(contour_moments(c), cv::moments(v), ctx);
}

TEST(ContourMeasures, ContoursOfRandomImages) {
  int n = 0;
  for (unsigned seed : {3u, 4u}) {
    const Image<u8> img = regions::random_binary(97, 61, 0.6, seed);
    for (ContourApprox a : {ContourApprox::None, ContourApprox::Simple}) {
      const Contours cs = find_contours(img.view(), ContourMode::List, a, {40, 7});
      for (std::size_t i = 0; i < cs.contours.size(); ++i, ++n)
        expect_as_opencv(cs.contours[i], "contour " + std::to_string(i));
    }
  }
  EXPECT_GT(n, 200);
}

// Every integer point of the box around the contour and one pixel beyond, and the half-integer
// points of its first rows, with and without the distance.
void expect_point_tests_as_opencv(const std::vector<raster::Point>& c, const std::string& ctx) {
  const std::vector<cv::Point> v = to_cv(c);
  const Rect r = bounding_rect(c);
  for (Index y = r.y - 1; y <= r.y + r.height; ++y)
    for (Index x = r.x - 1; x <= r.x + r.width; ++x)
      for (double f : {0.0, 0.5}) {
        if (f != 0 && y > r.y + 2) continue;
        const raster::PointF p{double(x) + f, double(y) + f};
        const cv::Point2f q(float(p.x), float(p.y));
        EXPECT_EQ(point_polygon_test(c, p, false), cv::pointPolygonTest(v, q, false))
            << ctx << " at " << p.x << "," << p.y;
        EXPECT_EQ(point_polygon_test(c, p, true), cv::pointPolygonTest(v, q, true))
            << ctx << " at " << p.x << "," << p.y;
      }
}

TEST(ContourMeasures, PointPolygonTest) {
  const Image<u8> img = regions::random_binary(41, 29, 0.6, 8);
  for (ContourApprox a : {ContourApprox::None, ContourApprox::Simple}) {
    const Contours cs = find_contours(img.view(), ContourMode::List, a);
    for (std::size_t i = 0; i < cs.contours.size(); i += 3)
      expect_point_tests_as_opencv(cs.contours[i], "contour " + std::to_string(i));
  }
  expect_point_tests_as_opencv({{0, 0}, {20, 0}, {20, 20}, {10, 5}, {0, 20}}, "concave");
  expect_point_tests_as_opencv({{3, 3}}, "one point");
  expect_point_tests_as_opencv({{0, 0}, {6, 3}}, "segment");
  EXPECT_EQ(point_polygon_test({}, {0, 0}, false), -1);
}

TEST(ContourMeasures, Polygons) {
  using P = raster::Point;
  // OpenCV refuses an empty vector (its type is unknown); ours are zero.
  EXPECT_EQ(contour_area({}), 0);
  EXPECT_EQ(arc_length({}, true), 0);
  EXPECT_EQ(bounding_rect({}), Rect{});
  EXPECT_EQ(contour_moments({}).m00, 0);
  expect_as_opencv({{5, 5}}, "one point");
  expect_as_opencv({{0, 0}, {3, 4}}, "two points");
  expect_as_opencv({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, "square, clockwise on screen");
  expect_as_opencv({{0, 0}, {0, 10}, {10, 10}, {10, 0}}, "square, counter-clockwise");
  expect_as_opencv({{0, 0}, {20, 0}, {20, 20}, {10, 5}, {0, 20}}, "concave");
  expect_as_opencv({P{1000, 2000}, {1003, 2001}, {999, 2007}, {1200, 2500}}, "far from 0");
  EXPECT_EQ(contour_area(std::vector<P>{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, true), 100);
}

}  // namespace
}  // namespace vc::test::contour_measures_test
