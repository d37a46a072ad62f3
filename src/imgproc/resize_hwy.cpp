// SIMD row kernels of resize (resize_kernels.hpp), compiled for every Highway target and
// chosen at run time. Same results as the scalar loops in resize.cpp, bit for bit.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "resize_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>
#include <cmath>

#include "resize_kernels.hpp"

HWY_BEFORE_NAMESPACE();
namespace vc::imgproc::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <int CH>
void Area2x2Scalar(const u8* a, const u8* b, u8* d, Index x0, Index dw) {
  for (Index x = x0; x < dw; ++x)
    for (int c = 0; c < CH; ++c) {
      const Index i = 2 * x * CH + c;
      d[x * CH + c] = u8((a[i] + a[i + CH] + b[i] + b[i + CH] + 2) >> 2);
    }
}

#if HWY_TARGET != HWY_SCALAR
// Sums of horizontally adjacent u8 lanes, as u16: each u16 lane holds one pair.
template <class D8, class V8>
HWY_INLINE auto PairSums(D8 d8, V8 v) {
  const hn::Repartition<uint16_t, D8> d16;
  (void)d8;
  const auto w = hn::BitCast(d16, v);
  return hn::Add(hn::And(w, hn::Set(d16, 0xFF)), hn::ShiftRight<8>(w));
}
// (pair sums of a + pair sums of b + 2) >> 2, as half as many u8 lanes.
template <class D8, class V8>
HWY_INLINE auto Average4(D8 d8, V8 a, V8 b) {
  const hn::Repartition<uint16_t, D8> d16;
  const hn::Repartition<int16_t, D8> di16;
  const hn::Rebind<uint8_t, decltype(d16)> dh;
  const auto s = hn::Add(hn::Add(PairSums(d8, a), PairSums(d8, b)), hn::Set(d16, 2));
  return hn::DemoteTo(dh, hn::BitCast(di16, hn::ShiftRight<2>(s)));
}
#endif

template <int CH>
void Area2x2(const u8* a, const u8* b, u8* d, Index dw) {
  Index x = 0;
#if HWY_TARGET != HWY_SCALAR
  const hn::ScalableTag<uint8_t> d8;
  const hn::Rebind<uint8_t, hn::Repartition<uint16_t, decltype(d8)>> dh;
  const Index n = Index(hn::Lanes(d8));  // source pixels per step; n / 2 out
  for (; 2 * x + n <= 2 * dw; x += n / 2) {
    const Index i = 2 * x * CH;
    if constexpr (CH == 1) {
      hn::StoreU(Average4(d8, hn::LoadU(d8, a + i), hn::LoadU(d8, b + i)), dh, d + x);
    } else if constexpr (CH == 2) {
      hn::Vec<decltype(d8)> a0, a1, b0, b1;
      hn::LoadInterleaved2(d8, a + i, a0, a1);
      hn::LoadInterleaved2(d8, b + i, b0, b1);
      hn::StoreInterleaved2(Average4(d8, a0, b0), Average4(d8, a1, b1), dh, d + x * CH);
    } else if constexpr (CH == 3) {
      hn::Vec<decltype(d8)> a0, a1, a2, b0, b1, b2;
      hn::LoadInterleaved3(d8, a + i, a0, a1, a2);
      hn::LoadInterleaved3(d8, b + i, b0, b1, b2);
      hn::StoreInterleaved3(Average4(d8, a0, b0), Average4(d8, a1, b1), Average4(d8, a2, b2), dh,
                            d + x * CH);
    } else {
      hn::Vec<decltype(d8)> a0, a1, a2, a3, b0, b1, b2, b3;
      hn::LoadInterleaved4(d8, a + i, a0, a1, a2, a3);
      hn::LoadInterleaved4(d8, b + i, b0, b1, b2, b3);
      hn::StoreInterleaved4(Average4(d8, a0, b0), Average4(d8, a1, b1), Average4(d8, a2, b2),
                            Average4(d8, a3, b3), dh, d + x * CH);
    }
  }
#endif
  Area2x2Scalar<CH>(a, b, d, x, dw);
}

void Area2x2U8(const u8* a, const u8* b, u8* d, Index dw, int ch) {
  switch (ch) {
    case 1:
      return Area2x2<1>(a, b, d, dw);
    case 2:
      return Area2x2<2>(a, b, d, dw);
    case 3:
      return Area2x2<3>(a, b, d, dw);
    default:
      return Area2x2<4>(a, b, d, dw);
  }
}

// Horizontal pass of one-channel u8 with K = 2 or 4 taps: out[d] = sum over t of
// s[x0[d] + t] w_t[d]. One 32-bit gather at byte offset x0[d] brings all four source
// bytes of an output at once; the caller keeps x0[d] + 4 <= row length, so the gather
// stays inside the row.
template <int K>
void HorizontalU8C1(const u8* s, const int32_t* x0, const int32_t* const* w, Index d0, Index d1,
                    int32_t* out) {
  Index d = d0;
#if HWY_TARGET != HWY_SCALAR
  const hn::ScalableTag<int32_t> di;
  const Index lanes = Index(hn::Lanes(di));
  const auto mask = hn::Set(di, 0xFF);
  const auto* base = reinterpret_cast<const int32_t*>(s);
  for (; d + lanes <= d1; d += lanes) {
    const auto v = hn::GatherOffset(di, base, hn::LoadU(di, x0 + d));
    auto sum = hn::Mul(hn::And(v, mask), hn::LoadU(di, w[0] + d));
    sum = hn::Add(sum, hn::Mul(hn::And(hn::ShiftRight<8>(v), mask), hn::LoadU(di, w[1] + d)));
    if constexpr (K == 4) {
      sum = hn::Add(sum, hn::Mul(hn::And(hn::ShiftRight<16>(v), mask), hn::LoadU(di, w[2] + d)));
      sum = hn::Add(sum, hn::Mul(hn::And(hn::ShiftRight<24>(v), mask), hn::LoadU(di, w[3] + d)));
    }
    hn::StoreU(sum, di, out + d);
  }
#endif
  for (; d < d1; ++d) {
    int32_t sum = 0;
    for (int t = 0; t < K; ++t) sum += int32_t(s[x0[d] + t]) * w[t][d];
    out[d] = sum;
  }
}
void HorizontalU8C1Taps(const u8* s, const int32_t* x0, const int32_t* const* w, int taps, Index d0,
                        Index d1, int32_t* out) {
  if (taps == 2)
    HorizontalU8C1<2>(s, x0, w, d0, d1, out);
  else
    HorizontalU8C1<4>(s, x0, w, d0, d1, out);
}

// 2-tap vertical pass: d = clamp((((r0 >> 4) b0 >> 16) + ((r1 >> 4) b1 >> 16) + 2) >> 2).
void Vertical2U8(const int* r0, const int* r1, int b0, int b1, Index n, u8* d) {
  Index x = 0;
#if HWY_TARGET != HWY_SCALAR
  const hn::ScalableTag<int32_t> di;
  const hn::Rebind<uint8_t, decltype(di)> d8;
  const Index lanes = Index(hn::Lanes(di));
  const auto vb0 = hn::Set(di, b0), vb1 = hn::Set(di, b1), two = hn::Set(di, 2);
  for (; x + lanes <= n; x += lanes) {
    const auto a = hn::ShiftRight<16>(hn::Mul(hn::ShiftRight<4>(hn::LoadU(di, r0 + x)), vb0));
    const auto b = hn::ShiftRight<16>(hn::Mul(hn::ShiftRight<4>(hn::LoadU(di, r1 + x)), vb1));
    hn::StoreU(hn::DemoteTo(d8, hn::ShiftRight<2>(hn::Add(hn::Add(a, b), two))), d8, d + x);
  }
#endif
  for (; x < n; ++x) {
    const int v = ((r0[x] >> 4) * b0 >> 16) + ((r1[x] >> 4) * b1 >> 16);
    d[x] = u8(std::clamp((v + 2) >> 2, 0, 255));
  }
}

// 4-tap float vertical pass over the first n columns (n a multiple of 8, the columns
// OpenCV's vector code covers): d = round(S0 f0 + (S1 f1 + (S2 f2 + S3 f3))), saturated.
void Vertical4FloatU8(const int* const* rows, const float* f, Index n, u8* d) {
  Index x = 0;
#if HWY_TARGET != HWY_SCALAR
  const hn::ScalableTag<float> df;
  const hn::Rebind<int32_t, decltype(df)> di;
  const hn::Rebind<uint8_t, decltype(df)> d8;
  const Index lanes = Index(hn::Lanes(df));
  const auto f0 = hn::Set(df, f[0]), f1 = hn::Set(df, f[1]), f2 = hn::Set(df, f[2]),
             f3 = hn::Set(df, f[3]);
  const auto lo = hn::Zero(df), hi = hn::Set(df, 255.f);
  auto row = [&](int t) { return hn::ConvertTo(df, hn::LoadU(di, rows[t] + x)); };
  for (; x + lanes <= n; x += lanes) {
    auto v = hn::Add(hn::Mul(row(2), f2), hn::Mul(row(3), f3));
    v = hn::Add(hn::Mul(row(1), f1), v);
    v = hn::Add(hn::Mul(row(0), f0), v);
    // Clamped first so that NearestInt stays in range; rounding is to nearest even.
    v = hn::Min(hn::Max(v, lo), hi);
    hn::StoreU(hn::DemoteTo(d8, hn::NearestInt(v)), d8, d + x);
  }
#endif
  for (; x < n; ++x) {
    const float v =
        float(rows[0][x]) * f[0] +
        (float(rows[1][x]) * f[1] + (float(rows[2][x]) * f[2] + float(rows[3][x]) * f[3]));
    d[x] = v <= 0 ? u8(0) : v >= 255 ? u8(255) : u8(std::nearbyint(v));
  }
}

}  // namespace vc::imgproc::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::imgproc::detail {
HWY_EXPORT(Area2x2U8);
HWY_EXPORT(Vertical2U8);
HWY_EXPORT(HorizontalU8C1Taps);
void horizontal_u8_c1_row(const u8* s, const int32_t* x0, const int32_t* const* w, int taps,
                          Index d0, Index d1, int32_t* out) {
  HWY_DYNAMIC_DISPATCH(HorizontalU8C1Taps)(s, x0, w, taps, d0, d1, out);
}
HWY_EXPORT(Vertical4FloatU8);
void vertical2_u8_row(const int* r0, const int* r1, int b0, int b1, Index n, u8* d) {
  HWY_DYNAMIC_DISPATCH(Vertical2U8)(r0, r1, b0, b1, n, d);
}
void vertical4_float_u8_row(const int* const* rows, const float* f, Index n, u8* d) {
  HWY_DYNAMIC_DISPATCH(Vertical4FloatU8)(rows, f, n, d);
}
void area2x2_u8_row(const u8* a, const u8* b, u8* d, Index dw, int ch) {
  HWY_DYNAMIC_DISPATCH(Area2x2U8)(a, b, d, dw, ch);
}
}  // namespace vc::imgproc::detail
#endif
