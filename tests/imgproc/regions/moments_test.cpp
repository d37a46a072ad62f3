// Moments against cv::moments and cv::HuMoments: binary and grey u8, u16, s16 and f32 images,
// per-label moments against cv::moments of each label's mask; the shape measures on shapes
// whose answers are known.
//
// Tolerances: ours are the exact sums rounded once (integer images), OpenCV sums in double
// tile by tile and derives the central moments from the spatial ones (μ30 = m30 − x̄(3μ20 +
// x̄ m10)), so its central moments carry an error of a few ulps of the spatial moment of the
// same order (for a small blob at x = 300, m30 is 1e8 times μ30). The spatial moments must agree
// to 1e-12 relative; central ones to 1e-9 of their scale (μ20 + μ02 for the second order,
// (μ20 + μ02)^1.5 for the third: a symmetric shape's μ30 is 0 up to OpenCV's rounding) plus
// 8 ulps of the spatial moments of that order; normalised ones likewise, scaled.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "../../support/cv_mat_util.hpp"
#include "regions_test_util.hpp"
#include "vc/imgproc/connected_components.hpp"
#include "vc/imgproc/moments.hpp"

namespace vc::test::moments_test {
namespace {

void expect_near_rel(double a, double b, double scale, double tol, const char* what) {
  EXPECT_LE(std::abs(a - b), tol * std::max(scale, 1e-300)) << what << ": " << a << " vs " << b;
}

void expect_matches(const imgproc::Moments& m, const cv::Moments& c) {
  const double spatial[10][2] = {{m.m00, c.m00}, {m.m10, c.m10}, {m.m01, c.m01}, {m.m20, c.m20},
                                 {m.m11, c.m11}, {m.m02, c.m02}, {m.m30, c.m30}, {m.m21, c.m21},
                                 {m.m12, c.m12}, {m.m03, c.m03}};
  for (const auto& p : spatial) expect_near_rel(p[0], p[1], std::abs(p[1]), 1e-12, "spatial");
  constexpr double ulp = 2.220446049250313e-16;
  const double r2 = 8 * ulp * (std::abs(c.m20) + std::abs(c.m11) + std::abs(c.m02));
  const double r3 =
      8 * ulp * (std::abs(c.m30) + std::abs(c.m21) + std::abs(c.m12) + std::abs(c.m03));
  const double s2 = std::abs(c.mu20) + std::abs(c.mu02), s3 = std::pow(s2, 1.5);
  auto t2 = [&](double scale) { return 1e-9 * scale + r2; };
  auto t3 = [&](double scale) { return 1e-9 * scale + r3; };
  expect_near_rel(m.mu20, c.mu20, t2(s2), 1, "mu20");
  expect_near_rel(m.mu11, c.mu11, t2(s2), 1, "mu11");
  expect_near_rel(m.mu02, c.mu02, t2(s2), 1, "mu02");
  expect_near_rel(m.mu30, c.mu30, t3(s3), 1, "mu30");
  expect_near_rel(m.mu21, c.mu21, t3(s3), 1, "mu21");
  expect_near_rel(m.mu12, c.mu12, t3(s3), 1, "mu12");
  expect_near_rel(m.mu03, c.mu03, t3(s3), 1, "mu03");
  // η = μ / m00^k: the same relative tolerance.
  const double k2 = 1 / (c.m00 * c.m00), k3 = k2 / std::sqrt(c.m00);
  const double n2 = std::abs(c.nu20) + std::abs(c.nu02), n3 = std::pow(n2, 1.5);
  expect_near_rel(m.nu20, c.nu20, t2(s2) * k2, 1, "nu20");
  expect_near_rel(m.nu11, c.nu11, t2(s2) * k2, 1, "nu11");
  expect_near_rel(m.nu02, c.nu02, t2(s2) * k2, 1, "nu02");
  expect_near_rel(m.nu30, c.nu30, t3(s3) * k3, 1, "nu30");
  expect_near_rel(m.nu21, c.nu21, t3(s3) * k3, 1, "nu21");
  expect_near_rel(m.nu12, c.nu12, t3(s3) * k3, 1, "nu12");
  expect_near_rel(m.nu03, c.nu03, t3(s3) * k3, 1, "nu03");
  // Hu's invariants are sums of products of η: each to the error of its terms.
  const double e2 = t2(s2) * k2 / std::max(n2, 1e-300), e3 = t3(s3) * k3 / std::max(n3, 1e-300);
  const double e = std::max(e2, e3) + 1e-12;
  // Hu: h1 scales as n2, h2 and h4..h7 as higher powers; compare each to its own order.
  double hu[7];
  cv::HuMoments(c, hu);
  const auto h = imgproc::hu_moments(m);
  const double scale[7] = {n2,           n2 * n2,          n3 * n3, n3 * n3, n3 * n3 * n3 * n3,
                           n2 * n3 * n3, n3 * n3 * n3 * n3};
  for (int i = 0; i < 7; ++i) expect_near_rel(h[std::size_t(i)], hu[i], scale[i], 4 * e, "hu");
}

template <class T>
Image<T> grey_noise(Index w, Index h, double lo, double hi, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  Image<T> img(w, h, 1);
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w; ++x) img.at(x, y) = T(u(rng));
  return img;
}

TEST(Moments, ImagesMatchOpenCV) {
  const Image<u8> coins = regions::skimage_grey("coins.png");
  expect_matches(imgproc::moments<u8>(coins.view()), cv::moments(as_mat(coins.view())));
  expect_matches(imgproc::moments<u8>(coins.view(), true), cv::moments(as_mat(coins.view()), true));
  const Image<u8> bin = regions::skimage_otsu("coins.png");
  expect_matches(imgproc::moments<u8>(bin.view(), true), cv::moments(as_mat(bin.view()), true));
  const auto a = grey_noise<u16>(131, 77, 0, 65536, 1);
  expect_matches(imgproc::moments<u16>(a.view()), cv::moments(as_mat(a.view())));
  const auto s = grey_noise<s16>(61, 45, 0, 30000, 2);
  expect_matches(imgproc::moments<s16>(s.view()), cv::moments(as_mat(s.view())));
  const auto f = grey_noise<f32>(70, 33, 0, 1, 3);
  expect_matches(imgproc::moments<f32>(f.view()), cv::moments(as_mat(f.view())));
  // A sub-view far from the origin of its parent: coordinates are the view's own.
  const auto sub = coins.view().sub({200, 150, 90, 70});
  expect_matches(imgproc::moments<u8>(sub), cv::moments(as_mat(sub)));
}

TEST(Moments, LabelMomentsMatchOpenCVPerMask) {
  const Image<u8> bin = regions::skimage_otsu("coins.png");
  const imgproc::Components c = imgproc::connected_components(bin.view());
  const auto m = imgproc::label_moments(c.labels.view(), c.count);
  ASSERT_EQ(Index(m.size()), c.count);
  for (Index l = 0; l < c.count; ++l) {
    cv::Mat mask = as_mat(c.labels.view()) == int(l);
    SCOPED_TRACE(l);
    expect_matches(m[std::size_t(l)], cv::moments(mask, true));
  }
}

TEST(Moments, ShapeMeasures) {
  // A w × h rectangle: μ20 = n(w² − 1)/12, μ02 = n(h² − 1)/12, μ11 = 0.
  Image<u8> r = Image<u8>::zeros(40, 30, 1);
  for (Index y = 5; y < 15; ++y)
    for (Index x = 3; x < 23; ++x) r.at(x, y) = 1;
  const auto m = imgproc::moments<u8>(r.view(), true);
  EXPECT_DOUBLE_EQ(m.mu20, 200 * (400 - 1) / 12.0);
  EXPECT_DOUBLE_EQ(m.mu02, 200 * (100 - 1) / 12.0);
  EXPECT_EQ(m.mu11, 0);
  EXPECT_DOUBLE_EQ(imgproc::eccentricity(m), std::sqrt(1 - 99.0 / 399.0));
  EXPECT_EQ(imgproc::orientation(m), 0);
  // A diagonal line from top-left to bottom-right: +45° (towards +y).
  Image<u8> d = Image<u8>::zeros(20, 20, 1);
  for (Index i = 0; i < 20; ++i) d.at(i, i) = 1;
  const auto md = imgproc::moments<u8>(d.view(), true);
  EXPECT_DOUBLE_EQ(imgproc::orientation(md), std::numbers::pi / 4);
  EXPECT_DOUBLE_EQ(imgproc::eccentricity(md), 1.0);
  // A disc: eccentricity near 0, Hu's h1 near 1/(2π).
  Image<u8> disc = Image<u8>::zeros(101, 101, 1);
  for (Index y = 0; y < 101; ++y)
    for (Index x = 0; x < 101; ++x)
      disc.at(x, y) = (x - 50) * (x - 50) + (y - 50) * (y - 50) <= 2500;
  const auto mc = imgproc::moments<u8>(disc.view(), true);
  EXPECT_LT(imgproc::eccentricity(mc), 1e-6);
  EXPECT_NEAR(imgproc::hu_moments(mc)[0], 1 / (2 * std::numbers::pi), 1e-4);
  EXPECT_EQ(imgproc::eccentricity(imgproc::Moments{}), 0);
}

TEST(Moments, BadArguments) {
  Image<u8> rgb(4, 4, 3);
  EXPECT_THROW((void)imgproc::moments<u8>(rgb.view()), Error);
  EXPECT_THROW((void)imgproc::moments<u8>(ImageView<const u8>{}), Error);
}

}  // namespace
}  // namespace vc::test::moments_test
