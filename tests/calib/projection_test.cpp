// Rodrigues, project_points and its Jacobians against OpenCV (cv::Rodrigues,
// cv::projectPoints).
#include "vc/calib/project.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/calib3d.hpp>

#include "calib_cv.hpp"
#include "vc/calib/rodrigues.hpp"
#include "vc/core/error.hpp"

using namespace vc;
using namespace vc::calib;
using namespace vc::calib::test;

namespace {
// |a - b| <= tol · max(1, |b|): the 1e-6 relative, absolute near zero.
::testing::AssertionResult near_rel(double a, double b, double tol) {
  if (std::abs(a - b) <= tol * std::max(1.0, std::abs(b))) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << a << " vs " << b;
}

const math::Vec3d kRvecs[] = {{0, 0, 0},        {1e-9, -2e-9, 3e-10}, {0.1, -0.2, 0.3},
                              {1.2, 0.4, -0.9}, {-2.5, 0.3, 1.1},     {0, 0, 3.1},
                              {3.14159, 0, 0},  {0.5, 2.0, -2.2}};
}  // namespace

TEST(Rodrigues, VectorToMatrixAndJacobianEqualOpenCv) {
  for (const auto& rv : kRvecs) {
    DenseMatrix j;
    const math::Mat3d r = rodrigues(rv, &j);
    cv::Mat cr, cj;
    cv::Rodrigues(cv_vec(rv), cr, cj);
    ASSERT_EQ(cj.rows, 3);
    ASSERT_EQ(cj.cols, 9);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) EXPECT_TRUE(near_rel(r(a, b), cr.at<double>(a, b), 1e-12));
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 9; ++b)
        EXPECT_TRUE(near_rel(j(a, b), cj.at<double>(a, b), 1e-9)) << rv.x << " " << a << "," << b;
  }
}

TEST(Rodrigues, MatrixToVectorAndJacobianEqualOpenCv) {
  for (const auto& rv : kRvecs) {
    const math::Mat3d r = rodrigues(rv);
    DenseMatrix j;
    const math::Vec3d back = rodrigues(r, &j);
    cv::Mat cv_r, cj;
    cv::Rodrigues(cv_matrix(r), cv_r, cj);
    ASSERT_EQ(cj.rows, 9);
    ASSERT_EQ(cj.cols, 3);
    const double theta = std::sqrt(rv.x * rv.x + rv.y * rv.y + rv.z * rv.z);
    if (std::abs(std::sin(theta)) < 1e-5 && theta > 1) {
      // Within 1e-5 of π OpenCV takes the axis from square roots of (1 + R_ii) / 2, which
      // keeps only half the digits (4e-6 off here); ours from a column of (R + I) / 2. Both
      // are held to the rotation vector that made R.
      for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(back[a], rv[a], 1e-9);
        EXPECT_NEAR(cv_r.at<double>(a), rv[a], 1e-5);
      }
    } else if (theta < 1e-5) {
      // Below 1e-5 rad OpenCV returns 0 and ours w / 2, the vector itself to O(θ³).
      for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(back[a], rv[a], 1e-18);
        EXPECT_EQ(cv_r.at<double>(a), 0);
      }
    } else {
      for (int a = 0; a < 3; ++a) EXPECT_TRUE(near_rel(back[a], cv_r.at<double>(a), 1e-9));
    }
    for (int a = 0; a < 9; ++a)
      for (int b = 0; b < 3; ++b)
        EXPECT_TRUE(near_rel(j(a, b), cj.at<double>(a, b), 1e-9)) << theta << " " << a << "," << b;
  }
  // Not quite a rotation (a calibration's estimate): both take the nearest one.
  math::Mat3d m = rodrigues(math::Vec3d(0.3, -0.1, 0.7));
  m(0, 1) += 0.01;
  m(2, 0) -= 0.02;
  cv::Mat cv_r;
  cv::Rodrigues(cv_matrix(m), cv_r);
  const math::Vec3d ours = rodrigues(m);
  for (int a = 0; a < 3; ++a) EXPECT_TRUE(near_rel(ours[a], cv_r.at<double>(a), 1e-9));
}

TEST(Rodrigues, RoundTripsAndRejectsBadInput) {
  for (const auto& rv : kRvecs) {
    const math::Vec3d back = rodrigues(rodrigues(rv));
    const math::Mat3d a = rodrigues(rv), b = rodrigues(back);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(a(r, c), b(r, c), 1e-9);
  }
  EXPECT_THROW(rodrigues(math::Vec3d(std::nan(""), 0, 0)), Error);
  math::Mat3d big = math::Mat3d::identity();
  big(1, 2) = 1e3;
  EXPECT_THROW(rodrigues(big), Error);
}

TEST(ProjectPoints, PixelsAndJacobianEqualOpenCvForEveryModel) {
  const auto obj = points_in_view(40, 7);
  const Intrinsics k = webcam();
  const Pose pose{{0.05, -0.1, 0.02}, {0.1, -0.05, 0.3}};
  for (const Distortion& d : lenses()) {
    ProjectionJacobian jac;
    const auto ours = project_points(obj, pose, k, d, &jac);
    const DenseMatrix j = jac.opencv_layout();
    std::vector<cv::Point2d> theirs;
    cv::Mat cj;
    cv::projectPoints(cv_points(obj), cv_vec(pose.rvec), cv_vec(pose.tvec), cv_camera(k),
                      cv_distortion(d), theirs, cj);
    ASSERT_EQ(theirs.size(), ours.size());
    ASSERT_EQ(cj.rows, j.rows());
    ASSERT_EQ(cj.cols, j.cols());
    for (std::size_t i = 0; i < ours.size(); ++i) {
      EXPECT_TRUE(near_rel(ours[i].x, theirs[i].x, 1e-9)) << d.count() << " point " << i;
      EXPECT_TRUE(near_rel(ours[i].y, theirs[i].y, 1e-9)) << d.count() << " point " << i;
    }
    for (int r = 0; r < cj.rows; ++r)
      for (int c = 0; c < cj.cols; ++c)
        EXPECT_TRUE(near_rel(j(r, c), cj.at<double>(r, c), 1e-6))
            << d.count() << " coefficients, row " << r << " column " << c;
  }
}

// OpenCV ignores the skew; ours is checked against central differences of the projection,
// as are the object-point derivatives OpenCV does not give.
TEST(ProjectPoints, SkewAndObjectDerivativesMatchFiniteDifferences) {
  auto obj = points_in_view(6, 11);
  Intrinsics k = webcam();
  k.skew = 1.7;
  const Pose pose{{0.2, 0.1, -0.3}, {0, 0.1, 0.5}};
  const Distortion d = webcam_lens();
  ProjectionJacobian jac;
  const auto base = project_points(obj, pose, k, d, &jac);
  const double h = 1e-6;
  Intrinsics kp = k, km = k;
  kp.skew += h;
  km.skew -= h;
  const auto up = project_points(obj, pose, kp, d), um = project_points(obj, pose, km, d);
  for (std::size_t i = 0; i < obj.size(); ++i) {
    EXPECT_NEAR(jac.skew(Index(2 * i), 0), (up[i].x - um[i].x) / (2 * h), 1e-6);
    EXPECT_NEAR(jac.skew(Index(2 * i + 1), 0), (up[i].y - um[i].y) / (2 * h), 1e-6);
    for (int c = 0; c < 3; ++c) {
      auto op = obj, om = obj;
      op[i][c] += h;
      om[i][c] -= h;
      const auto pp = project_points(op, pose, k, d), pm = project_points(om, pose, k, d);
      // Central differences of a smooth function with |f'''| ~ 1e3 px: error ~ h² · 1e3.
      EXPECT_NEAR(jac.object(Index(2 * i), Index(3 * i + c)), (pp[i].x - pm[i].x) / (2 * h), 1e-4);
      EXPECT_NEAR(jac.object(Index(2 * i + 1), Index(3 * i + c)), (pp[i].y - pm[i].y) / (2 * h),
                  1e-4);
    }
  }
  EXPECT_EQ(base.size(), obj.size());
}

TEST(ProjectPoints, DistortPointsIsTheLensOnPixels) {
  const Intrinsics k = webcam();
  const Distortion d = webcam_lens();
  const auto obj = points_in_view(10, 3);
  const auto ideal = project_points(obj, Pose{}, k, Distortion{});
  const auto seen = project_points(obj, Pose{}, k, d);
  const auto ours = distort_points(ideal, k, d);
  for (std::size_t i = 0; i < ours.size(); ++i) {
    EXPECT_NEAR(ours[i].x, seen[i].x, 1e-9);
    EXPECT_NEAR(ours[i].y, seen[i].y, 1e-9);
  }
}

TEST(ProjectPoints, BadInputThrows) {
  const auto obj = points_in_view(3, 1);
  Intrinsics k = webcam();
  k.fx = 0;
  EXPECT_THROW(project_points(obj, Pose{}, k, Distortion{}), Error);
  std::vector<math::Vec3d> nan_obj = {{std::nan(""), 0, 1}};
  EXPECT_THROW(project_points(nan_obj, Pose{}, webcam(), Distortion{}), Error);
  const double seven[7] = {1, 2, 3, 4, 5, 6, 7};
  EXPECT_THROW(Distortion(std::span<const double>(seven)), Error);
  const double fourteen[14] = {};
  EXPECT_THROW(Distortion(std::span<const double>(fourteen)), Error);
  const double inf4[4] = {0, INFINITY, 0, 0};
  EXPECT_THROW(Distortion(std::span<const double>(inf4)), Error);
}
