// gaussian_blur against cv::GaussianBlur (u8 bit-exact through the fixed-point path; f32 within
// float rounding) and the SIMD path against the scalar reference.
#include "vc/imgproc/gaussian.hpp"

#include <opencv2/imgproc.hpp>

#include "../support/hwy_targets.hpp"
#include "filter_test_util.hpp"
#include "vc/core/parallel.hpp"
#include "vc/imgproc/kernel.hpp"

namespace vc::imgproc {
namespace {

using vc::test::as_mat;
using vc::test::compare;
using vc::test::random_image;

TEST(GaussianKernel, MatchesGetGaussianKernel) {
  for (int k : {1, 3, 5, 7, 9, 11, 21}) {
    for (double sigma : {0.0, 0.8, 1.5, 3.0}) {
      const std::vector<double> ours = gaussian_kernel(k, sigma);
      const cv::Mat cvk = cv::getGaussianKernel(k, sigma, CV_64F);
      for (int i = 0; i < k; ++i)
        EXPECT_NEAR(ours[size_t(i)], cvk.at<double>(i), 1e-15) << "k=" << k << " s=" << sigma;
    }
  }
}

TEST(GaussianKernel, KsizeFromSigmaAsOpenCV) {
  EXPECT_EQ(gaussian_ksize(1.0, Depth::U8), 7);
  EXPECT_EQ(gaussian_ksize(1.0, Depth::F32), 9);
  EXPECT_EQ(gaussian_ksize(3.0, Depth::U8), 19);
  EXPECT_EQ(gaussian_ksize(0.5, Depth::U8), 5);  // round(4) | 1
}

TEST(GaussianKernel, Q8SumsTo256) {
  for (int k : {3, 5, 7, 9, 19}) {
    int s = 0;
    for (int v : gaussian_kernel_q8(k, 0)) s += v;
    EXPECT_EQ(s, 256);
  }
}

struct GaussCase {
  int ksize;
  double sigma;
};

class GaussianU8Oracle : public ::testing::TestWithParam<GaussCase> {};

TEST_P(GaussianU8Oracle, BitExactWithOpenCV) {
  const auto [ksize, sigma] = GetParam();
  for (int ch : {1, 3}) {
    Image<u8> src = random_image<u8>(97, 61, ch, 7u + unsigned(ch));
    for (Border b : {Border::Reflect101, Border::Replicate, Border::Reflect, Border::Constant}) {
      Image<u8> ours(src.width(), src.height(), ch);
      gaussian_blur<u8>(src.view(), ours.view(), GaussianParams{sigma, ksize, 0, 0, b});
      cv::Mat theirs;
      const int cvb = b == Border::Reflect101  ? cv::BORDER_REFLECT_101
                      : b == Border::Replicate ? cv::BORDER_REPLICATE
                      : b == Border::Reflect   ? cv::BORDER_REFLECT
                                               : cv::BORDER_CONSTANT;
      cv::GaussianBlur(as_mat(src), theirs, cv::Size(ksize, ksize), sigma, sigma, cvb);
      const auto d = compare<u8>(ours.view(), theirs);
      EXPECT_EQ(d.max_abs, 0) << "ksize=" << ksize << " sigma=" << sigma
                              << " border=" << to_string(b) << " ch=" << ch
                              << " differing=" << d.count;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, GaussianU8Oracle,
                         ::testing::Values(GaussCase{3, 0}, GaussCase{5, 0}, GaussCase{7, 0},
                                           GaussCase{5, 1.2}, GaussCase{0, 3.0}, GaussCase{9, 0},
                                           GaussCase{0, 0.7}));

TEST(Gaussian, F32WithinFloatRounding) {
  Image<f32> src = random_image<f32>(130, 77, 1, 3, 0, 1);
  for (double sigma : {1.0, 2.5}) {
    Image<f32> ours = gaussian_blur<f32>(src.view(), sigma);
    cv::Mat theirs;
    cv::GaussianBlur(as_mat(src), theirs, cv::Size(0, 0), sigma, sigma, cv::BORDER_REFLECT_101);
    // Float sums in a different order (OpenCV folds symmetric taps): a few ulps apart.
    EXPECT_LT(compare<f32>(ours.view(), theirs).max_rel, 1e-4);
  }
}

TEST(Gaussian, SimdEqualsReferenceAndThreadCountDoesNotMatter) {
  Image<u8> src = random_image<u8>(301, 203, 3, 11);
  const GaussianParams p{2.0, 0, 0, 0, Border::Reflect101};
  Image<u8> ref(src.width(), src.height(), 3), fast1(src.width(), src.height(), 3),
      fast2(src.width(), src.height(), 3);
  gaussian_blur_u8_reference(src.view(), ref.view(), p);
  set_threads(1);
  gaussian_blur<u8>(src.view(), fast1.view(), p);
  set_threads(2);
  gaussian_blur<u8>(src.view(), fast2.view(), p);
  set_threads(0);
  EXPECT_TRUE(vc::test::same_pixels<u8>(ref.view(), fast1.view()));
  EXPECT_TRUE(vc::test::same_pixels<u8>(ref.view(), fast2.view()));
}

// Every SIMD path of the u8 blur (the u8-reading row pass, the two-rows-per-multiply-add
// column pass, their scalar tails, and the 16-bit column pass, which the binomial 3 × 3 and
// 5 × 5 take on weights scaled down by their common power of two while sigma 1.2's 5 × 5
// shares too small a power and keeps 32 bits) on every Highway target, against the 32-bit
// reference byte for byte: kernels of 3 to 19 taps (sigma 3 gives 19), unequal x and y,
// 1-4 channels, an odd-width sub-view with an inner stride, wide enough for whole vectors of
// every target, every border, 1 and 2 threads.
TEST(Gaussian, SimdPathsEqualReferenceOnEveryTarget) {
  const GaussianParams kernels[] = {{0, 3}, {0, 5}, {1.2, 5}, {0, 7}, {0, 9}, {3.0}, {2.0, 0, 0.8}};
  vc::test::for_each_target([&] {
    for (int ch : {1, 2, 3, 4}) {
      Image<u8> big = random_image<u8>(157, 47, ch, 40u + unsigned(ch));
      ImageView<const u8> src = big.view().sub({5, 3, 139, 41});
      for (Border b :
           {Border::Reflect101, Border::Replicate, Border::Reflect, Border::Wrap, Border::Constant})
        for (GaussianParams p : kernels) {
          p.border = b;
          Image<u8> ref(139, 41, ch);
          gaussian_blur_u8_reference(src, ref.view(), p);
          for (int t : {1, 2}) {
            set_threads(t);
            Image<u8> fast(139, 41, ch);
            gaussian_blur<u8>(src, fast.view(), p);
            EXPECT_TRUE(vc::test::same_pixels<u8>(ref.view(), fast.view()))
                << "ch " << ch << " k " << p.ksize_x << " s " << p.sigma_x << " " << to_string(b)
                << " t " << t;
          }
        }
    }
  });
  set_threads(0);
}

TEST(Gaussian, InPlaceEqualsOutOfPlace) {
  Image<u8> src = random_image<u8>(64, 40, 1, 5);
  Image<u8> out = gaussian_blur<u8>(src.view(), 1.5);
  gaussian_blur<u8>(src.view(), src.view(), GaussianParams{1.5});
  EXPECT_TRUE(vc::test::same_pixels<u8>(src.view(), out.view()));
}

TEST(Gaussian, BadArguments) {
  Image<u8> src = random_image<u8>(8, 8, 1, 1);
  Image<u8> dst(8, 8, 1);
  EXPECT_THROW(gaussian_blur<u8>(src.view(), dst.view(), GaussianParams{0, 0}), vc::Error);
  EXPECT_THROW(gaussian_blur<u8>(src.view(), dst.view(), GaussianParams{-1, 0}), vc::Error);
  EXPECT_THROW(gaussian_blur<u8>(src.view(), dst.view(), GaussianParams{1, 4}), vc::Error);
  Image<u8> other(9, 8, 1);
  EXPECT_THROW(gaussian_blur<u8>(src.view(), other.view(), GaussianParams{1, 3}), vc::Error);
  try {
    gaussian_blur<u8>(src.view(), dst.view(), GaussianParams{1, 4});
  } catch (const vc::Error& e) {
    EXPECT_NE(std::string(e.what()).find("gaussian_blur"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("ksize"), std::string::npos);
  }
}

}  // namespace
}  // namespace vc::imgproc
