// box_filter (running sums) against cv::blur / cv::boxFilter and against the direct reference.
#include "vc/imgproc/box.hpp"

#include <opencv2/imgproc.hpp>

#include "filter_test_util.hpp"
#include "vc/core/parallel.hpp"

namespace vc::imgproc {
namespace {

using vc::test::as_mat;
using vc::test::compare;
using vc::test::random_image;

TEST(Box, BlurU8AsOpenCV) {
  for (int ch : {1, 3}) {
    Image<u8> src = random_image<u8>(83, 47, ch, 30u + unsigned(ch));
    for (Index k : {3, 5, 9, 4}) {
      Image<u8> ours = box_blur<u8>(src.view(), k);
      cv::Mat theirs;
      cv::blur(as_mat(src), theirs, cv::Size(int(k), int(k)));
      // OpenCV divides by multiplying with a 16-bit reciprocal for small windows (rounding
      // half up); here sum / (k·k) rounds half to even in double. For odd k·k there are no ties
      // and the results agree; for even areas a tie may go the other way: within 1.
      const auto d = compare<u8>(ours.view(), theirs);
      if (k % 2)
        EXPECT_EQ(d.max_abs, 0) << k;
      else
        EXPECT_LE(d.max_abs, 1) << k;
    }
  }
}

TEST(Box, UnnormalisedSumsAndF32) {
  Image<u8> src = random_image<u8>(40, 30, 1, 33);
  Image<u16> ours = box_filter<u16, u8>(src.view(), 5, 3, false);
  cv::Mat theirs;
  cv::boxFilter(as_mat(src), theirs, CV_16U, cv::Size(5, 3), cv::Point(-1, -1), false);
  EXPECT_EQ(compare<u16>(ours.view(), theirs).max_abs, 0);
  Image<f32> f = random_image<f32>(40, 30, 1, 34, 0, 1);
  Image<f32> of = box_blur<f32>(f.view(), 7);
  cv::blur(as_mat(f), theirs, cv::Size(7, 7));
  EXPECT_LT(compare<f32>(of.view(), theirs).max_abs, 1e-5);
}

TEST(Box, RunningSumsEqualDirectReferenceEveryBorder) {
  Image<s16> src = random_image<s16>(37, 29, 2, 35, -500, 500);
  for (Border b :
       {Border::Constant, Border::Replicate, Border::Reflect, Border::Reflect101, Border::Wrap}) {
    Image<f32> ref(37, 29, 2);
    box_filter_reference<s16, f32>(src.view(), ref.view(), 6, 5, true, b, 7);
    for (int t : {1, 2}) {
      set_threads(t);
      Image<f32> fast(37, 29, 2);
      box_filter<s16, f32>(src.view(), fast.view(), 6, 5, true, b, 7);
      EXPECT_TRUE(vc::test::same_pixels<f32>(ref.view(), fast.view())) << to_string(b);
    }
  }
  set_threads(0);
}

TEST(Box, WindowLargerThanImage) {
  Image<u8> src = random_image<u8>(5, 4, 1, 36);
  Image<u8> ours = box_blur<u8>(src.view(), 11);
  cv::Mat theirs;
  cv::blur(as_mat(src), theirs, cv::Size(11, 11));
  EXPECT_EQ(compare<u8>(ours.view(), theirs).max_abs, 0);
}

TEST(Box, BadArguments) {
  Image<u8> src(4, 4, 1);
  EXPECT_THROW(box_blur<u8>(src.view(), 0), vc::Error);
  EXPECT_THROW((box_filter<u8, u8>(src.view(), 3, -1)), vc::Error);
}

// The u8 -> u8 fast path (u16 column sums, fixed-point division) against the direct
// reference: byte-equal on odd widths, sub-views (strides that are not the width), 1-4
// channels, every border (Constant with a value), windows square or not, odd or even, at
// 1 and 2 threads; kw > 15 takes the general path and must agree too.
TEST(Box, U8FastPathEqualsReference) {
  const std::vector<std::pair<Index, Index>> windows = {{3, 3}, {5, 5},  {4, 6},  {1, 7},
                                                        {7, 1}, {15, 3}, {17, 5}, {2, 2}};
  for (int ch : {1, 2, 3, 4}) {
    Image<u8> big = random_image<u8>(61, 40, ch, 70u + unsigned(ch));
    ImageView<const u8> src = big.view().sub({3, 2, 53, 31});  // odd width, inner stride
    for (Border b :
         {Border::Constant, Border::Replicate, Border::Reflect, Border::Reflect101, Border::Wrap})
      for (auto [kw, kh] : windows) {
        Image<u8> ref(53, 31, ch);
        box_filter_reference<u8, u8>(src, ref.view(), kw, kh, true, b, 9);
        for (int t : {1, 2}) {
          set_threads(t);
          Image<u8> fast(53, 31, ch);
          box_filter<u8, u8>(src, fast.view(), kw, kh, true, b, 9);
          EXPECT_TRUE(vc::test::same_pixels<u8>(ref.view(), fast.view()))
              << ch << " " << to_string(b) << " " << kw << "x" << kh << " t" << t;
        }
        Image<u8> ref_sum(53, 31, ch), fast_sum(53, 31, ch);  // unnormalised: saturating sums
        box_filter_reference<u8, u8>(src, ref_sum.view(), kw, kh, false, b, 9);
        box_filter<u8, u8>(src, fast_sum.view(), kw, kh, false, b, 9);
        EXPECT_TRUE(vc::test::same_pixels<u8>(ref_sum.view(), fast_sum.view())) << kw;
      }
  }
  set_threads(0);
}

}  // namespace
}  // namespace vc::imgproc
