// in_range against cv::inRange: every pixel type, 1–4 channels, bounds that fall between
// integers (OpenCV rounds them half to even), outside the type's range, or empty.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <random>

#include "../../support/cv_mat_util.hpp"
#include "vc/imgproc/in_range.hpp"

namespace vc::test::in_range_test {
namespace {

template <class T>
Image<T> noise(Index w, Index h, int ch, double lo, double hi, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  Image<T> img(w, h, ch);
  for (Index y = 0; y < h; ++y)
    for (Index i = 0; i < w * ch; ++i) img.row(y)[i] = T(u(rng));
  return img;
}

template <class T>
void check(const Image<T>& src, std::vector<double> lo, std::vector<double> hi) {
  const Image<u8> ours = imgproc::in_range<T>(src.view(), lo, hi);
  cv::Scalar clo, chi;
  for (int c = 0; c < src.channels(); ++c) {
    clo[c] = lo[lo.size() == 1 ? 0 : std::size_t(c)];
    chi[c] = hi[hi.size() == 1 ? 0 : std::size_t(c)];
  }
  cv::Mat theirs;
  cv::inRange(as_mat(src), clo, chi, theirs);
  for (Index y = 0; y < src.height(); ++y)
    for (Index x = 0; x < src.width(); ++x)
      ASSERT_EQ(ours.at(x, y), theirs.at<u8>(int(y), int(x)))
          << "at " << x << "," << y << " bounds " << clo << " " << chi;
}

TEST(InRange, MatchesOpenCV) {
  for (int ch : {1, 2, 3, 4}) {
    const auto a = noise<u8>(37, 23, ch, 0, 256, unsigned(ch));
    check(a, {10.5}, {200.5});
    check(a, {11.5}, {200.4999});
    check(a, {-20}, {300});
    check(a, {300}, {400});
    check(a, {120}, {100});
    std::vector<double> lo(static_cast<std::size_t>(ch)), hi(static_cast<std::size_t>(ch));
    for (int c = 0; c < ch; ++c) lo[std::size_t(c)] = 30 * c, hi[std::size_t(c)] = 140 + 30 * c;
    check(a, lo, hi);
    const auto b = noise<u16>(19, 17, ch, 0, 65536, unsigned(ch + 10));
    check(b, {1000.5}, {40000.5});
    check(b, {-5}, {70000});
    const auto s = noise<s16>(19, 17, ch, -32768, 32768, unsigned(ch + 20));
    check(s, {-1000.5}, {2000.5});
    check(s, {-40000}, {-30000});
    const auto f = noise<f32>(19, 17, ch, -1, 1, unsigned(ch + 30));
    check(f, {-0.25}, {0.5});
    check(f, {0.1}, {0.1000001});
  }
}

TEST(InRange, BadArguments) {
  Image<u8> a(4, 4, 3), dst(4, 4, 3);
  const std::vector<double> two{1, 2}, one{1};
  EXPECT_THROW((void)imgproc::in_range<u8>(a.view(), two, two), Error);
  EXPECT_THROW(imgproc::in_range<u8>(a.view(), dst.view(), one, one), Error);
  EXPECT_THROW((void)imgproc::in_range<u8>(ImageView<const u8>{}, 0, 1), Error);
  EXPECT_THROW((void)imgproc::in_range<u8>(a.view(), 0, NAN), Error);
}

}  // namespace
}  // namespace vc::test::in_range_test
