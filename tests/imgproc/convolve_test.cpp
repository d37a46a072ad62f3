// correlate/convolve against cv::filter2D (a correlation) and sepFilter2D; the three paths
// (direct, separable, FFT) against each other and the scalar reference; kernel algebra.
#include "vc/imgproc/convolve.hpp"

#include <opencv2/imgproc.hpp>

#include "filter_test_util.hpp"
#include "vc/core/parallel.hpp"
#include "vc/imgproc/separable.hpp"

namespace vc::imgproc {
namespace {

using vc::test::as_mat;
using vc::test::compare;
using vc::test::random_image;

cv::Mat kernel_mat(const Kernel& k) {
  cv::Mat m(int(k.height), int(k.width), CV_32F);
  for (Index j = 0; j < k.height; ++j)
    for (Index i = 0; i < k.width; ++i) m.at<float>(int(j), int(i)) = k.at(i, j);
  return m;
}

Kernel random_kernel(Index w, Index h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1, 1);
  Kernel k(w, h, {});
  for (Index i = 0; i < w * h; ++i) k.values.push_back(u(rng) / float(w * h));
  return k;
}

int cv_border(Border b) {
  switch (b) {
    case Border::Constant:
      return cv::BORDER_CONSTANT;
    case Border::Replicate:
      return cv::BORDER_REPLICATE;
    case Border::Reflect:
      return cv::BORDER_REFLECT;
    case Border::Wrap:
      return cv::BORDER_WRAP;
    default:
      return cv::BORDER_REFLECT_101;
  }
}

TEST(Correlate, F32EqualsFilter2DEveryBorder) {
  Image<f32> src = random_image<f32>(61, 43, 1, 1, 0, 1);
  const Kernel k = random_kernel(5, 3, 2);
  // filter2D has no BORDER_WRAP; the other four.
  for (Border b : {Border::Reflect101, Border::Replicate, Border::Reflect, Border::Constant}) {
    FilterOptions o;
    o.border = b;
    o.method = FilterMethod::Direct;
    Image<f32> ours = correlate<f32, f32>(src.view(), k, o);
    cv::Mat theirs;
    cv::filter2D(as_mat(src), theirs, CV_32F, kernel_mat(k), cv::Point(-1, -1), 0, cv_border(b));
    // Same sum, different order (OpenCV's vectorised loops): float rounding only.
    EXPECT_LT(compare<f32>(ours.view(), theirs).max_abs, 1e-5) << to_string(b);
  }
}

TEST(Correlate, U8EqualsFilter2DWithin1) {
  Image<u8> src = random_image<u8>(64, 50, 3, 3);
  for (Index ks : {3, 7}) {
    Kernel k = random_kernel(ks, ks, unsigned(ks));
    for (float& v : k.values) v = std::abs(v) * 2;  // a smoothing-like kernel, results in range
    Image<u8> ours = correlate<u8, u8>(src.view(), k, {});
    cv::Mat theirs;
    cv::filter2D(as_mat(src), theirs, CV_8U, kernel_mat(k));
    // Both sum in f32 and round to nearest; the order of the f32 sums differs, which can move
    // a value lying within float rounding of .5 to the other side: at most 1.
    const auto d = compare<u8>(ours.view(), theirs);
    EXPECT_LE(d.max_abs, 1) << ks;
    EXPECT_LT(double(d.count) / double(d.total), 0.001) << ks;
  }
}

TEST(Correlate, AnchorAndEvenKernelAsFilter2D) {
  Image<f32> src = random_image<f32>(30, 20, 1, 4, 0, 1);
  Kernel k = random_kernel(4, 2, 5);
  k.anchor_x = 1;
  k.anchor_y = 0;
  FilterOptions o;
  o.method = FilterMethod::Direct;
  Image<f32> ours = correlate<f32, f32>(src.view(), k, o);
  cv::Mat theirs;
  cv::filter2D(as_mat(src), theirs, CV_32F, kernel_mat(k), cv::Point(1, 0));
  EXPECT_LT(compare<f32>(ours.view(), theirs).max_abs, 1e-5);
}

TEST(Convolve, FlipsTheKernel) {
  // An impulse convolved with k reproduces k itself (correlation gives it rotated by 180°).
  Image<f32> imp = Image<f32>::zeros(7, 7);
  imp.at(3, 3) = 1;
  const Kernel k(3, 3, {1, 2, 3, 4, 5, 6, 7, 8, 9});
  FilterOptions o;
  o.border = Border::Constant;
  Image<f32> conv = convolve<f32, f32>(imp.view(), k, o);
  Image<f32> corr = correlate<f32, f32>(imp.view(), k, o);
  for (Index j = 0; j < 3; ++j)
    for (Index i = 0; i < 3; ++i) {
      EXPECT_EQ(conv.at(2 + i, 2 + j), k.at(i, j));
      EXPECT_EQ(corr.at(2 + i, 2 + j), k.at(2 - i, 2 - j));
    }
}

TEST(Convolve, Associativity) {
  // (I ∗ a) ∗ b = I ∗ (a ∗ b) away from the borders (borders re-extend the intermediate).
  Image<f32> src = random_image<f32>(40, 30, 1, 6, 0, 1);
  const Kernel a = random_kernel(3, 3, 7), b = random_kernel(5, 3, 8);
  FilterOptions o;
  o.method = FilterMethod::Direct;
  Image<f32> ia = convolve<f32, f32>(src.view(), a, o);
  Image<f32> iab = convolve<f32, f32>(ia.view(), b, o);
  Image<f32> i_ab = convolve<f32, f32>(src.view(), compose_kernels(a, b), o);
  for (Index y = 3; y < 27; ++y)
    for (Index x = 3; x < 37; ++x) EXPECT_NEAR(iab.at(x, y), i_ab.at(x, y), 1e-6);
}

TEST(Kernel, ParseAndSeparate) {
  const Kernel k = parse_kernel("1,2,1; 2,4,2 ;1, 2, 1");
  EXPECT_EQ(k.width, 3);
  EXPECT_EQ(k.height, 3);
  EXPECT_DOUBLE_EQ(kernel_sum(k), 16);
  const auto s = separate_kernel(k);
  ASSERT_TRUE(s.has_value());
  const Kernel back = outer_kernel(s->x, s->y);
  for (Index i = 0; i < 9; ++i) EXPECT_FLOAT_EQ(back.values[size_t(i)], k.values[size_t(i)]);
  EXPECT_FALSE(separate_kernel(parse_kernel("0,1,0;1,-4,1;0,1,0")).has_value());
  for (const char* bad : {"", "1,,2", "1,2;3", "a,b", "1;2;", "1e999"})
    EXPECT_THROW(parse_kernel(bad), vc::Error) << bad;
  try {
    parse_kernel("1,x");
  } catch (const vc::Error& e) {
    EXPECT_NE(std::string(e.what()).find("parse_kernel"), std::string::npos);
  }
}

TEST(Correlate, PathsAgree) {
  Image<u8> src = random_image<u8>(77, 66, 1, 9);
  const std::vector<float> kx = {0.1f, 0.2f, 0.4f, 0.2f, 0.1f}, ky = {0.25f, 0.5f, 0.25f};
  const Kernel k = outer_kernel(kx, ky);
  for (FilterMethod m : {FilterMethod::Separable, FilterMethod::Fft}) {
    FilterOptions o;
    o.method = m;
    Image<f32> a = correlate<f32, u8>(src.view(), k, o);
    o.method = FilterMethod::Direct;
    Image<f32> b = correlate<f32, u8>(src.view(), k, o);
    for (Index y = 0; y < a.height(); ++y)
      for (Index x = 0; x < a.width(); ++x) EXPECT_NEAR(a.at(x, y), b.at(x, y), 1e-3);
  }
  // A large non-separable kernel takes the FFT automatically; compare with direct.
  const Kernel big = random_kernel(19, 17, 10);
  FilterOptions o;
  Image<f32> fft = correlate<f32, u8>(src.view(), big, o);
  o.method = FilterMethod::Direct;
  Image<f32> direct = correlate<f32, u8>(src.view(), big, o);
  for (Index y = 0; y < fft.height(); ++y)
    for (Index x = 0; x < fft.width(); ++x) EXPECT_NEAR(fft.at(x, y), direct.at(x, y), 1e-3);
}

TEST(Correlate, SimdEqualsReferenceAnyThreads) {
  Image<u8> src = random_image<u8>(101, 57, 3, 11);
  const Kernel k = random_kernel(5, 5, 12);
  FilterOptions o;
  o.method = FilterMethod::Direct;
  o.delta = 20;
  Image<s16> ref(src.width(), src.height(), 3);
  correlate_reference<u8, s16>(src.view(), ref.view(), k, o);
  for (int t : {1, 2}) {
    set_threads(t);
    Image<s16> fast = correlate<s16, u8>(src.view(), k, o);
    EXPECT_TRUE(vc::test::same_pixels<s16>(ref.view(), fast.view())) << t;
  }
  set_threads(0);
}

// The fused direct pass (all taps in registers; 3 × 3 unrolled) against the scalar reference:
// byte-equal (same float operations in the same order) for non-separable 3 × 3, 5 × 5 and
// 7 × 7 kernels, u8 -> u8 / s16 / f32, 1-4 channels, a sub-view of odd width, every border.
TEST(Correlate, DirectFusedEqualsReference) {
  for (Index ks : {3, 5, 7}) {
    std::vector<float> v(std::size_t(ks * ks));
    for (std::size_t t = 0; t < v.size(); ++t) v[t] = float(int(t * 7 % 11) - 4) * 0.0625f;
    const Kernel k(ks, ks, v);
    FilterOptions o;
    o.method = FilterMethod::Direct;
    o.scale = 1.5;
    o.delta = 3;
    for (int ch : {1, 2, 3, 4}) {
      Image<u8> big = random_image<u8>(47, 21, ch, 300u + unsigned(ch));
      ImageView<const u8> src = big.view().sub({2, 1, 43, 19});
      for (Border b : {Border::Constant, Border::Replicate, Border::Reflect, Border::Reflect101,
                       Border::Wrap}) {
        o.border = b;
        o.border_value = 17;
        Image<u8> r8(43, 19, ch), f8(43, 19, ch);
        correlate_reference<u8, u8>(src, r8.view(), k, o);
        correlate<u8, u8>(src, f8.view(), k, o);
        EXPECT_TRUE(vc::test::same_pixels<u8>(r8.view(), f8.view())) << ks << " " << ch;
        Image<s16> r16(43, 19, ch), f16(43, 19, ch);
        correlate_reference<u8, s16>(src, r16.view(), k, o);
        correlate<u8, s16>(src, f16.view(), k, o);
        EXPECT_TRUE(vc::test::same_pixels<s16>(r16.view(), f16.view())) << ks << " " << ch;
        Image<f32> rf(43, 19, ch), ff(43, 19, ch);
        correlate_reference<u8, f32>(src, rf.view(), k, o);
        correlate<u8, f32>(src, ff.view(), k, o);
        EXPECT_TRUE(vc::test::same_pixels<f32>(rf.view(), ff.view())) << ks << " " << ch;
      }
    }
  }
}

TEST(SeparableFilter, EqualsSepFilter2DAndReference) {
  Image<f32> src = random_image<f32>(70, 40, 1, 13, 0, 1);
  const std::vector<float> kx = {-1, 0, 1}, ky = {0.1f, 0.3f, 0.5f, 0.3f, 0.1f};
  Image<f32> ours = separable_filter<f32, f32>(src.view(), kx, ky);
  cv::Mat theirs;
  cv::sepFilter2D(as_mat(src), theirs, CV_32F, cv::Mat(kx), cv::Mat(ky));
  EXPECT_LT(compare<f32>(ours.view(), theirs).max_abs, 1e-5);
  Image<u8> s8 = random_image<u8>(90, 31, 3, 14);
  Image<u8> ref(90, 31, 3), fast(90, 31, 3);
  const std::vector<float> g = {0.2f, 0.6f, 0.2f};
  separable_filter_reference<u8, u8>(s8.view(), ref.view(), g, g);
  separable_filter<u8, u8>(s8.view(), fast.view(), g, g);
  EXPECT_TRUE(vc::test::same_pixels<u8>(ref.view(), fast.view()));
  // u8 -> u8: OpenCV quantises these weights to 8 fraction bits (0.2 -> 51/256); within 1.
  cv::sepFilter2D(as_mat(s8), theirs, CV_8U, cv::Mat(g), cv::Mat(g));
  EXPECT_LE(compare<u8>(fast.view(), theirs).max_abs, 1);
}

TEST(Correlate, BadArguments) {
  Image<u8> src(8, 8, 1), other(8, 9, 1);
  EXPECT_THROW((correlate<u8, u8>(src.view(), Kernel(), {})), vc::Error);
  EXPECT_THROW((correlate<u8, u8>(src.view(), other.view(), Kernel(1, 1, {1}), {})), vc::Error);
  EXPECT_THROW((correlate<u8, u8>(src.view(), Kernel(2, 1, {1}), {})), vc::Error);
  FilterOptions o;
  o.method = FilterMethod::Separable;
  EXPECT_THROW((correlate<u8, u8>(src.view(), parse_kernel("0,1,0;1,-4,1;0,1,0"), o)), vc::Error);
}

}  // namespace
}  // namespace vc::imgproc
