#pragma once
// Test helpers for the imgproc1 tests: seeded synthetic images, and zero-copy cv::Mat views
// of vc images for the OpenCV oracle (channels stay in RGB order; the tests use OpenCV's
// RGB conversion codes or swap explicitly).
#include <gtest/gtest.h>
#include <hwy/targets.h>

#include <cmath>
#include <cstring>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>

#include "../support/cv_mat_util.hpp"
#include "../support/hwy_targets.hpp"
#include "vc/core/image.hpp"
#include "vc/core/parallel.hpp"
#include "vc/imgproc/interpolation.hpp"

namespace vc::test1 {

using vc::test::for_each_target;  // every Highway target (tests/support/hwy_targets.hpp)

// Runs body at 1 and at 2 threads, then restores the default.
template <class F>
void for_each_thread_count(F&& body) {
  for (int n : {1, 2}) {
    set_threads(n);
    SCOPED_TRACE("threads " + std::to_string(n));
    body();
  }
  set_threads(0);
}

// Bit-for-bit equality of two views of the same shape; reports the first difference.
template <class T>
::testing::AssertionResult same_pixels(ImageView<const T> a, ImageView<const T> b) {
  if (a.width() != b.width() || a.height() != b.height() || a.channels() != b.channels())
    return ::testing::AssertionFailure() << "shapes differ";
  for (Index y = 0; y < a.height(); ++y)
    for (Index i = 0; i < a.row_elements(); ++i)
      if (std::memcmp(&a.row(y)[i], &b.row(y)[i], sizeof(T)) != 0)
        return ::testing::AssertionFailure()
               << "element " << i << " of row " << y << ": " << double(a.row(y)[i]) << " vs "
               << double(b.row(y)[i]);
  return ::testing::AssertionSuccess();
}

// OpenCV's flag for each of our interpolations.
inline int cv_interp(imgproc::Interpolation i) {
  switch (i) {
    case imgproc::Interpolation::Nearest:
      return cv::INTER_NEAREST;
    case imgproc::Interpolation::Linear:
      return cv::INTER_LINEAR;
    case imgproc::Interpolation::Cubic:
      return cv::INTER_CUBIC;
    case imgproc::Interpolation::Lanczos4:
      return cv::INTER_LANCZOS4;
    case imgproc::Interpolation::Area:
      return cv::INTER_AREA;
  }
  return cv::INTER_LINEAR;
}

// Zero-copy cv::Mat views (cv_mat_util.hpp, shared with the filter tests).
using vc::test::as_mat;
using vc::test::cv_depth;

template <class T>
Image<T> from_mat(const cv::Mat& m) {
  Image<T> out(m.cols, m.rows, m.channels());
  for (int y = 0; y < m.rows; ++y)
    std::memcpy(out.row(y), m.ptr(y), std::size_t(m.cols) * m.elemSize());
  return out;
}

// Uniform noise over the type's range (f32: [0, 1]).
template <class T>
Image<T> random_image(Index w, Index h, int ch, unsigned seed) {
  std::mt19937 rng(seed);
  Image<T> img(w, h, ch);
  for (Index y = 0; y < h; ++y)
    for (Index i = 0; i < w * ch; ++i) {
      if constexpr (std::is_same_v<T, f32>)
        img.row(y)[i] = std::uniform_real_distribution<float>(0.f, 1.f)(rng);
      else
        img.row(y)[i] = T(std::uniform_int_distribution<int>(0, int(full_scale<T>()))(rng));
    }
  return img;
}

// A smooth picture (sums of low-frequency waves) plus mild noise: shapes whose histogram
// has structure, and gradients small enough that sub-pixel shifts move values by < 1 level.
inline Image<u8> smooth_image(Index w, Index h, int ch, unsigned seed, double noise = 0) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, noise > 0 ? noise : 1);
  Image<u8> img(w, h, ch);
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w; ++x)
      for (int c = 0; c < ch; ++c) {
        double v = 128 + 60 * std::sin(x * 0.021 + c) * std::cos(y * 0.017 - c) +
                   40 * std::sin((x + y) * 0.011 + 2 * c);
        if (noise > 0) v += n(rng);
        img.at(x, y, c) = u8(std::clamp(v, 0.0, 255.0));
      }
  return img;
}

// Largest absolute difference and the number of differing elements.
struct Diff {
  double max = 0;
  long count = 0;
};
inline Diff diff(const cv::Mat& a, const cv::Mat& b) {
  EXPECT_EQ(a.size(), b.size());
  EXPECT_EQ(a.type(), b.type());
  Diff d;
  if (a.size() != b.size() || a.type() != b.type()) {
    d.max = 1e30;
    return d;
  }
  cv::Mat da, db;
  a.convertTo(da, CV_64F);
  b.convertTo(db, CV_64F);
  cv::Mat ad = cv::abs(da - db);
  cv::minMaxLoc(ad.reshape(1), nullptr, &d.max);
  d.count = cv::countNonZero(ad.reshape(1) > 0);
  return d;
}

}  // namespace vc::test1

// The names the imgproc1 SIMD tests use unqualified, in one place: a test file says
// `using namespace vc::test1::simd_names;` (using-directives carry over).
namespace vc::test1::simd_names {
using namespace vc;
using namespace vc::imgproc;
using vc::test1::as_mat;
using vc::test1::for_each_target;
using vc::test1::for_each_thread_count;
using vc::test1::random_image;
using vc::test1::same_pixels;
}  // namespace vc::test1::simd_names
