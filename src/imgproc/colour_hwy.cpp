// SIMD rows of the u8 colour conversions (colour_kernels.hpp): pixels deinterleaved into
// planes a quarter vector at a time, widened to 32-bit lanes, the fixed-point sums formed
// exactly, and narrowed with saturation. Same results as colour.cpp's per-pixel formulas.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "colour_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>
// After highway.h: the per-target maths (exp, log) is re-included for each target.
#include <hwy/contrib/math/math-inl.h>

#include <algorithm>

#include "colour_kernels.hpp"
#include "vc/core/saturate.hpp"

HWY_BEFORE_NAMESPACE();
namespace vc::imgproc::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

inline int grey_value(int r, int g, int b) {
  return (r * kGreyR + g * kGreyG + b * kGreyB + (1 << (kGreyBits - 1))) >> kGreyBits;
}

void RgbToGreyU8(const u8* s, u8* d, Index w, int sc) {
  const hn::ScalableTag<int32_t> di;
  const hn::Rebind<uint8_t, decltype(di)> d8;  // a quarter vector of u8
  const Index n = Index(hn::Lanes(di));
  const auto cr = hn::Set(di, kGreyR), cg = hn::Set(di, kGreyG), cb = hn::Set(di, kGreyB);
  const auto half = hn::Set(di, 1 << (kGreyBits - 1));
  Index x = 0;
  for (; x + n <= w; x += n) {
    hn::Vec<decltype(d8)> r, g, b, a;
    if (sc == 3)
      hn::LoadInterleaved3(d8, s + 3 * x, r, g, b);
    else
      hn::LoadInterleaved4(d8, s + 4 * x, r, g, b, a);
    auto v = hn::Add(hn::Mul(hn::PromoteTo(di, r), cr), hn::Mul(hn::PromoteTo(di, g), cg));
    v = hn::Add(hn::Add(v, hn::Mul(hn::PromoteTo(di, b), cb)), half);
    hn::StoreU(hn::DemoteTo(d8, hn::ShiftRight<kGreyBits>(v)), d8, d + x);
  }
  for (; x < w; ++x) {
    const u8* p = s + x * sc;
    d[x] = u8(grey_value(p[0], p[1], p[2]));
  }
}

void RgbToYCrCbU8(const u8* s, u8* d, Index w) {
  const hn::ScalableTag<int32_t> di;
  const hn::Rebind<uint8_t, decltype(di)> d8;
  const Index n = Index(hn::Lanes(di));
  const auto cr = hn::Set(di, kYR), cg = hn::Set(di, kYG), cb = hn::Set(di, kYB);
  const auto kr = hn::Set(di, kCr), kb = hn::Set(di, kCb);
  const auto half = hn::Set(di, 1 << (kYBits - 1));
  const auto delta_half = hn::Set(di, (128 << kYBits) + (1 << (kYBits - 1)));
  Index x = 0;
  for (; x + n <= w; x += n) {
    hn::Vec<decltype(d8)> r8, g8, b8;
    hn::LoadInterleaved3(d8, s + 3 * x, r8, g8, b8);
    const auto r = hn::PromoteTo(di, r8), g = hn::PromoteTo(di, g8), b = hn::PromoteTo(di, b8);
    auto y = hn::Add(hn::Mul(r, cr), hn::Mul(g, cg));
    y = hn::ShiftRight<kYBits>(hn::Add(hn::Add(y, hn::Mul(b, cb)), half));
    const auto vcr = hn::ShiftRight<kYBits>(hn::Add(hn::Mul(hn::Sub(r, y), kr), delta_half));
    const auto vcb = hn::ShiftRight<kYBits>(hn::Add(hn::Mul(hn::Sub(b, y), kb), delta_half));
    hn::StoreInterleaved3(hn::DemoteTo(d8, y), hn::DemoteTo(d8, vcr), hn::DemoteTo(d8, vcb), d8,
                          d + 3 * x);
  }
  for (; x < w; ++x) {
    const u8* p = s + 3 * x;
    const int y = (p[0] * kYR + p[1] * kYG + p[2] * kYB + (1 << (kYBits - 1))) >> kYBits;
    const int vcr = ((p[0] - y) * kCr + (128 << kYBits) + (1 << (kYBits - 1))) >> kYBits;
    const int vcb = ((p[2] - y) * kCb + (128 << kYBits) + (1 << (kYBits - 1))) >> kYBits;
    d[3 * x] = u8(y);
    d[3 * x + 1] = u8(std::clamp(vcr, 0, 255));
    d[3 * x + 2] = u8(std::clamp(vcb, 0, 255));
  }
}

// OpenCV's integer RGB -> HSV: S = (diff sdiv[V] + 2^11) >> 12 and H = (h' hdiv[diff] +
// 2^11) >> 12 with sdiv[i] = round(255 2^12 / i), hdiv[i] = round(180 2^12 / (6 i)). The
// reciprocals are computed per lane in float rather than gathered from the tables: N / i
// for integers N < 2^21 and i <= 255 is never within float rounding of a .5 tie, so
// NearestInt gives the table's value (a test runs all 2^24 colours against the reference).
void RgbToHsvU8(const u8* s, u8* d, Index w) {
  const hn::ScalableTag<int32_t> di;
  const hn::Rebind<float, decltype(di)> df;
  const hn::Rebind<uint8_t, decltype(di)> d8;
  const Index n = Index(hn::Lanes(di));
  const auto one = hn::Set(di, 1), round = hn::Set(di, 1 << 11);
  const auto snum = hn::Set(df, float(255 << 12)), hnum = hn::Set(df, float((180 << 12) / 6));
  Index x = 0;
  for (; x + n <= w; x += n) {
    hn::Vec<decltype(d8)> r8, g8, b8;
    hn::LoadInterleaved3(d8, s + 3 * x, r8, g8, b8);
    const auto r = hn::PromoteTo(di, r8), g = hn::PromoteTo(di, g8), b = hn::PromoteTo(di, b8);
    const auto v = hn::Max(hn::Max(r, g), b);
    const auto diff = hn::Sub(v, hn::Min(hn::Min(r, g), b));
    const auto sdiv = hn::NearestInt(hn::Div(snum, hn::ConvertTo(df, hn::Max(v, one))));
    const auto hdiv = hn::NearestInt(hn::Div(hnum, hn::ConvertTo(df, hn::Max(diff, one))));
    const auto sat = hn::ShiftRight<12>(hn::Add(hn::Mul(diff, sdiv), round));
    const auto diff2 = hn::Add(diff, diff);
    auto h = hn::IfThenElse(hn::Eq(v, r), hn::Sub(g, b),
                            hn::IfThenElse(hn::Eq(v, g), hn::Add(hn::Sub(b, r), diff2),
                                           hn::Add(hn::Sub(r, g), hn::Add(diff2, diff2))));
    h = hn::ShiftRight<12>(hn::Add(hn::Mul(h, hdiv), round));
    h = hn::IfThenElse(hn::Lt(h, hn::Zero(di)), hn::Add(h, hn::Set(di, 180)), h);
    hn::StoreInterleaved3(hn::DemoteTo(d8, h), hn::DemoteTo(d8, sat), hn::DemoteTo(d8, v), d8,
                          d + 3 * x);
  }
  for (; x < w; ++x) {
    const u8* p = s + 3 * x;
    const int r = p[0], g = p[1], b = p[2];
    const int v = std::max(std::max(r, g), b), diff = v - std::min(std::min(r, g), b);
    const int sdiv = hsv_sdiv(v), hdiv = hsv_hdiv(diff);
    int h = v == r ? g - b : v == g ? b - r + 2 * diff : r - g + 4 * diff;
    h = (h * hdiv + (1 << 11)) >> 12;
    if (h < 0) h += 180;
    d[3 * x] = u8(h);
    d[3 * x + 1] = u8((diff * sdiv + (1 << 11)) >> 12);
    d[3 * x + 2] = u8(v);
  }
}

// cbrt(t) for t in [0.008856, 2] without exp or log: the float bit-pattern estimate
// (the bits divided by 3 plus a bias: within 3.5 %), one Halley step in float,
// y ← y (y^3 + 2t) / (2y^3 + t), which cubes the relative error (3e-5), then one in double
// (2e-14 relative, about 1e-11 in the u8 output's units, where std::cbrt is within an ulp).
// The exhaustive test of all 2^24 colours on every target shows that no u8 result moves.
template <class D, class V>
HWY_INLINE V Cbrt(D d, V t) {
  const hn::Rebind<float, D> df;
  const hn::Rebind<int32_t, D> di;
  const auto tf = hn::DemoteTo(df, t);
  const auto bits = hn::ConvertTo(df, hn::BitCast(di, tf));
  auto yf = hn::BitCast(
      df, hn::Add(hn::ConvertTo(di, hn::Mul(bits, hn::Set(df, 1.0f / 3))), hn::Set(di, 709921077)));
  auto halley = [](auto y, auto x) {
    const auto y3 = hn::Mul(hn::Mul(y, y), y);
    return hn::Div(hn::Mul(y, hn::Add(y3, hn::Add(x, x))), hn::Add(hn::Add(y3, y3), x));
  };
  yf = halley(yf, tf);
  auto y = hn::PromoteTo(d, yf);
  return halley(y, t);
}

// colour.cpp's linear_rgb_to_lab_d in double lanes, the same operations in the same order
// (no fused multiply-add), except that cbrt is Cbrt above. u8 in, u8 out through blocks of
// 64 pixels: the table look-ups and the byte interleave are scalar, the maths and rounding SIMD.
void RgbToLabU8(const u8* s, u8* d, Index w, int sc, const LabConstants& k) {
  const hn::ScalableTag<double> dd;
  const Index n = Index(hn::Lanes(dd));
  constexpr Index kBlock = 64;
  alignas(64) double lr[kBlock], lg[kBlock], lb[kBlock], vl[kBlock], va[kBlock], vb[kBlock];
  const auto m0 = hn::Set(dd, k.m[0]), m1 = hn::Set(dd, k.m[1]), m2 = hn::Set(dd, k.m[2]);
  const auto m3 = hn::Set(dd, k.m[3]), m4 = hn::Set(dd, k.m[4]), m5 = hn::Set(dd, k.m[5]);
  const auto m6 = hn::Set(dd, k.m[6]), m7 = hn::Set(dd, k.m[7]), m8 = hn::Set(dd, k.m[8]);
  const auto wx = hn::Set(dd, k.white_x), wz = hn::Set(dd, k.white_z);
  const auto eps = hn::Set(dd, 0.008856), slope = hn::Set(dd, 7.787),
             offset = hn::Set(dd, 16.0 / 116);
  auto lab_f = [&](auto t) {
    const auto cube_root = Cbrt(dd, hn::Max(t, eps));
    return hn::IfThenElse(hn::Gt(t, eps), cube_root, hn::Add(hn::Mul(slope, t), offset));
  };
  for (Index x0 = 0; x0 < w; x0 += kBlock) {
    const Index m = std::min(kBlock, w - x0);
    const u8* p = s + x0 * sc;
    for (Index i = 0; i < m; ++i) {
      lr[i] = k.linear[p[i * sc]];
      lg[i] = k.linear[p[i * sc + 1]];
      lb[i] = k.linear[p[i * sc + 2]];
    }
    for (Index i = m; i < kBlock; ++i) lr[i] = lg[i] = lb[i] = 0;
    for (Index i = 0; i < kBlock; i += n) {
      const auto r = hn::Load(dd, lr + i), g = hn::Load(dd, lg + i), b = hn::Load(dd, lb + i);
      const auto x = hn::Div(hn::Add(hn::Add(hn::Mul(m0, r), hn::Mul(m1, g)), hn::Mul(m2, b)), wx);
      const auto y = hn::Add(hn::Add(hn::Mul(m3, r), hn::Mul(m4, g)), hn::Mul(m5, b));
      const auto z = hn::Div(hn::Add(hn::Add(hn::Mul(m6, r), hn::Mul(m7, g)), hn::Mul(m8, b)), wz);
      const auto fx = lab_f(x), fy = lab_f(y), fz = lab_f(z);
      const auto l = hn::IfThenElse(hn::Gt(y, eps),
                                    hn::Sub(hn::Mul(hn::Set(dd, 116.0), fy), hn::Set(dd, 16.0)),
                                    hn::Mul(hn::Set(dd, 903.3), y));
      // saturate<u8> of a finite value in lanes: clamped, rounded to nearest even.
      auto to_u8 = [&](auto v) {
        return hn::Round(hn::Min(hn::Max(v, hn::Zero(dd)), hn::Set(dd, 255.0)));
      };
      hn::Store(to_u8(hn::Div(hn::Mul(l, hn::Set(dd, 255.0)), hn::Set(dd, 100.0))), dd, vl + i);
      hn::Store(to_u8(hn::Add(hn::Mul(hn::Set(dd, 500.0), hn::Sub(fx, fy)), hn::Set(dd, 128.0))),
                dd, va + i);
      hn::Store(to_u8(hn::Add(hn::Mul(hn::Set(dd, 200.0), hn::Sub(fy, fz)), hn::Set(dd, 128.0))),
                dd, vb + i);
    }
    u8* q = d + x0 * 3;
    for (Index i = 0; i < m; ++i) {
      q[3 * i] = u8(vl[i]);  // whole numbers in 0..255 already
      q[3 * i + 1] = u8(va[i]);
      q[3 * i + 2] = u8(vb[i]);
    }
  }
}

}  // namespace vc::imgproc::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::imgproc::detail {
HWY_EXPORT(RgbToGreyU8);
HWY_EXPORT(RgbToYCrCbU8);
HWY_EXPORT(RgbToHsvU8);
HWY_EXPORT(RgbToLabU8);
void rgb_to_lab_u8_row(const u8* s, u8* d, Index w, int src_channels, const LabConstants& k) {
  HWY_DYNAMIC_DISPATCH(RgbToLabU8)(s, d, w, src_channels, k);
}
void rgb_to_hsv_u8_row(const u8* s, u8* d, Index w) {
  HWY_DYNAMIC_DISPATCH(RgbToHsvU8)(s, d, w);
}
void rgb_to_grey_u8_row(const u8* s, u8* d, Index w, int src_channels) {
  HWY_DYNAMIC_DISPATCH(RgbToGreyU8)(s, d, w, src_channels);
}
void rgb_to_ycrcb_u8_row(const u8* s, u8* d, Index w) {
  HWY_DYNAMIC_DISPATCH(RgbToYCrCbU8)(s, d, w);
}
}  // namespace vc::imgproc::detail
#endif
