// SIMD row kernels of match_template (Highway dynamic dispatch): vectors over output positions,
// one broadcast template weight at a time; same operations in the same order as the references.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "template_match_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>

#include "template_match_kernels.hpp"

HWY_BEFORE_NAMESPACE();
namespace vc::imgproc::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void CcorrU8(const u8* const* rows, const u8* t, Index tw, Index th, Index n,
             std::int32_t* HWY_RESTRICT out) {
  const hn::ScalableTag<int32_t> di;
  const hn::Rebind<uint8_t, decltype(di)> d8;
  const Index L = Index(hn::Lanes(di));
  Index x = 0;
  for (; x + 2 * L <= n; x += 2 * L) {
    auto a0 = hn::Zero(di), a1 = hn::Zero(di);
    for (Index j = 0; j < th; ++j)
      for (Index i = 0; i < tw; ++i) {
        const auto w = hn::Set(di, int32_t(t[j * tw + i]));
        const u8* r = rows[j] + i + x;
        const auto v0 = hn::PromoteTo(di, hn::LoadU(d8, r));
        const auto v1 = hn::PromoteTo(di, hn::LoadU(d8, r + L));
        a0 = hn::Add(a0, hn::Mul(w, v0));
        a1 = hn::Add(a1, hn::Mul(w, v1));
      }
    hn::StoreU(a0, di, out + x);
    hn::StoreU(a1, di, out + x + L);
  }
  if (x < n) {
    const u8* tail[4096];
    for (Index j = 0; j < th; ++j) tail[j] = rows[j] + x;
    ccorr_rows_reference(tail, t, tw, th, n - x, out + x);
  }
}

// Four vectors of positions at once: each accumulator is one chain of dependent adds, so four
// chains keep the adder busy (two left it waiting on its latency); per position the sum is
// still taken in the reference's j-then-i order.
template <bool kSad>
void RowsF32(const f32* const* rows, const f32* t, Index tw, Index th, Index n,
             f32* HWY_RESTRICT out) {
  const hn::ScalableTag<float> df;
  const Index L = Index(hn::Lanes(df));
  const auto tap = [](auto a, auto v, auto w) {
    if constexpr (kSad)
      return hn::Add(a, hn::Abs(hn::Sub(v, w)));
    else
      return hn::Add(a, hn::Mul(w, v));
  };
  Index x = 0;
  for (; x + 4 * L <= n; x += 4 * L) {
    auto a0 = hn::Zero(df), a1 = hn::Zero(df), a2 = hn::Zero(df), a3 = hn::Zero(df);
    for (Index j = 0; j < th; ++j) {
      const f32* HWY_RESTRICT r = rows[j] + x;
      const f32* HWY_RESTRICT tj = t + j * tw;
      for (Index i = 0; i < tw; ++i) {
        const auto w = hn::Set(df, tj[i]);
        a0 = tap(a0, hn::LoadU(df, r + i), w);
        a1 = tap(a1, hn::LoadU(df, r + i + L), w);
        a2 = tap(a2, hn::LoadU(df, r + i + 2 * L), w);
        a3 = tap(a3, hn::LoadU(df, r + i + 3 * L), w);
      }
    }
    hn::StoreU(a0, df, out + x);
    hn::StoreU(a1, df, out + x + L);
    hn::StoreU(a2, df, out + x + 2 * L);
    hn::StoreU(a3, df, out + x + 3 * L);
  }
  for (; x + L <= n; x += L) {
    auto a0 = hn::Zero(df);
    for (Index j = 0; j < th; ++j)
      for (Index i = 0; i < tw; ++i)
        a0 = tap(a0, hn::LoadU(df, rows[j] + x + i), hn::Set(df, t[j * tw + i]));
    hn::StoreU(a0, df, out + x);
  }
  if (x < n) {
    const f32* tail[4096];
    for (Index j = 0; j < th; ++j) tail[j] = rows[j] + x;
    if constexpr (kSad)
      sad_rows_reference(tail, t, tw, th, n - x, out + x);
    else
      ccorr_rows_reference(tail, t, tw, th, n - x, out + x);
  }
}

void CcorrPairs(const std::int16_t* const* prows, const std::int32_t* tpairs, Index npairs,
                Index th, Index n, std::int32_t* HWY_RESTRICT out) {
  Index x = 0;
#if HWY_TARGET != HWY_SCALAR  // 16-bit pairs need vectors of at least two 16-bit lanes
  const hn::ScalableTag<int32_t> d32;
  const hn::Repartition<int16_t, decltype(d32)> d16;
  const Index L = Index(hn::Lanes(d32));
  for (; x + L <= n; x += L) {
    auto s0 = hn::Zero(d32), s1 = hn::Zero(d32);
    for (Index j = 0; j < th; ++j) {
      const std::int16_t* r = prows[j] + 2 * x;
      const std::int32_t* tp = tpairs + j * npairs;
      for (Index p = 0; p < npairs; ++p) {
        const auto w = hn::BitCast(d16, hn::Set(d32, tp[p]));
        s0 = hn::ReorderWidenMulAccumulate(d32, hn::LoadU(d16, r + 4 * p), w, s0, s1);
      }
    }
    hn::StoreU(hn::RearrangeToOddPlusEven(s0, s1), d32, out + x);
  }
#endif
  for (; x < n; ++x) {
    std::int32_t acc = 0;
    for (Index j = 0; j < th; ++j)
      for (Index p = 0; p < npairs; ++p) {
        const std::int32_t packed = tpairs[j * npairs + p];
        const std::int32_t w0 = std::int16_t(packed & 0xffff), w1 = std::int16_t(packed >> 16);
        acc += w0 * prows[j][2 * (x + 2 * p)] + w1 * prows[j][2 * (x + 2 * p) + 1];
      }
    out[x] = acc;
  }
}

// SAD in 16-bit lanes, twice the positions per instruction of 32-bit lanes: each template
// row's |I − t| (≤ 255) summed in int16 over chunks of at most 128 columns (≤ 32640), each
// chunk's sum widened into the int32 totals. Two vectors of positions share each broadcast
// template value. Exact integers, so the reference's value.
void SadU8(const u8* const* rows, const u8* t, Index tw, Index th, Index n,
           std::int32_t* HWY_RESTRICT out) {
  Index x = 0;
#if HWY_TARGET != HWY_SCALAR
  const hn::ScalableTag<int16_t> d16;
  const hn::Rebind<uint8_t, decltype(d16)> d8;
  const hn::Half<decltype(d16)> dh;
  const hn::Rebind<int32_t, decltype(dh)> d32;
  const Index L = Index(hn::Lanes(d16)), H = Index(hn::Lanes(d32));
  using V16 = hn::Vec<decltype(d16)>;
  using V32 = hn::Vec<decltype(d32)>;
  const auto widen_into = [&](V16 acc, V32& lo, V32& hi) {
    lo = hn::Add(lo, hn::PromoteTo(d32, hn::LowerHalf(dh, acc)));
    hi = hn::Add(hi, hn::PromoteTo(d32, hn::UpperHalf(dh, acc)));
  };
  const auto absdiff = [&](const u8* p, V16 w) {
    return hn::Abs(hn::Sub(hn::PromoteTo(d16, hn::LoadU(d8, p)), w));
  };
  for (; x + 2 * L <= n; x += 2 * L) {
    V32 lo0 = hn::Zero(d32), hi0 = lo0, lo1 = lo0, hi1 = lo0;
    for (Index j = 0; j < th; ++j)
      for (Index i0 = 0; i0 < tw; i0 += 128) {
        const u8* HWY_RESTRICT r = rows[j] + x;
        const u8* HWY_RESTRICT tj = t + j * tw;
        V16 acc0 = hn::Zero(d16), acc1 = acc0;
        for (Index i = i0; i < std::min(tw, i0 + 128); ++i) {
          const auto w = hn::Set(d16, int16_t(tj[i]));
          acc0 = hn::Add(acc0, absdiff(r + i, w));
          acc1 = hn::Add(acc1, absdiff(r + i + L, w));
        }
        widen_into(acc0, lo0, hi0);
        widen_into(acc1, lo1, hi1);
      }
    hn::StoreU(lo0, d32, out + x);
    hn::StoreU(hi0, d32, out + x + H);
    hn::StoreU(lo1, d32, out + x + L);
    hn::StoreU(hi1, d32, out + x + L + H);
  }
  for (; x + L <= n; x += L) {
    V32 lo = hn::Zero(d32), hi = lo;
    for (Index j = 0; j < th; ++j)
      for (Index i0 = 0; i0 < tw; i0 += 128) {
        V16 acc = hn::Zero(d16);
        for (Index i = i0; i < std::min(tw, i0 + 128); ++i)
          acc = hn::Add(acc, absdiff(rows[j] + x + i, hn::Set(d16, int16_t(t[j * tw + i]))));
        widen_into(acc, lo, hi);
      }
    hn::StoreU(lo, d32, out + x);
    hn::StoreU(hi, d32, out + x + H);
  }
#endif
  if (x < n) {
    const u8* tail[4096];
    for (Index j = 0; j < th; ++j) tail[j] = rows[j] + x;
    sad_rows_reference(tail, t, tw, th, n - x, out + x);
  }
}

void CcorrF32(const f32* const* rows, const f32* t, Index tw, Index th, Index n, f32* out) {
  RowsF32<false>(rows, t, tw, th, n, out);
}
void SadF32(const f32* const* rows, const f32* t, Index tw, Index th, Index n, f32* out) {
  RowsF32<true>(rows, t, tw, th, n, out);
}

}  // namespace vc::imgproc::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::imgproc::detail {
HWY_EXPORT(CcorrPairs);
void ccorr_pairs_simd(const std::int16_t* const* prows, const std::int32_t* tpairs, Index npairs,
                      Index th, Index n, std::int32_t* out) {
  HWY_DYNAMIC_DISPATCH(CcorrPairs)(prows, tpairs, npairs, th, n, out);
}
HWY_EXPORT(CcorrU8);
HWY_EXPORT(SadU8);
HWY_EXPORT(CcorrF32);
HWY_EXPORT(SadF32);
void ccorr_rows_simd(const u8* const* rows, const u8* t, Index tw, Index th, Index n,
                     std::int32_t* out) {
  HWY_DYNAMIC_DISPATCH(CcorrU8)(rows, t, tw, th, n, out);
}
void ccorr_rows_simd(const f32* const* rows, const f32* t, Index tw, Index th, Index n, f32* out) {
  HWY_DYNAMIC_DISPATCH(CcorrF32)(rows, t, tw, th, n, out);
}
void sad_rows_simd(const u8* const* rows, const u8* t, Index tw, Index th, Index n,
                   std::int32_t* out) {
  HWY_DYNAMIC_DISPATCH(SadU8)(rows, t, tw, th, n, out);
}
void sad_rows_simd(const f32* const* rows, const f32* t, Index tw, Index th, Index n, f32* out) {
  HWY_DYNAMIC_DISPATCH(SadF32)(rows, t, tw, th, n, out);
}
}  // namespace vc::imgproc::detail
#endif
