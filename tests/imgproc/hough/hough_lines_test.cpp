// The standard and multi-scale line transforms against cv::HoughLines (OpenCV 4.6, with the
// votes of HoughLinesWithAccumulator): the same lines, bit for bit in rho and theta, with the
// same votes, in the same order — on synthetic lines at every angle (exactly vertical and
// horizontal among them) and on photographs' edge maps. The fast path (threads, SIMD on every
// Highway target) against the reference; the accumulator against its definition.
#include "vc/imgproc/hough_lines.hpp"

#include <opencv2/imgproc.hpp>

#include "../../support/hwy_targets.hpp"
#include "hough_test_util.hpp"
#include "vc/core/error.hpp"
#include "vc/core/parallel.hpp"

namespace vc::imgproc {
namespace {

using vc::test::as_mat;

std::vector<PolarLine> opencv_lines(const Image<u8>& edges, const HoughLinesOptions& o) {
  std::vector<cv::Vec3f> l;
  cv::HoughLines(as_mat(edges), l, o.rho, o.theta, o.threshold, o.srn, o.stn, o.min_theta,
                 o.max_theta);
  std::vector<PolarLine> out;
  for (const auto& v : l) out.push_back({v[0], v[1], int(v[2])});
  return out;
}

// Equal lists, and the first difference named when they are not.
void expect_same_lines(const std::vector<PolarLine>& ours, const std::vector<PolarLine>& theirs) {
  ASSERT_EQ(ours.size(), theirs.size());
  for (std::size_t i = 0; i < ours.size(); ++i) {
    ASSERT_EQ(ours[i], theirs[i]) << "line " << i << ": ours (" << ours[i].rho << ", "
                                  << ours[i].theta << ", " << ours[i].votes << "), OpenCV's ("
                                  << theirs[i].rho << ", " << theirs[i].theta << ", "
                                  << theirs[i].votes << ")";
  }
}

struct LinesCase {
  double rho, theta_deg;
  int threshold;
  double min_deg, max_deg;
};

class HoughLinesOracle : public ::testing::TestWithParam<LinesCase> {};

TEST_P(HoughLinesOracle, SyntheticLinesAtEveryAngle) {
  const LinesCase c = GetParam();
  // Lines every 7.5 degrees (0 and 90 among them) and noise of every grey level.
  const Image<u8> edges = vc::test::hough::line_edges(181, 127, 7.5, 300, 3);
  HoughLinesOptions o;
  o.rho = c.rho;
  o.theta = c.theta_deg * CV_PI / 180;
  o.threshold = c.threshold;
  o.min_theta = c.min_deg * CV_PI / 180;
  o.max_theta = c.max_deg * CV_PI / 180;
  const auto theirs = opencv_lines(edges, o);
  EXPECT_GT(theirs.size(), 10u);
  expect_same_lines(hough_lines(edges, o), theirs);
  expect_same_lines(hough_lines_reference(edges, o), theirs);
}

INSTANTIATE_TEST_SUITE_P(Params, HoughLinesOracle,
                         ::testing::Values(LinesCase{1, 1, 40, 0, 180},
                                           LinesCase{2, 0.5, 60, 0, 180},
                                           LinesCase{0.7, 1.3, 30, 0, 180},
                                           LinesCase{1, 1, 40, 20, 135},
                                           LinesCase{3, 2, 0, 0, 180},  // every local maximum
                                           LinesCase{1.5, 0.25, 50, 80, 100}));

// Exactly vertical and horizontal lines come out at theta 0 and pi / 2, with rho their x and y.
TEST(HoughLines, VerticalAndHorizontalLines) {
  Image<u8> edges = Image<u8>::zeros(64, 48);
  for (Index y = 0; y < 48; ++y) edges.at(17, y) = 255;
  for (Index x = 0; x < 64; ++x) edges.at(x, 30) = 255;
  const auto lines = hough_lines(edges, {.threshold = 40});
  expect_same_lines(lines, opencv_lines(edges, {.threshold = 40}));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], (PolarLine{30, float(90 * float(CV_PI / 180)), 64}));
  EXPECT_EQ(lines[1], (PolarLine{17, 0, 48}));
}

TEST(HoughLines, PhotographsEdgeMaps) {
  for (const char* name : {"camera.png", "brick.png", "rocket.jpg"}) {
    SCOPED_TRACE(name);
    const Image<u8> edges = vc::test::hough::photo_edges(name);
    for (const int threshold : {70, 140}) {
      HoughLinesOptions o;
      o.threshold = threshold;
      const auto theirs = opencv_lines(edges, o);
      EXPECT_GE(theirs.size(), 2u);
      expect_same_lines(hough_lines(edges, o), theirs);
    }
  }
}

// srn, stn: OpenCV's HoughLinesSDiv, including its fall-back to the standard transform when
// more than 1 % of the coarse cells pass the threshold.
TEST(HoughLines, MultiScaleAgreesWithOpenCV) {
  const Image<u8> sparse = vc::test::hough::line_edges(97, 71, 30, 20, 5);
  const Image<u8> dense = vc::test::hough::line_edges(61, 45, 3, 400, 6);
  for (const auto& [img, thr] : {std::pair{&sparse, 30}, std::pair{&dense, 8}})
    for (const auto& [srn, stn] : {std::pair{2.0, 2.0}, std::pair{3.0, 5.0}, std::pair{1.0, 4.0}}) {
      SCOPED_TRACE(::testing::Message() << "srn " << srn << " stn " << stn << " thr " << thr);
      HoughLinesOptions o;
      o.threshold = thr;
      o.srn = srn;
      o.stn = stn;
      const auto theirs = opencv_lines(*img, o);
      EXPECT_FALSE(theirs.empty());
      expect_same_lines(hough_lines(*img, o), theirs);
      expect_same_lines(hough_lines_reference(*img, o), theirs);
    }
}

TEST(HoughLines, FastPathEqualsReferenceOnEveryTargetAndThreadCount) {
  const Image<u8> edges = vc::test::hough::line_edges(203, 151, 4, 2000, 9);
  HoughLinesOptions o;
  o.threshold = 20;
  o.theta = 0.7 * CV_PI / 180;
  const auto ref = hough_lines_reference(edges, o);
  ASSERT_GT(ref.size(), 50u);
  vc::test::for_each_target([&] {
    for (int t : {1, 2, 7}) {
      set_threads(t);
      expect_same_lines(hough_lines(edges, o), ref);
    }
  });
  set_threads(0);
}

TEST(HoughLines, AccumulatorHoldsEveryVote) {
  const Image<u8> edges = vc::test::hough::line_edges(90, 70, 15, 50, 2);
  HoughLinesOptions o;
  o.threshold = 25;
  const LineAccumulator acc = hough_line_accumulator(edges, o);
  EXPECT_EQ(acc.angles, 180);
  EXPECT_EQ(acc.distances, 2 * (90 + 70) + 1);
  // Every edge point votes once per angle.
  Index points = 0;
  for (Index y = 0; y < edges.height(); ++y)
    for (Index x = 0; x < edges.width(); ++x) points += edges.at(x, y) != 0;
  long long total = 0;
  for (const auto v : acc.votes) total += v;
  EXPECT_EQ(total, points * acc.angles);
  // A point (x, y) votes in the bin of x cos + y sin at each angle.
  const Index n = 37;
  const double th = double(acc.theta_of(n));
  Image<u8> one = Image<u8>::zeros(90, 70);
  one.at(40, 20) = 255;
  const LineAccumulator a1 = hough_line_accumulator(one, o);
  const Index r =
      Index(std::lround((40 * std::cos(th) + 20 * std::sin(th)) / o.rho)) + (a1.distances - 1) / 2;
  EXPECT_EQ(a1.at(n, r), 1);
  // The lines are the accumulator's local maxima.
  expect_same_lines(lines_in_accumulator(acc, o.threshold), hough_lines(edges, o));
  // The picture: one column block per angle, a red ring at each line.
  const auto lines = hough_lines(edges, o);
  const Image<u8> pic = accumulator_picture(acc, lines);
  EXPECT_EQ(pic.width() % acc.angles, 0);
  EXPECT_EQ(pic.channels(), 3);
  long long red = 0;
  for (Index y = 0; y < pic.height(); ++y)
    for (Index x = 0; x < pic.width(); ++x)
      red += pic.at(x, y, 0) > 200 && pic.at(x, y, 1) < 90 && pic.at(x, y, 2) < 90;
  EXPECT_GT(red, 20 * (long long)lines.size());
}

TEST(HoughLines, BadInput) {
  const Image<u8> edges = vc::test::hough::line_edges(40, 30, 45, 0, 1);
  auto bad = [&](HoughLinesOptions o, const char* what) {
    try {
      (void)hough_lines(edges, o);
      ADD_FAILURE() << "no error for " << what;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("hough_lines"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  bad({.rho = 0}, "rho");
  bad({.rho = -1}, "rho");
  bad({.theta = 0}, "theta");
  bad({.theta = std::nan("")}, "theta");
  bad({.threshold = 1200}, "threshold");  // 40 x 30 pixels
  bad({.min_theta = 1, .max_theta = 0.5}, "max_theta");
  bad({.srn = 2, .stn = 0}, "srn");
  bad({.srn = -1, .stn = 1}, "srn");
  bad({.rho = 1e-7}, "rho");      // 2^22 distance bins or more
  bad({.theta = 1e-9}, "theta");  // more than 2^28 cells
  EXPECT_THROW((void)hough_lines(Image<u8>(), {}), Error);
  EXPECT_THROW((void)hough_lines(Image<u8>(8, 8, 3), {.threshold = 1}), Error);
  // An empty range of angles is no error: no lines.
  EXPECT_TRUE(hough_lines(edges, {.threshold = 1, .min_theta = 1, .max_theta = 1}).empty());
}

}  // namespace
}  // namespace vc::imgproc
