// convert<S, D>(src, dst, scale, offset) against OpenCV's Mat::convertTo(dst, type, alpha,
// beta) for all 16 pairs of u8, u16, s16 and f32.
//
// Both compute saturate<D>(float(s) * scale + offset) with round-half-to-even. Known
// differences, tested separately below and kept out of the element-wise comparison:
// OpenCV's cvRound turns NaN, infinities and floats beyond the int32 range into INT_MIN,
// which then saturates to the type's minimum (0 for u8), while ours saturates +inf and huge
// positive values to the maximum (NaN -> 0 in both).
//
// Rounding difference for f32 destinations with a non-zero offset: OpenCV rounds s*alpha+beta
// once (a fused multiply-add, or double arithmetic), we round the product and then the sum
// (float multiply, float add: what every Highway target computes identically, see
// -ffp-contract=off). They differ by the product's rounding error (half an ulp of the product,
// more than an ulp of the result when the offset cancels it). The test holds ours to the
// two-rounding definition and OpenCV's to the single rounding, both exactly.
// With offset 0 both round once and must agree exactly; integer destinations agree exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <opencv2/core.hpp>
#include <random>

#include "../support/cv_mat_util.hpp"
#include "vc/core/convert.hpp"

using namespace vc;

namespace {

using vc::test::cv_depth;

template <class T>
ImageView<T> view_of(cv::Mat& m) {
  return {m.ptr<T>(), m.cols, m.rows, m.channels(), Index(m.step)};
}

// Random source values over the type's whole range; f32 also gets exact halves and values
// beyond every integer range (but inside int32, see the file comment).
template <class T>
cv::Mat random_mat(int w, int h, int ch, std::mt19937& rng) {
  cv::Mat m(h, w, CV_MAKETYPE(cv_depth<T>(), ch));
  for (int y = 0; y < h; ++y) {
    T* row = m.ptr<T>(y);
    for (int i = 0; i < w * ch; ++i) {
      if constexpr (std::is_same_v<T, f32>) {
        const float v = std::uniform_real_distribution<float>(-70000.f, 70000.f)(rng);
        row[i] = (i % 3 == 0) ? std::floor(v) + 0.5f : (i % 3 == 1) ? v : v / 256.f;
      } else {
        row[i] = T(std::uniform_int_distribution<int>(std::numeric_limits<T>::min(),
                                                      std::numeric_limits<T>::max())(rng));
      }
    }
  }
  return m;
}

template <class S, class D>
void compare_with_opencv(float scale, float offset) {
  std::mt19937 rng(42);
  for (int ch : {1, 3, 4}) {
    cv::Mat src = random_mat<S>(37, 11, ch, rng);
    cv::Mat theirs;
    src.convertTo(theirs, cv_depth<D>(), double(scale), double(offset));
    cv::Mat ours(src.rows, src.cols, theirs.type());
    convert<S, D>(view_of<const S>(src), view_of<D>(ours), scale, offset);
    for (int y = 0; y < src.rows; ++y)
      for (int i = 0; i < src.cols * ch; ++i) {
        const D a = ours.ptr<D>(y)[i], b = theirs.ptr<D>(y)[i];
        if constexpr (std::is_same_v<D, f32>) {
          if (offset != 0) {
            const float product = float(src.ptr<S>(y)[i]) * scale;  // rounded once
            const float sum = product + offset;                     // rounded again
            ASSERT_EQ(std::memcmp(&a, &sum, sizeof a), 0);
            // The float product is exact in double; OpenCV's result is the exact value
            // s * alpha + beta rounded to float once.
            const float once = float(double(src.ptr<S>(y)[i]) * double(scale) + double(offset));
            ASSERT_EQ(std::memcmp(&b, &once, sizeof b), 0)
                << "src " << double(src.ptr<S>(y)[i]) << ": ours " << a << " opencv " << b;
            continue;
          }
        }
        ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0)
            << "src " << double(src.ptr<S>(y)[i]) << " scale " << scale << " offset " << offset
            << ": ours " << double(a) << " opencv " << double(b);
      }
  }
}

template <class S, class D>
void compare_all_scales() {
  const float so[][2] = {{1, 0},         {0.5f, 0}, {1.f / 255, 0},        {255, 0},
                         {2.5f, -3.25f}, {-1, 100}, {0.0039215689f, 0.5f}, {1.f / 257, 0},
                         {257, 0}};
  for (const auto& p : so) {
    SCOPED_TRACE(::testing::Message() << "scale " << p[0] << " offset " << p[1]);
    compare_with_opencv<S, D>(p[0], p[1]);
  }
}

}  // namespace

#define VC_PAIR_TEST(S, D)            \
  TEST(ConvertVsOpenCV, S##_to_##D) { \
    compare_all_scales<S, D>();       \
  }
VC_PAIR_TEST(u8, u8)
VC_PAIR_TEST(u8, u16)
VC_PAIR_TEST(u8, s16)
VC_PAIR_TEST(u8, f32)
VC_PAIR_TEST(u16, u8)
VC_PAIR_TEST(u16, u16)
VC_PAIR_TEST(u16, s16)
VC_PAIR_TEST(u16, f32)
VC_PAIR_TEST(s16, u8)
VC_PAIR_TEST(s16, u16)
VC_PAIR_TEST(s16, s16)
VC_PAIR_TEST(s16, f32)
VC_PAIR_TEST(f32, u8)
VC_PAIR_TEST(f32, u16)
VC_PAIR_TEST(f32, s16)
VC_PAIR_TEST(f32, f32)

TEST(ConvertVsOpenCV, SpecialValuesDifferAsDocumented) {
  const float inf = std::numeric_limits<float>::infinity();
  cv::Mat src = (cv::Mat_<float>(1, 5) << NAN, inf, -inf, 3e9f, -3e9f);
  cv::Mat theirs;
  src.convertTo(theirs, CV_8U);
  cv::Mat ours(1, 5, CV_8U);
  convert<f32, u8>(view_of<const f32>(src), view_of<u8>(ours));
  // NaN: 0 in both. +inf and 3e9: OpenCV 0 (cvRound overflow), ours 255. -inf, -3e9: 0 both.
  const int want_theirs[] = {0, 0, 0, 0, 0}, want_ours[] = {0, 255, 0, 255, 0};
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(int(theirs.at<u8>(0, i)), want_theirs[i]) << "OpenCV changed, element " << i;
    EXPECT_EQ(int(ours.at<u8>(0, i)), want_ours[i]) << "element " << i;
  }
}
