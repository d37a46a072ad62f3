// MSE / PSNR against cv::PSNR and the definition; SSIM against its defining properties and a
// direct double-precision evaluation of Wang et al.'s formula; noise determinism; unsharp mask;
// the course's edge map.
#include "vc/imgproc/quality.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "filter_test_util.hpp"
#include "vc/core/parallel.hpp"
#include "vc/imgproc/edges.hpp"
#include "vc/imgproc/kernel.hpp"
#include "vc/imgproc/noise.hpp"
#include "vc/imgproc/sharpen.hpp"

namespace vc::imgproc {
namespace {

using vc::test::as_mat;
using vc::test::random_image;

TEST(Quality, MsePsnrAsOpenCV) {
  Image<u8> a = random_image<u8>(40, 30, 3, 70), b = random_image<u8>(40, 30, 3, 71);
  EXPECT_NEAR(psnr<u8>(a.view(), b.view()), cv::PSNR(as_mat(a), as_mat(b)), 1e-9);
  cv::Mat d;
  cv::absdiff(as_mat(a), as_mat(b), d);
  d.convertTo(d, CV_64F);
  const cv::Scalar per_channel = cv::sum(d.mul(d));
  const double sq = per_channel[0] + per_channel[1] + per_channel[2];
  EXPECT_NEAR(mse<u8>(a.view(), b.view()), sq / (40 * 30 * 3), 1e-9);
  EXPECT_TRUE(std::isinf(psnr<u8>(a.view(), a.view())));
}

TEST(Quality, SsimProperties) {
  Image<u8> a = vc::test::test_scene(64, 48, 1);
  EXPECT_NEAR(ssim<u8>(a.view(), a.view()), 1.0, 1e-6);
  Image<u8> n1 = add_gaussian_noise<u8>(a.view(), 5, 1),
            n2 = add_gaussian_noise<u8>(a.view(), 25, 1);
  const double s1 = ssim<u8>(a.view(), n1.view()), s2 = ssim<u8>(a.view(), n2.view());
  EXPECT_LT(s1, 1.0);
  EXPECT_LT(s2, s1);  // more noise, less similar
  EXPECT_NEAR(ssim<u8>(a.view(), n1.view()), ssim<u8>(n1.view(), a.view()), 1e-6);  // symmetric
}

TEST(Quality, SsimEqualsDirectFormula) {
  // Wang et al.'s formula evaluated directly in double at every valid position.
  Image<u8> a = random_image<u8>(20, 16, 1, 72), b = random_image<u8>(20, 16, 1, 73);
  const std::vector<double> g = gaussian_kernel(11, 1.5);
  const double c1 = 6.5025, c2 = 58.5225;
  double total = 0;
  int count = 0;
  for (Index y = 5; y < 11; ++y)
    for (Index x = 5; x < 15; ++x) {
      double mx = 0, my = 0, sxx = 0, syy = 0, sxy = 0;
      for (int j = 0; j < 11; ++j)
        for (int i = 0; i < 11; ++i) {
          const double w = g[size_t(i)] * g[size_t(j)];
          const double u = a.at(x + i - 5, y + j - 5), v = b.at(x + i - 5, y + j - 5);
          mx += w * u, my += w * v, sxx += w * u * u, syy += w * v * v, sxy += w * u * v;
        }
      const double vx = sxx - mx * mx, vy = syy - my * my, cxy = sxy - mx * my;
      total += (2 * mx * my + c1) * (2 * cxy + c2) / ((mx * mx + my * my + c1) * (vx + vy + c2));
      ++count;
    }
  // f32 local statistics (values up to 255² summed): agreement to ~1e-4.
  EXPECT_NEAR(ssim<u8>(a.view(), b.view()), total / count, 2e-4);
}

TEST(Noise, SeededAndThreadIndependent) {
  Image<u8> a = random_image<u8>(64, 40, 1, 74);
  set_threads(1);
  Image<u8> n1 = add_gaussian_noise<u8>(a.view(), 10, 42);
  Image<u8> s1 = add_salt_pepper<u8>(a.view(), 0.1, 42);
  set_threads(2);
  Image<u8> n2 = add_gaussian_noise<u8>(a.view(), 10, 42);
  Image<u8> s2 = add_salt_pepper<u8>(a.view(), 0.1, 42);
  set_threads(0);
  EXPECT_TRUE(vc::test::same_pixels<u8>(n1.view(), n2.view()));
  EXPECT_TRUE(vc::test::same_pixels<u8>(s1.view(), s2.view()));
  Image<u8> other = add_gaussian_noise<u8>(a.view(), 10, 43);
  EXPECT_FALSE(vc::test::same_pixels<u8>(n1.view(), other.view()));
  // Salt and pepper: about 10% of pixels changed to 0 or 255.
  int changed = 0;
  for (Index y = 0; y < 40; ++y)
    for (Index x = 0; x < 64; ++x)
      if (s1.at(x, y) != a.at(x, y)) {
        ++changed;
        EXPECT_TRUE(s1.at(x, y) == 0 || s1.at(x, y) == 255);
      }
  EXPECT_NEAR(changed / (64.0 * 40), 0.1, 0.03);
  // Gaussian noise on a mid-grey image: sample standard deviation near sigma.
  Image<f32> grey = Image<f32>::zeros(200, 200);
  Image<f32> gn = add_gaussian_noise<f32>(grey.view(), 2.0, 7);
  double s = 0, s2sum = 0;
  for (Index y = 0; y < 200; ++y)
    for (Index x = 0; x < 200; ++x) s += gn.at(x, y), s2sum += double(gn.at(x, y)) * gn.at(x, y);
  const double mean = s / 40000, sd = std::sqrt(s2sum / 40000 - mean * mean);
  EXPECT_NEAR(mean, 0, 0.05);
  EXPECT_NEAR(sd, 2.0, 0.05);
  EXPECT_THROW(add_salt_pepper<u8>(a.view(), 1.5, 1), vc::Error);
}

TEST(Sharpen, UnsharpMaskDefinition) {
  Image<f32> src = random_image<f32>(30, 20, 1, 75, 0, 1);
  Image<f32> out = unsharp_mask<f32>(src.view(), 1.5, 2.0);
  cv::Mat blur;
  cv::GaussianBlur(as_mat(src), blur, cv::Size(0, 0), 2.0);
  for (Index y = 0; y < 20; ++y)
    for (Index x = 0; x < 30; ++x) {
      const double s = src.at(x, y), expect = s + 1.5 * (s - blur.at<float>(int(y), int(x)));
      EXPECT_NEAR(out.at(x, y), expect, 1e-5);
    }
  EXPECT_THROW(unsharp_mask<f32>(src.view(), -1, 1), vc::Error);
  EXPECT_THROW(unsharp_mask<f32>(src.view(), 1, 0), vc::Error);
}

TEST(Edges, ThresholdedOrOfBothDirections) {
  // A vertical step edge (x) and a horizontal one (y): both found, weaker one dropped by a
  // higher threshold.
  Image<u8> img = Image<u8>::zeros(20, 20);
  for (Index y = 0; y < 20; ++y)
    for (Index x = 0; x < 20; ++x) img.at(x, y) = u8((x >= 10 ? 100 : 0) + (y >= 10 ? 40 : 0));
  Image<u8> low = edge_map<u8>(img.view(), EdgeOperator::Sobel, 50);
  Image<u8> high = edge_map<u8>(img.view(), EdgeOperator::Sobel, 200);
  EXPECT_EQ(low.at(10, 3), 255);  // vertical edge (|gx| = 400)
  EXPECT_EQ(low.at(3, 10), 255);  // horizontal edge (|gy| = 160)
  EXPECT_EQ(high.at(10, 3), 255);
  EXPECT_EQ(high.at(3, 10), 0);  // weaker edge dropped
  EXPECT_EQ(low.at(3, 3), 0);
  Image<u8> rob = edge_map<u8>(img.view(), EdgeOperator::Roberts, 50);
  EXPECT_EQ(rob.at(9, 3), 255);
}

}  // namespace
}  // namespace vc::imgproc
