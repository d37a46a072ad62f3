// bilateral_filter against cv::bilateralFilter (u8, 1 and 3 channels).
#include "vc/imgproc/bilateral.hpp"

#include <opencv2/imgproc.hpp>

#include "../support/hwy_targets.hpp"
#include "filter_test_util.hpp"
#include "vc/core/parallel.hpp"

namespace vc::imgproc {
namespace {

TEST(Bilateral, U8WithinOneOfOpenCV) {
  for (int ch : {1, 3})
    for (auto [d, sc, ss] : {std::tuple{5, 30.0, 2.0}, {9, 75.0, 75.0}, {0, 20.0, 3.0}}) {
      Image<u8> src =
          ch == 1 ? vc::test::test_scene(70, 50, 5) : vc::test::random_image<u8>(70, 50, 3, 60);
      Image<u8> ours = bilateral_filter(src.view(), d, sc, ss);
      cv::Mat theirs;
      cv::bilateralFilter(vc::test::as_mat(src), theirs, d, sc, ss);
      // Same weights (f32 tables of the same exp values); OpenCV's SIMD loop sums the taps in
      // another order, so a quotient lying within float rounding of .5 can round the other way.
      const auto diff = vc::test::compare<u8>(ours.view(), theirs);
      EXPECT_LE(diff.max_abs, 1) << d << " " << ch;
      EXPECT_LT(double(diff.count) / double(diff.total), 0.01) << d << " " << ch;
    }
}

TEST(Bilateral, FlatImageUnchangedAndBadArguments) {
  Image<u8> flat(20, 20, 1);
  for (Index y = 0; y < 20; ++y)
    for (Index x = 0; x < 20; ++x) flat.at(x, y) = 77;
  Image<u8> out = bilateral_filter(flat.view(), 7, 10, 10);
  EXPECT_TRUE(vc::test::same_pixels<u8>(flat.view(), out.view()));
  Image<u8> two(4, 4, 2);
  EXPECT_THROW(bilateral_filter(two.view(), 5, 10, 10), vc::Error);
}

// The SIMD paths (grey and RGB) against the per-pixel reference, on every Highway target
// (AVX-512 looks the grey colour weights up in registers, the others gather): byte-equal (same
// tables, same order of the float sums, no fused multiply-add) on a sub-view of odd width,
// every border (Constant: the kernels on the interior, the reference on the frame), several
// diameters, at 1 and 2 threads.
TEST(Bilateral, SimdEqualsReference) {
  vc::test::for_each_target([] {
    for (int ch : {1, 3}) {
      Image<u8> big = vc::test::random_image<u8>(91, 45, ch, 61);
      ImageView<const u8> src = big.view().sub({2, 3, 83, 40});
      for (Border b :
           {Border::Replicate, Border::Reflect, Border::Reflect101, Border::Wrap, Border::Constant})
        for (auto [d, sc, ss] : {std::tuple{9, 75.0, 75.0}, {5, 10.0, 2.0}, {0, 30.0, 4.0}}) {
          Image<u8> ref = bilateral_filter_reference(src, d, sc, ss, b);
          for (int t : {1, 2}) {
            set_threads(t);
            Image<u8> fast = bilateral_filter(src, d, sc, ss, b);
            EXPECT_TRUE(vc::test::same_pixels<u8>(ref.view(), fast.view()))
                << to_string(b) << " d" << d << " t" << t << " ch" << ch;
          }
        }
    }
  });
  set_threads(0);
}

// The fast paths compute each pair's weight once, in blocks of 256 columns and bands of 64+
// rows (the weight rows of the pixels above kept per block): on a picture wider than a block
// and taller than a band, at odd sizes in a sub-view, grey and RGB, Reflect101 and Constant,
// on every Highway target, they still equal the reference byte for byte, at 1 and 2 threads;
// a radius whose disc has more than 1024 taps takes the per-tap row kernels, also equal; and
// a Constant-border image no larger than the frame is the reference's.
TEST(Bilateral, BlocksEqualReference) {
  vc::test::for_each_target([] {
    for (int ch : {1, 3}) {
      Image<u8> big = vc::test::random_image<u8>(309, 161, ch, 62);
      ImageView<const u8> src = big.view().sub({5, 4, 301, 151});
      for (Border b : {Border::Reflect101, Border::Constant})
        for (auto [d, sc, ss] : {std::tuple{9, 75.0, 75.0}, {7, 20.0, 3.0}}) {
          Image<u8> ref = bilateral_filter_reference(src, d, sc, ss, b);
          for (int t : {1, 2}) {
            set_threads(t);
            Image<u8> fast = bilateral_filter(src, d, sc, ss, b);
            EXPECT_TRUE(vc::test::same_pixels<u8>(ref.view(), fast.view()))
                << "d" << d << " t" << t << " ch" << ch << " " << to_string(b);
          }
        }
      set_threads(0);
      ImageView<const u8> small = big.view().sub({0, 0, 61, 47});
      for (Border b : {Border::Reflect, Border::Constant}) {
        Image<u8> ref = bilateral_filter_reference(small, 41, 30, 10, b);  // > 1024 taps
        Image<u8> fast = bilateral_filter(small, 41, 30, 10, b);
        EXPECT_TRUE(vc::test::same_pixels<u8>(ref.view(), fast.view())) << ch;
      }
      ImageView<const u8> tiny = big.view().sub({1, 1, 8, 30});  // narrower than 2r
      Image<u8> ref = bilateral_filter_reference(tiny, 9, 75, 75, Border::Constant);
      Image<u8> fast = bilateral_filter(tiny, 9, 75, 75, Border::Constant);
      EXPECT_TRUE(vc::test::same_pixels<u8>(ref.view(), fast.view())) << ch;
    }
  });
}

}  // namespace
}  // namespace vc::imgproc
