// Sobel, Scharr, Laplacian against OpenCV (integer results exact: integer kernels on integer
// pixels are exact in f32), Roberts/Prewitt/magnitude against their definitions.
#include "vc/imgproc/gradient.hpp"

#include <opencv2/imgproc.hpp>

#include "filter_test_util.hpp"
#include "vc/core/parallel.hpp"
#include "vc/imgproc/convolve.hpp"
#include "vc/imgproc/kernel.hpp"

namespace vc::imgproc {
namespace {

using vc::test::as_mat;
using vc::test::compare;
using vc::test::random_image;

TEST(DerivativeKernels, MatchGetDerivKernels) {
  for (int ksize : {-1, 1, 3, 5, 7})
    for (int dx = 0; dx <= 3; ++dx)
      for (int dy = 0; dy <= 3; ++dy) {
        if (dx + dy == 0) continue;
        if (ksize == -1 && dx + dy != 1) continue;
        if (ksize > 0 && (dx >= std::max(ksize, 3) || dy >= std::max(ksize, 3))) continue;
        for (bool norm : {false, true}) {
          const SeparableKernel k = derivative_kernels(dx, dy, ksize, norm);
          cv::Mat kx, ky;
          cv::getDerivKernels(kx, ky, dx, dy, ksize, norm, CV_32F);
          ASSERT_EQ(int(k.x.size()), kx.rows) << ksize << dx << dy;
          ASSERT_EQ(int(k.y.size()), ky.rows) << ksize << dx << dy;
          for (int i = 0; i < kx.rows; ++i) EXPECT_FLOAT_EQ(k.x[size_t(i)], kx.at<float>(i));
          for (int i = 0; i < ky.rows; ++i) EXPECT_FLOAT_EQ(k.y[size_t(i)], ky.at<float>(i));
        }
      }
}

TEST(Sobel, U8ToS16EqualsOpenCVEveryAperture) {
  Image<u8> src = random_image<u8>(83, 57, 1, 3);
  for (int ksize : {1, 3, 5, 7})
    for (auto [dx, dy] : {std::pair{1, 0}, {0, 1}, {1, 1}, {2, 0}, {0, 2}}) {
      if (ksize == 1 && dx == 1 && dy == 1) continue;  // OpenCV: 3×3 for mixed order
      Image<s16> ours = sobel<s16, u8>(src.view(), dx, dy, ksize);
      cv::Mat theirs;
      cv::Sobel(as_mat(src), theirs, CV_16S, dx, dy, ksize);
      EXPECT_EQ(compare<s16>(ours.view(), theirs).max_abs, 0) << ksize << " " << dx << dy;
    }
}

TEST(Sobel, ScaleDeltaBorderAndF32) {
  Image<u8> src = random_image<u8>(40, 31, 3, 4);
  DerivOptions o{0.5, 10, Border::Replicate};
  Image<f32> ours = sobel<f32, u8>(src.view(), 1, 0, 3, o);
  cv::Mat theirs;
  cv::Sobel(as_mat(src), theirs, CV_32F, 1, 0, 3, 0.5, 10, cv::BORDER_REPLICATE);
  EXPECT_LT(compare<f32>(ours.view(), theirs).max_rel, 1e-6);
  Image<u8> ours8 = sobel<u8, u8>(src.view(), 0, 1, 3, o);
  cv::Sobel(as_mat(src), theirs, CV_8U, 0, 1, 3, 0.5, 10, cv::BORDER_REPLICATE);
  EXPECT_EQ(compare<u8>(ours8.view(), theirs).max_abs, 0);
}

TEST(Scharr, EqualsOpenCV) {
  Image<u8> src = random_image<u8>(64, 48, 1, 5);
  for (auto [dx, dy] : {std::pair{1, 0}, {0, 1}}) {
    Image<s16> ours = scharr<s16, u8>(src.view(), dx, dy);
    cv::Mat theirs;
    cv::Scharr(as_mat(src), theirs, CV_16S, dx, dy);
    EXPECT_EQ(compare<s16>(ours.view(), theirs).max_abs, 0);
  }
}

TEST(Laplacian, EqualsOpenCVEveryAperture) {
  Image<u8> src = random_image<u8>(71, 45, 1, 6);
  for (int ksize : {1, 3, 5, 7}) {
    Image<s16> ours = laplacian<s16, u8>(src.view(), ksize);
    cv::Mat theirs;
    cv::Laplacian(as_mat(src), theirs, CV_16S, ksize);
    EXPECT_EQ(compare<s16>(ours.view(), theirs).max_abs, 0) << ksize;
    Image<f32> srcf = random_image<f32>(50, 30, 1, 9, -1, 1);
    Image<f32> oursf = laplacian<f32, f32>(srcf.view(), ksize);
    cv::Laplacian(as_mat(srcf), theirs, CV_32F, ksize);
    // Sums of ±1-scale values in a different order: tiny absolute differences near zero.
    const auto d = compare<f32>(oursf.view(), theirs);
    EXPECT_LT(d.max_abs, 1e-4 * 64) << ksize;
  }
}

TEST(Roberts, Definition) {
  Image<u8> src = random_image<u8>(9, 7, 1, 8);
  Image<s16> gx = roberts<s16, u8>(src.view(), 1, 0);
  Image<s16> gy = roberts<s16, u8>(src.view(), 0, 1);
  for (Index y = 0; y + 1 < 7; ++y)
    for (Index x = 0; x + 1 < 9; ++x) {
      EXPECT_EQ(gx.at(x, y), int(src.at(x, y)) - int(src.at(x + 1, y + 1)));
      EXPECT_EQ(gy.at(x, y), int(src.at(x + 1, y)) - int(src.at(x, y + 1)));
    }
}

TEST(Prewitt, EqualsFilter2DWithPrewittKernel) {
  Image<u8> src = random_image<u8>(33, 21, 1, 10);
  Image<s16> ours = prewitt<s16, u8>(src.view(), 1, 0);
  cv::Mat k = (cv::Mat_<float>(3, 3) << -1, 0, 1, -1, 0, 1, -1, 0, 1), theirs;
  cv::filter2D(as_mat(src), theirs, CV_16S, k);
  EXPECT_EQ(compare<s16>(ours.view(), theirs).max_abs, 0);
}

TEST(Gradient, MagnitudeAndDirection) {
  Image<f32> gx(2, 1), gy(2, 1);
  gx.at(0, 0) = 3, gy.at(0, 0) = -4, gx.at(1, 0) = 0, gy.at(1, 0) = 1;
  Image<f32> l2 = gradient_magnitude<f32>(gx.view(), gy.view(), GradientNorm::L2);
  Image<f32> l1 = gradient_magnitude<f32>(gx.view(), gy.view(), GradientNorm::L1);
  Image<f32> dir = gradient_direction<f32>(gx.view(), gy.view());
  EXPECT_FLOAT_EQ(l2.at(0, 0), 5);
  EXPECT_FLOAT_EQ(l1.at(0, 0), 7);
  EXPECT_NEAR(dir.at(1, 0), M_PI / 2, 1e-6);
  EXPECT_NEAR(dir.at(0, 0), 2 * M_PI - std::atan2(4.0, 3.0), 1e-6);
}

TEST(DifferenceOfGaussians, IsBlurMinusBlur) {
  Image<u8> src = random_image<u8>(30, 20, 1, 12);
  Image<f32> dog = difference_of_gaussians<u8>(src.view(), 1.0, 2.0);
  cv::Mat f, a, b;
  as_mat(src).convertTo(f, CV_32F);
  cv::GaussianBlur(f, a, cv::Size(0, 0), 1.0);
  cv::GaussianBlur(f, b, cv::Size(0, 0), 2.0);
  cv::Mat d = a - b;
  EXPECT_LT(compare<f32>(dog.view(), d).max_abs, 1e-3);
}

TEST(Sobel, BadArguments) {
  Image<u8> src(8, 8, 1);
  EXPECT_THROW((sobel<s16, u8>(src.view(), 1, 0, 4)), vc::Error);
  EXPECT_THROW((sobel<s16, u8>(src.view(), 0, 0, 3)), vc::Error);
  EXPECT_THROW((sobel<s16, u8>(src.view(), 3, 0, 3)), vc::Error);
  EXPECT_THROW((scharr<s16, u8>(src.view(), 1, 1)), vc::Error);
  EXPECT_THROW((laplacian<s16, u8>(src.view(), 2)), vc::Error);
}

// The exact 16-bit integer path (u8 -> s16 / u8, unit scale) against the scalar f32
// correlation reference with the same 2D kernel: byte-equal for Sobel 1/3/5, Scharr, Laplacian
// 1/3/5, on a sub-view of odd width, 1-4 channels, every border, at 1 and 2 threads.
// Narrow images: all or most pixels are border pixels of the integer path (summed through the
// border map rather than by the vector kernel).
TEST(Sobel, IntegerPathNarrowImages) {
  for (Index w : {1, 2, 3, 4, 5, 6, 7})
    for (int ks : {3, 5})
      for (Border b : {Border::Constant, Border::Replicate, Border::Reflect, Border::Reflect101,
                       Border::Wrap}) {
        Image<u8> src = random_image<u8>(w, 9, 1, 140u + unsigned(w));
        const SeparableKernel k = derivative_kernels(1, 1, ks);
        Image<s16> ref(w, 9, 1), fast(w, 9, 1);
        correlate_reference<u8, s16>(src.view(), ref.view(), outer_kernel(k.x, k.y),
                                     FilterOptions{b});
        DerivOptions o;
        o.border = b;
        sobel<u8, s16>(src.view(), fast.view(), 1, 1, ks, o);
        EXPECT_TRUE(vc::test::same_pixels<s16>(ref.view(), fast.view()))
            << w << " " << ks << " " << to_string(b);
      }
}

TEST(Sobel, IntegerPathEqualsReference) {
  for (int ch : {1, 2, 3, 4}) {
    Image<u8> big = random_image<u8>(77, 31, ch, 120u + unsigned(ch));
    ImageView<const u8> src = big.view().sub({4, 2, 67, 27});
    for (Border b :
         {Border::Constant, Border::Replicate, Border::Reflect, Border::Reflect101, Border::Wrap}) {
      for (int t : {1, 2}) {
        set_threads(t);
        DerivOptions o;
        o.border = b;
        for (int ks : {1, 3, 5})
          for (auto [dx, dy] : {std::pair{1, 0}, {0, 1}, {1, 1}, {2, 0}}) {
            if (ks == 1 && dx + dy > 1) continue;
            const SeparableKernel k = derivative_kernels(dx, dy, ks);
            Image<s16> ref(67, 27, ch), fast(67, 27, ch);
            correlate_reference<u8, s16>(src, ref.view(), outer_kernel(k.x, k.y), FilterOptions{b});
            sobel<u8, s16>(src, fast.view(), dx, dy, ks, o);
            EXPECT_TRUE(vc::test::same_pixels<s16>(ref.view(), fast.view()))
                << ks << " " << dx << dy << " " << to_string(b);
            Image<u8> ref8(67, 27, ch), fast8(67, 27, ch);  // u8 out saturates
            correlate_reference<u8, u8>(src, ref8.view(), outer_kernel(k.x, k.y), FilterOptions{b});
            sobel<u8, u8>(src, fast8.view(), dx, dy, ks, o);
            EXPECT_TRUE(vc::test::same_pixels<u8>(ref8.view(), fast8.view())) << ks;
          }
        for (int dx : {0, 1}) {
          Image<s16> ref(67, 27, ch), fast(67, 27, ch);
          const Kernel k =
              dx ? outer_kernel({-1, 0, 1}, {3, 10, 3}) : outer_kernel({3, 10, 3}, {-1, 0, 1});
          correlate_reference<u8, s16>(src, ref.view(), k, FilterOptions{b});
          sobel<u8, s16>(src, fast.view(), dx, 1 - dx, -1, o);
          EXPECT_TRUE(vc::test::same_pixels<s16>(ref.view(), fast.view())) << "scharr";
        }
        for (int ks : {1, 3, 5}) {
          Kernel k;
          if (ks == 1) k = Kernel(3, 3, {0, 1, 0, 1, -4, 1, 0, 1, 0});
          if (ks == 3) k = Kernel(3, 3, {2, 0, 2, 0, -8, 0, 2, 0, 2});
          if (ks == 5) {
            const SeparableKernel kd = derivative_kernels(2, 0, 5);
            k = outer_kernel(kd.x, kd.y);
            const Kernel ky = outer_kernel(kd.y, kd.x);
            for (std::size_t i = 0; i < k.values.size(); ++i) k.values[i] += ky.values[i];
          }
          Image<s16> ref(67, 27, ch), fast(67, 27, ch);
          correlate_reference<u8, s16>(src, ref.view(), k, FilterOptions{b});
          laplacian<u8, s16>(src, fast.view(), ks, o);
          EXPECT_TRUE(vc::test::same_pixels<s16>(ref.view(), fast.view())) << "laplacian " << ks;
        }
      }
    }
  }
  set_threads(0);
}

}  // namespace
}  // namespace vc::imgproc
