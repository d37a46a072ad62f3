// Point operations: each is a function F(v) on values in [0, M]; integer images evaluate F
// once per possible value into a table (apply_lut), f32 images evaluate it per pixel.
// Fast paths through the one row driver (point_rows.hpp) with SIMD row kernels
// (point_hwy.cpp): negate of u8/u16; u8 tables as vectors where the CPU has AVX-512 VBMI
// (lut_hwy.cpp), and otherwise brightness/contrast of u8 as a float multiply-add whenever
// that reproduces the exact table for all 256 values (checked per call).
#include "vc/imgproc/point_ops.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <mutex>
#include <vector>

#include "checks.hpp"
#include "lut_kernels.hpp"
#include "point_kernels.hpp"
#include "point_rows.hpp"
#include "vc/core/saturate.hpp"
#include "vc/imgproc/histogram.hpp"
#include "vc/imgproc/lut.hpp"

namespace vc::imgproc {
namespace {

template <class T>
constexpr double kMax = full_scale<T>();

template <class T>
T clip_round(double v) {
  if constexpr (std::is_same_v<T, f32>) {
    if (!(v == v)) return 0.f;
    return f32(std::clamp(v, 0.0, 1.0));
  } else {
    return saturate<T>(v);
  }
}

// Runs F over every element: table look-up for u8/u16 (one table per channel when
// `tables` holds channels × entries), per pixel for f32.
template <class T, class F>
void run_point(std::string_view op, ImageView<const T> src, ImageView<T> dst, const F& f) {
  detail::check_not_empty(op, src);
  check_same_shape(op, src, dst);
  if constexpr (std::is_same_v<T, f32>) {
    map_pixels<f32>(src, dst, [&](f32 v) { return clip_round<f32>(f(double(v))); });
  } else {
    const std::size_t n = std::size_t(kMax<T>) + 1;
    std::vector<T> table(n);
    for (std::size_t v = 0; v < n; ++v) table[v] = clip_round<T>(f(double(v)));
    apply_lut(src, dst, std::span<const T>(table));
  }
}

template <class T>
Image<T> like(ImageView<const T> src) {
  return Image<T>(src.width(), src.height(), src.channels());
}

// The value at fraction q of the sorted values of channel c: the smallest v with more than
// q × N values <= v (q = 0: the minimum), or for `from_top` the largest v with more than
// q × N values >= v (q = 0: the maximum). Integer types read it off the channel's histogram
// (`counts`, one bin per value); f32 sorts the values.
double channel_percentile(ImageView<const f32> src, int c, double q, bool from_top) {
  const double total = double(src.width()) * double(src.height());
  const double need = q * total;
  std::vector<f32> v;
  v.reserve(std::size_t(total));
  for (Index y = 0; y < src.height(); ++y)
    for (Index x = 0; x < src.width(); ++x) v.push_back(src.at(x, y, c));
  std::sort(v.begin(), v.end());
  std::size_t k = std::min(v.size() - 1, std::size_t(std::floor(need)));
  return from_top ? v[v.size() - 1 - k] : v[k];
}
// The smallest and largest value of each channel (integer types): for a min–max stretch one
// pass of SIMD compares (point_hwy.cpp) instead of a histogram. Rows are split over threads
// and the per-chunk results merged (min and max do not depend on the order).
template <class T>
void channel_min_max(ImageView<const T> src, double* lo, double* hi) {
  const int ch = src.channels();
  const Index n = src.row_elements();
  T glo[4], ghi[4];
  std::fill_n(glo, 4, std::numeric_limits<T>::max());
  std::fill_n(ghi, 4, T(0));
  std::mutex merge;
  parallel_rows(src.height(), n, [&](Index y0, Index y1) {
    T l[4], h[4];
    std::fill_n(l, 4, std::numeric_limits<T>::max());
    std::fill_n(h, 4, T(0));
    detail::min_max_rows(src.row(y0), src.stride_bytes(), y1 - y0, n, ch, l, h);
    const std::lock_guard<std::mutex> lock(merge);
    for (int c = 0; c < ch; ++c) glo[c] = std::min(glo[c], l[c]), ghi[c] = std::max(ghi[c], h[c]);
  });
  for (int c = 0; c < ch; ++c) lo[c] = double(glo[c]), hi[c] = double(ghi[c]);
}

double histogram_percentile(const std::vector<std::uint64_t>& counts, double total, double q,
                            bool from_top) {
  const double need = q * total;
  double acc = 0;
  const Index n = Index(counts.size());
  for (Index i = 0; i < n; ++i) {
    const Index v = from_top ? n - 1 - i : i;
    acc += double(counts[std::size_t(v)]);
    if (acc > need) return double(v);
  }
  return from_top ? 0 : double(n - 1);
}

}  // namespace

namespace detail {
template <class T>
void point_reference(ImageView<const T> src, ImageView<T> dst,
                     const std::function<double(double)>& f) {
  check_same_shape("point_reference", src, dst);
  for (Index y = 0; y < src.height(); ++y)
    for (Index x = 0; x < src.width(); ++x)
      for (int c = 0; c < src.channels(); ++c)
        dst.at(x, y, c) = clip_round<T>(f(double(src.at(x, y, c))));
}
}  // namespace detail

template <class T>
void negate(ImageView<const T> src, ImageView<T> dst) {
  if constexpr (std::is_same_v<T, f32>) {
    run_point("negate", src, dst, [](double v) { return kMax<T> - v; });
  } else {
    // M - v is always in range: no table needed.
    detail::check_not_empty("negate", src);
    check_same_shape("negate", src, dst);
    detail::for_each_span_streamed<T>(src, dst, [](const T* s, T* d, Index n, bool stream) {
      if constexpr (std::is_same_v<T, u8>)
        detail::negate_u8_row(s, d, n, stream);
      else
        detail::negate_u16_row(s, d, n, stream);
    });
  }
}

// clip(gain × v + bias): the exact table for integer types, or for u8 the SIMD
// multiply-add in float when it gives that same table (it does unless gain × v + bias lands
// within float rounding of a .5 tie or the parameters are too large for float).
template <class T>
void scale_add(std::string_view op, ImageView<const T> src, ImageView<T> dst, double gain,
               double bias) {
  auto f = [=](double v) { return gain * v + bias; };
  if constexpr (std::is_same_v<T, u8>) {
    detail::check_not_empty(op, src);
    check_same_shape(op, src, dst);
    // With a vector table look-up the table is the fastest form, and exact by construction.
    if (!detail::lut_u8_is_vector() && std::fabs(gain) <= 1e30 && std::fabs(bias) <= 1e30) {
      const float gf = float(gain), bf = float(bias);
      bool same = true;
      for (int v = 0; v < 256 && same; ++v)
        same = detail::scale_add_u8_value(u8(v), gf, bf) == clip_round<u8>(f(double(v)));
      if (same) {
        detail::for_each_span<u8>(src, dst, [=](const u8* s, u8* d, Index n) {
          detail::scale_add_u8_row(s, d, n, gf, bf);
        });
        return;
      }
    }
  }
  run_point(op, src, dst, f);
}
template <class T>
void brightness(ImageView<const T> src, ImageView<T> dst, double b) {
  detail::check_finite("brightness", "b", b);
  scale_add<T>("brightness", src, dst, 1.0, b);
}
template <class T>
void contrast(ImageView<const T> src, ImageView<T> dst, double gain, double bias) {
  detail::check_finite("contrast", "gain", gain);
  detail::check_finite("contrast", "bias", bias);
  check_arg(gain >= 0, "contrast", "gain", "must be >= 0");
  scale_add<T>("contrast", src, dst, gain, bias);
}
template <class T>
void gamma(ImageView<const T> src, ImageView<T> dst, double g) {
  detail::check_finite("gamma", "gamma", g);
  check_arg(g > 0, "gamma", "gamma", "must be > 0");
  run_point("gamma", src, dst,
            [g](double v) { return kMax<T> * std::pow(std::max(v, 0.0) / kMax<T>, g); });
}
template <class T>
void solarise(ImageView<const T> src, ImageView<T> dst, double t) {
  detail::check_finite("solarise", "threshold", t);
  check_arg(t >= 0 && t <= kMax<T>, "solarise", "threshold", "must be in [0, full scale]");
  run_point("solarise", src, dst, [=](double v) { return v > t ? kMax<T> - v : v; });
}
template <class T>
void quantise(ImageView<const T> src, ImageView<T> dst, int levels) {
  const double steps = std::is_same_v<T, f32> ? 1.0 : kMax<T> + 1;
  check_arg(levels >= 2 && (std::is_same_v<T, f32> || levels <= steps), "quantise", "levels",
            "must be in 2..(full scale + 1)");
  run_point("quantise", src, dst, [=](double v) {
    const double k = std::min(std::floor(v * levels / steps), double(levels - 1));
    return k * kMax<T> / (levels - 1);
  });
}

template <class T>
void stretch(ImageView<const T> src, ImageView<T> dst, double percentile) {
  detail::check_finite("stretch", "percentile", percentile);
  check_arg(percentile >= 0 && percentile < 50, "stretch", "percentile", "must be in [0, 50)");
  detail::check_not_empty("stretch", src);
  check_same_shape("stretch", src, dst);
  const int ch = src.channels();
  double lo[4], hi[4];
  if constexpr (std::is_same_v<T, f32>) {
    for (int c = 0; c < ch; ++c) {
      lo[c] = channel_percentile(src, c, percentile / 100, false);
      hi[c] = channel_percentile(src, c, percentile / 100, true);
    }
  } else if (percentile == 0) {
    // The 0 % limits are the minimum and the maximum.
    channel_min_max(src, lo, hi);
  } else {
    // One bin per value: the exact counts, from the threaded SIMD histogram.
    const Histogram h = histogram<T>(src, int(kMax<T>) + 1);
    const double total = double(src.width()) * double(src.height());
    for (int c = 0; c < ch; ++c) {
      lo[c] = histogram_percentile(h.counts[std::size_t(c)], total, percentile / 100, false);
      hi[c] = histogram_percentile(h.counts[std::size_t(c)], total, percentile / 100, true);
    }
  }
  auto f = [&](int c, double v) {
    if (!(hi[c] > lo[c])) return v;
    return (v - lo[c]) * kMax<T> / (hi[c] - lo[c]);
  };
  if constexpr (std::is_same_v<T, f32>) {
    const Index w = src.width();
    parallel_rows(src.height(), w * ch, [&](Index y0, Index y1) {
      for (Index y = y0; y < y1; ++y)
        for (Index x = 0; x < w; ++x)
          for (int c = 0; c < ch; ++c)
            dst.at(x, y, c) = clip_round<f32>(f(c, double(src.at(x, y, c))));
    });
  } else {
    const std::size_t n = std::size_t(kMax<T>) + 1;
    std::vector<T> table(n * std::size_t(ch));
    for (std::size_t v = 0; v < n; ++v)
      for (int c = 0; c < ch; ++c) table[v * ch + c] = clip_round<T>(f(c, double(v)));
    apply_lut(src, dst, std::span<const T>(table));
  }
}

template <class T>
Image<T> negate(ImageView<const T> src) {
  Image<T> out = like(src);
  negate<T>(src, out.view());
  return out;
}
template <class T>
Image<T> brightness(ImageView<const T> src, double b) {
  Image<T> out = like(src);
  brightness<T>(src, out.view(), b);
  return out;
}
template <class T>
Image<T> contrast(ImageView<const T> src, double gain, double bias) {
  Image<T> out = like(src);
  contrast<T>(src, out.view(), gain, bias);
  return out;
}
template <class T>
Image<T> gamma(ImageView<const T> src, double g) {
  Image<T> out = like(src);
  gamma<T>(src, out.view(), g);
  return out;
}
template <class T>
Image<T> solarise(ImageView<const T> src, double t) {
  Image<T> out = like(src);
  solarise<T>(src, out.view(), t);
  return out;
}
template <class T>
Image<T> stretch(ImageView<const T> src, double p) {
  Image<T> out = like(src);
  stretch<T>(src, out.view(), p);
  return out;
}
template <class T>
Image<T> quantise(ImageView<const T> src, int levels) {
  Image<T> out = like(src);
  quantise<T>(src, out.view(), levels);
  return out;
}

#define VC_INSTANTIATE_POINT(T)                                                   \
  template void detail::point_reference<T>(ImageView<const T>, ImageView<T>,      \
                                           const std::function<double(double)>&); \
  template void negate<T>(ImageView<const T>, ImageView<T>);                      \
  template Image<T> negate<T>(ImageView<const T>);                                \
  template void brightness<T>(ImageView<const T>, ImageView<T>, double);          \
  template Image<T> brightness<T>(ImageView<const T>, double);                    \
  template void contrast<T>(ImageView<const T>, ImageView<T>, double, double);    \
  template Image<T> contrast<T>(ImageView<const T>, double, double);              \
  template void gamma<T>(ImageView<const T>, ImageView<T>, double);               \
  template Image<T> gamma<T>(ImageView<const T>, double);                         \
  template void solarise<T>(ImageView<const T>, ImageView<T>, double);            \
  template Image<T> solarise<T>(ImageView<const T>, double);                      \
  template void stretch<T>(ImageView<const T>, ImageView<T>, double);             \
  template Image<T> stretch<T>(ImageView<const T>, double);                       \
  template void quantise<T>(ImageView<const T>, ImageView<T>, int);               \
  template Image<T> quantise<T>(ImageView<const T>, int);
VC_INSTANTIATE_POINT(u8)
VC_INSTANTIATE_POINT(u16)
VC_INSTANTIATE_POINT(f32)

}  // namespace vc::imgproc
