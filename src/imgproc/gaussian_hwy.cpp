// SIMD fixed-point Gaussian passes for u8 (Highway dynamic dispatch): 16-bit multiply-adds in
// the row pass, 32-bit in the column pass; exact integers, same bytes as the references.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "gaussian_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "gaussian_kernels.hpp"

HWY_BEFORE_NAMESPACE();
namespace vc::imgproc::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Odd length and q[t] == q[taps - 1 - t] (Gaussian kernels are, but not assumed).
inline bool symmetric(const u16* q, Index taps) {
  if (taps % 2 == 0) return false;
  for (Index t = 0; t < taps / 2; ++t)
    if (q[t] != q[taps - 1 - t]) return false;
  return true;
}

// The row pass, reading the padded row as u8 (each tap's pixels widened as they are loaded,
// so no u16 copy of the row is written and read back). Mirrored taps share one multiply; any
// order is exact: the sum fits u16 and the lanes compute modulo 2^16.
void Q8RowU8(const u8* HWY_RESTRICT pad, u16* HWY_RESTRICT out, Index n, Index step, const u16* q,
             Index taps) {
  const hn::ScalableTag<uint16_t> d;
  const hn::Rebind<uint8_t, decltype(d)> d8;
  const Index L = Index(hn::Lanes(d));
  const auto at = [&](Index k) { return hn::PromoteTo(d, hn::LoadU(d8, pad + k)); };
  Index i = 0;
  if (symmetric(q, taps)) {
    const Index c = taps / 2;
    for (; i + L <= n; i += L) {
      auto acc = hn::Mul(hn::Set(d, q[c]), at(i + c * step));
      for (Index t = 0; t < c; ++t)
        acc = hn::Add(acc, hn::Mul(hn::Set(d, q[t]),
                                   hn::Add(at(i + t * step), at(i + (taps - 1 - t) * step))));
      hn::StoreU(acc, d, out + i);
    }
  }
  for (; i + L <= n; i += L) {
    auto acc = hn::Mul(hn::Set(d, q[0]), at(i));
    for (Index t = 1; t < taps; ++t)
      acc = hn::Add(acc, hn::Mul(hn::Set(d, q[t]), at(i + t * step)));
    hn::StoreU(acc, d, out + i);
  }
  q8_row_reference(pad + i, out + i, n - i, step, q, taps);
}

#if HWY_ARCH_X86 && HWY_TARGET != HWY_SCALAR && HWY_TARGET != HWY_EMU128
// Two rows per multiply-add instruction (pmaddwd: 16-bit pairs into 32 bits), OpenCV's way.
// The rows' values v ≤ 65280 do not fit int16, v − 2^15 does, and
//   Σ q·v = Σ q·(v − 2^15) + 2^15·Σ q,
// so the bias 2^15·Σq + 2^15 added before the shift gives q8_col_reference's value exactly
// (|Σ q·(v − 2^15)| ≤ 2^15·Σ q ≤ 2^23 for Σ q ≤ 256). Rows t and t + 1 are interleaved lane
// by lane (within 128-bit blocks) with the weight pair (q[t], q[t+1]); packing the two 32-bit
// halves back (per block as well) restores the pixel order. Returns the pixels done.
Index Q8ColPairs(const u16* const* rows, u8* HWY_RESTRICT out, Index n, const u16* q, Index taps) {
  const hn::ScalableTag<int16_t> d16;
  const hn::RebindToUnsigned<decltype(d16)> du16;
  const hn::Repartition<int32_t, decltype(d16)> d32;
  const hn::Rebind<uint8_t, decltype(d16)> d8;
  const Index L = Index(hn::Lanes(d16));
  std::uint32_t qsum = 0;
  for (Index t = 0; t < taps; ++t) qsum += q[t];
  if (qsum > 256 || taps > 4096) return 0;
  const auto flip = hn::Set(du16, u16(0x8000));
  const auto bias = hn::Set(d32, std::int32_t(qsum << 15) + (1 << 15));
  const auto signed_row = [&](const u16* r) {
    return hn::BitCast(d16, hn::Xor(hn::LoadU(du16, r), flip));
  };
  const Index pairs = (taps + 1) / 2;
  std::int32_t packed[2048];  // the weight pairs, q[2p] in the low half
  for (Index p = 0; p < pairs; ++p) {
    const std::uint32_t q1 = 2 * p + 1 < taps ? q[2 * p + 1] : 0;
    packed[p] = std::int32_t(q[2 * p] | (q1 << 16));
  }
  Index i = 0;
  for (; i + L <= n; i += L) {
    auto lo = hn::Zero(d32), hi = hn::Zero(d32), unused = hn::Zero(d32);
    for (Index p = 0; p < pairs; ++p) {
      const auto a = signed_row(rows[2 * p] + i);
      const auto b = 2 * p + 1 < taps ? signed_row(rows[2 * p + 1] + i) : a;  // weight 0
      const auto w = hn::BitCast(d16, hn::Set(d32, packed[p]));
      lo = hn::ReorderWidenMulAccumulate(d32, hn::InterleaveLower(d16, a, b), w, lo, unused);
      hi = hn::ReorderWidenMulAccumulate(d32, hn::InterleaveUpper(d16, a, b), w, hi, unused);
    }
    lo = hn::ShiftRight<16>(hn::Add(lo, bias));  // in [0, 255]
    hi = hn::ShiftRight<16>(hn::Add(hi, bias));
    hn::StoreU(hn::DemoteTo(d8, hn::ReorderDemote2To(d16, lo, hi)), d8, out + i);
  }
  return i;
}
#endif

void Q8Col(const u16* const* rows, u8* HWY_RESTRICT out, Index n, const u16* q, Index taps) {
  const hn::ScalableTag<uint32_t> d32;
  const hn::Rebind<uint16_t, decltype(d32)> d16;
  const hn::Rebind<int32_t, decltype(d32)> di32;
  const hn::Rebind<uint8_t, decltype(d32)> d8;
  const Index L = Index(hn::Lanes(d32));
  const auto half = hn::Set(d32, 1u << 15);
  Index i = 0;
#if HWY_ARCH_X86 && HWY_TARGET != HWY_SCALAR && HWY_TARGET != HWY_EMU128
  i = Q8ColPairs(rows, out, n, q, taps);
#endif
  if (taps % 2 == 1 && symmetric(q, taps)) {
    // Mirrored rows share one 32-bit multiply (exact in any order: the sum fits u32).
    const Index c = taps / 2;
    for (; i + L <= n; i += L) {
      auto acc = hn::Mul(hn::Set(d32, q[c]), hn::PromoteTo(d32, hn::LoadU(d16, rows[c] + i)));
      for (Index t = 0; t < c; ++t) {
        const auto pair = hn::Add(hn::PromoteTo(d32, hn::LoadU(d16, rows[t] + i)),
                                  hn::PromoteTo(d32, hn::LoadU(d16, rows[taps - 1 - t] + i)));
        acc = hn::Add(acc, hn::Mul(hn::Set(d32, q[t]), pair));
      }
      const auto r = hn::ShiftRight<16>(hn::Add(acc, half));
      hn::StoreU(hn::DemoteTo(d8, hn::BitCast(di32, r)), d8, out + i);
    }
  }
  for (; i + L <= n; i += L) {
    auto acc = hn::Mul(hn::Set(d32, q[0]), hn::PromoteTo(d32, hn::LoadU(d16, rows[0] + i)));
    for (Index t = 1; t < taps; ++t)
      acc = hn::Add(acc,
                    hn::Mul(hn::Set(d32, q[t]), hn::PromoteTo(d32, hn::LoadU(d16, rows[t] + i))));
    const auto r = hn::ShiftRight<16>(hn::Add(acc, half));
    hn::StoreU(hn::DemoteTo(d8, hn::BitCast(di32, r)), d8, out + i);
  }
  if (i < n) {
    const u16* tail[4096];
    // Taps beyond 4096 are not reached here: the Gaussian u8 path limits ksize (see gaussian.cpp).
    for (Index t = 0; t < taps; ++t) tail[t] = rows[t] + i;
    q8_col_reference(tail, out + i, n - i, q, taps);
  }
}

// 16-bit lanes (see q8_col16_reference): twice the pixels per instruction of Q8Col. Exact in
// any order: every partial sum is ≤ the final T < 2^16.
void Q8Col16(const u16* const* rows, u8* HWY_RESTRICT out, Index n, const u16* q, Index taps,
             int shift) {
  const hn::ScalableTag<uint16_t> d;
  const hn::RebindToSigned<decltype(d)> di;
  const hn::Rebind<uint8_t, decltype(d)> d8;
  const Index L = Index(hn::Lanes(d));
  const auto half = hn::Set(d, u16(1u << (shift - 1)));
  const bool sym = symmetric(q, taps);
  const Index c = taps / 2;
  Index i = 0;
  for (; i + L <= n; i += L) {
    hn::Vec<decltype(d)> acc;
    if (sym) {
      acc = hn::Mul(hn::Set(d, q[c]), hn::LoadU(d, rows[c] + i));
      for (Index t = 0; t < c; ++t) {
        const auto pair = hn::Add(hn::LoadU(d, rows[t] + i), hn::LoadU(d, rows[taps - 1 - t] + i));
        acc = hn::Add(acc, hn::Mul(hn::Set(d, q[t]), pair));
      }
    } else {
      acc = hn::Mul(hn::Set(d, q[0]), hn::LoadU(d, rows[0] + i));
      for (Index t = 1; t < taps; ++t)
        acc = hn::Add(acc, hn::Mul(hn::Set(d, q[t]), hn::LoadU(d, rows[t] + i)));
    }
    const auto r = hn::ShiftRightSame(hn::Add(acc, half), shift);  // ≤ 255
    hn::StoreU(hn::DemoteTo(d8, hn::BitCast(di, r)), d8, out + i);
  }
  if (i < n) {
    const u16* tail[4096];
    for (Index t = 0; t < taps; ++t) tail[t] = rows[t] + i;
    q8_col16_reference(tail, out + i, n - i, q, taps, shift);
  }
}

}  // namespace vc::imgproc::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::imgproc::detail {
HWY_EXPORT(Q8RowU8);
HWY_EXPORT(Q8Col);
HWY_EXPORT(Q8Col16);
void q8_col16_simd(const u16* const* rows, u8* out, Index n, const u16* q, Index taps, int shift) {
  HWY_DYNAMIC_DISPATCH(Q8Col16)(rows, out, n, q, taps, shift);
}
void q8_col_simd(const u16* const* rows, u8* out, Index n, const u16* q, Index taps) {
  HWY_DYNAMIC_DISPATCH(Q8Col)(rows, out, n, q, taps);
}
void q8_row_u8_simd(const u8* pad, u16* out, Index n, Index step, const u16* q, Index taps) {
  HWY_DYNAMIC_DISPATCH(Q8RowU8)(pad, out, n, step, q, taps);
}
}  // namespace vc::imgproc::detail
#endif
