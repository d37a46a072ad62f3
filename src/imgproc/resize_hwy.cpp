// SIMD row kernels of resize (resize_kernels.hpp), compiled for every Highway target and
// chosen at run time. Same results as the scalar loops in resize.cpp, bit for bit.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "resize_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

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

// The u8 horizontal pass over the plan's blocks (resize_kernels.hpp): per half of 4
// elements, for each pair of taps one 16-byte load, one byte shuffle into (byte, 0) u16
// lanes and one pairwise multiply-add into the int32 sums (integer sums: the order of the
// pairs does not matter). With 256-bit vectors (AVX2, AVX-512) the two halves of a block
// share one shuffle and one multiply-add. Halves the shuffle cannot do are summed element by
// element.
template <int K>
void HorizontalBlocksK(const u8* HWY_RESTRICT s, const HorizontalPlan& p,
                       int32_t* HWY_RESTRICT out32, int16_t* HWY_RESTRICT out16) {
  const Index n = p.n, lo = p.lo, blocks = p.blocks;
  const int ch = p.ch;
  const int32_t* HWY_RESTRICT off = p.off;
  const int32_t* HWY_RESTRICT wt = p.w;
  const int32_t* HWY_RESTRICT base = p.base;
  const u8* HWY_RESTRICT masks = p.masks;
  const int16_t* HWY_RESTRICT wpairs = p.wpairs;
  const u8* HWY_RESTRICT ok = p.ok;
  auto by_element = [&](Index j0) {
    for (Index j = j0; j < j0 + 4; ++j) {
      int32_t sum = 0;
      for (int t = 0; t < K; ++t) sum += int32_t(s[off[j] + t * ch]) * wt[t * n + j];
      if constexpr (K == 2)
        out16[j] = int16_t(sum >> 4);
      else
        out32[j] = sum;
    }
  };
#if HWY_TARGET != HWY_SCALAR
  const hn::Full128<uint8_t> d8;
  const hn::Full128<int16_t> d16;
  const hn::Full128<int32_t> d32;
  const hn::Full64<int16_t> d16h;
  // One half by 128-bit vectors.
  auto half = [&](Index b, int h) {
    const Index j0 = lo + 8 * b + 4 * h;
    const u8* src = s + base[2 * b + h];
    const auto mask = hn::LoadU(d8, masks + 32 * b + 16 * h);
    const int16_t* w = wpairs + b * (K / 2) * 16 + 8 * h;
    auto acc = hn::Zero(d32), odd = hn::Zero(d32);
    for (int q = 0; q < K / 2; ++q) {
      const auto v =
          hn::BitCast(d16, hn::TableLookupBytesOr0(hn::LoadU(d8, src + 2 * q * ch), mask));
      acc = hn::ReorderWidenMulAccumulate(d32, v, hn::LoadU(d16, w + 16 * q), acc, odd);
    }
    acc = hn::RearrangeToOddPlusEven(acc, odd);
    if constexpr (K == 2)
      hn::StoreU(hn::DemoteTo(d16h, hn::ShiftRight<4>(acc)), d16h, out16 + j0);
    else
      hn::StoreU(acc, d32, out32 + j0);
  };
  for (Index b = 0; b < blocks; ++b) {
#if HWY_TARGET <= HWY_AVX2
    if (ok[b] == 3) {  // both halves at once
      const hn::Full256<uint8_t> e8;
      const hn::Full256<int16_t> e16;
      const hn::Full256<int32_t> e32;
      const u8* s0 = s + base[2 * b];
      const u8* s1 = s + base[2 * b + 1];
      const auto mask = hn::LoadU(e8, masks + 32 * b);
      const int16_t* w = wpairs + b * (K / 2) * 16;
      auto acc = hn::Zero(e32), odd = hn::Zero(e32);
      for (int q = 0; q < K / 2; ++q) {
        const auto v =
            hn::Combine(e8, hn::LoadU(d8, s1 + 2 * q * ch), hn::LoadU(d8, s0 + 2 * q * ch));
        acc = hn::ReorderWidenMulAccumulate(e32, hn::BitCast(e16, hn::TableLookupBytesOr0(v, mask)),
                                            hn::LoadU(e16, w + 16 * q), acc, odd);
      }
      acc = hn::RearrangeToOddPlusEven(acc, odd);
      if constexpr (K == 2)
        hn::StoreU(hn::DemoteTo(d16, hn::ShiftRight<4>(acc)), d16, out16 + lo + 8 * b);
      else
        hn::StoreU(acc, e32, out32 + lo + 8 * b);
      continue;
    }
#endif
    for (int h = 0; h < 2; ++h) {
      if ((ok[b] >> h) & 1)
        half(b, h);
      else
        by_element(lo + 8 * b + 4 * h);
    }
  }
#else
  (void)base, (void)masks, (void)wpairs, (void)ok;
  for (Index b = 0; b < blocks; ++b) {
    by_element(lo + 8 * b);
    by_element(lo + 8 * b + 4);
  }
#endif
}

void HorizontalBlocks(const u8* s, const HorizontalPlan& p, int32_t* out32, int16_t* out16) {
  if (p.taps == 2) return HorizontalBlocksK<2>(s, p, out32, out16);
  if (p.taps == 4) return HorizontalBlocksK<4>(s, p, out32, out16);
  HorizontalBlocksK<8>(s, p, out32, out16);
}

// 2-tap vertical pass from the horizontal sums >> 4 (int16):
// d = clamp(((r0 b0 >> 16) + (r1 b1 >> 16) + 2) >> 2, 0, 255), the products' high halves.
void Vertical2S16(const int16_t* r0, const int16_t* r1, int b0, int b1, Index n, u8* d) {
  Index x = 0;
#if HWY_TARGET != HWY_SCALAR
  const hn::ScalableTag<int16_t> di;
  const hn::Rebind<uint8_t, decltype(di)> d8;
  const Index lanes = Index(hn::Lanes(di));
  const auto vb0 = hn::Set(di, int16_t(b0)), vb1 = hn::Set(di, int16_t(b1));
  const auto two = hn::Set(di, int16_t(2));
  for (; x + lanes <= n; x += lanes) {
    const auto a = hn::MulHigh(hn::LoadU(di, r0 + x), vb0);
    const auto b = hn::MulHigh(hn::LoadU(di, r1 + x), vb1);
    hn::StoreU(hn::DemoteTo(d8, hn::ShiftRight<2>(hn::Add(hn::Add(a, b), two))), d8, d + x);
  }
#endif
  for (; x < n; ++x) {
    const int v = ((r0[x] * b0) >> 16) + ((r1[x] * b1) >> 16);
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

// Float horizontal pass over 3- or 4-channel pixels: one 4-lane vector a pixel.
template <class T, int K>
void HorizontalFloatPixelsK(const T* HWY_RESTRICT s, int ch, const Index* HWY_RESTRICT start,
                            const float* HWY_RESTRICT w, Index d0, Index d1,
                            float* HWY_RESTRICT out) {
#if HWY_TARGET != HWY_SCALAR
  const hn::Full128<float> df;
  auto load = [&](const T* p) {
    if constexpr (std::is_same_v<T, float>) {
      return hn::LoadU(df, p);
    } else {
      const hn::Full64<uint16_t> d16;
      const hn::Full128<int32_t> di;
      return hn::ConvertTo(
          df, hn::BitCast(di, hn::PromoteTo(hn::Full128<uint32_t>(), hn::LoadU(d16, p))));
    }
  };
  for (Index d = d0; d < d1; ++d) {
    const T* p = s + start[d] * ch;
    const float* wd = w + d * K;
    auto acc = hn::Mul(load(p), hn::Set(df, wd[0]));
    for (int t = 1; t < K; ++t) acc = hn::Add(acc, hn::Mul(load(p + t * ch), hn::Set(df, wd[t])));
    hn::StoreU(acc, df, out + d * ch);
  }
#else
  for (Index d = d0; d < d1; ++d)
    for (int c = 0; c < ch; ++c) {
      const T* p = s + start[d] * ch + c;
      float v = float(p[0]) * w[d * K];
      for (int t = 1; t < K; ++t) v += float(p[t * ch]) * w[d * K + t];
      out[d * ch + c] = v;
    }
#endif
}
#if HWY_TARGET != HWY_SCALAR
// n consecutive source values from p as floats (n = 2 or 4 lanes of a 128-bit vector).
template <class T, class D>
HWY_INLINE hn::Vec<D> LoadAsFloat(D df, const T* HWY_RESTRICT p) {
  if constexpr (std::is_same_v<T, float>) {
    return hn::LoadU(df, p);
  } else {
    const hn::Rebind<uint16_t, D> d16;
    const hn::Rebind<int32_t, D> di;
    const hn::Rebind<uint32_t, D> du;
    return hn::ConvertTo(df, hn::BitCast(di, hn::PromoteTo(du, hn::LoadU(d16, p))));
  }
}
#endif

// Float horizontal pass over 1-channel pixels, four outputs a vector: each output's K
// products (its window times its weights, contiguous in w) in one vector, four such
// transposed so that the taps are summed with vector adds strictly from the left.
template <class T, int K>
void HorizontalFloatMonoK(const T* HWY_RESTRICT s, const Index* HWY_RESTRICT start,
                          const float* HWY_RESTRICT w, Index d0, Index d1,
                          float* HWY_RESTRICT out) {
  Index d = d0;
#if HWY_TARGET != HWY_SCALAR
  const hn::Full128<float> df;
  const hn::Full64<float> dh;
  // The transposed sums of four 4-product vectors, added onto acc from tap 0 on.
  auto add4 = [&](auto q0, auto q1, auto q2, auto q3, auto acc, bool first) {
    const auto t0 = hn::InterleaveLower(q0, q1), t1 = hn::InterleaveLower(q2, q3);
    const auto t2 = hn::InterleaveUpper(df, q0, q1), t3 = hn::InterleaveUpper(df, q2, q3);
    auto v = hn::ConcatLowerLower(df, t1, t0);
    v = first ? v : hn::Add(acc, v);
    v = hn::Add(v, hn::ConcatUpperUpper(df, t1, t0));
    v = hn::Add(v, hn::ConcatLowerLower(df, t3, t2));
    return hn::Add(v, hn::ConcatUpperUpper(df, t3, t2));
  };
  for (; d + 4 <= d1; d += 4) {
    const T* p0 = s + start[d];
    const T* p1 = s + start[d + 1];
    const T* p2 = s + start[d + 2];
    const T* p3 = s + start[d + 3];
    const float* wd = w + d * K;
    hn::Vec<decltype(df)> r;
    if constexpr (K == 2) {
      const auto q01 =
          hn::Mul(hn::Combine(df, LoadAsFloat(dh, p1), LoadAsFloat(dh, p0)), hn::LoadU(df, wd));
      const auto q23 =
          hn::Mul(hn::Combine(df, LoadAsFloat(dh, p3), LoadAsFloat(dh, p2)), hn::LoadU(df, wd + 4));
      r = hn::Add(hn::ConcatEven(df, q23, q01), hn::ConcatOdd(df, q23, q01));
    } else {
      r = hn::Zero(df);
      for (int h = 0; h < K / 4; ++h)
        r = add4(hn::Mul(LoadAsFloat(df, p0 + 4 * h), hn::LoadU(df, wd + 4 * h)),
                 hn::Mul(LoadAsFloat(df, p1 + 4 * h), hn::LoadU(df, wd + K + 4 * h)),
                 hn::Mul(LoadAsFloat(df, p2 + 4 * h), hn::LoadU(df, wd + 2 * K + 4 * h)),
                 hn::Mul(LoadAsFloat(df, p3 + 4 * h), hn::LoadU(df, wd + 3 * K + 4 * h)), r,
                 h == 0);
    }
    hn::StoreU(r, df, out + d);
  }
#endif
  for (; d < d1; ++d) {
    const T* p = s + start[d];
    float v = float(p[0]) * w[d * K];
    for (int t = 1; t < K; ++t) v += float(p[t]) * w[d * K + t];
    out[d] = v;
  }
}

template <class T>
void HorizontalFloatPixels(const T* s, int ch, int k, const Index* start, const float* w, Index d0,
                           Index d1, float* out) {
  if (ch == 1) {
    if (k == 2) return HorizontalFloatMonoK<T, 2>(s, start, w, d0, d1, out);
    if (k == 4) return HorizontalFloatMonoK<T, 4>(s, start, w, d0, d1, out);
    return HorizontalFloatMonoK<T, 8>(s, start, w, d0, d1, out);
  }
  if (k == 2) return HorizontalFloatPixelsK<T, 2>(s, ch, start, w, d0, d1, out);
  if (k == 4) return HorizontalFloatPixelsK<T, 4>(s, ch, start, w, d0, d1, out);
  HorizontalFloatPixelsK<T, 8>(s, ch, start, w, d0, d1, out);
}
void HorizontalFloatPixelsU16(const u16* s, int ch, int k, const Index* start, const float* w,
                              Index d0, Index d1, float* out) {
  HorizontalFloatPixels(s, ch, k, start, w, d0, d1, out);
}
void HorizontalFloatPixelsF32(const f32* s, int ch, int k, const Index* start, const float* w,
                              Index d0, Index d1, float* out) {
  HorizontalFloatPixels(s, ch, k, start, w, d0, d1, out);
}

// 8-tap u8 vertical pass: (sum of rows[t] b[t] + 2^21) >> 22 in int32, saturated.
void Vertical8I32U8(const int* const* rows, const int* b, Index n, u8* d) {
  Index x = 0;
#if HWY_TARGET != HWY_SCALAR
  const hn::ScalableTag<int32_t> di;
  const hn::Rebind<uint8_t, decltype(di)> d8;
  const Index lanes = Index(hn::Lanes(di));
  const auto half = hn::Set(di, 1 << 21);
  for (; x + lanes <= n; x += lanes) {
    auto v = hn::Mul(hn::LoadU(di, rows[0] + x), hn::Set(di, b[0]));
    for (int t = 1; t < 8; ++t)
      v = hn::Add(v, hn::Mul(hn::LoadU(di, rows[t] + x), hn::Set(di, b[t])));
    hn::StoreU(hn::DemoteTo(d8, hn::ShiftRight<22>(hn::Add(v, half))), d8, d + x);
  }
#endif
  for (; x < n; ++x) {
    int v = 0;
    for (int t = 0; t < 8; ++t) v += rows[t][x] * b[t];
    d[x] = u8(std::clamp((v + (1 << 21)) >> 22, 0, 255));
  }
}

// saturate<T>(float) of one value, as vc::saturate (nearest even, clamped, NaN to 0).
template <class T>
HWY_INLINE T SaturateScalar(float v) {
  if constexpr (std::is_same_v<T, float>) {
    return v;
  } else {
    if (!(v == v)) return T(0);
    if (v <= 0.f) return T(0);
    if (v >= float(std::numeric_limits<T>::max())) return std::numeric_limits<T>::max();
    return T(std::nearbyint(v));
  }
}

#if HWY_TARGET != HWY_SCALAR
// The same on a vector of floats, stored as T.
template <class T, class DF, class V>
HWY_INLINE void StoreSaturated(DF df, V v, T* d) {
  if constexpr (std::is_same_v<T, float>) {
    hn::StoreU(v, df, d);
  } else {
    const hn::Rebind<int32_t, DF> di;
    const hn::Rebind<T, DF> dt;
    v = hn::IfThenElseZero(hn::Eq(v, v), v);
    v = hn::Min(hn::Max(v, hn::Zero(df)), hn::Set(df, float(std::numeric_limits<T>::max())));
    hn::StoreU(hn::DemoteTo(dt, hn::NearestInt(v)), dt, d);
  }
}
#endif

// Float vertical pass (u16, f32): cubic's vector order on the first n / 8 × 8 columns,
// left to right otherwise (resize_kernels.hpp).
template <class T>
void VerticalFloat(const float* const* rows, const float* b, int k, Index n, T* d) {
  Index x = 0;
  const Index ordered = k == 4 ? n / 8 * 8 : 0;
#if HWY_TARGET != HWY_SCALAR
  const hn::ScalableTag<float> df;
  const Index lanes = Index(hn::Lanes(df));
  if (k == 4) {
    const auto b0 = hn::Set(df, b[0]), b1 = hn::Set(df, b[1]), b2 = hn::Set(df, b[2]),
               b3 = hn::Set(df, b[3]);
    for (; x + lanes <= ordered; x += lanes) {
      auto v =
          hn::Add(hn::Mul(hn::LoadU(df, rows[2] + x), b2), hn::Mul(hn::LoadU(df, rows[3] + x), b3));
      v = hn::Add(hn::Mul(hn::LoadU(df, rows[1] + x), b1), v);
      v = hn::Add(hn::Mul(hn::LoadU(df, rows[0] + x), b0), v);
      StoreSaturated(df, v, d + x);
    }
  }
#endif
  for (; x < ordered; ++x)
    d[x] = SaturateScalar<T>(rows[0][x] * b[0] +
                             (rows[1][x] * b[1] + (rows[2][x] * b[2] + rows[3][x] * b[3])));
#if HWY_TARGET != HWY_SCALAR
  for (; x + lanes <= n; x += lanes) {
    auto v = hn::Mul(hn::LoadU(df, rows[0] + x), hn::Set(df, b[0]));
    for (int t = 1; t < k; ++t)
      v = hn::Add(v, hn::Mul(hn::LoadU(df, rows[t] + x), hn::Set(df, b[t])));
    StoreSaturated(df, v, d + x);
  }
#endif
  for (; x < n; ++x) {
    float v = rows[0][x] * b[0];
    for (int t = 1; t < k; ++t) v += rows[t][x] * b[t];
    d[x] = SaturateScalar<T>(v);
  }
}
void VerticalFloatU16(const float* const* rows, const float* b, int k, Index n, u16* d) {
  VerticalFloat(rows, b, k, n, d);
}
void VerticalFloatF32(const float* const* rows, const float* b, int k, Index n, f32* d) {
  VerticalFloat(rows, b, k, n, d);
}

void AreaAccumulate(const float* buf, float beta, bool first, Index n, float* sum) {
  Index x = 0;
#if HWY_TARGET != HWY_SCALAR
  const hn::ScalableTag<float> df;
  const Index lanes = Index(hn::Lanes(df));
  const auto vb = hn::Set(df, beta);
  for (; x + lanes <= n; x += lanes) {
    const auto p = hn::Mul(vb, hn::LoadU(df, buf + x));
    hn::StoreU(first ? p : hn::Add(hn::LoadU(df, sum + x), p), df, sum + x);
  }
#endif
  for (; x < n; ++x) sum[x] = first ? beta * buf[x] : sum[x] + beta * buf[x];
}

template <class T>
void StoreFloat(const float* v, Index n, T* d) {
  Index x = 0;
#if HWY_TARGET != HWY_SCALAR
  const hn::ScalableTag<float> df;
  const Index lanes = Index(hn::Lanes(df));
  for (; x + lanes <= n; x += lanes) StoreSaturated(df, hn::LoadU(df, v + x), d + x);
#endif
  for (; x < n; ++x) d[x] = SaturateScalar<T>(v[x]);
}
void StoreFloatU8(const float* v, Index n, u8* d) {
  StoreFloat(v, n, d);
}
void StoreFloatU16(const float* v, Index n, u16* d) {
  StoreFloat(v, n, d);
}
void StoreFloatF32(const float* v, Index n, f32* d) {
  StoreFloat(v, n, d);
}

}  // namespace vc::imgproc::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::imgproc::detail {
HWY_EXPORT(Area2x2U8);
HWY_EXPORT(HorizontalBlocks);
HWY_EXPORT(Vertical2S16);
HWY_EXPORT(Vertical4FloatU8);
HWY_EXPORT(Vertical8I32U8);
HWY_EXPORT(VerticalFloatU16);
HWY_EXPORT(VerticalFloatF32);
HWY_EXPORT(AreaAccumulate);
HWY_EXPORT(HorizontalFloatPixelsU16);
HWY_EXPORT(HorizontalFloatPixelsF32);
HWY_EXPORT(StoreFloatU8);
HWY_EXPORT(StoreFloatU16);
HWY_EXPORT(StoreFloatF32);

void area2x2_u8_row(const u8* a, const u8* b, u8* d, Index dw, int ch) {
  HWY_DYNAMIC_DISPATCH(Area2x2U8)(a, b, d, dw, ch);
}
void horizontal_u8_blocks(const u8* s, const HorizontalPlan& plan, int32_t* out32, int16_t* out16) {
  HWY_DYNAMIC_DISPATCH(HorizontalBlocks)(s, plan, out32, out16);
}
void vertical2_s16_u8_row(const int16_t* r0, const int16_t* r1, int b0, int b1, Index n, u8* d) {
  HWY_DYNAMIC_DISPATCH(Vertical2S16)(r0, r1, b0, b1, n, d);
}
void vertical4_float_u8_row(const int* const* rows, const float* f, Index n, u8* d) {
  HWY_DYNAMIC_DISPATCH(Vertical4FloatU8)(rows, f, n, d);
}
void vertical8_i32_u8_row(const int* const* rows, const int* b, Index n, u8* d) {
  HWY_DYNAMIC_DISPATCH(Vertical8I32U8)(rows, b, n, d);
}
void vertical_float_row(const float* const* rows, const float* b, int k, Index n, u16* d) {
  HWY_DYNAMIC_DISPATCH(VerticalFloatU16)(rows, b, k, n, d);
}
void vertical_float_row(const float* const* rows, const float* b, int k, Index n, f32* d) {
  HWY_DYNAMIC_DISPATCH(VerticalFloatF32)(rows, b, k, n, d);
}
void horizontal_float_pixels(const u16* s, int ch, int k, const Index* start, const float* w,
                             Index d0, Index d1, float* out) {
  HWY_DYNAMIC_DISPATCH(HorizontalFloatPixelsU16)(s, ch, k, start, w, d0, d1, out);
}
void horizontal_float_pixels(const f32* s, int ch, int k, const Index* start, const float* w,
                             Index d0, Index d1, float* out) {
  HWY_DYNAMIC_DISPATCH(HorizontalFloatPixelsF32)(s, ch, k, start, w, d0, d1, out);
}
void area_accumulate_row(const float* buf, float beta, bool first, Index n, float* sum) {
  HWY_DYNAMIC_DISPATCH(AreaAccumulate)(buf, beta, first, n, sum);
}
void store_float_row(const float* v, Index n, u8* d) {
  HWY_DYNAMIC_DISPATCH(StoreFloatU8)(v, n, d);
}
void store_float_row(const float* v, Index n, u16* d) {
  HWY_DYNAMIC_DISPATCH(StoreFloatU16)(v, n, d);
}
void store_float_row(const float* v, Index n, f32* d) {
  HWY_DYNAMIC_DISPATCH(StoreFloatF32)(v, n, d);
}
}  // namespace vc::imgproc::detail
#endif
