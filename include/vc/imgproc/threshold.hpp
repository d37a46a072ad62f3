#pragma once
// Thresholds: fixed (five modes, as cv::threshold), automatic choices of T (p-tile, Otsu,
// triangle) and adaptive (local mean or Gaussian-weighted mean).

#include <optional>
#include <string_view>

#include "vc/core/image.hpp"

namespace vc::imgproc {

// With value v, threshold t and maximum m:
//   Binary         v > t ? m : 0          BinaryInverse  v > t ? 0 : m
//   Truncate       v > t ? t : v          ToZero         v > t ? v : 0
//   ToZeroInverse  v > t ? 0 : v
enum class ThresholdMode { Binary, BinaryInverse, Truncate, ToZero, ToZeroInverse };
std::string_view to_string(ThresholdMode m);
// "binary", "inverse" (or "binary-inverse"), "truncate", "tozero", "tozero-inverse".
std::optional<ThresholdMode> parse_threshold_mode(std::string_view name);

// dst = mode(src, t, max_value) per element; any channel count; u8, u16, f32; in place
// allowed. For integer types t is floored and max_value rounded and clamped to the type's
// range first (as cv::threshold), so v > t compares integers. t, max_value finite.
template <class T>
void threshold(ImageView<const T> src, ImageView<T> dst, double t, double max_value,
               ThresholdMode mode = ThresholdMode::Binary);
template <class T>
Image<T> threshold(ImageView<const T> src, double t, double max_value,
                   ThresholdMode mode = ThresholdMode::Binary);

namespace detail {
// The scalar reference of threshold(): the table above, one element at a time, one thread.
template <class T>
void threshold_reference(ImageView<const T> src, ImageView<T> dst, double t, double max_value,
                         ThresholdMode mode = ThresholdMode::Binary);
}  // namespace detail

// The p-tile threshold (Doyle 1962) as the course gives it: the object is expected to
// cover `fraction` (0 < fraction < 1) of the pixels and to be darker than the background;
// accumulate the histogram from grey level 0 until the total exceeds fraction × N pixels:
// that grey level is T. With object_is_bright, accumulate from 255 downwards instead.
// u8, one channel.
int percentile_threshold(ImageView<const u8> src, double fraction, bool object_is_bright = false);

// Otsu (1979): the T in 0..255 maximising the between-class variance
// q1 q2 (mu1 - mu2)^2 of the classes {v <= T} and {v > T} (first maximum). u8, one channel.
// Matches cv::threshold(..., THRESH_OTSU).
int otsu_threshold(ImageView<const u8> src);

// Triangle (Zack, Rogers & Latt 1977): the line from the histogram peak to the far end of
// the longer tail; T is the level of greatest distance to it, minus one, mirrored back when
// the long tail is on the right. u8, one channel. Matches THRESH_TRIANGLE.
int triangle_threshold(ImageView<const u8> src);

enum class AdaptiveMethod { Mean, Gaussian };
// Adaptive threshold (as cv::adaptiveThreshold): the local mean mu(x, y) over a block × block
// window (Mean: box average; Gaussian: Gaussian weights with sigma = 0.3((block-1)/2 - 1) +
// 0.8), borders replicated, rounded to u8; then
//   Binary:        dst = src - mu > -c' ? max : 0      (c' = ceil(c))
//   BinaryInverse: dst = src - mu > -c' ? 0 : max      (c' = floor(c))
// block odd, 3..255 (at most 2 × image side + 1); c finite; mode Binary or BinaryInverse.
// u8, one channel. Not in place.
void adaptive_threshold(ImageView<const u8> src, ImageView<u8> dst, double max_value,
                        AdaptiveMethod method, ThresholdMode mode, int block, double c);
Image<u8> adaptive_threshold(ImageView<const u8> src, double max_value, AdaptiveMethod method,
                             ThresholdMode mode, int block, double c);

}  // namespace vc::imgproc
