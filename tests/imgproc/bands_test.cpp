// The fast paths split the rows into fixed bands (each band re-reads the rows around it); the
// band size is chosen from the row width, so small test images fit in one band. These tall,
// narrow images give every kernel several bands (and band joins) and hold the result to the
// scalar reference at 1 and 2 threads.
#include <gtest/gtest.h>

#include "filter_test_util.hpp"
#include "vc/core/parallel.hpp"
#include "vc/imgproc/canny.hpp"
#include "vc/imgproc/filter.hpp"
#include "vc/imgproc/gaussian.hpp"
#include "vc/imgproc/gradient.hpp"
#include "vc/imgproc/kernel.hpp"

namespace vc::imgproc {
namespace {

using vc::test::random_image;
using vc::test::same_pixels;

constexpr Index kW = 41, kH = 3400;  // ≥ 3 bands for every grain in use (≤ 65536 / 41 rows)

TEST(Bands, BoxMedianSobelDirectFilterEqualReferences) {
  Image<u8> src = random_image<u8>(kW, kH, 1, 201);
  Image<u8> box_ref(kW, kH, 1), med3_ref(kW, kH, 1), med5_ref(kW, kH, 1), f_ref(kW, kH, 1);
  Image<s16> sob_ref(kW, kH, 1);
  box_filter_reference<u8, u8>(src.view(), box_ref.view(), 5, 5, true, Border::Reflect101, 0);
  median_blur_reference<u8>(src.view(), med3_ref.view(), 3);
  median_blur_reference<u8>(src.view(), med5_ref.view(), 5);
  const SeparableKernel k = derivative_kernels(1, 0, 3);
  correlate_reference<u8, s16>(src.view(), sob_ref.view(), outer_kernel(k.x, k.y), FilterOptions{});
  const Kernel k3(3, 3, {0.06f, 0.1f, 0.05f, 0.1f, 0.4f, 0.1f, 0.05f, 0.1f, 0.05f});
  correlate_reference<u8, u8>(src.view(), f_ref.view(), k3, FilterOptions{});
  for (int t : {1, 2}) {
    set_threads(t);
    Image<u8> box(kW, kH, 1), med3(kW, kH, 1), med5(kW, kH, 1), f(kW, kH, 1);
    Image<s16> sob(kW, kH, 1);
    box_filter<u8, u8>(src.view(), box.view(), 5, 5);
    median_blur<u8>(src.view(), med3.view(), 3);
    median_blur<u8>(src.view(), med5.view(), 5);
    sobel<u8, s16>(src.view(), sob.view(), 1, 0, 3);
    correlate<u8, u8>(src.view(), f.view(), k3);
    EXPECT_TRUE(same_pixels<u8>(box_ref.view(), box.view())) << t;
    EXPECT_TRUE(same_pixels<u8>(med3_ref.view(), med3.view())) << t;
    EXPECT_TRUE(same_pixels<u8>(med5_ref.view(), med5.view())) << t;
    EXPECT_TRUE(same_pixels<s16>(sob_ref.view(), sob.view())) << t;
    EXPECT_TRUE(same_pixels<u8>(f_ref.view(), f.view())) << t;
  }
  set_threads(0);
}

TEST(Bands, CannyAndBilateralEqualReferences) {
  Image<u8> scene = vc::test::test_scene(kW, kH, 9);
  Image<u8> src = gaussian_blur<u8>(scene.view(), 1.0);
  const Image<u8> canny_ref = canny_reference(src.view(), 20, 60);
  const Image<u8> bil_ref = bilateral_filter_reference(src.view(), 5, 30, 2);
  Index edges = 0;  // the map must not be trivially empty
  for (Index y = 0; y < kH; ++y)
    for (Index x = 0; x < kW; ++x) edges += canny_ref.at(x, y) != 0;
  EXPECT_GT(edges, 1000);
  for (int t : {1, 2}) {
    set_threads(t);
    EXPECT_TRUE(same_pixels<u8>(canny_ref.view(), canny(src.view(), 20, 60).view())) << t;
    EXPECT_TRUE(same_pixels<u8>(bil_ref.view(), bilateral_filter(src.view(), 5, 30, 2).view()))
        << t;
  }
  set_threads(0);
}

}  // namespace
}  // namespace vc::imgproc
