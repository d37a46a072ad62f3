// Fixed thresholds and the automatic choices of T from the histogram.
#include "vc/imgproc/threshold.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "checks.hpp"
#include "point_kernels.hpp"
#include "point_rows.hpp"
#include "vc/core/convert.hpp"
#include "vc/core/parallel.hpp"
#include "vc/core/saturate.hpp"
#include "vc/imgproc/box.hpp"
#include "vc/imgproc/gaussian.hpp"
#include "vc/imgproc/histogram.hpp"

namespace vc::imgproc {

std::string_view to_string(ThresholdMode m) {
  switch (m) {
    case ThresholdMode::Binary:
      return "binary";
    case ThresholdMode::BinaryInverse:
      return "inverse";
    case ThresholdMode::Truncate:
      return "truncate";
    case ThresholdMode::ToZero:
      return "tozero";
    case ThresholdMode::ToZeroInverse:
      return "tozero-inverse";
  }
  return "?";
}

std::optional<ThresholdMode> parse_threshold_mode(std::string_view n) {
  if (n == "binary") return ThresholdMode::Binary;
  if (n == "inverse" || n == "binary-inverse") return ThresholdMode::BinaryInverse;
  if (n == "truncate") return ThresholdMode::Truncate;
  if (n == "tozero") return ThresholdMode::ToZero;
  if (n == "tozero-inverse") return ThresholdMode::ToZeroInverse;
  return std::nullopt;
}

namespace {
struct ThresholdArgs {
  double th;  // integer types: floor(t) clamped to [-1, M]
  double mx;
};
template <class T>
ThresholdArgs threshold_args(ImageView<const T> src, ImageView<T> dst, double t, double max_value) {
  detail::check_not_empty("threshold", src);
  check_same_shape("threshold", src, dst);
  detail::check_finite("threshold", "t", t);
  detail::check_finite("threshold", "max_value", max_value);
  if constexpr (std::is_same_v<T, f32>)
    return {double(f32(t)), double(f32(max_value))};
  else
    return {std::floor(std::clamp(t, -1.0, full_scale<T>())), double(saturate<T>(max_value))};
}

// The definition, one element at a time.
template <class T>
void threshold_rows(ImageView<const T> src, ImageView<T> dst, ThresholdArgs a, ThresholdMode mode) {
  using W = std::conditional_t<std::is_same_v<T, f32>, f32, long long>;
  const W th = W(a.th);
  const T mx = T(a.mx);
  const Index n = src.row_elements();
  for (Index y = 0; y < src.height(); ++y) {
    const T* s = src.row(y);
    T* d = dst.row(y);
    switch (mode) {
      case ThresholdMode::Binary:
        for (Index i = 0; i < n; ++i) d[i] = W(s[i]) > th ? mx : T(0);
        break;
      case ThresholdMode::BinaryInverse:
        for (Index i = 0; i < n; ++i) d[i] = W(s[i]) > th ? T(0) : mx;
        break;
      case ThresholdMode::Truncate:
        for (Index i = 0; i < n; ++i) d[i] = W(s[i]) > th ? T(std::max<W>(th, 0)) : s[i];
        break;
      case ThresholdMode::ToZero:
        for (Index i = 0; i < n; ++i) d[i] = W(s[i]) > th ? s[i] : T(0);
        break;
      case ThresholdMode::ToZeroInverse:
        for (Index i = 0; i < n; ++i) d[i] = W(s[i]) > th ? T(0) : s[i];
        break;
    }
  }
}
}  // namespace

template <class T>
void detail::threshold_reference(ImageView<const T> src, ImageView<T> dst, double t,
                                 double max_value, ThresholdMode mode) {
  threshold_rows<T>(src, dst, threshold_args(src, dst, t, max_value), mode);
}

template <class T>
void threshold(ImageView<const T> src, ImageView<T> dst, double t, double max_value,
               ThresholdMode mode) {
  const ThresholdArgs a = threshold_args(src, dst, t, max_value);
  const int m = int(mode);
  // Integer t = -1 or t = M make the compare constant; the SIMD kernels take 0 <= t < M.
  if (!std::is_same_v<T, f32> && (a.th < 0 || a.th >= full_scale<T>())) {
    parallel_rows(src.height(), src.row_elements(), [&](Index y0, Index y1) {
      threshold_rows<T>(src.sub({0, y0, src.width(), y1 - y0}),
                        dst.sub({0, y0, dst.width(), y1 - y0}), a, mode);
    });
    return;
  }
  detail::for_each_span_streamed<T>(src, dst, [&](const T* s, T* d, Index n, bool stream) {
    if constexpr (std::is_same_v<T, u8>)
      detail::threshold_u8_row(s, d, n, u8(a.th), u8(a.mx), m, stream);
    else if constexpr (std::is_same_v<T, u16>)
      detail::threshold_u16_row(s, d, n, u16(a.th), u16(a.mx), m, stream);
    else
      detail::threshold_f32_row(s, d, n, f32(a.th), f32(a.mx), m, stream);
  });
}

template <class T>
Image<T> threshold(ImageView<const T> src, double t, double max_value, ThresholdMode mode) {
  Image<T> out(src.width(), src.height(), src.channels());
  threshold<T>(src, out.view(), t, max_value, mode);
  return out;
}

template void detail::threshold_reference<u8>(ImageView<const u8>, ImageView<u8>, double, double,
                                              ThresholdMode);
template void detail::threshold_reference<u16>(ImageView<const u16>, ImageView<u16>, double, double,
                                               ThresholdMode);
template void detail::threshold_reference<f32>(ImageView<const f32>, ImageView<f32>, double, double,
                                               ThresholdMode);
template void threshold<u8>(ImageView<const u8>, ImageView<u8>, double, double, ThresholdMode);
template void threshold<u16>(ImageView<const u16>, ImageView<u16>, double, double, ThresholdMode);
template void threshold<f32>(ImageView<const f32>, ImageView<f32>, double, double, ThresholdMode);
template Image<u8> threshold<u8>(ImageView<const u8>, double, double, ThresholdMode);
template Image<u16> threshold<u16>(ImageView<const u16>, double, double, ThresholdMode);
template Image<f32> threshold<f32>(ImageView<const f32>, double, double, ThresholdMode);

namespace {
std::vector<std::uint64_t> grey_histogram(std::string_view op, ImageView<const u8> src) {
  detail::check_not_empty(op, src);
  detail::check_channels(op, src, 1, 1);
  return histogram(src, 256).counts[0];
}
}  // namespace

int percentile_threshold(ImageView<const u8> src, double fraction, bool object_is_bright) {
  detail::check_finite("percentile_threshold", "fraction", fraction);
  check_arg(fraction > 0 && fraction < 1, "percentile_threshold", "fraction", "must be in (0, 1)");
  const auto h = grey_histogram("percentile_threshold", src);
  const double object_pixels = fraction * double(src.width()) * double(src.height());
  double total = 0;
  for (int i = 0; i < 256; ++i) {
    const int level = object_is_bright ? 255 - i : i;
    total += double(h[std::size_t(level)]);
    if (total > object_pixels) return level;
  }
  return object_is_bright ? 0 : 255;
}

int otsu_threshold(ImageView<const u8> src) {
  const auto h = grey_histogram("otsu_threshold", src);
  const double n = double(src.width()) * double(src.height());
  double mu = 0;
  for (int i = 0; i < 256; ++i) mu += i * double(h[std::size_t(i)]);
  mu /= n;
  // q1, mu1: weight and mean of {v <= i}; running updates in the order of Otsu's paper.
  double q1 = 0, mu1 = 0, best = 0;
  int t = 0;
  for (int i = 0; i < 256; ++i) {
    const double p = double(h[std::size_t(i)]) / n;
    mu1 *= q1;
    q1 += p;
    const double q2 = 1 - q1;
    if (std::min(q1, q2) < FLT_EPSILON || std::max(q1, q2) > 1 - FLT_EPSILON) continue;
    mu1 = (mu1 + i * p) / q1;
    const double mu2 = (mu - q1 * mu1) / q2;
    const double sigma = q1 * q2 * (mu1 - mu2) * (mu1 - mu2);
    if (sigma > best) best = sigma, t = i;
  }
  return t;
}

int triangle_threshold(ImageView<const u8> src) {
  auto h = grey_histogram("triangle_threshold", src);
  constexpr int n = 256;
  int left = 0, right = n - 1;
  while (left < n && h[std::size_t(left)] == 0) ++left;
  while (right > 0 && h[std::size_t(right)] == 0) --right;
  // The ends of the histogram are the empty bins just outside the occupied range.
  if (left > 0) --left;
  if (right < n - 1) ++right;
  int peak = 0;
  for (int i = 0; i < n; ++i)
    if (h[std::size_t(i)] > h[std::size_t(peak)]) peak = i;
  const bool flipped = peak - left < right - peak;
  if (flipped) {
    std::reverse(h.begin(), h.end());
    left = n - 1 - right;
    peak = n - 1 - peak;
  }
  // Distance to the line from (left, 0) to (peak, h[peak]), up to a constant factor.
  int t = left;
  const double a = double(h[std::size_t(peak)]), b = double(left - peak);
  double best = 0;
  for (int i = left + 1; i <= peak; ++i) {
    const double d = a * i + b * double(h[std::size_t(i)]);
    if (d > best) best = d, t = i;
  }
  --t;
  return flipped ? n - 1 - t : t;
}

}  // namespace vc::imgproc

// ---- adaptive threshold: the local mean from box.hpp / gaussian.hpp ----

namespace vc::imgproc {

void adaptive_threshold(ImageView<const u8> src, ImageView<u8> dst, double max_value,
                        AdaptiveMethod method, ThresholdMode mode, int block, double c) {
  constexpr std::string_view op = "adaptive_threshold";
  detail::check_not_empty(op, src);
  detail::check_channels(op, src, 1, 1);
  check_same_shape(op, src, dst);
  check_arg(src.data() != dst.data(), op, "dst", "must not be the source (not in place)");
  check_arg(block >= 3 && block % 2 == 1 && block <= 255, op, "block", "must be odd, 3..255");
  detail::check_finite(op, "c", c);
  detail::check_finite(op, "max_value", max_value);
  check_arg(mode == ThresholdMode::Binary || mode == ThresholdMode::BinaryInverse, op, "mode",
            "must be binary or inverse");
  // The local mean, rounded to u8, with replicated borders (as cv::adaptiveThreshold).
  // The mean is written into dst and compared there in place (each element reads its own
  // position only): no image-sized allocation, whose page faults cost as much as the compare.
  const ImageView<u8> mean = dst;
  if (method == AdaptiveMethod::Mean)
    box_filter<u8, u8>(src, mean, block, block, true, Border::Replicate);
  else {
    // OpenCV blurs a float copy and rounds the result to u8 (not its fixed-point u8 path).
    Image<f32> f = convert_to<f32, u8>(src);
    Image<f32> g(src.width(), src.height(), 1);
    gaussian_blur<f32>(f.cview(), g.view(), GaussianParams{0, block, 0, 0, Border::Replicate});
    convert<f32, u8>(g.cview(), mean);
  }
  const bool binary = mode == ThresholdMode::Binary;
  // src - mean lies in -255..255, so clamping c first changes no compare (and keeps the
  // conversion to int defined for any finite c).
  const double cc = std::clamp(c, -1000.0, 1000.0);
  const int delta = binary ? int(std::ceil(cc)) : int(std::floor(cc));
  const u8 on = saturate<u8>(max_value);
  // dst = (src - mean > -delta) == binary ? on : 0, a row at a time (SIMD, point_hwy.cpp).
  parallel_rows(src.height(), src.width(), [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y)
      detail::adaptive_compare_u8_row(src.row(y), mean.row(y), dst.row(y), src.width(), delta,
                                      binary, on);
  });
}

Image<u8> adaptive_threshold(ImageView<const u8> src, double max_value, AdaptiveMethod method,
                             ThresholdMode mode, int block, double c) {
  Image<u8> out(src.width(), src.height(), 1);
  adaptive_threshold(src, out.view(), max_value, method, mode, block, c);
  return out;
}

}  // namespace vc::imgproc
