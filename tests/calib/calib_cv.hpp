#pragma once
// The calibration types as OpenCV's matrices for the oracle tests, and the camera the tests
// share: a 640 × 480 camera with a moderate barrel lens, as a webcam calibration gives.
#include <opencv2/core.hpp>
#include <random>
#include <span>
#include <vector>

#include "vc/calib/distortion.hpp"
#include "vc/calib/intrinsics.hpp"
#include "vc/calib/pose.hpp"
#include "vc/math/mat.hpp"

namespace vc::calib::test {

inline cv::Mat cv_matrix(const math::Mat3d& m) {
  cv::Mat out(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.at<double>(r, c) = m(r, c);
  return out;
}
inline math::Mat3d from_cv(const cv::Mat& m) {
  math::Mat3d out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = m.at<double>(r, c);
  return out;
}
inline cv::Mat cv_camera(const Intrinsics& k) {
  return cv_matrix(k.matrix());
}
inline cv::Mat cv_distortion(const Distortion& d) {
  cv::Mat out(1, d.count(), CV_64F);
  for (int i = 0; i < d.count(); ++i) out.at<double>(0, i) = d[i];
  return out;
}
inline cv::Mat cv_vec(const math::Vec3d& v) {
  return (cv::Mat_<double>(3, 1) << v.x, v.y, v.z);
}
inline std::vector<cv::Point3d> cv_points(std::span<const math::Vec3d> p) {
  std::vector<cv::Point3d> out;
  for (const auto& q : p) out.emplace_back(q.x, q.y, q.z);
  return out;
}
inline std::vector<cv::Point2d> cv_points(std::span<const math::Vec2d> p) {
  std::vector<cv::Point2d> out;
  for (const auto& q : p) out.emplace_back(q.x, q.y);
  return out;
}

inline Intrinsics webcam() {
  return {612.4, 608.9, 322.7, 236.1, 0};
}
// Barrel with a little tangential and k3, as OpenCV's 5 coefficients.
inline Distortion webcam_lens() {
  return {-0.28, 0.11, 0.0012, -0.0007, -0.021};
}
// The rational model and the thin prism (12 coefficients).
inline Distortion wide_lens() {
  return {-0.31, 0.09, 0.001, -0.002, -0.01, 0.02, -0.004, 0.002, 0.0015, -0.0003, -0.001, 0.0002};
}
inline std::vector<Distortion> lenses() {
  return {Distortion{}, Distortion{-0.2, 0.05, 0.001, 0.002}, webcam_lens(),
          Distortion{-0.3, 0.1, 0.001, -0.001, -0.02, 0.05, -0.01, 0.003}, wide_lens()};
}

// n random points in front of the camera within its field of view (seeded).
inline std::vector<math::Vec3d> points_in_view(int n, unsigned seed, double spread = 0.45) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> xy(-spread, spread), z(1.5, 4.0);
  std::vector<math::Vec3d> out;
  for (int i = 0; i < n; ++i) {
    const double zz = z(rng);
    out.push_back({xy(rng) * zz, xy(rng) * zz, zz});
  }
  return out;
}

// A chessboard's inner corners (cols × rows, square side s) in its own plane z = 0.
inline std::vector<math::Vec3d> board(int cols, int rows, double s) {
  std::vector<math::Vec3d> out;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) out.push_back({c * s, r * s, 0});
  return out;
}

}  // namespace vc::calib::test
