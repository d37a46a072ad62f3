#pragma once
// Helpers of the filter/edge/matching tests (imgproc2): seeded random images, views as
// cv::Mat headers (no copy, cv_mat_util.hpp) and element-wise comparison.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <random>
#include <string>

#include "../support/cv_mat_util.hpp"
#include "vc/core/image.hpp"

namespace vc::test {

template <PixelType T>
Image<T> random_image(Index w, Index h, int ch, unsigned seed, double lo = 0, double hi = 255) {
  Image<T> img(w, h, ch);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  for (Index y = 0; y < h; ++y)
    for (Index i = 0; i < w * ch; ++i) {
      const double v = u(rng);
      img.row(y)[i] = std::is_integral_v<T> ? T(std::floor(v)) : T(v);
    }
  return img;
}

// A smooth picture with edges (a disc, a bar and a gradient) plus mild noise: gives real
// structure for edge detectors and matching, unlike white noise.
inline Image<u8> test_scene(Index w, Index h, unsigned seed = 1) {
  Image<u8> img(w, h, 1);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, 4);
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w; ++x) {
      double v = 40 + 100.0 * x / double(w);
      const double dx = x - w * 0.35, dy = y - h * 0.45;
      if (dx * dx + dy * dy < (h * 0.25) * (h * 0.25)) v = 200;
      if (x > w * 0.65 && x < w * 0.8 && y > h * 0.1 && y < h * 0.9) v = 20;
      v += noise(rng);
      img.at(x, y) = u8(std::clamp(std::lround(v), 0L, 255L));
    }
  return img;
}

struct Diff {
  double max_abs = 0;
  double max_rel = 0;  // |a - b| / max(|b|, 1)
  Index count = 0;     // elements that differ at all
  Index total = 0;
};

// Compares our image with an OpenCV result of the same shape and element type.
template <PixelType T>
Diff compare(ImageView<const T> ours, const cv::Mat& theirs) {
  Diff d;
  EXPECT_EQ(theirs.rows, ours.height());
  EXPECT_EQ(theirs.cols, ours.width());
  EXPECT_EQ(theirs.channels(), ours.channels());
  EXPECT_EQ(theirs.depth(), cv_depth<T>());
  if (theirs.rows != ours.height() || theirs.cols != ours.width()) return d;
  for (Index y = 0; y < ours.height(); ++y) {
    const T* t = theirs.ptr<T>(int(y));
    for (Index i = 0; i < ours.row_elements(); ++i) {
      const double a = double(ours.row(y)[i]), b = double(t[i]);
      const double e = std::abs(a - b);
      d.total++;
      if (e > 0) d.count++;
      d.max_abs = std::max(d.max_abs, e);
      d.max_rel = std::max(d.max_rel, e / std::max(std::abs(b), 1.0));
    }
  }
  return d;
}

template <PixelType T>
bool same_pixels(ImageView<const T> a, ImageView<const T> b) {
  if (a.width() != b.width() || a.height() != b.height() || a.channels() != b.channels())
    return false;
  for (Index y = 0; y < a.height(); ++y)
    if (std::memcmp(a.row(y), b.row(y), size_t(a.row_elements()) * sizeof(T)) != 0) return false;
  return true;
}

}  // namespace vc::test
