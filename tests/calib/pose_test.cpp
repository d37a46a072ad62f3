// find_homography and solve_pnp against OpenCV (cv::findHomography, cv::solvePnP with
// SOLVEPNP_ITERATIVE).
#include "vc/calib/pose.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <random>

#include "calib_cv.hpp"
#include "vc/calib/homography.hpp"
#include "vc/calib/project.hpp"
#include "vc/calib/rodrigues.hpp"
#include "vc/core/error.hpp"

using namespace vc;
using namespace vc::calib;
using namespace vc::calib::test;

namespace {
// Pixels with Gaussian noise of sigma px (seeded): what a corner detector gives.
std::vector<math::Vec2d> noisy(std::vector<math::Vec2d> p, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, sigma);
  for (auto& q : p) q = {q.x + n(rng), q.y + n(rng)};
  return p;
}
double rms(std::span<const math::Vec2d> a, std::span<const math::Vec2d> b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    s += (a[i].x - b[i].x) * (a[i].x - b[i].x) + (a[i].y - b[i].y) * (a[i].y - b[i].y);
  return std::sqrt(s / double(a.size()));
}
}  // namespace

TEST(FindHomography, EqualsOpenCvOnNoisyPoints) {
  std::vector<math::Vec2d> src, dst;
  const math::Mat3d h = math::Mat3d::from_rows(
      math::Vec3d(1.1, 0.2, 30), math::Vec3d(-0.1, 0.9, 12), math::Vec3d(2e-4, -1e-4, 1));
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 9; ++x) {
      src.push_back({x * 25.0, y * 25.0});
      const math::Vec3d q = h * math::Vec3d(x * 25.0, y * 25.0, 1);
      dst.push_back({q.x / q.z, q.y / q.z});
    }
  dst = noisy(dst, 0.3, 5);
  const math::Mat3d ours = find_homography(src, dst);
  const math::Mat3d theirs = from_cv(cv::findHomography(cv_points(src), cv_points(dst), 0));
  // Both minimise the same transfer error by Levenberg–Marquardt from nearby starts and stop
  // at their own tolerances (OpenCV after 10 iterations at FLT_EPSILON steps): ours must reach
  // an error no larger than OpenCV's, and map the points to within 1e-5 px of it (the noise
  // is 0.3 px).
  auto transfer = [&](const math::Mat3d& h, std::size_t i) {
    const math::Vec3d a = h * math::Vec3d(src[i].x, src[i].y, 1);
    return math::Vec2d(a.x / a.z, a.y / a.z);
  };
  double e_ours = 0, e_theirs = 0;
  for (std::size_t i = 0; i < src.size(); ++i) {
    const math::Vec2d a = transfer(ours, i), b = transfer(theirs, i);
    EXPECT_NEAR(a.x, b.x, 1e-5);
    EXPECT_NEAR(a.y, b.y, 1e-5);
    e_ours += (a.x - dst[i].x) * (a.x - dst[i].x) + (a.y - dst[i].y) * (a.y - dst[i].y);
    e_theirs += (b.x - dst[i].x) * (b.x - dst[i].x) + (b.y - dst[i].y) * (b.y - dst[i].y);
  }
  EXPECT_LE(e_ours, e_theirs * (1 + 1e-12));
  EXPECT_EQ(ours(2, 2), 1);
  std::vector<math::Vec2d> line = {{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 4}};
  EXPECT_THROW(find_homography(line, line), Error);
  EXPECT_THROW(find_homography(std::span(src).first(3), std::span(dst).first(3)), Error);
}

TEST(SolvePnp, PlanarBoardEqualsOpenCv) {
  const Intrinsics k = webcam();
  const Distortion d = webcam_lens();
  const auto obj = board(9, 6, 0.025);
  const Pose poses[] = {{{0.1, -0.2, 0.05}, {-0.1, -0.06, 0.45}},
                        {{-0.6, 0.3, 1.2}, {0.02, -0.1, 0.6}},
                        {{2.8, 0.1, -0.2}, {-0.08, 0.05, 0.5}}};
  unsigned seed = 1;
  for (const Pose& truth : poses) {
    const auto px = noisy(project_points(obj, truth, k, d), 0.2, seed++);
    const Pose ours = solve_pnp(obj, px, k, d);
    cv::Mat rv, tv;
    ASSERT_TRUE(cv::solvePnP(cv_points(obj), cv_points(px), cv_camera(k), cv_distortion(d), rv, tv,
                             false, cv::SOLVEPNP_ITERATIVE));
    for (int i = 0; i < 3; ++i) {
      // The same least-squares minimum: equal well below the noise's effect on the pose.
      EXPECT_NEAR(ours.rvec[i], rv.at<double>(i), 1e-6) << i;
      EXPECT_NEAR(ours.tvec[i], tv.at<double>(i), 1e-7) << i;
      EXPECT_NEAR(ours.tvec[i], truth.tvec[i], 2e-3);
    }
    // The reprojection error OpenCV reaches, or less.
    const Pose cv_pose{{rv.at<double>(0), rv.at<double>(1), rv.at<double>(2)},
                       {tv.at<double>(0), tv.at<double>(1), tv.at<double>(2)}};
    EXPECT_LE(rms(project_points(obj, ours, k, d), px),
              rms(project_points(obj, cv_pose, k, d), px) * (1 + 1e-9));
  }
}

TEST(SolvePnp, GeneralPointsEqualOpenCvAndGuessIsUsed) {
  const Intrinsics k = webcam();
  const Distortion d = wide_lens();
  const auto cam = points_in_view(30, 21, 0.35);
  // Object points in another frame: X = R⁻¹ (X_c - t).
  const Pose truth{{0.3, -0.5, 0.2}, {0.1, 0.2, 0.4}};
  const math::Mat3d r = rodrigues(truth.rvec);
  std::vector<math::Vec3d> obj;
  for (const auto& q : cam) obj.push_back(math::transpose(r) * (q - truth.tvec));
  const auto px = noisy(project_points(obj, truth, k, d), 0.1, 9);
  const Pose ours = solve_pnp(obj, px, k, d);
  cv::Mat rv, tv;
  cv::solvePnP(cv_points(obj), cv_points(px), cv_camera(k), cv_distortion(d), rv, tv);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(ours.rvec[i], rv.at<double>(i), 1e-6);
    EXPECT_NEAR(ours.tvec[i], tv.at<double>(i), 1e-6);
  }
  SolvePnpOptions o;
  o.use_extrinsic_guess = true;
  o.guess = {{0.25, -0.45, 0.25}, {0.12, 0.18, 0.45}};
  const Pose guessed = solve_pnp(obj, px, k, d, o);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(guessed.rvec[i], ours.rvec[i], 1e-6);
}

TEST(SolvePnp, BadInputThrows) {
  const Intrinsics k = webcam();
  const auto obj = board(3, 1, 0.1);  // three collinear points... and a fourth on the line
  std::vector<math::Vec3d> line = obj;
  line.push_back({0.3, 0, 0});
  const auto px = project_points(line, Pose{{0, 0, 0}, {0, 0, 1}}, k, Distortion{});
  EXPECT_THROW(solve_pnp(line, px, k, Distortion{}), Error);
  EXPECT_THROW(solve_pnp(std::span(line).first(3), std::span(px).first(3), k, Distortion{}), Error);
  EXPECT_THROW(solve_pnp(line, std::span(px).first(3), k, Distortion{}), Error);
  auto nan_px = px;
  nan_px[1].x = std::nan("");
  EXPECT_THROW(solve_pnp(line, nan_px, k, Distortion{}), Error);
  // Five points off a plane: the DLT needs six.
  const auto cam = points_in_view(5, 3);
  const auto p5 = project_points(cam, Pose{}, k, Distortion{});
  EXPECT_THROW(solve_pnp(cam, p5, k, Distortion{}), Error);
}
