// median_blur against cv::medianBlur (exact: a median is one of the inputs) and the SIMD and
// histogram paths against the nth_element reference.
#include "vc/imgproc/median.hpp"

#include <opencv2/imgproc.hpp>

#include "../support/hwy_targets.hpp"
#include "filter_test_util.hpp"
#include "vc/core/parallel.hpp"

namespace vc::imgproc {
namespace {

using vc::test::as_mat;
using vc::test::compare;
using vc::test::random_image;

TEST(Median, U8EqualsOpenCV) {
  for (int ch : {1, 3})
    for (int k : {3, 5, 7, 11}) {
      Image<u8> src = random_image<u8>(67, 45, ch, 40u + unsigned(k));
      Image<u8> ours = median_blur<u8>(src.view(), k);
      cv::Mat theirs;
      cv::medianBlur(as_mat(src), theirs, k);
      EXPECT_EQ(compare<u8>(ours.view(), theirs).max_abs, 0) << "k=" << k << " ch=" << ch;
    }
}

TEST(Median, U16AndF32EqualOpenCV) {
  for (int k : {3, 5}) {
    Image<u16> a = random_image<u16>(50, 33, 1, 50, 0, 65535);
    cv::Mat theirs;
    cv::medianBlur(as_mat(a), theirs, k);
    EXPECT_EQ(compare<u16>(median_blur<u16>(a.view(), k).view(), theirs).max_abs, 0);
    Image<f32> f = random_image<f32>(50, 33, 1, 51, -1, 1);
    cv::medianBlur(as_mat(f), theirs, k);
    EXPECT_EQ(compare<f32>(median_blur<f32>(f.view(), k).view(), theirs).max_abs, 0);
  }
}

TEST(Median, FastPathsEqualReference) {
  Image<s16> s = random_image<s16>(45, 37, 2, 52, -1000, 1000);
  for (int k : {3, 5, 7}) {
    Image<s16> ref(45, 37, 2);
    median_blur_reference<s16>(s.view(), ref.view(), k);
    EXPECT_TRUE(vc::test::same_pixels<s16>(ref.view(), median_blur<s16>(s.view(), k).view()));
  }
  Image<u8> u = random_image<u8>(80, 41, 1, 53);
  for (int k : {3, 5, 9, 15}) {
    Image<u8> ref(80, 41, 1);
    median_blur_reference<u8>(u.view(), ref.view(), k);
    for (int t : {1, 2}) {
      set_threads(t);
      EXPECT_TRUE(vc::test::same_pixels<u8>(ref.view(), median_blur<u8>(u.view(), k).view())) << k;
    }
  }
  set_threads(0);
  // Narrow images: every pixel, or all but a few, is a border pixel.
  for (Index w : {1, 2, 3, 4, 5, 6, 9})
    for (int k : {3, 5}) {
      Image<u8> u = random_image<u8>(w, 7, 2, 99u + unsigned(w));
      Image<u8> ref(w, 7, 2), fast(w, 7, 2);
      median_blur_reference<u8>(u.view(), ref.view(), k);
      median_blur<u8>(u.view(), fast.view(), k);
      EXPECT_TRUE(vc::test::same_pixels<u8>(ref.view(), fast.view())) << w << " " << k;
    }
}

TEST(Median, BadArguments) {
  Image<u8> src(5, 5, 1);
  EXPECT_THROW(median_blur<u8>(src.view(), 4), vc::Error);
  EXPECT_THROW(median_blur<u8>(src.view(), 0), vc::Error);
}

// The straight-line 3x3 / 5x5 networks against nth_element: every type, 1-4 channels,
// a sub-view of odd width (inner stride), at 1 and 2 threads; values with many ties.
TEST(Median, NetworksEqualReferenceOnSubViews) {
  for (int ch : {1, 2, 3, 4})
    for (int k : {3, 5}) {
      Image<u8> big = random_image<u8>(150, 33, ch, 90u + unsigned(ch));
      ImageView<const u8> v = big.view().sub({5, 1, 139, 30});
      Image<u8> ref(139, 30, ch);
      median_blur_reference<u8>(v, ref.view(), k);
      Image<f32> bigf = random_image<f32>(150, 33, ch, 95u + unsigned(ch), -3, 3);
      ImageView<const f32> vf = bigf.view().sub({5, 1, 139, 30});
      Image<f32> reff(139, 30, ch);
      median_blur_reference<f32>(vf, reff.view(), k);
      Image<u16> bigw = random_image<u16>(150, 33, ch, 97u + unsigned(ch), 0, 8);  // ties
      ImageView<const u16> vw = bigw.view().sub({5, 1, 139, 30});
      Image<u16> refw(139, 30, ch);
      median_blur_reference<u16>(vw, refw.view(), k);
      for (int t : {1, 2}) {
        set_threads(t);
        Image<u8> fast(139, 30, ch);
        median_blur<u8>(v, fast.view(), k);
        EXPECT_TRUE(vc::test::same_pixels<u8>(ref.view(), fast.view())) << k << " " << ch;
        Image<f32> fastf(139, 30, ch);
        median_blur<f32>(vf, fastf.view(), k);
        EXPECT_TRUE(vc::test::same_pixels<f32>(reff.view(), fastf.view())) << k << " " << ch;
        Image<u16> fastw(139, 30, ch);
        median_blur<u16>(vw, fastw.view(), k);
        EXPECT_TRUE(vc::test::same_pixels<u16>(refw.view(), fastw.view())) << k << " " << ch;
      }
    }
  set_threads(0);
}

// Destinations of 16 MiB and more: the 3x3 integer path writes two rows at a time with
// streaming stores (aligned rows, and a head before the first aligned vector otherwise);
// chunks of an odd number of rows end with a single-row call. Every Highway target, 1 and 2
// threads, a whole image and sub-view destinations, against nth_element.
TEST(Median, LargeDestinationsEqualReference) {
  const Index n = 4100;
  Image<u8> src = random_image<u8>(n, n, 1, 301u);
  Image<u8> ref(n, n, 1);
  median_blur_reference<u8>(src.view(), ref.view(), 3);
  Image<u16> srcw = random_image<u16>(2900, 2901, 1, 302u, 0, 40);  // ties
  Image<u16> refw(2900, 2901, 1);
  median_blur_reference<u16>(srcw.view(), refw.view(), 3);
  Image<u8> big(n + 80, n + 9, 1);
  Image<u16> bigw(2900 + 40, 2901 + 5, 1);
  vc::test::for_each_target([&] {
    for (int t : {1, 2}) {
      set_threads(t);
      Image<u8> fast(n, n, 1);
      median_blur<u8>(src.view(), fast.view(), 3);
      EXPECT_TRUE(vc::test::same_pixels<u8>(ref.view(), fast.view())) << t;
      for (Index x0 : {64, 3}) {
        ImageView<u8> sub = big.view().sub({x0, 5, n, n});
        median_blur<u8>(src.view(), sub, 3);
        EXPECT_TRUE(vc::test::same_pixels<u8>(ref.view(), ImageView<const u8>(sub)))
            << t << " " << x0;
      }
      ImageView<u16> subw = bigw.view().sub({7, 3, 2900, 2901});
      median_blur<u16>(srcw.view(), subw, 3);
      EXPECT_TRUE(vc::test::same_pixels<u16>(refw.view(), ImageView<const u16>(subw))) << t;
    }
  });
  set_threads(0);
}

}  // namespace
}  // namespace vc::imgproc
