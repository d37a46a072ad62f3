// Circles against cv::HoughCircles (OpenCV 4.6, with the votes of its CV_32FC4 output): the same
// circles, bit for bit in x, y and r, with the same votes, in the same order — on rendered
// discs and rings of known centres and radii (drawn with vc::raster, with noise, overlapping,
// at odd sizes), dp 1, 1.5 and 2, default and given radius ranges, and a photograph. The fast
// path (threads) against the reference; the detected circles against the drawn ones.
#include "vc/imgproc/hough_circles.hpp"

#include <opencv2/imgproc.hpp>
#include <random>

#include "../../support/hwy_targets.hpp"
#include "hough_test_util.hpp"
#include "vc/core/error.hpp"
#include "vc/core/parallel.hpp"
#include "vc/raster/drawing.hpp"

namespace vc::imgproc {
namespace {

using vc::test::as_mat;

std::vector<HoughCircle> opencv_circles(const Image<u8>& grey, const HoughCirclesOptions& o) {
  std::vector<cv::Vec4f> c;
  cv::HoughCircles(
      as_mat(grey), c,
      o.method == HoughCirclesMethod::Gradient ? cv::HOUGH_GRADIENT : cv::HOUGH_GRADIENT_ALT, o.dp,
      o.min_dist, o.param1, o.param2, o.min_radius, o.max_radius);
  std::vector<HoughCircle> out;
  for (const auto& v : c) out.push_back({v[0], v[1], v[2], int(v[3])});
  return out;
}

void expect_same_circles(const std::vector<HoughCircle>& ours,
                         const std::vector<HoughCircle>& theirs, bool votes = true) {
  ASSERT_EQ(ours.size(), theirs.size());
  for (std::size_t i = 0; i < ours.size(); ++i) {
    const HoughCircle& a = ours[i];
    const HoughCircle& b = theirs[i];
    EXPECT_TRUE(a.x == b.x && a.y == b.y && a.r == b.r && (!votes || a.votes == b.votes))
        << "circle " << i << ": ours (" << a.x << ", " << a.y << ", " << a.r << "; " << a.votes
        << "), OpenCV's (" << b.x << ", " << b.y << ", " << b.r << "; " << b.votes << ")";
  }
}

struct Drawn {
  int x, y, r;
};

// Discs and rings of different greys on a gradient background (some overlapping, one cut by
// the border), Gaussian noise of `sigma` levels, then a 5x5 blur as HoughCircles users do.
Image<u8> circles_picture(int w, int h, const std::vector<Drawn>& discs,
                          const std::vector<Drawn>& rings, double sigma, unsigned seed) {
  Image<u8> img(w, h);
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w; ++x) img.at(x, y) = u8(60 + 40 * x / w);
  int k = 0;
  for (const Drawn& d : discs)
    raster::circle(img.view(), {d.x, d.y}, d.r, {double(150 + 40 * (k++ % 3))},
                   {.thickness = raster::kFilled});
  for (const Drawn& d : rings)
    raster::circle(img.view(), {d.x, d.y}, d.r, {230.0}, {.thickness = 3});
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, sigma);
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w; ++x)
      img.at(x, y) = u8(std::clamp(double(img.at(x, y)) + n(rng), 0.0, 255.0) + 0.5);
  cv::Mat blurred;
  cv::GaussianBlur(as_mat(img), blurred, cv::Size(5, 5), 1.5);
  return vc::test::hough::from_mat(blurred);
}

const std::vector<Drawn> kDiscs = {{60, 50, 30},   {150, 70, 22}, {120, 150, 40}, {40, 170, 16},
                                   {205, 160, 28}, {226, 20, 25}};  // the last cut by the border
const std::vector<Drawn> kRings = {{150, 70, 35}, {90, 100, 12}};   // one around a disc

const Image<u8>& picture() {
  static const Image<u8> p = circles_picture(241, 203, kDiscs, kRings, 12, 5);
  return p;
}

struct CirclesCase {
  double dp, min_dist, param1, param2;
  int min_radius, max_radius;
};

class HoughCirclesOracle : public ::testing::TestWithParam<CirclesCase> {};

TEST_P(HoughCirclesOracle, RenderedCircles) {
  const CirclesCase c = GetParam();
  const HoughCirclesOptions o{.dp = c.dp,
                              .min_dist = c.min_dist,
                              .param1 = c.param1,
                              .param2 = c.param2,
                              .min_radius = c.min_radius,
                              .max_radius = c.max_radius};
  const auto theirs = opencv_circles(picture(), o);
  EXPECT_GE(theirs.size(), 3u);
  // Only the centres (max_radius < 0): OpenCV's fourth number is then the cell's index, ours
  // the cell's votes.
  const bool votes = c.max_radius >= 0;
  expect_same_circles(hough_circles_reference(picture(), o), theirs, votes);
  for (int t : {1, 2, 3}) {
    set_threads(t);
    expect_same_circles(hough_circles(picture(), o), theirs, votes);
  }
  set_threads(0);
}

INSTANTIATE_TEST_SUITE_P(Params, HoughCirclesOracle,
                         ::testing::Values(CirclesCase{1, 20, 100, 30, 10, 50},
                                           CirclesCase{1.5, 15, 80, 20, 8, 45},
                                           CirclesCase{2, 25, 120, 15, 0, 0},  // default radii
                                           CirclesCase{1, 5, 60, 12, 0, 60},   // many candidates
                                           CirclesCase{1.3, 10, 100, 10, 20, 10},  // max <= min
                                           CirclesCase{1, 20, 100, 30, 0, -1}));   // centres only

// HOUGH_GRADIENT_ALT. OpenCV appends each thread's circles as the thread finishes, and its final
// merge of near-duplicates depends on that order, so OpenCV runs on one thread here (centre
// order, the order ours keeps at any thread count).
class HoughCirclesAltOracle : public ::testing::TestWithParam<CirclesCase> {};

TEST_P(HoughCirclesAltOracle, RenderedCircles) {
  const CirclesCase c = GetParam();
  const HoughCirclesOptions o{.method = HoughCirclesMethod::GradientAlt,
                              .dp = c.dp,
                              .min_dist = c.min_dist,
                              .param1 = c.param1,
                              .param2 = c.param2,
                              .min_radius = c.min_radius,
                              .max_radius = c.max_radius};
  const int cv_threads = cv::getNumThreads();
  cv::setNumThreads(1);
  const auto theirs = opencv_circles(picture(), o);
  cv::setNumThreads(cv_threads);
  EXPECT_GE(theirs.size(), 3u);
  expect_same_circles(hough_circles_reference(picture(), o), theirs);
  for (int t : {1, 2}) {
    set_threads(t);
    expect_same_circles(hough_circles(picture(), o), theirs);
  }
  set_threads(0);
}

INSTANTIATE_TEST_SUITE_P(Params, HoughCirclesAltOracle,
                         ::testing::Values(CirclesCase{1.5, 10, 150, 0.8, 0, 0},
                                           CirclesCase{1, 20, 100, 0.9, 10, 50},
                                           CirclesCase{2, 8, 80, 0.6, 5, 60},
                                           CirclesCase{1.3, 15, 120, 0.7, 45, 8}));  // reversed

// The circles found are the drawn ones: centres within 1 pixel, radii within 1.5.
TEST(HoughCircles, FindsTheDrawnDiscs) {
  const auto found = hough_circles(
      picture(),
      {.dp = 1, .min_dist = 20, .param1 = 100, .param2 = 30, .min_radius = 10, .max_radius = 50});
  for (const Drawn& d : {kDiscs[0], kDiscs[2], kDiscs[3], kDiscs[4]}) {
    const auto it = std::find_if(found.begin(), found.end(), [&](const HoughCircle& c) {
      return std::hypot(c.x - d.x, c.y - d.y) <= 1.0 && std::abs(c.r - d.r) <= 1.5;
    });
    EXPECT_NE(it, found.end()) << "disc at (" << d.x << ", " << d.y << ") radius " << d.r;
  }
}

TEST(HoughCircles, Photograph) {
  const Image<u8> coins = vc::test::hough::photo_grey("coins.png");
  cv::Mat blurred;
  cv::medianBlur(as_mat(coins), blurred, 5);
  const Image<u8> grey = vc::test::hough::from_mat(blurred);
  for (double dp : {1.0, 1.5}) {
    const HoughCirclesOptions o{
        .dp = dp, .min_dist = 15, .param1 = 120, .param2 = 25, .min_radius = 10, .max_radius = 40};
    const auto theirs = opencv_circles(grey, o);
    EXPECT_GE(theirs.size(), 15u);
    expect_same_circles(hough_circles(grey, o), theirs);
  }
  const HoughCirclesOptions alt{.method = HoughCirclesMethod::GradientAlt,
                                .dp = 1.5,
                                .min_dist = 10,
                                .param1 = 150,
                                .param2 = 0.8};
  const int cv_threads = cv::getNumThreads();
  cv::setNumThreads(1);  // OpenCV's order, as in HoughCirclesAltOracle
  const auto theirs = opencv_circles(grey, alt);
  cv::setNumThreads(cv_threads);
  EXPECT_GE(theirs.size(), 10u);
  expect_same_circles(hough_circles(grey, alt), theirs);
}

// An odd-sized picture, small, with a circle touching the border, at every thread count.
TEST(HoughCircles, OddSizes) {
  const Image<u8> img = circles_picture(97, 61, {{30, 30, 20}, {80, 40, 18}}, {{60, 25, 9}}, 6, 9);
  for (double dp : {1.0, 1.5, 2.0}) {
    const HoughCirclesOptions o{.dp = dp, .min_dist = 10, .param1 = 90, .param2 = 12};
    const auto theirs = opencv_circles(img, o);
    EXPECT_GE(theirs.size(), 1u) << dp;
    expect_same_circles(hough_circles(img, o), theirs);
    expect_same_circles(hough_circles_reference(img, o), theirs);
  }
}

// The SIMD radius histograms on every Highway target, both of their point selections (all
// voting pixels, and the window around the centre when there are more pixels than max_radius²),
// against the reference.
TEST(HoughCircles, EveryTargetAgreesWithTheReference) {
  for (const HoughCirclesOptions& o : {HoughCirclesOptions{.dp = 1.5,
                                      .min_dist = 8,
                                      .param1 = 80,
                                      .param2 = 15,
                                      .min_radius = 5,
                                      .max_radius = 200},  // all pixels
                                       HoughCirclesOptions{.dp = 1,
                                       .min_dist = 8,
                                       .param1 = 80,
                                       .param2 = 15,
                                       .min_radius = 5,
                                       .max_radius = 25}}) {  // windows
    const auto ref = hough_circles_reference(picture(), o);
    EXPECT_GE(ref.size(), 5u);
    vc::test::for_each_target([&] { expect_same_circles(hough_circles(picture(), o), ref); });
  }
}

TEST(HoughCircles, FlatImageHasNoCircles) {
  const Image<u8> flat = Image<u8>::zeros(40, 30);
  EXPECT_TRUE(hough_circles(flat, {}).empty());
  EXPECT_TRUE(opencv_circles(flat, {}).empty());
}

TEST(HoughCircles, BadArguments) {
  const Image<u8> img = Image<u8>::zeros(20, 20);
  auto bad = [&](HoughCirclesOptions o, const char* arg) {
    try {
      hough_circles(img, o);
      ADD_FAILURE() << "no error for " << arg;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(arg), std::string::npos) << e.what();
    }
  };
  bad({.dp = 0}, "dp");
  bad({.dp = std::nan("")}, "dp");
  bad({.min_dist = -1}, "min_dist");
  bad({.param1 = 0}, "param1");
  bad({.param2 = 0}, "param2");
  bad({.param2 = 1e300}, "param2");
  bad({.min_radius = 2000000000}, "min_radius");
  bad({.method = HoughCirclesMethod::GradientAlt, .param2 = 1}, "param2");
  bad({.method = HoughCirclesMethod::GradientAlt, .dp = -1}, "dp");
  EXPECT_THROW(hough_circles(Image<u8>(), {}), Error);
  EXPECT_THROW(hough_circles(Image<u8>::zeros(4, 4, 3), {}), Error);
}

}  // namespace
}  // namespace vc::imgproc
