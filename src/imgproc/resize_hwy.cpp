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

// Horizontal pass of u8 with K = 2 or 4 taps and CH channels by gathers, over output
// elements [j0, j1) of the row (element j = channel j % CH of output pixel j / CH):
// out[j] = sum over t of s[off[j] + t CH] w_t[j]. 32-bit gathers at off[j] + 4 g
// (g < G) bring the K source bytes of a lane; the caller keeps off[j] + 4 G <= the row's
// length, so no gather leaves the row. kShift4: out16[j] = out >> 4 as int16 (the value
// the 2-tap vertical pass uses), else out32[j] = out.
template <int K, int CH>
constexpr int kGathers = ((K - 1) * CH) / 4 + 1;

template <int K, int CH, bool kShift4>
void HorizontalU8(const u8* s, const int32_t* off, const int32_t* const* w, Index j0, Index j1,
                  int32_t* out32, int16_t* out16) {
  Index j = j0;
#if HWY_TARGET != HWY_SCALAR
  const hn::ScalableTag<int32_t> di;
  const hn::Rebind<int16_t, decltype(di)> d16;
  const Index lanes = Index(hn::Lanes(di));
  const auto mask = hn::Set(di, 0xFF);
  const auto* base = reinterpret_cast<const int32_t*>(s);
  constexpr int G = kGathers<K, CH>;
  for (; j + lanes <= j1; j += lanes) {
    const auto o = hn::LoadU(di, off + j);
    hn::Vec<decltype(di)> g[G];
    for (int q = 0; q < G; ++q) g[q] = hn::GatherOffset(di, base, hn::Add(o, hn::Set(di, 4 * q)));
    auto tap = [&](int t) {
      const int byte = t * CH;
      auto v = g[byte / 4];
      switch (byte % 4) {
        case 1:
          v = hn::ShiftRight<8>(v);
          break;
        case 2:
          v = hn::ShiftRight<16>(v);
          break;
        case 3:
          v = hn::ShiftRight<24>(v);
          break;
        default:
          break;
      }
      return hn::Mul(hn::And(v, mask), hn::LoadU(di, w[t] + j));
    };
    auto sum = tap(0);
    for (int t = 1; t < K; ++t) sum = hn::Add(sum, tap(t));
    if constexpr (kShift4)
      hn::StoreU(hn::DemoteTo(d16, hn::ShiftRight<4>(sum)), d16, out16 + j);
    else
      hn::StoreU(sum, di, out32 + j);
  }
#endif
  for (; j < j1; ++j) {
    int32_t sum = 0;
    for (int t = 0; t < K; ++t) sum += int32_t(s[off[j] + t * CH]) * w[t][j];
    if constexpr (kShift4)
      out16[j] = int16_t(sum >> 4);
    else
      out32[j] = sum;
  }
}

// The plan's blocks (resize_kernels.hpp): one 16-byte load, two byte shuffles into u16
// (byte, 0) lanes and two pairwise multiply-adds per block. 2 taps: 8 elements, the pairs
// are each element's two taps; 4 taps: 4 elements, the first multiply-add gives taps 0 + 1
// and the second taps 2 + 3 (integer sums: the order does not matter).
template <int K, int CH>
void HorizontalPlanned(const u8* s, const HorizontalPlan& p, int32_t* out32, int16_t* out16) {
  constexpr bool k16 = K == 2;
  Index j = p.lo;
#if HWY_TARGET != HWY_SCALAR
  constexpr Index L = 16 / K;
  Index b = 0;
  const hn::Full128<uint8_t> d8;
  const hn::Full128<int16_t> d16;
  const hn::Full128<int32_t> d32;
  const hn::Full64<int16_t> d16h;
  for (; b < p.blocks;) {
    if (!p.ok[b]) {  // a run of blocks the shuffle cannot do: gathered
      Index e = b;
      while (e < p.blocks && !p.ok[e]) ++e;
      HorizontalU8<K, CH, k16>(s, p.off, p.w, j, j + (e - b) * L, out32, out16);
      j += (e - b) * L, b = e;
      continue;
    }
    const auto v = hn::LoadU(d8, s + p.base[b]);
    const auto a0 = hn::BitCast(d16, hn::TableLookupBytesOr0(v, hn::LoadU(d8, p.masks + 32 * b)));
    const auto a1 =
        hn::BitCast(d16, hn::TableLookupBytesOr0(v, hn::LoadU(d8, p.masks + 32 * b + 16)));
    auto odd0 = hn::Zero(d32), odd1 = hn::Zero(d32);
    auto r0 = hn::ReorderWidenMulAccumulate(d32, a0, hn::LoadU(d16, p.wpairs + 16 * b),
                                            hn::Zero(d32), odd0);
    auto r1 = hn::ReorderWidenMulAccumulate(d32, a1, hn::LoadU(d16, p.wpairs + 16 * b + 8),
                                            hn::Zero(d32), odd1);
    r0 = hn::RearrangeToOddPlusEven(r0, odd0);
    r1 = hn::RearrangeToOddPlusEven(r1, odd1);
    if constexpr (k16) {
      hn::StoreU(hn::DemoteTo(d16h, hn::ShiftRight<4>(r0)), d16h, out16 + j);
      hn::StoreU(hn::DemoteTo(d16h, hn::ShiftRight<4>(r1)), d16h, out16 + j + 4);
    } else {
      hn::StoreU(hn::Add(r0, r1), d32, out32 + j);
    }
    j += L, ++b;
  }
#endif
  HorizontalU8<K, CH, k16>(s, p.off, p.w, j, p.hi, out32, out16);
}

template <int K>
void HorizontalU8K(const u8* s, const HorizontalPlan& p, int ch, int32_t* out32, int16_t* out16) {
  switch (ch) {
    case 1:
      return HorizontalPlanned<K, 1>(s, p, out32, out16);
    case 2:
      return HorizontalPlanned<K, 2>(s, p, out32, out16);
    case 3:
      return HorizontalPlanned<K, 3>(s, p, out32, out16);
    default:
      return HorizontalPlanned<K, 4>(s, p, out32, out16);
  }
}
void HorizontalU8Taps(const u8* s, const HorizontalPlan& p, int taps, int ch, int32_t* out32,
                      int16_t* out16) {
  if (taps == 2)
    HorizontalU8K<2>(s, p, ch, out32, out16);
  else
    HorizontalU8K<4>(s, p, ch, out32, out16);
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

}  // namespace vc::imgproc::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::imgproc::detail {
HWY_EXPORT(Area2x2U8);
HWY_EXPORT(HorizontalU8Taps);
HWY_EXPORT(Vertical2S16);
void horizontal_u8_row(const u8* s, const HorizontalPlan& plan, int taps, int ch, int32_t* out32,
                       int16_t* out16) {
  HWY_DYNAMIC_DISPATCH(HorizontalU8Taps)(s, plan, taps, ch, out32, out16);
}
void vertical2_s16_u8_row(const int16_t* r0, const int16_t* r1, int b0, int b1, Index n, u8* d) {
  HWY_DYNAMIC_DISPATCH(Vertical2S16)(r0, r1, b0, b1, n, d);
}
HWY_EXPORT(Vertical4FloatU8);
void vertical4_float_u8_row(const int* const* rows, const float* f, Index n, u8* d) {
  HWY_DYNAMIC_DISPATCH(Vertical4FloatU8)(rows, f, n, d);
}
void area2x2_u8_row(const u8* a, const u8* b, u8* d, Index dw, int ch) {
  HWY_DYNAMIC_DISPATCH(Area2x2U8)(a, b, d, dw, ch);
}
}  // namespace vc::imgproc::detail
#endif
