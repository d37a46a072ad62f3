#pragma once
// What the Hough transforms share, private to vc::imgproc: OpenCV's rounding (cvRound, cvFloor),
// the edge points of an image in raster order, and the checks of the accumulator's size.
#include <cmath>
#include <cstdint>
#include <string_view>
#include <vector>

#include "vc/core/error.hpp"
#include "vc/core/image.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace vc::imgproc::hough {

// cvRound: to nearest, ties to even (the default rounding mode), for values well inside int.
inline int cv_round(float v) {
#if defined(__SSE2__)
  return _mm_cvtss_si32(_mm_set_ss(v));
#else
  return int(std::nearbyint(v));
#endif
}
inline int cv_round(double v) {
#if defined(__SSE2__)
  return _mm_cvtsd_si32(_mm_set_sd(v));
#else
  return int(std::nearbyint(v));
#endif
}
// cvFloor of a double or a float.
inline int cv_floor(double v) {
  const int i = cv_round(v);
  return i - (double(i) > v);
}
inline int cv_floor(float v) {
  const int i = cv_round(v);
  return i - (float(i) > v);
}

// cv::fastAtan2 (OpenCV 4.6): atan2(y, x) in degrees, 0..360, by a degree-7 polynomial in
// single precision (error about 0.01 degree). Its exact values matter where OpenCV bins them.
inline float fast_atan2_deg(float y, float x) {
  constexpr float k = float(180 / 3.14159265358979323846);
  constexpr float p1 = 0.9997878412794807f * k, p3 = -0.3258083974640975f * k;
  constexpr float p5 = 0.1555786518463281f * k, p7 = -0.04432655554792128f * k;
  constexpr float eps = float(2.2204460492503131e-16);  // (float)DBL_EPSILON
  const float ax = std::abs(x), ay = std::abs(y);
  float a;
  if (ax >= ay) {
    const float c = ay / (ax + eps), c2 = c * c;
    a = (((p7 * c2 + p5) * c2 + p3) * c2 + p1) * c;
  } else {
    const float c = ax / (ay + eps), c2 = c * c;
    a = 90.f - (((p7 * c2 + p5) * c2 + p3) * c2 + p1) * c;
  }
  if (x < 0) a = 180.f - a;
  if (y < 0) a = 360.f - a;
  return a;
}

struct EdgePoint {
  std::int32_t x, y;
};

// The non-zero pixels of a one-channel u8 image, row by row, left to right.
std::vector<EdgePoint> edge_points(ImageView<const u8> edges);

// Common argument checks of the line transforms: a non-empty one-channel u8 image no larger
// than 2^24 pixels a side (coordinates exact in float).
void check_edge_image(std::string_view op, ImageView<const u8> edges);

// The largest accumulator any transform allocates (cells of 4 bytes): 2^28, 1 GiB.
inline constexpr double kMaxAccumulatorCells = double(1 << 28);

// Throws LimitExceeded naming `op` when rows x cols cells are more than kMaxAccumulatorCells.
void check_accumulator_size(std::string_view op, std::string_view arg, double rows, double cols);

}  // namespace vc::imgproc::hough
