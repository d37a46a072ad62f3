// Thresholds against cv::threshold (five modes, Otsu, triangle) and the p-tile definition.
#include "vc/imgproc/threshold.hpp"

#include <opencv2/imgproc.hpp>

#include "imgproc1_util.hpp"
#include "vc/core/error.hpp"
#include "vc/core/parallel.hpp"
#include "vc/core/saturate.hpp"

using namespace vc;
using namespace vc::imgproc;
using vc::test1::as_mat;
using vc::test1::random_image;
using vc::test1::smooth_image;

namespace {
int cv_type(ThresholdMode m) {
  switch (m) {
    case ThresholdMode::Binary:
      return cv::THRESH_BINARY;
    case ThresholdMode::BinaryInverse:
      return cv::THRESH_BINARY_INV;
    case ThresholdMode::Truncate:
      return cv::THRESH_TRUNC;
    case ThresholdMode::ToZero:
      return cv::THRESH_TOZERO;
    case ThresholdMode::ToZeroInverse:
      return cv::THRESH_TOZERO_INV;
  }
  return 0;
}
constexpr ThresholdMode kModes[] = {ThresholdMode::Binary, ThresholdMode::BinaryInverse,
                                    ThresholdMode::Truncate, ThresholdMode::ToZero,
                                    ThresholdMode::ToZeroInverse};
}  // namespace

TEST(Threshold, EveryModeEqualsOpenCv) {
  auto a = random_image<u8>(257, 63, 3, 31);
  auto f = random_image<f32>(129, 31, 1, 32);
  auto u = random_image<u16>(129, 31, 1, 33);
  for (auto m : kModes) {
    for (double t : {-5.0, 0.0, 99.5, 128.0, 254.0, 255.0, 300.0}) {
      auto ours = threshold<u8>(a.cview(), t, 200, m);
      cv::Mat theirs;
      cv::threshold(as_mat(a), theirs, t, 200, cv_type(m));
      ASSERT_EQ(cv::norm(as_mat(ours), theirs, cv::NORM_INF), 0) << to_string(m) << " t " << t;
    }
    auto of = threshold<f32>(f.cview(), 0.37, 0.9, m);
    cv::Mat tf;
    cv::threshold(as_mat(f), tf, 0.37, 0.9, cv_type(m));
    EXPECT_EQ(cv::norm(as_mat(of), tf, cv::NORM_INF), 0) << to_string(m);
    auto ou = threshold<u16>(u.cview(), 30000.7, 60000, m);
    cv::Mat tu;
    cv::threshold(as_mat(u), tu, 30000.7, 60000, cv_type(m));
    EXPECT_EQ(cv::norm(as_mat(ou), tu, cv::NORM_INF), 0) << to_string(m);
  }
}

TEST(Threshold, OtsuAndTriangleEqualOpenCv) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    auto a = smooth_image(300 + seed * 7, 200, 1, seed, 4.0 * seed);
    cv::Mat tmp;
    const double cv_otsu =
        cv::threshold(as_mat(a), tmp, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
    EXPECT_EQ(otsu_threshold(a.cview()), int(cv_otsu)) << "seed " << seed;
    const double cv_tri =
        cv::threshold(as_mat(a), tmp, 0, 255, cv::THRESH_BINARY | cv::THRESH_TRIANGLE);
    EXPECT_EQ(triangle_threshold(a.cview()), int(cv_tri)) << "seed " << seed;
  }
  // A bimodal image: Otsu separates the modes.
  Image<u8> b(100, 100, 1);
  std::mt19937 rng(5);
  std::normal_distribution<double> lo(60, 8), hi(190, 8);
  for (Index y = 0; y < 100; ++y)
    for (Index x = 0; x < 100; ++x) b.at(x, y) = saturate<u8>(x < 40 ? lo(rng) : hi(rng));
  const int t = otsu_threshold(b.cview());
  EXPECT_GT(t, 80);
  EXPECT_LT(t, 170);
  cv::Mat tmp;
  EXPECT_EQ(t, int(cv::threshold(as_mat(b), tmp, 0, 255, cv::THRESH_OTSU)));
  // Right-skewed histogram to exercise the triangle's flip.
  Image<u8> r(64, 64, 1);
  for (Index y = 0; y < 64; ++y)
    for (Index x = 0; x < 64; ++x)
      r.at(x, y) = u8(std::min<Index>(255, 200 + (x * y) % 56 - (x % 50) * 3));
  EXPECT_EQ(triangle_threshold(r.cview()),
            int(cv::threshold(as_mat(r), tmp, 0, 255, cv::THRESH_TRIANGLE)));
}

TEST(Threshold, PercentileIsTheCourseDefinition) {
  // 100 pixels: values 0..99 once each. 30 % object pixels: the accumulated count exceeds
  // 30 at level 30 (31 pixels <= 30).
  Image<u8> a(10, 10, 1);
  for (int i = 0; i < 100; ++i) a.at(i % 10, i / 10) = u8(i);
  EXPECT_EQ(percentile_threshold(a.cview(), 0.30), 30);
  EXPECT_EQ(percentile_threshold(a.cview(), 0.30, true), 69);  // from the bright end
  EXPECT_THROW(percentile_threshold(a.cview(), 0.0), Error);
  EXPECT_THROW(percentile_threshold(a.cview(), 1.5), Error);
}

TEST(Threshold, BadInputThrows) {
  auto a = random_image<u8>(8, 8, 3, 1);
  EXPECT_THROW(otsu_threshold(a.cview()), Error);  // three channels
  EXPECT_THROW(threshold<u8>(a.cview(), std::nan(""), 255), Error);
  EXPECT_THROW(threshold<u8>(ImageView<const u8>(), 1, 255), Error);
  EXPECT_FALSE(parse_threshold_mode("sideways"));
}

TEST(Threshold, AdaptiveEqualsOpenCv) {
  for (unsigned seed : {1u, 2u}) {
    auto a = smooth_image(257, 191, 1, seed, 12.0);
    for (int block : {3, 5, 11, 31})
      for (double c : {-3.5, 0.0, 2.0, 7.2})
        for (auto mode : {ThresholdMode::Binary, ThresholdMode::BinaryInverse})
          for (auto method : {AdaptiveMethod::Mean, AdaptiveMethod::Gaussian}) {
            auto ours = adaptive_threshold(a.cview(), 200, method, mode, block, c);
            cv::Mat theirs;
            cv::adaptiveThreshold(as_mat(a), theirs, 200,
                                  method == AdaptiveMethod::Mean ? cv::ADAPTIVE_THRESH_MEAN_C
                                                                 : cv::ADAPTIVE_THRESH_GAUSSIAN_C,
                                  cv_type(mode), block, c);
            ASSERT_EQ(cv::norm(as_mat(ours), theirs, cv::NORM_INF), 0)
                << "block " << block << " c " << c << " mode " << to_string(mode) << " method "
                << int(method);
          }
  }
  auto a = random_image<u8>(20, 20, 1, 3);
  EXPECT_THROW(
      adaptive_threshold(a.cview(), 255, AdaptiveMethod::Mean, ThresholdMode::Binary, 4, 0), Error);
  EXPECT_THROW(
      adaptive_threshold(a.cview(), 255, AdaptiveMethod::Mean, ThresholdMode::Truncate, 5, 0),
      Error);
}
