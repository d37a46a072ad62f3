// undistort_points, the undistortion maps, undistort and get_optimal_new_camera_matrix against
// OpenCV (cv::undistortPoints, cv::initUndistortRectifyMap, cv::undistort,
// cv::getOptimalNewCameraMatrix).
#include "vc/calib/undistort_map.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "calib_cv.hpp"
#include "support/cv_mat_util.hpp"
#include "vc/calib/project.hpp"
#include "vc/calib/rodrigues.hpp"
#include "vc/core/error.hpp"

using namespace vc;
using namespace vc::calib;
using namespace vc::calib::test;
using vc::test::as_mat;

namespace {
std::vector<math::Vec2d> pixel_grid(Size2 s, int step) {
  std::vector<math::Vec2d> out;
  for (Index y = 0; y < s.height; y += step)
    for (Index x = 0; x < s.width; x += step) out.push_back({x + 0.25, y - 0.125});
  return out;
}
// A smooth test picture (undistortion interpolates; a smooth one shows every sample).
Image<u8> picture(Index w, Index h, int ch) {
  Image<u8> img(w, h, ch);
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w; ++x)
      for (int c = 0; c < ch; ++c)
        img.at(x, y, c) =
            u8(128 + 100 * std::sin(0.07 * double(x) + c) * std::cos(0.05 * double(y) - c));
  return img;
}
}  // namespace

TEST(UndistortPoints, EqualsOpenCvForEveryModelWithAndWithoutRAndP) {
  const Intrinsics k = webcam();
  const auto px = pixel_grid({640, 480}, 37);
  const math::Mat3d r = rodrigues(math::Vec3d(0.01, -0.02, 0.005));
  const Intrinsics p{500, 505, 320, 240, 0};
  for (const Distortion& d : lenses())
    for (int variant = 0; variant < 3; ++variant) {
      UndistortPointsOptions o;
      cv::Mat cr, cp;
      if (variant >= 1) {
        o.r = r;
        cr = cv_matrix(r);
      }
      if (variant == 2) {
        o.p = p.matrix();
        cp = cv_camera(p);
      }
      const auto ours = undistort_points(px, k, d, o);
      std::vector<cv::Point2d> theirs;
      cv::undistortPoints(cv_points(px), theirs, cv_camera(k), cv_distortion(d), cr, cp);
      ASSERT_EQ(theirs.size(), ours.size());
      for (std::size_t i = 0; i < ours.size(); ++i) {
        const double scale = variant == 2 ? 640 : 1;
        EXPECT_NEAR(ours[i].x, theirs[i].x, 1e-6 * scale) << d.count() << " " << variant;
        EXPECT_NEAR(ours[i].y, theirs[i].y, 1e-6 * scale) << d.count() << " " << variant;
      }
    }
}

TEST(UndistortPoints, TerminationCriteriaAsOpenCv) {
  const Intrinsics k = webcam();
  const Distortion d = wide_lens();
  const auto px = pixel_grid({640, 480}, 53);
  const std::pair<TermCriteria, cv::TermCriteria> cases[] = {
      {{1, std::nullopt}, {cv::TermCriteria::COUNT, 1, 0}},
      {{20, std::nullopt}, {cv::TermCriteria::COUNT, 20, 0}},
      {{std::nullopt, 0.01}, {cv::TermCriteria::EPS, 0, 0.01}},
      {{100, 1e-9}, {cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-9}}};
  for (const auto& [ours_tc, cv_tc] : cases) {
    UndistortPointsOptions o;
    o.criteria = ours_tc;
    const auto ours = undistort_points(px, k, d, o);
    std::vector<cv::Point2d> theirs;
    cv::undistortPoints(cv_points(px), theirs, cv_camera(k), cv_distortion(d), cv::noArray(),
                        cv::noArray(), cv_tc);
    for (std::size_t i = 0; i < ours.size(); ++i) {
      EXPECT_NEAR(ours[i].x, theirs[i].x, 1e-9) << i;
      EXPECT_NEAR(ours[i].y, theirs[i].y, 1e-9) << i;
    }
  }
  // Converged, the inverse re-distorts onto the input.
  UndistortPointsOptions tight;
  tight.criteria = {200, 1e-10};
  tight.p = k.matrix();
  const auto und = undistort_points(px, k, d, tight);
  const auto back = distort_points(und, k, d);
  for (std::size_t i = 0; i < px.size(); ++i) {
    EXPECT_NEAR(back[i].x, px[i].x, 1e-8);
    EXPECT_NEAR(back[i].y, px[i].y, 1e-8);
  }
}

TEST(UndistortMap, BothMapTypesEqualOpenCv) {
  const Intrinsics k = webcam();
  const Size2 size{161, 97};  // odd size: the map is per pixel, the default centre (w-1)/2
  Intrinsics kk = k;
  kk.fx /= 4;
  kk.fy /= 4;
  kk.cx /= 4;
  kk.cy /= 4;
  const math::Mat3d r = rodrigues(math::Vec3d(0.02, 0.01, -0.01));
  const Intrinsics newk{150, 152, 79, 50, 0};
  for (const Distortion& d : lenses())
    for (int variant = 0; variant < 3; ++variant) {
      std::optional<math::Mat3d> rr;
      std::optional<Intrinsics> nk;
      cv::Mat cr, cnk;
      if (variant >= 1) {
        rr = r;
        cr = cv_matrix(r);
      }
      if (variant == 2) {
        nk = newk;
        cnk = cv_camera(newk);
      }
      const auto fm = init_undistort_rectify_map(kk, d, rr, nk, size, MapType::Float);
      cv::Mat m1, m2;
      cv::initUndistortRectifyMap(cv_camera(kk), cv_distortion(d), cr, cnk, {161, 97}, CV_32FC1, m1,
                                  m2);
      // Both compute in double and round to float once: the same floats.
      EXPECT_EQ(cv::norm(as_mat(fm.map_x), m1, cv::NORM_INF), 0) << d.count() << " " << variant;
      EXPECT_EQ(cv::norm(as_mat(fm.map_y), m2, cv::NORM_INF), 0) << d.count() << " " << variant;
      const auto xm = init_undistort_rectify_map(kk, d, rr, nk, size, MapType::Fixed);
      cv::Mat f1, f2;
      cv::initUndistortRectifyMap(cv_camera(kk), cv_distortion(d), cr, cnk, {161, 97}, CV_16SC2, f1,
                                  f2);
      EXPECT_EQ(cv::norm(as_mat(xm.map_xy), f1, cv::NORM_INF), 0) << d.count() << " " << variant;
      EXPECT_EQ(cv::norm(as_mat(xm.map_frac), f2, cv::NORM_INF), 0) << d.count() << " " << variant;
    }
}

TEST(Undistort, EqualsCvUndistortAndRemapWithFixedMaps) {
  const Intrinsics k{300, 298, 160.5, 119.2, 0};
  const Distortion d = webcam_lens();
  for (int ch : {1, 3}) {
    const auto src = picture(321, 241, ch);
    const auto ours = undistort<u8>(src.cview(), k, d);
    cv::Mat theirs;
    cv::undistort(as_mat(src), theirs, cv_camera(k), cv_distortion(d));
    EXPECT_EQ(cv::norm(as_mat(ours), theirs, cv::NORM_INF), 0) << ch;
    // The fixed-point remap with OpenCV's own maps, each interpolation it takes.
    const auto m = init_undistort_rectify_map(k, d, std::nullopt, k, src.size(), MapType::Fixed);
    for (auto interp : {imgproc::Interpolation::Nearest, imgproc::Interpolation::Linear,
                        imgproc::Interpolation::Cubic, imgproc::Interpolation::Lanczos4}) {
      imgproc::RemapOptions o;
      o.interp = interp;
      o.border = Border::Replicate;
      const auto a = apply_map<u8>(src.cview(), m, o);
      cv::Mat b;
      const int cv_interp = interp == imgproc::Interpolation::Nearest  ? cv::INTER_NEAREST
                            : interp == imgproc::Interpolation::Linear ? cv::INTER_LINEAR
                            : interp == imgproc::Interpolation::Cubic  ? cv::INTER_CUBIC
                                                                       : cv::INTER_LANCZOS4;
      cv::remap(as_mat(src), b, as_mat(m.map_xy), as_mat(m.map_frac), cv_interp,
                cv::BORDER_REPLICATE);
      if (interp != imgproc::Interpolation::Nearest) {
        EXPECT_EQ(cv::norm(as_mat(a), b, cv::NORM_INF), 0) << ch << " interp " << int(interp);
        continue;
      }
      // Nearest: ours takes the pixel nearest to the position, integer part + 1 where the
      // fraction is half a pixel or more. OpenCV 4.6 adds the 1 where the fraction is below
      // one half (its NNDeltaTab_i is the other way round), one pixel off for every sample
      // with a fraction; both rules are checked here, OpenCV's to show the difference.
      for (Index v = 0; v < src.height(); ++v)
        for (Index u = 0; u < src.width(); ++u) {
          const int fr = m.map_frac.at(u, v) & 1023, fx = fr & 31, fy = fr >> 5;
          auto at = [&](int dx, int dy, int c) {
            const Index x = std::clamp<Index>(m.map_xy.at(u, v, 0) + dx, 0, src.width() - 1);
            const Index y = std::clamp<Index>(m.map_xy.at(u, v, 1) + dy, 0, src.height() - 1);
            return src.at(x, y, c);
          };
          for (int c = 0; c < ch; ++c) {
            ASSERT_EQ(a.at(u, v, c), at(fx >= 16, fy >= 16, c)) << u << "," << v;
            ASSERT_EQ(b.ptr<u8>(int(v))[u * ch + c], at(fx < 16, fy < 16, c)) << u << "," << v;
          }
        }
    }
  }
  // f32 images through the fixed map as well.
  Image<f32> fsrc(64, 48, 1);
  for (Index y = 0; y < 48; ++y)
    for (Index x = 0; x < 64; ++x) fsrc.at(x, y) = f32(std::sin(0.3 * double(x + y)));
  const Intrinsics ks{60, 60, 31.5, 23.5, 0};
  const auto fo = undistort<f32>(fsrc.cview(), ks, d);
  cv::Mat ft;
  cv::undistort(as_mat(fsrc), ft, cv_camera(ks), cv_distortion(d));
  EXPECT_LE(cv::norm(as_mat(fo), ft, cv::NORM_INF), 1e-6);
}

TEST(OptimalNewCamera, EqualsOpenCvForAlphaAndCentre) {
  const Intrinsics k = webcam();
  for (const Distortion& d : {webcam_lens(), Distortion{0.12, 0.01, 0, 0}})
    for (double alpha : {0.0, 0.35, 1.0})
      for (bool centre : {false, true})
        for (Size2 ns : {Size2{640, 480}, Size2{800, 500}}) {
          const auto ours = get_optimal_new_camera_matrix(k, d, {640, 480}, alpha, ns, centre);
          cv::Rect roi;
          const cv::Mat theirs =
              cv::getOptimalNewCameraMatrix(cv_camera(k), cv_distortion(d), {640, 480}, alpha,
                                            {int(ns.width), int(ns.height)}, &roi, centre);
          const math::Mat3d m = ours.camera.matrix();
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
              EXPECT_NEAR(m(r, c), theirs.at<double>(r, c), 1e-6 * 640)
                  << alpha << " " << centre << " " << r << c;
          EXPECT_EQ(ours.valid.x, roi.x) << alpha << " " << centre;
          EXPECT_EQ(ours.valid.y, roi.y) << alpha << " " << centre;
          EXPECT_EQ(ours.valid.width, roi.width) << alpha << " " << centre;
          EXPECT_EQ(ours.valid.height, roi.height) << alpha << " " << centre;
        }
}

TEST(UndistortMap, BadInputThrows) {
  const Intrinsics k = webcam();
  const Distortion d = webcam_lens();
  EXPECT_THROW(init_undistort_rectify_map(k, d, std::nullopt, std::nullopt, {0, 10}), Error);
  EXPECT_THROW(init_undistort_rectify_map(k, d, std::nullopt, std::nullopt, {40000, 10}), Error);
  Intrinsics bad = k;
  bad.fy = std::nan("");
  EXPECT_THROW(init_undistort_rectify_map(bad, d, std::nullopt, std::nullopt, {10, 10}), Error);
  EXPECT_THROW(get_optimal_new_camera_matrix(k, d, {640, 480}, std::nan("")), Error);
  Image<u8> empty;
  EXPECT_THROW(undistort<u8>(empty.cview(), k, d), Error);
  math::Mat3d zero;
  EXPECT_THROW(init_undistort_rectify_map(k, d, zero, std::nullopt, {10, 10}), Error);
}

// The distortion map inverts the undistortion one: each pixel it gives, distorted, lands on
// the pixel it was made for; an image distorted then undistorted comes back inside the
// region both maps keep.
TEST(DistortMap, InvertsTheLensAndRoundTripsAnImage) {
  const Intrinsics k{150, 149, 80.3, 59.6, 0};  // small: the map iterates per pixel
  const Distortion d = webcam_lens();
  const Size2 size{161, 121};
  const auto m = init_distort_map(k, d, std::nullopt, size);
  for (Index v = 0; v < size.height; v += 3)
    for (Index u = 0; u < size.width; u += 3) {
      const math::Vec2d ideal{m.map_x.at(u, v), m.map_y.at(u, v)};
      const auto back = distort_points(std::span(&ideal, 1), k, d);
      // The map holds floats: 2^-24 relative of ~150 px is 1e-5 px, plus the 1e-4 tolerance.
      EXPECT_NEAR(back[0].x, double(u), 2e-4) << u << "," << v;
      EXPECT_NEAR(back[0].y, double(v), 2e-4) << u << "," << v;
    }
  const auto src = picture(161, 121, 1);
  const auto fixed = init_distort_map(k, d, std::nullopt, size, MapType::Fixed);
  const auto seen = apply_map<u8>(src.cview(), fixed);
  const auto flat = undistort<u8>(seen.cview(), k, d);
  // Two bilinear resamplings of a smooth picture: within 3 levels away from the border.
  int worst = 0;
  for (Index y = 20; y < 100; ++y)
    for (Index x = 25; x < 135; ++x)
      worst = std::max(worst, std::abs(int(flat.at(x, y)) - src.at(x, y)));
  EXPECT_LE(worst, 3);
  // A barrel lens that folds the image (x (1 - 2 r²) turns back at r² = 1/6): the corners
  // have no ideal point, and map outside (the border).
  const Distortion fold{-2.0, 0, 0, 0, 0};
  const auto fm = init_distort_map({30, 30, 16, 12, 0}, fold, std::nullopt, {33, 25});
  EXPECT_LT(fm.map_x.at(0, 0), -1000);
  EXPECT_THROW(init_distort_map(k, d, std::nullopt, {0, 5}), Error);
}
