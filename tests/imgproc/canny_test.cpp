// Canny against cv::Canny: the same stages in the same integer arithmetic, so the edge maps
// are expected to agree on every pixel; the test requires >= 99% (the bar) and also
// reports the exact count. NMS and hysteresis against their definitions.
#include "vc/imgproc/canny.hpp"

#include <opencv2/imgproc.hpp>

#include "../support/hwy_targets.hpp"
#include "filter_test_util.hpp"
#include "vc/core/parallel.hpp"
#include "vc/imgproc/gaussian.hpp"
#include "vc/imgproc/gradient.hpp"
#include "vc/imgproc/nms.hpp"

namespace vc::imgproc {
namespace {

using vc::test::as_mat;
using vc::test::compare;

struct CannyCase {
  double low, high;
  int aperture;
  bool l2;
};

class CannyOracle : public ::testing::TestWithParam<CannyCase> {};

TEST_P(CannyOracle, AgreesWithOpenCV) {
  const auto c = GetParam();
  Image<u8> scene = vc::test::test_scene(160, 120, 3);
  Image<u8> src = gaussian_blur<u8>(scene.view(), 1.0);
  Image<u8> ours = canny(src.view(), c.low, c.high, CannyOptions{c.aperture, c.l2});
  cv::Mat theirs;
  cv::Canny(as_mat(src), theirs, c.low, c.high, c.aperture, c.l2);
  const auto d = compare<u8>(ours.view(), theirs);
  EXPECT_GE(1.0 - double(d.count) / double(d.total), 0.99);
  // Every aperture: equal on every pixel. Aperture 7 too, on a full-contrast picture: OpenCV
  // scales its Sobel by 1/16 (rounded to s16) and divides the thresholds by 16, and so do we.
  EXPECT_EQ(d.count, 0) << "pixels differing from cv::Canny";
  // Not a trivial map: some edges and many non-edges.
  EXPECT_GT(cv::countNonZero(theirs), 100);
}

INSTANTIATE_TEST_SUITE_P(
    Params, CannyOracle,
    ::testing::Values(CannyCase{50, 150, 3, false}, CannyCase{20, 60, 3, true},
                      CannyCase{150, 50, 3, false},  // swapped
                      CannyCase{200, 600, 5, false}, CannyCase{100, 400, 5, true},
                      CannyCase{1500, 4000, 7, false}, CannyCase{1000, 3000, 7, true},
                      CannyCase{15000, 40000, 7, false}, CannyCase{10000, 30000, 7, true}));

// Aperture 7 is Canny on the Sobel derivatives scaled by 1/16 (rounded half to even into
// s16) with the thresholds divided by 16: canny(src) equals canny(dx, dy) given those, and
// cv::Canny on a three-channel picture (the multi-channel path) equals ours.
TEST(Canny, Aperture7ScalesDerivativesAndThresholds) {
  Image<u8> scene = vc::test::test_scene(151, 97, 5);
  Image<u8> src = gaussian_blur<u8>(scene.view(), 1.0);
  DerivOptions d;
  d.border = Border::Replicate;
  d.scale = 1.0 / 16;
  const Image<s16> dx = sobel<s16, u8>(src.view(), 1, 0, 7, d);
  const Image<s16> dy = sobel<s16, u8>(src.view(), 0, 1, 7, d);
  for (bool l2 : {false, true}) {
    const double low = l2 ? 8000 : 12000, high = l2 ? 24000 : 36000;
    const Image<u8> a = canny(src.view(), low, high, CannyOptions{7, l2});
    const Image<u8> b = canny(dx.view(), dy.view(), low / 16, high / 16, l2);
    EXPECT_TRUE(vc::test::same_pixels<u8>(a.view(), b.view())) << l2;
    EXPECT_GT(cv::countNonZero(as_mat(a)), 100);
  }
  Image<u8> rgb(src.width(), src.height(), 3);
  for (Index y = 0; y < src.height(); ++y)
    for (Index x = 0; x < src.width(); ++x)
      for (int c = 0; c < 3; ++c) rgb.at(x, y, c) = src.at((x + 5 * c) % src.width(), y);
  const Image<u8> ours = canny(rgb.view(), 12000, 36000, CannyOptions{7, false});
  cv::Mat theirs;
  cv::Canny(as_mat(rgb), theirs, 12000, 36000, 7, false);
  EXPECT_EQ(compare<u8>(ours.view(), theirs).count, 0);
}

TEST(Canny, NoiseImageAndThreadCounts) {
  Image<u8> src = vc::test::random_image<u8>(203, 101, 1, 4);
  set_threads(1);
  Image<u8> a = canny(src.view(), 300, 600);
  set_threads(2);
  Image<u8> b = canny(src.view(), 300, 600);
  set_threads(0);
  EXPECT_TRUE(vc::test::same_pixels<u8>(a.view(), b.view()));
  cv::Mat theirs;
  cv::Canny(as_mat(src), theirs, 300, 600);
  EXPECT_EQ(compare<u8>(a.view(), theirs).count, 0);
}

// The banded path (three-row magnitude ring per band, 32-bit magnitudes, per-band seeds)
// against the plain reference: equal bytes for every aperture and norm, on a sub-view of odd
// width, at 1 and 2 threads, including thresholds that make long hysteresis chains.
TEST(Canny, BandedEqualsReference) {
  Image<u8> scene = vc::test::test_scene(233, 151, 7);
  Image<u8> blurred = gaussian_blur<u8>(scene.view(), 1.0);
  ImageView<const u8> src = blurred.view().sub({3, 2, 221, 143});
  for (int ap : {3, 5, 7})
    for (bool l2 : {false, true})
      for (auto [lo, hi] : {std::pair{10.0, 30.0}, {50.0, 150.0}, {400.0, 2000.0}}) {
        const double s = ap == 3 ? 1 : ap == 5 ? 8 : 40;
        const CannyOptions o{ap, l2};
        Image<u8> ref = canny_reference(src, lo * s, hi * s, o);
        for (int t : {1, 2}) {
          set_threads(t);
          Image<u8> fast = canny(src, lo * s, hi * s, o);
          EXPECT_TRUE(vc::test::same_pixels<u8>(ref.view(), fast.view()))
              << ap << " " << l2 << " " << lo << " t" << t;
        }
      }
  set_threads(0);
}

// Several row bands (each grows edges through its own rows and defers what reaches another
// band's): a picture tall enough for five bands, whose bar and disc edges and noise chains
// cross the band boundaries, on every Highway target, at 1 and 2 threads, equal to the
// reference byte for byte.
TEST(Canny, BandsGrowAcrossBoundariesAsReference) {
  Image<u8> scene = vc::test::test_scene(157, 1000, 9);
  Image<u8> blurred = gaussian_blur<u8>(scene.view(), 0.7);
  ImageView<const u8> src = blurred.view().sub({0, 1, 157, 997});
  vc::test::for_each_target([&] {
    for (auto [lo, hi] : {std::pair{5.0, 40.0}, {20.0, 60.0}, {50.0, 150.0}})
      for (bool l2 : {false, true}) {
        const CannyOptions o{3, l2};
        Image<u8> ref = canny_reference(src, lo, hi, o);
        for (int t : {1, 2}) {
          set_threads(t);
          Image<u8> fast = canny(src, lo, hi, o);
          EXPECT_TRUE(vc::test::same_pixels<u8>(ref.view(), fast.view()))
              << lo << " " << l2 << " t" << t;
        }
      }
  });
  set_threads(0);
}

TEST(Canny, BadArguments) {
  Image<u8> src(8, 8, 1);
  EXPECT_THROW(canny(src.view(), 1, 2, CannyOptions{4, false}), vc::Error);
  EXPECT_THROW(canny(src.view(), 1, 2, CannyOptions{1, false}), vc::Error);
  EXPECT_THROW(canny(src.view(), std::nan(""), 2), vc::Error);
}

TEST(Nms, KeepsRidgeOnly) {
  // A vertical ridge of magnitude: gradient along x, so only the column maximum stays.
  Image<f32> m(5, 3), gx(5, 3), gy(5, 3);
  const float prof[5] = {1, 3, 5, 3, 1};
  for (Index y = 0; y < 3; ++y)
    for (Index x = 0; x < 5; ++x) m.at(x, y) = prof[x], gx.at(x, y) = 1, gy.at(x, y) = 0;
  Image<f32> t = non_maximum_suppression(m.view(), gx.view(), gy.view());
  for (Index y = 0; y < 3; ++y)
    for (Index x = 0; x < 5; ++x) EXPECT_EQ(t.at(x, y), x == 2 ? 5.f : 0.f);
}

TEST(Hysteresis, WeakConnectedToStrongSurvives) {
  Image<f32> s = Image<f32>::zeros(6, 1);
  s.at(0, 0) = 10;  // strong
  s.at(1, 0) = 3;   // weak, touches strong
  s.at(2, 0) = 3;   // weak, chained
  s.at(4, 0) = 3;   // weak, isolated
  Image<u8> e = hysteresis_threshold(s.view(), 2, 5);
  EXPECT_EQ(e.at(0, 0), 255);
  EXPECT_EQ(e.at(1, 0), 255);
  EXPECT_EQ(e.at(2, 0), 255);
  EXPECT_EQ(e.at(3, 0), 0);
  EXPECT_EQ(e.at(4, 0), 0);
}

}  // namespace
}  // namespace vc::imgproc
