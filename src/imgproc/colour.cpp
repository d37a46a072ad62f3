// Colour-space conversions (colour.hpp). Each conversion is a per-pixel function
// (const T* in, T* out); the driver runs it over rows split between threads.
#include "vc/imgproc/colour.hpp"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>

#include "checks.hpp"
#include "colour_kernels.hpp"
#include "vc/core/parallel.hpp"
#include "vc/core/saturate.hpp"

namespace vc::imgproc {

std::string_view to_string(ColourSpace s) {
  switch (s) {
    case ColourSpace::Rgb:
      return "rgb";
    case ColourSpace::Grey:
      return "grey";
    case ColourSpace::Hsv:
      return "hsv";
    case ColourSpace::Hls:
      return "hls";
    case ColourSpace::YCrCb:
      return "ycrcb";
    case ColourSpace::Lab:
      return "lab";
    case ColourSpace::Xyz:
      return "xyz";
  }
  return "?";
}

std::optional<ColourSpace> parse_colour_space(std::string_view n) {
  if (n == "rgb") return ColourSpace::Rgb;
  if (n == "grey" || n == "gray") return ColourSpace::Grey;
  if (n == "hsv") return ColourSpace::Hsv;
  if (n == "hls") return ColourSpace::Hls;
  if (n == "ycrcb") return ColourSpace::YCrCb;
  if (n == "lab") return ColourSpace::Lab;
  if (n == "xyz") return ColourSpace::Xyz;
  return std::nullopt;
}

namespace {

constexpr int kYuvShift = 14;   // fixed-point bits of grey and YCrCb
constexpr int kXyzShift = 12;   // fixed-point bits of XYZ
constexpr int kGreyShift = 15;  // fixed-point bits of grey
constexpr int fix(double c, int bits) {
  return int(c * (1 << bits) + (c >= 0 ? 0.5 : -0.5));
}
constexpr int descale(long long v, int bits) {
  return int((v + (1LL << (bits - 1))) >> bits);
}

// BT.601 luma weights.
constexpr double kWr = 0.299, kWg = 0.587, kWb = 0.114;
// The SIMD rows (colour_hwy.cpp) use the same fixed-point weights as the references here.
static_assert(detail::kGreyR == fix(kWr, kGreyShift) && detail::kGreyG == fix(kWg, kGreyShift) &&
              detail::kGreyB == (1 << kGreyShift) - detail::kGreyR - detail::kGreyG &&
              detail::kGreyBits == kGreyShift);
static_assert(detail::kYR == fix(kWr, kYuvShift) && detail::kYG == fix(kWg, kYuvShift) &&
              detail::kYB == fix(kWb, kYuvShift) && detail::kCr == fix(0.713, kYuvShift) &&
              detail::kCb == fix(0.564, kYuvShift) && detail::kYBits == kYuvShift);
// sRGB primaries with the D65 white point (linear RGB -> XYZ), and the inverse.
constexpr double kRgbToXyz[9] = {0.412453, 0.357580, 0.180423, 0.212671, 0.715160,
                                 0.072169, 0.019334, 0.119193, 0.950227};
constexpr double kXyzToRgb[9] = {3.240479, -1.53715, -0.498535, -0.969256, 1.875991,
                                 0.041556, 0.055648, -0.204043, 1.057311};
constexpr double kWhiteX = 0.950456, kWhiteZ = 1.088754;  // D65, Y = 1

template <class T>
constexpr bool kInt = !std::is_same_v<T, f32>;
template <class T>
constexpr int kHalf = std::is_same_v<T, u8> ? 128 : 32768;

// ---- grey ----
template <class T>
inline void rgb_to_grey_px(const T* s, T* d) {
  if constexpr (kInt<T>) {
    // 15-bit weights that sum to exactly 2^15 (blue takes the remainder, 3735 rather than
    // round(0.114 × 2^15) = 3736), so white stays white: cvtColor's RGB2GRAY, found by
    // comparing all 2^24 colours against it.
    static constexpr int cr = fix(kWr, kGreyShift), cg = fix(kWg, kGreyShift),
                         cb = (1 << kGreyShift) - cr - cg;
    d[0] =
        T(descale((long long)s[0] * cr + (long long)s[1] * cg + (long long)s[2] * cb, kGreyShift));
  } else {
    d[0] = s[0] * 0.299f + s[1] * 0.587f + s[2] * 0.114f;
  }
}
template <class T>
inline void grey_to_rgb_px(const T* s, T* d) {
  d[0] = d[1] = d[2] = s[0];
}

// ---- YCrCb ----
template <class T>
inline void rgb_to_ycrcb_px(const T* s, T* d) {
  if constexpr (kInt<T>) {
    static constexpr int cr = fix(kWr, kYuvShift), cg = fix(kWg, kYuvShift),
                         cb = fix(kWb, kYuvShift), kcr = fix(0.713, kYuvShift),
                         kcb = fix(0.564, kYuvShift);
    const long long delta = (long long)kHalf<T> << kYuvShift;
    const int y = descale(s[0] * cr + s[1] * cg + s[2] * cb, kYuvShift);
    d[0] = saturate<T>(y);
    d[1] = saturate<T>(descale((long long)(s[0] - y) * kcr + delta, kYuvShift));
    d[2] = saturate<T>(descale((long long)(s[2] - y) * kcb + delta, kYuvShift));
  } else {
    const float y = s[0] * 0.299f + s[1] * 0.587f + s[2] * 0.114f;
    d[0] = y;
    d[1] = (s[0] - y) * 0.713f + 0.5f;
    d[2] = (s[2] - y) * 0.564f + 0.5f;
  }
}
template <class T>
inline void ycrcb_to_rgb_px(const T* s, T* d) {
  if constexpr (kInt<T>) {
    static constexpr int c0 = fix(1.403, kYuvShift), c1 = fix(-0.714, kYuvShift),
                         c2 = fix(-0.344, kYuvShift), c3 = fix(1.773, kYuvShift);
    const int y = s[0], cr = s[1] - kHalf<T>, cb = s[2] - kHalf<T>;
    d[0] = saturate<T>(y + descale((long long)cr * c0, kYuvShift));
    d[1] = saturate<T>(y + descale((long long)cb * c2 + (long long)cr * c1, kYuvShift));
    d[2] = saturate<T>(y + descale((long long)cb * c3, kYuvShift));
  } else {
    const float y = s[0], cr = s[1] - 0.5f, cb = s[2] - 0.5f;
    d[0] = y + cr * 1.403f;
    d[1] = y + cr * -0.714f + cb * -0.344f;
    d[2] = y + cb * 1.773f;
  }
}

// ---- XYZ ----
template <class T>
inline void matrix_px(const T* s, T* d, const double* m) {
  if constexpr (kInt<T>) {
    for (int r = 0; r < 3; ++r) {
      const long long v = (long long)s[0] * fix(m[3 * r], kXyzShift) +
                          (long long)s[1] * fix(m[3 * r + 1], kXyzShift) +
                          (long long)s[2] * fix(m[3 * r + 2], kXyzShift);
      d[r] = saturate<T>(descale(v, kXyzShift));
    }
  } else {
    for (int r = 0; r < 3; ++r)
      d[r] = s[0] * float(m[3 * r]) + s[1] * float(m[3 * r + 1]) + s[2] * float(m[3 * r + 2]);
  }
}

// ---- HSV ----
// u8: OpenCV's integer RGB->HSV. S = round(diff × 255/V) and H = round(h' × 180/(6 diff)),
// each through a table of 12-bit fixed-point reciprocals.
struct HsvTables {
  int sdiv[256], hdiv[256];
  HsvTables() {
    sdiv[0] = hdiv[0] = 0;
    for (int i = 1; i < 256; ++i) {
      sdiv[i] = int(std::nearbyint((255 << 12) / double(i)));
      hdiv[i] = int(std::nearbyint((180 << 12) / (6.0 * i)));
    }
  }
};
inline void rgb_to_hsv_u8(const u8* s, u8* d) {
  static const HsvTables t;
  const int r = s[0], g = s[1], b = s[2];
  const int v = std::max({r, g, b}), vmin = std::min({r, g, b});
  const int diff = v - vmin;
  const int sat = (diff * t.sdiv[v] + (1 << 11)) >> 12;
  int h = v == r ? g - b : v == g ? b - r + 2 * diff : r - g + 4 * diff;
  h = (h * t.hdiv[diff] + (1 << 11)) >> 12;
  if (h < 0) h += 180;
  d[0] = u8(h), d[1] = u8(sat), d[2] = u8(v);
}
// Float RGB in [0, 1] -> H in [0, 360), S, V in [0, 1] (OpenCV's float formula, with its
// FLT_EPSILON guards against division by zero).
inline void rgb_to_hsv_f(float r, float g, float b, float* d) {
  const float v = std::max({r, g, b}), vmin = std::min({r, g, b});
  float diff = v - vmin;
  const float s = diff / (std::fabs(v) + FLT_EPSILON);
  diff = float(60. / (diff + FLT_EPSILON));
  float h = v == r ? (g - b) * diff : v == g ? (b - r) * diff + 120.f : (r - g) * diff + 240.f;
  if (h < 0) h += 360.f;
  d[0] = h, d[1] = s, d[2] = v;
}
// Sector table: which of {v, p, q, t} (or {p2, p1, q, t} for HLS) is R, G, B per sixth of the
// hue circle.
constexpr int kSector[6][3] = {{0, 3, 1}, {2, 0, 1}, {1, 0, 3}, {1, 2, 0}, {3, 1, 0}, {0, 1, 2}};
inline float wrap_hue6(float h, int& sector) {
  if (h < 0) do
      h += 6;
    while (h < 0);
  else if (h >= 6)
    do h -= 6;
    while (h >= 6);
  sector = int(std::floor(h));
  h -= float(sector);
  if (unsigned(sector) >= 6u) sector = 0, h = 0.f;
  return h;
}
// H scaled by hscale to sixths of the circle; S, V in [0, 1] -> RGB in [0, 1].
inline void hsv_to_rgb_f(float h, float s, float v, float hscale, float* rgb) {
  if (s == 0) {
    rgb[0] = rgb[1] = rgb[2] = v;
    return;
  }
  int sector;
  h = wrap_hue6(h * hscale, sector);
  const float tab[4] = {v, v * (1.f - s), v * (1.f - s * h), v * (1.f - s * (1.f - h))};
  for (int k = 0; k < 3; ++k) rgb[k] = tab[kSector[sector][k]];
}

// ---- HLS ----
inline void rgb_to_hls_f(float r, float g, float b, float* d) {
  const float vmax = std::max({r, g, b}), vmin = std::min({r, g, b});
  float diff = vmax - vmin, h = 0, s = 0;
  const float l = (vmax + vmin) * 0.5f;
  if (diff > FLT_EPSILON) {
    s = l < 0.5f ? diff / (vmax + vmin) : diff / (2 - vmax - vmin);
    diff = 60.f / diff;
    h = vmax == r ? (g - b) * diff : vmax == g ? (b - r) * diff + 120.f : (r - g) * diff + 240.f;
    if (h < 0.f) h += 360.f;
  }
  d[0] = h, d[1] = l, d[2] = s;
}
inline void hls_to_rgb_f(float h, float l, float s, float hscale, float* rgb) {
  if (s == 0) {
    rgb[0] = rgb[1] = rgb[2] = l;
    return;
  }
  const float p2 = l <= 0.5f ? l * (1 + s) : l + s - l * s;
  const float p1 = 2 * l - p2;
  int sector;
  h = wrap_hue6(h * hscale, sector);
  const float tab[4] = {p2, p1, p1 + (p2 - p1) * (1 - h), p1 + (p2 - p1) * h};
  for (int k = 0; k < 3; ++k) rgb[k] = tab[kSector[sector][k]];
}

constexpr float kInv255 = 1.f / 255.f;

template <class T>
inline void rgb_to_hsv_px(const T* s, T* d) {
  if constexpr (std::is_same_v<T, u8>)
    rgb_to_hsv_u8(s, d);
  else
    rgb_to_hsv_f(s[0], s[1], s[2], d);
}
template <class T>
inline void hsv_to_rgb_px(const T* s, T* d) {
  if constexpr (std::is_same_v<T, u8>) {
    float rgb[3];
    hsv_to_rgb_f(float(s[0]), s[1] * kInv255, s[2] * kInv255, 6.f / 180.f, rgb);
    for (int k = 0; k < 3; ++k) d[k] = saturate<u8>(rgb[k] * 255.f);
  } else {
    hsv_to_rgb_f(s[0], s[1], s[2], 6.f / 360.f, d);
  }
}
template <class T>
inline void rgb_to_hls_px(const T* s, T* d) {
  if constexpr (std::is_same_v<T, u8>) {
    float hls[3];
    rgb_to_hls_f(s[0] * kInv255, s[1] * kInv255, s[2] * kInv255, hls);
    d[0] = saturate<u8>(hls[0] * 0.5f);
    d[1] = saturate<u8>(hls[1] * 255.f);
    d[2] = saturate<u8>(hls[2] * 255.f);
  } else {
    rgb_to_hls_f(s[0], s[1], s[2], d);
  }
}
template <class T>
inline void hls_to_rgb_px(const T* s, T* d) {
  if constexpr (std::is_same_v<T, u8>) {
    float rgb[3];
    hls_to_rgb_f(float(s[0]), s[1] * kInv255, s[2] * kInv255, 6.f / 180.f, rgb);
    for (int k = 0; k < 3; ++k) d[k] = saturate<u8>(rgb[k] * 255.f);
  } else {
    hls_to_rgb_f(s[0], s[1], s[2], 6.f / 360.f, d);
  }
}

// ---- CIE L*a*b* (CIE 1976; sRGB transfer curve of IEC 61966-2-1; D65) ----
inline double srgb_to_linear(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
inline double linear_to_srgb(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
}
inline double lab_f(double t) {
  return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116;
}
// Lab from linear RGB.
inline void linear_rgb_to_lab_d(double lr, double lg, double lb, double* lab) {
  const double* m = kRgbToXyz;
  const double x = (m[0] * lr + m[1] * lg + m[2] * lb) / kWhiteX;
  const double y = m[3] * lr + m[4] * lg + m[5] * lb;
  const double z = (m[6] * lr + m[7] * lg + m[8] * lb) / kWhiteZ;
  const double fx = lab_f(x), fy = lab_f(y), fz = lab_f(z);
  lab[0] = y > 0.008856 ? 116 * fy - 16 : 903.3 * y;
  lab[1] = 500 * (fx - fy);
  lab[2] = 200 * (fy - fz);
}
inline void rgb_to_lab_d(double r, double g, double b, double* lab) {
  linear_rgb_to_lab_d(srgb_to_linear(r), srgb_to_linear(g), srgb_to_linear(b), lab);
}
// srgb_to_linear(v / 255) for every u8 value: the same doubles as the formula, once.
struct LinearTable {
  double v[256];
  LinearTable() {
    for (int i = 0; i < 256; ++i) v[i] = srgb_to_linear(i / 255.0);
  }
};
const double* linear_table() {
  static const LinearTable t;
  return t.v;
}
inline void lab_to_rgb_d(double l, double a, double b, double* rgb) {
  double y, fy;
  if (l <= 8) {
    y = l / 903.3;
    fy = 7.787 * y + 16.0 / 116;
  } else {
    fy = (l + 16) / 116;
    y = fy * fy * fy;
  }
  auto finv = [](double f) { return f > 0.206893 ? f * f * f : (f - 16.0 / 116) / 7.787; };
  const double x = finv(a / 500 + fy) * kWhiteX, z = finv(fy - b / 200) * kWhiteZ;
  const double* m = kXyzToRgb;
  for (int k = 0; k < 3; ++k)
    rgb[k] = linear_to_srgb(m[3 * k] * x + m[3 * k + 1] * y + m[3 * k + 2] * z);
}
template <class T>
inline void rgb_to_lab_px(const T* s, T* d) {
  double lab[3];
  if constexpr (std::is_same_v<T, u8>) {
    const double* lin = linear_table();
    linear_rgb_to_lab_d(lin[s[0]], lin[s[1]], lin[s[2]], lab);
    d[0] = saturate<u8>(lab[0] * 255 / 100);
    d[1] = saturate<u8>(lab[1] + 128);
    d[2] = saturate<u8>(lab[2] + 128);
  } else {
    rgb_to_lab_d(s[0], s[1], s[2], lab);
    for (int k = 0; k < 3; ++k) d[k] = f32(lab[k]);
  }
}
template <class T>
inline void lab_to_rgb_px(const T* s, T* d) {
  double rgb[3];
  if constexpr (std::is_same_v<T, u8>) {
    lab_to_rgb_d(s[0] * 100.0 / 255, s[1] - 128.0, s[2] - 128.0, rgb);
    for (int k = 0; k < 3; ++k) d[k] = saturate<u8>(rgb[k] * 255);
  } else {
    lab_to_rgb_d(s[0], s[1], s[2], rgb);
    for (int k = 0; k < 3; ++k) d[k] = f32(rgb[k]);
  }
}

template <class T>
using PixelFn = void (*)(const T*, T*);

template <class T>
PixelFn<T> pick(ColourSpace from, ColourSpace to) {
  using S = ColourSpace;
  constexpr bool int16 = std::is_same_v<T, u16>;
  if (from == S::Rgb && to == S::Grey) return rgb_to_grey_px<T>;
  if (from == S::Grey && to == S::Rgb) return grey_to_rgb_px<T>;
  if (from == S::Rgb && to == S::YCrCb) return rgb_to_ycrcb_px<T>;
  if (from == S::YCrCb && to == S::Rgb) return ycrcb_to_rgb_px<T>;
  if (from == S::Rgb && to == S::Xyz)
    return [](const T* s, T* d) { matrix_px<T>(s, d, kRgbToXyz); };
  if (from == S::Xyz && to == S::Rgb)
    return [](const T* s, T* d) { matrix_px<T>(s, d, kXyzToRgb); };
  if constexpr (!int16) {
    if (from == S::Rgb && to == S::Hsv) return rgb_to_hsv_px<T>;
    if (from == S::Hsv && to == S::Rgb) return hsv_to_rgb_px<T>;
    if (from == S::Rgb && to == S::Hls) return rgb_to_hls_px<T>;
    if (from == S::Hls && to == S::Rgb) return hls_to_rgb_px<T>;
    if (from == S::Rgb && to == S::Lab) return rgb_to_lab_px<T>;
    if (from == S::Lab && to == S::Rgb) return lab_to_rgb_px<T>;
  }
  return nullptr;
}

template <class T>
PixelFn<T> validate(ImageView<const T> src, ImageView<T> dst, ColourSpace from, ColourSpace to) {
  constexpr std::string_view op = "convert_colour";
  detail::check_not_empty(op, src);
  if (from == ColourSpace::Rgb)
    detail::check_channels(op, src, 3, 4);
  else if (from == ColourSpace::Grey)
    detail::check_channels(op, src, 1, 1);
  else
    detail::check_channels(op, src, 3, 3);
  check_arg(from == to || from == ColourSpace::Rgb || to == ColourSpace::Rgb, op, "to",
            "one side must be rgb (convert in two steps)");
  const int out_ch = from == to ? src.channels() : to == ColourSpace::Grey ? 1 : 3;
  detail::check_dst(op, src, dst, out_ch);
  check_arg(src.data() != dst.data(), op, "dst", "must not be the source (not in place)");
  if (from == to) return nullptr;
  PixelFn<T> f = pick<T>(from, to);
  if (!f)
    throw Error(ErrorCode::Unsupported, op, "src",
                std::string(to_string(from)) + " -> " + std::string(to_string(to)) +
                    " takes u8 or f32 images");
  return f;
}

}  // namespace

template <class T>
void convert_colour_reference(ImageView<const T> src, ImageView<T> dst, ColourSpace from,
                              ColourSpace to) {
  PixelFn<T> f = validate(src, dst, from, to);
  if (!f) {
    for (Index y = 0; y < src.height(); ++y)
      std::copy_n(src.row(y), src.row_elements(), dst.row(y));
    return;
  }
  for (Index y = 0; y < src.height(); ++y)
    for (Index x = 0; x < src.width(); ++x) f(&src.at(x, y), &dst.at(x, y));
}

template <class T>
void convert_colour(ImageView<const T> src, ImageView<T> dst, ColourSpace from, ColourSpace to) {
  PixelFn<T> f = validate(src, dst, from, to);
  const int sc = src.channels(), dc = dst.channels();
  const Index w = src.width();
  // Dispatch once per call to a loop with the pixel function inlined.
  auto run = [&](auto fn) {
    parallel_rows(src.height(), w, [&](Index y0, Index y1) {
      for (Index y = y0; y < y1; ++y) {
        const T* s = src.row(y);
        T* d = dst.row(y);
        for (Index x = 0; x < w; ++x) fn(s + x * sc, d + x * dc);
      }
    });
  };
  using S = ColourSpace;
  if constexpr (std::is_same_v<T, u8>) {
    // SIMD rows for the common u8 conversions (colour_hwy.cpp), same fixed point.
    const bool grey = from == S::Rgb && to == S::Grey;
    const bool ycrcb = from == S::Rgb && to == S::YCrCb && sc == 3;
    const bool hsv = from == S::Rgb && to == S::Hsv && sc == 3;
    if (from == S::Rgb && to == S::Lab) {
      detail::LabConstants k{linear_table(), {}, kWhiteX, kWhiteZ};
      std::copy_n(kRgbToXyz, 9, k.m);
      parallel_rows(src.height(), w * 8, [&](Index y0, Index y1) {
        for (Index y = y0; y < y1; ++y) detail::rgb_to_lab_u8_row(src.row(y), dst.row(y), w, sc, k);
      });
      return;
    }
    if (grey || ycrcb || hsv) {
      parallel_rows(src.height(), w, [&](Index y0, Index y1) {
        for (Index y = y0; y < y1; ++y) {
          if (grey)
            detail::rgb_to_grey_u8_row(src.row(y), dst.row(y), w, sc);
          else if (ycrcb)
            detail::rgb_to_ycrcb_u8_row(src.row(y), dst.row(y), w);
          else
            detail::rgb_to_hsv_u8_row(src.row(y), dst.row(y), w);
        }
      });
      return;
    }
  }
  if (!f) {
    run([&](const T* s, T* d) { std::copy_n(s, sc, d); });
  } else if (from == S::Rgb && to == S::Grey) {
    run(rgb_to_grey_px<T>);
  } else if (from == S::Rgb && to == S::YCrCb) {
    run(rgb_to_ycrcb_px<T>);
  } else {
    run(f);
  }
}

template <class T>
Image<T> convert_colour(ImageView<const T> src, ColourSpace from, ColourSpace to) {
  const int out_ch = from == to ? src.channels() : to == ColourSpace::Grey ? 1 : 3;
  Image<T> out(src.width(), src.height(), out_ch);
  convert_colour<T>(src, out.view(), from, to);
  return out;
}

template <class T>
Image<T> rgb_to_grey(ImageView<const T> src) {
  return convert_colour<T>(src, ColourSpace::Rgb, ColourSpace::Grey);
}
template <class T>
Image<T> grey_to_rgb(ImageView<const T> src) {
  return convert_colour<T>(src, ColourSpace::Grey, ColourSpace::Rgb);
}

#define VC_INSTANTIATE_COLOUR(T)                                                               \
  template void convert_colour<T>(ImageView<const T>, ImageView<T>, ColourSpace, ColourSpace); \
  template Image<T> convert_colour<T>(ImageView<const T>, ColourSpace, ColourSpace);           \
  template void convert_colour_reference<T>(ImageView<const T>, ImageView<T>, ColourSpace,     \
                                            ColourSpace);                                      \
  template Image<T> rgb_to_grey<T>(ImageView<const T>);                                        \
  template Image<T> grey_to_rgb<T>(ImageView<const T>);
VC_INSTANTIATE_COLOUR(u8)
VC_INSTANTIATE_COLOUR(u16)
VC_INSTANTIATE_COLOUR(f32)

}  // namespace vc::imgproc
