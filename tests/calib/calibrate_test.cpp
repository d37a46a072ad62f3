// calibrate_camera against cv::calibrateCameraExtended on synthetic views of a chessboard.
#include "vc/calib/calibrate.hpp"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <random>

#include "calib_cv.hpp"
#include "vc/calib/distortion.hpp"
#include "vc/calib/project.hpp"
#include "vc/calib/rodrigues.hpp"
#include "vc/core/error.hpp"

using namespace vc;
using namespace vc::calib;
using namespace vc::calib::test;

namespace {

struct Views {
  std::vector<std::vector<math::Vec3d>> object;
  std::vector<std::vector<math::Vec2d>> image;
};

// n views of a 9 × 6 board of 25 mm squares, 0.4..0.7 m away, tilted up to ~35°, seen
// through k and d with Gaussian corner noise of sigma px (seeded).
Views board_views(int n, const Intrinsics& k, const Distortion& d, double sigma, unsigned seed,
                  double max_tilt = 0.6) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> tilt(-max_tilt, max_tilt), spin(-0.3, 0.3), dist(0.4, 0.7),
      shift(-0.05, 0.05);
  std::normal_distribution<double> noise(0, sigma);
  const auto obj = board(9, 6, 0.025);
  const math::Vec3d centre(4 * 0.025, 2.5 * 0.025, 0);
  Views out;
  for (int v = 0; v < n; ++v) {
    Pose p;
    p.rvec = {tilt(rng), tilt(rng), spin(rng)};
    const math::Mat3d r = rodrigues(p.rvec);
    p.tvec = math::Vec3d(shift(rng), shift(rng), dist(rng)) - r * centre;
    auto px = project_points(obj, p, k, d);
    for (auto& q : px) q = {q.x + noise(rng), q.y + noise(rng)};
    out.object.push_back(obj);
    out.image.push_back(px);
  }
  return out;
}

struct CvResult {
  cv::Mat k, d, std_in;
  double rms;
  std::vector<double> view_errors;
};

CvResult cv_calibrate(const Views& v, int flags, int iterations = 30) {
  std::vector<std::vector<cv::Point3f>> obj;
  std::vector<std::vector<cv::Point2f>> img;
  for (std::size_t i = 0; i < v.object.size(); ++i) {
    obj.emplace_back();
    img.emplace_back();
    for (const auto& p : v.object[i]) obj.back().emplace_back(float(p.x), float(p.y), float(p.z));
    for (const auto& p : v.image[i]) img.back().emplace_back(float(p.x), float(p.y));
  }
  CvResult r;
  std::vector<cv::Mat> rv, tv;
  cv::Mat std_ex, per_view;
  r.rms = cv::calibrateCamera(
      obj, img, {640, 480}, r.k, r.d, rv, tv, r.std_in, std_ex, per_view, flags,
      {cv::TermCriteria::COUNT + cv::TermCriteria::EPS, iterations, DBL_EPSILON});
  for (int i = 0; i < per_view.rows; ++i) r.view_errors.push_back(per_view.at<double>(i));
  return r;
}

// The corners as OpenCV receives them (float): both calibrate from the same numbers.
Views as_float(Views v) {
  for (auto& view : v.image)
    for (auto& q : view) q = {double(float(q.x)), double(float(q.y))};
  for (auto& view : v.object)
    for (auto& q : view) q = {double(float(q.x)), double(float(q.y)), double(float(q.z))};
  return v;
}

void expect_same(const Calibration& ours, const CvResult& theirs, const char* what) {
  // Both run Levenberg–Marquardt to OpenCV's criteria from different starts (Zhang's closed
  // form here, the centred one in OpenCV) to the same minimum: K to 1e-6 relative (the issue
  // asks 0.5 %), each coefficient to 1 % of OpenCV's standard deviation of it (the issue asks
  // one), the RMS to 1e-6 px (the issue asks 0.02).
  const math::Mat3d k = ours.camera.matrix();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(k(r, c), theirs.k.at<double>(r, c), 1e-6 * 640) << what << " K " << r << c;
  // OpenCV gives the rational model as 14 coefficients (the thin prism and tilt ones 0).
  ASSERT_LE(ours.distortion.count(), int(theirs.d.total())) << what;
  for (int i = ours.distortion.count(); i < int(theirs.d.total()); ++i)
    EXPECT_EQ(theirs.d.at<double>(i), 0);
  for (int i = 0; i < ours.distortion.count(); ++i) {
    const double sd = theirs.std_in.at<double>(4 + i);
    EXPECT_NEAR(ours.distortion[i], theirs.d.at<double>(i), std::max(0.01 * sd, 1e-12))
        << what << " coefficient " << i;
    EXPECT_NEAR(ours.std_intrinsics[std::size_t(4 + i)], sd, 1e-3 * sd + 1e-15) << what << i;
  }
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(ours.std_intrinsics[std::size_t(i)], theirs.std_in.at<double>(i),
                1e-3 * theirs.std_in.at<double>(i) + 1e-15)
        << what << " std " << i;
  EXPECT_NEAR(ours.rms, theirs.rms, 1e-6) << what;
  ASSERT_EQ(ours.view_errors.size(), theirs.view_errors.size());
  for (std::size_t i = 0; i < ours.view_errors.size(); ++i)
    EXPECT_NEAR(ours.view_errors[i], theirs.view_errors[i], 1e-5) << what << " view " << i;
}

}  // namespace

TEST(CalibrateCamera, EqualsOpenCvAndRecoversTheCamera) {
  const Intrinsics k = webcam();
  const Distortion d = webcam_lens();
  const Views v = as_float(board_views(13, k, d, 0.1, 3));
  const Calibration ours = calibrate_camera(v.object, v.image, {640, 480});
  expect_same(ours, cv_calibrate(v, 0), "default");
  // And the truth, to what 0.1 px of noise on 13 views allows.
  EXPECT_NEAR(ours.camera.fx, k.fx, 0.005 * k.fx);
  EXPECT_NEAR(ours.camera.fy, k.fy, 0.005 * k.fy);
  EXPECT_NEAR(ours.rms, 0.1 * std::sqrt(2.0), 0.02);
  for (int i = 0; i < 5; ++i)
    EXPECT_NEAR(ours.distortion[i], d[i], 4 * ours.std_intrinsics[std::size_t(4 + i)]) << i;
}

TEST(CalibrateCamera, FlagsEqualOpenCv) {
  const Intrinsics k = webcam();
  const Views v = as_float(board_views(10, k, wide_lens(), 0.1, 8));
  struct Case {
    const char* name;
    int cv_flags;
    CalibrateOptions o;
  };
  std::vector<Case> cases;
  cases.push_back({"fix principal point", cv::CALIB_FIX_PRINCIPAL_POINT, {}});
  cases.back().o.fix_principal_point = true;
  cases.push_back({"fix aspect ratio + zero tangent",
                   cv::CALIB_FIX_ASPECT_RATIO | cv::CALIB_ZERO_TANGENT_DIST,
                   {}});
  cases.back().o.fix_aspect_ratio = true;
  cases.back().o.zero_tangent_dist = true;
  cases.push_back({"fix k3", cv::CALIB_FIX_K3, {}});
  cases.back().o.fix_k[2] = true;
  for (const auto& c : cases) {
    const Calibration ours = calibrate_camera(v.object, v.image, {640, 480}, c.o);
    expect_same(ours, cv_calibrate(v, c.cv_flags), c.name);
  }
}

// The rational model's k1..k3 and k4..k6 nearly cancel (numerator and denominator of the
// radial factor): the coefficients are undetermined along that valley (OpenCV's standard
// deviations of k1, k2 here are in the hundreds), and two solvers stop at different points of
// it. Held to OpenCV where it is determined: an error no larger than OpenCV's, K within the
// issue's 0.5 %, and the lens itself — a pixel's ray through OpenCV's camera, back to a pixel
// through ours — within the corners' noise (0.1 px) wherever a board was seen.
TEST(CalibrateCamera, RationalModelAgreesWithOpenCvOnTheLens) {
  const Intrinsics k = webcam();
  const Distortion lens{-0.3, 0.1, 0.001, -0.001, -0.02, 0.05, -0.01, 0.003};
  const Views v = as_float(board_views(10, k, lens, 0.1, 8));
  CalibrateOptions o;
  o.rational_model = true;
  const Calibration ours = calibrate_camera(v.object, v.image, {640, 480}, o);
  const CvResult theirs = cv_calibrate(v, cv::CALIB_RATIONAL_MODEL);
  ASSERT_EQ(ours.distortion.count(), 8);
  EXPECT_LE(ours.rms, theirs.rms + 1e-9);
  const math::Mat3d km = ours.camera.matrix();
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(km(r, c), theirs.k.at<double>(r, c), 0.005 * theirs.k.at<double>(0, 0));
  std::vector<double> cd(8);
  for (int i = 0; i < 8; ++i) cd[std::size_t(i)] = theirs.d.at<double>(i);
  const Intrinsics ck = Intrinsics::from_matrix(from_cv(theirs.k));
  std::vector<math::Vec2d> grid;
  // Where the boards were seen (within 10 px of a corner): outside, the lens is extrapolated.
  for (int y = 0; y <= 480; y += 20)
    for (int x = 0; x <= 640; x += 20) {
      bool seen = false;
      for (const auto& view : v.image)
        for (const auto& q : view) seen = seen || std::hypot(q.x - x, q.y - y) < 10;
      if (seen) grid.push_back({double(x), double(y)});
    }
  ASSERT_GT(grid.size(), 100u);
  // Through each camera: pixel -> its ray (undistorted, P = K) -> the lens of the other.
  UndistortPointsOptions uo;
  uo.criteria = {100, 1e-12};
  const auto rays = undistort_points(grid, ck, Distortion(cd), uo);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const std::vector<math::Vec3d> ray = {{rays[i].x, rays[i].y, 1}};
    const auto p_ours = project_points(ray, Pose{}, ours.camera, ours.distortion);
    EXPECT_NEAR(p_ours[0].x, grid[i].x, 0.1) << i;
    EXPECT_NEAR(p_ours[0].y, grid[i].y, 0.1) << i;
  }
}

TEST(CalibrateCamera, BadInputThrows) {
  const Intrinsics k = webcam();
  const Distortion d = webcam_lens();
  Views v = board_views(3, k, d, 0.1, 5);
  // All boards parallel to the image plane: the focal length is not determined.
  Views flat = board_views(4, k, d, 0.0, 6, 0.0);
  try {
    calibrate_camera(flat.object, flat.image, {640, 480});
    ADD_FAILURE() << "parallel boards calibrated";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("parallel"), std::string::npos) << e.what();
  }
  Views few = v;
  few.image[1].pop_back();
  EXPECT_THROW(calibrate_camera(few.object, few.image, {640, 480}), Error);
  Views nan = v;
  nan.image[2][5].x = std::nan("");
  EXPECT_THROW(calibrate_camera(nan.object, nan.image, {640, 480}), Error);
  Views bent = v;
  bent.object[0][3].z = 0.01;
  EXPECT_THROW(calibrate_camera(bent.object, bent.image, {640, 480}), Error);
  std::vector<std::vector<math::Vec3d>> none;
  std::vector<std::vector<math::Vec2d>> none2;
  EXPECT_THROW(calibrate_camera(none, none2, {640, 480}), Error);
}
