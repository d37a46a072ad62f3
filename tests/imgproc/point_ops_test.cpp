// Point operations against their definitions, the LUT fast path against the per-pixel
// reference, and cv::LUT as the oracle for table look-up.
#include "vc/imgproc/point_ops.hpp"

#include <fstream>
#include <opencv2/core.hpp>

#include "imgproc1_util.hpp"
#include "vc/core/error.hpp"
#include "vc/core/parallel.hpp"
#include "vc/core/saturate.hpp"
#include "vc/imgproc/lut.hpp"

using namespace vc;
using namespace vc::imgproc;
using vc::test1::as_mat;
using vc::test1::random_image;

namespace {
template <class T>
void expect_matches_reference(ImageView<const T> src, const Image<T>& got,
                              const std::function<double(double)>& f) {
  Image<T> ref(src.width(), src.height(), src.channels());
  vc::imgproc::detail::point_reference<T>(src, ref.view(), f);
  for (Index y = 0; y < src.height(); ++y)
    for (Index i = 0; i < src.row_elements(); ++i)
      ASSERT_EQ(got.row(y)[i], ref.row(y)[i]) << "at " << i << "," << y;
}
}  // namespace

TEST(PointOps, NegateIsFullScaleMinusValue) {
  auto a = random_image<u8>(67, 31, 3, 1);
  auto n = negate<u8>(a.cview());
  for (Index i = 0; i < 67 * 3; ++i) EXPECT_EQ(n.row(5)[i], 255 - a.row(5)[i]);
  auto b = random_image<u16>(20, 9, 1, 2);
  auto nb = negate<u16>(b.cview());
  EXPECT_EQ(nb.at(3, 4), 65535 - b.at(3, 4));
  auto f = random_image<f32>(20, 9, 1, 2);
  EXPECT_FLOAT_EQ(negate<f32>(f.cview()).at(7, 7), 1.f - f.at(7, 7));
}

TEST(PointOps, BrightnessAndContrastClipInsteadOfWrapping) {
  Image<u8> a(4, 1, 1);
  const u8 v[4] = {0, 100, 200, 255};
  std::copy_n(v, 4, a.row(0));
  auto b = brightness<u8>(a.cview(), 100);
  EXPECT_EQ(b.at(2, 0), 255);  // 300 clipped, never wrapped to 44
  EXPECT_EQ(b.at(1, 0), 200);
  auto c = contrast<u8>(a.cview(), 2.0, -10);
  EXPECT_EQ(c.at(0, 0), 0);
  EXPECT_EQ(c.at(1, 0), 190);
  EXPECT_EQ(c.at(2, 0), 255);
  // Exact halves round to even, as saturate_cast does: 0.5 × 1 + 0 -> 0, 0.5 × 3 -> 2.
  Image<u8> h(2, 1, 1);
  h.at(0, 0) = 1, h.at(1, 0) = 3;
  auto hc = contrast<u8>(h.cview(), 0.5);
  EXPECT_EQ(hc.at(0, 0), 0);
  EXPECT_EQ(hc.at(1, 0), 2);
}

TEST(PointOps, FastPathMatchesScalarReferenceForEveryOp) {
  auto a = random_image<u8>(203, 57, 3, 7);
  auto s = a.cview();
  expect_matches_reference<u8>(s, brightness<u8>(s, -37.5), [](double v) { return v - 37.5; });
  expect_matches_reference<u8>(s, contrast<u8>(s, 1.7, 12), [](double v) { return 1.7 * v + 12; });
  expect_matches_reference<u8>(s, gamma<u8>(s, 0.45),
                               [](double v) { return 255 * std::pow(v / 255, 0.45); });
  expect_matches_reference<u8>(s, solarise<u8>(s, 128),
                               [](double v) { return v > 128 ? 255 - v : v; });
  auto b = random_image<u16>(101, 33, 2, 8);
  expect_matches_reference<u16>(b.cview(), gamma<u16>(b.cview(), 2.2),
                                [](double v) { return 65535 * std::pow(v / 65535, 2.2); });
  auto f = random_image<f32>(64, 17, 1, 9);
  expect_matches_reference<f32>(f.cview(), contrast<f32>(f.cview(), 1.5, -0.2),
                                [](double v) { return 1.5 * v - 0.2; });
}

TEST(PointOps, SameResultAtAnyThreadCount) {
  auto a = random_image<u8>(1000, 300, 1, 3);
  set_threads(1);
  auto one = gamma<u8>(a.cview(), 1.8);
  set_threads(2);
  auto two = gamma<u8>(a.cview(), 1.8);
  set_threads(0);
  EXPECT_EQ(cv::norm(as_mat(one), as_mat(two), cv::NORM_INF), 0);
}

TEST(PointOps, InPlace) {
  auto a = random_image<u8>(50, 20, 1, 4);
  auto ref = negate<u8>(a.cview());
  negate<u8>(a.cview(), a.view());
  EXPECT_EQ(cv::norm(as_mat(a), as_mat(ref), cv::NORM_INF), 0);
}

TEST(PointOps, StretchMapsMinMaxToFullRange) {
  Image<u8> a(3, 1, 1);
  a.at(0, 0) = 50, a.at(1, 0) = 100, a.at(2, 0) = 150;
  auto s = stretch<u8>(a.cview());
  EXPECT_EQ(s.at(0, 0), 0);
  EXPECT_EQ(s.at(1, 0), 128);  // 50 × 255 / 100 = 127.5 -> 128 (to even)
  EXPECT_EQ(s.at(2, 0), 255);
}

TEST(PointOps, PercentileStretchIgnoresOutliers) {
  // 1000 pixels in 100..199 plus one 0 and one 255: a 1 % stretch ignores the outliers.
  Image<u8> a(1002, 1, 1);
  for (Index x = 0; x < 1000; ++x) a.at(x, 0) = u8(100 + x % 100);
  a.at(1000, 0) = 0, a.at(1001, 0) = 255;
  auto s = stretch<u8>(a.cview(), 1.0);
  EXPECT_EQ(s.at(1000, 0), 0);
  EXPECT_EQ(s.at(1001, 0), 255);
  // lo = 100 (more than 1 % of pixels are <= 100), hi = 199 -> 150 maps to 50 × 255/99.
  EXPECT_EQ(s.at(50, 0), saturate<u8>(50 * 255.0 / 99));
  auto mm = stretch<u8>(a.cview(), 0.0);
  EXPECT_EQ(mm.at(50, 0), 150);  // min 0, max 255: identity
}

TEST(PointOps, QuantiseToLevels) {
  Image<u8> a(256, 1, 1);
  for (int v = 0; v < 256; ++v) a.at(v, 0) = u8(v);
  auto q = quantise<u8>(a.cview(), 4);
  EXPECT_EQ(q.at(0, 0), 0);
  EXPECT_EQ(q.at(63, 0), 0);
  EXPECT_EQ(q.at(64, 0), 85);
  EXPECT_EQ(q.at(191, 0), 170);
  EXPECT_EQ(q.at(255, 0), 255);
}

TEST(PointOps, BadParametersThrow) {
  auto a = random_image<u8>(8, 8, 1, 1);
  EXPECT_THROW(gamma<u8>(a.cview(), 0), Error);
  EXPECT_THROW(gamma<u8>(a.cview(), std::nan("")), Error);
  EXPECT_THROW(brightness<u8>(a.cview(), INFINITY), Error);
  EXPECT_THROW(contrast<u8>(a.cview(), -1), Error);
  EXPECT_THROW(stretch<u8>(a.cview(), 50), Error);
  EXPECT_THROW(quantise<u8>(a.cview(), 1), Error);
  EXPECT_THROW(negate<u8>(ImageView<const u8>()), Error);
  try {
    gamma<u8>(a.cview(), -2);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("gamma"), std::string::npos);
  }
}

TEST(Lut, EqualsOpenCvLut) {
  auto a = random_image<u8>(321, 77, 3, 11);
  std::vector<u8> table(256);
  for (int i = 0; i < 256; ++i) table[std::size_t(i)] = u8((i * 37 + 11) % 256);
  auto ours = apply_lut(a.cview(), std::span<const u8>(table));
  cv::Mat theirs;
  cv::LUT(as_mat(a), cv::Mat(1, 256, CV_8U, table.data()), theirs);
  EXPECT_EQ(cv::norm(as_mat(ours), theirs, cv::NORM_INF), 0);
  // A table per channel (cv::LUT with a 3-channel table).
  std::vector<u8> t3(256 * 3);
  for (int i = 0; i < 256 * 3; ++i) t3[std::size_t(i)] = u8((i * 13) % 251);
  auto ours3 = apply_lut(a.cview(), std::span<const u8>(t3));
  cv::LUT(as_mat(a), cv::Mat(1, 256, CV_8UC3, t3.data()), theirs);
  EXPECT_EQ(cv::norm(as_mat(ours3), theirs, cv::NORM_INF), 0);
  Image<u8> ref(321, 77, 3);
  apply_lut_reference<u8>(a.cview(), ref.view(), std::span<const u8>(t3));
  EXPECT_EQ(cv::norm(as_mat(ours3), as_mat(ref), cv::NORM_INF), 0);
}

TEST(Lut, U16TableAndWrongLengthThrows) {
  auto a = random_image<u16>(40, 10, 1, 12);
  std::vector<u16> t(65536);
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = u16(65535 - i);
  auto o = apply_lut(a.cview(), std::span<const u16>(t));
  EXPECT_EQ(o.at(3, 3), 65535 - a.at(3, 3));
  std::vector<u8> bad(255);
  auto b = random_image<u8>(4, 4, 1, 1);
  EXPECT_THROW(apply_lut(b.cview(), std::span<const u8>(bad)), Error);
}

TEST(Lut, FileReaderChecksLength) {
  const std::string good = ::testing::TempDir() + "/imgproc1_lut_good.txt";
  const std::string bad = ::testing::TempDir() + "/imgproc1_lut_bad.txt";
  {
    std::ofstream g(good);
    for (int i = 0; i < 256; ++i) g << 255 - i << (i % 16 == 15 ? "\n" : ", ");
    std::ofstream b(bad);
    for (int i = 0; i < 255; ++i) b << i << " ";
  }
  auto t = read_lut_file(good, 256, 255);
  ASSERT_EQ(t.size(), 256u);
  EXPECT_EQ(t[0], 255);
  EXPECT_EQ(t[255], 0);
  EXPECT_THROW(read_lut_file(bad, 256, 255), Error);
  EXPECT_THROW(read_lut_file(good, 256, 100), Error);  // values above the maximum
  EXPECT_THROW(read_lut_file("/nonexistent/lut.txt", 256, 255), Error);
}
