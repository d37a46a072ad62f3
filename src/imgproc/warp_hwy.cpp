// SIMD row kernels of the bilinear u8 affine and perspective warps and remap
// (warp_kernels.hpp), compiled for every Highway target and chosen at run time. They differ
// only in how a vector of source positions is computed; the gathers and the blend are
// shared. Same results as the sampler (sampler.cpp), bit for bit; the scalar tail and the
// pixels near the edges are left to it.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "warp_hwy.cpp"
#include <hwy/cache_control.h>
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>
#include <climits>
#include <cstring>

#include "warp_kernels.hpp"

HWY_BEFORE_NAMESPACE();
namespace vc::imgproc::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

inline int clamp_s16(int v) {
  return std::clamp(v, -32768, 32767);
}

// Records [x0, x1) as left to the sampler, merged with the previous run when adjacent.
inline void add_run(Index* runs, Index& nruns, Index x0, Index x1) {
  if (nruns > 0 && runs[2 * nruns - 1] == x0)
    runs[2 * nruns - 1] = x1;
  else
    runs[2 * nruns] = x0, runs[2 * nruns + 1] = x1, ++nruns;
}

#if HWY_TARGET != HWY_SCALAR
// One vector of pixels whose source positions in 1/32 pixel are X, Y (int32 lanes), at
// destination pixel x: writes dst when the vector can be done here (its neighbourhoods all
// inside, or all outside under a Constant border); else writes xy and alpha and returns
// false (the vector is left to the sampler).
template <int CH, class DI, class VI = hn::Vec<DI>>
HWY_INLINE bool LinearVector(DI di, const LinearU8Source& s, VI X, VI Y, Index x,
                             const LinearU8Out& o) {
  const hn::Rebind<uint8_t, DI> d8;
  const Index lanes = Index(hn::Lanes(di));
  const auto m31 = hn::Set(di, 31), m255 = hn::Set(di, 255), v32 = hn::Set(di, 32);
  const auto lo16 = hn::Set(di, -32768), hi16 = hn::Set(di, 32767);
  // 32-bit gathers read 4 bytes from sx·CH: the columns whose reads stay in the row.
  constexpr int kSpan = CH == 1 ? 4 : CH == 3 ? 3 : 2;
  const auto zero = hn::Zero(di);
  // The sampler sees the positions clamped to int16: so do the tests and the gathers.
  const auto sx = hn::Min(hn::Max(hn::ShiftRight<5>(X), lo16), hi16);
  const auto sy = hn::Min(hn::Max(hn::ShiftRight<5>(Y), lo16), hi16);
  const auto fx = hn::And(X, m31), fy = hn::And(Y, m31);
  // The sampler's inputs, written only for vectors left to it (saves 12 bytes of stores
  // per pixel, and keeps the xy and alpha rows out of the cache).
  const auto to_sampler = [&] {
    hn::StoreInterleaved2(sx, sy, di, o.xy + 2 * x);
    hn::StoreU(hn::Add(hn::ShiftLeft<5>(fy), fx), di, o.alpha + x);
    return false;
  };
  const auto out = hn::Or(hn::Or(hn::Lt(sx, zero), hn::Lt(sy, zero)),
                          hn::Or(hn::Gt(sx, hn::Set(di, int32_t(s.w - kSpan))),
                                 hn::Gt(sy, hn::Set(di, int32_t(s.h - 2)))));
  if (!hn::AllFalse(di, out)) {
    // Constant border: a vector whose every 2 × 2 neighbourhood misses the image is the
    // border value (the sampler's first test); anything else goes to the sampler.
    if (!s.border) return to_sampler();
    const auto gone =
        hn::Or(hn::Or(hn::Gt(sx, hn::Set(di, int32_t(s.w - 1))), hn::Lt(sx, hn::Set(di, -1))),
               hn::Or(hn::Gt(sy, hn::Set(di, int32_t(s.h - 1))), hn::Lt(sy, hn::Set(di, -1))));
    if (!hn::AllTrue(di, gone)) return to_sampler();
    u8* d = o.dst + CH * x;
    for (Index i = 0; i < lanes; ++i) std::memcpy(d + CH * i, s.border, CH);
    return true;
  }
  const auto* base = reinterpret_cast<const int32_t*>(s.data);
  const auto vstride = hn::Set(di, int32_t(s.stride));
  const auto off0 = hn::Add(hn::Mul(sy, vstride), hn::Mul(sx, hn::Set(di, CH)));
  const auto off1 = hn::Add(off0, vstride);
  const auto wx0 = hn::Sub(v32, fx), wy0 = hn::Sub(v32, fy);
  auto blend = [&](auto p00, auto p01, auto p10, auto p11) {
    const auto top = hn::Add(hn::Mul(p00, wx0), hn::Mul(p01, fx));
    const auto bottom = hn::Add(hn::Mul(p10, wx0), hn::Mul(p11, fx));
    return hn::ShiftRight<10>(
        hn::Add(hn::Add(hn::Mul(top, wy0), hn::Mul(bottom, fy)), hn::Set(di, 512)));
  };
  // CH = 1, 2: the 32-bit words at pixel sx of both rows.
  const auto g0 = CH > 2 ? zero : hn::GatherOffset(di, base, off0);
  const auto g1 = CH > 2 ? zero : hn::GatherOffset(di, base, off1);
  alignas(64) int32_t packed[64];  // CH > 1: whole pixels, then copied out
  if constexpr (CH == 1) {
    const auto r = blend(hn::And(g0, m255), hn::And(hn::ShiftRight<8>(g0), m255), hn::And(g1, m255),
                         hn::And(hn::ShiftRight<8>(g1), m255));
    hn::StoreU(hn::DemoteTo(d8, r), d8, o.dst + x);
  } else if constexpr (CH == 2) {
    const auto r0 = blend(hn::And(g0, m255), hn::And(hn::ShiftRight<16>(g0), m255),
                          hn::And(g1, m255), hn::And(hn::ShiftRight<16>(g1), m255));
    // (ShiftRight of int32 is arithmetic: every byte is masked.)
    const auto r1 =
        blend(hn::And(hn::ShiftRight<8>(g0), m255), hn::And(hn::ShiftRight<24>(g0), m255),
              hn::And(hn::ShiftRight<8>(g1), m255), hn::And(hn::ShiftRight<24>(g1), m255));
    const auto v = hn::Or(r0, hn::ShiftLeft<8>(r1));
    const hn::Rebind<uint16_t, DI> d16;
    hn::StoreU(hn::DemoteTo(d16, v), d16, reinterpret_cast<uint16_t*>(packed));
    std::memcpy(o.dst + 2 * x, packed, std::size_t(2 * lanes));
  } else {
    // Both pixels' bytes from 8 at sx·CH by 64-bit gathers (half the elements of two 32-bit
    // gathers, which cost about as much per element): as 32-bit lanes, the even ones hold
    // bytes 0..3, the odd ones bytes 4..7. CH = 4: pixel sx and pixel sx + 1. CH = 3: pixel
    // sx and channel 0 of sx + 1, then channels 1 and 2 of sx + 1 in the low bytes. kSpan
    // keeps the 8 bytes inside the row.
    const hn::Half<DI> dh;
    const hn::Repartition<int64_t, DI> d64;
    const auto* base64 = reinterpret_cast<const int64_t*>(s.data);
    auto pixel_pair = [&](auto off, auto& even, auto& odd) {
      const auto lo = hn::BitCast(
          di, hn::GatherOffset(d64, base64, hn::PromoteTo(d64, hn::LowerHalf(dh, off))));
      const auto hi = hn::BitCast(
          di, hn::GatherOffset(d64, base64, hn::PromoteTo(d64, hn::UpperHalf(dh, off))));
      even = hn::ConcatEven(di, hi, lo);
      odd = hn::ConcatOdd(di, hi, lo);
    };
    VI e0, o0, e1, o1;
    pixel_pair(off0, e0, o0);
    pixel_pair(off1, e1, o1);
    auto byte = [&](auto v, int c) { return hn::And(hn::ShiftRightSame(v, 8 * c), m255); };
    // Channel c of pixel sx + 1.
    auto right = [&](auto e, auto od, int c) {
      if constexpr (CH == 4) return byte(od, c);
      return c == 0 ? byte(e, 3) : byte(od, c - 1);
    };
    auto v = blend(byte(e0, 0), right(e0, o0, 0), byte(e1, 0), right(e1, o1, 0));
    for (int c = 1; c < CH; ++c)
      v = hn::Or(
          v, hn::ShiftLeftSame(blend(byte(e0, c), right(e0, o0, c), byte(e1, c), right(e1, o1, c)),
                               8 * c));
    if constexpr (CH == 4) {
      hn::StoreU(hn::BitCast(hn::Repartition<uint8_t, DI>(), v), hn::Repartition<uint8_t, DI>(),
                 o.dst + 4 * x);
      return true;
    }
    // Each 16-byte block's four pixels packed to its first 12 bytes by a byte shuffle,
    // then the blocks stored 12 bytes apart: 16 bytes each (the next block overwrites the
    // 4 spare ones), 12 for the last so nothing lands past this vector's pixels.
    const hn::Repartition<uint8_t, DI> db;
    alignas(16) static constexpr uint8_t kPack[16] = {0,  1,  2,  4,  5,  6,  8,  9,
                                                      10, 12, 13, 14, 15, 15, 15, 15};
    hn::Store(hn::TableLookupBytes(hn::BitCast(db, v), hn::LoadDup128(db, kPack)), db,
              reinterpret_cast<uint8_t*>(packed));
    const auto* bytes = reinterpret_cast<const u8*>(packed);
    u8* d = o.dst + 3 * x;
    const Index blocks = lanes / 4;
    for (Index b = 0; b + 1 < blocks; ++b) std::memcpy(d + 12 * b, bytes + 16 * b, 16);
    std::memcpy(d + 12 * (blocks - 1), bytes + 16 * (blocks - 1), 12);
  }
  return true;
}
#endif

// The row loop shared by the three kernels: vpos(di, x, X, Y) gives a vector's positions,
// spos(x, X, Y) one pixel's (the scalar formula, for the tail).
template <int CH, class VPos, class SPos>
Index LinearRow(const LinearU8Source& s, Index n, const LinearU8Out& o, const VPos& vpos,
                const SPos& spos) {
  Index x = 0, nruns = 0;
#if HWY_TARGET != HWY_SCALAR
  const hn::ScalableTag<int32_t> di;
  const Index lanes = Index(hn::Lanes(di));
  // A source larger than the L2 cache: prefetch the neighbourhoods of every fourth pixel
  // kAhead vectors ahead. A slanted walk through the source defeats the hardware
  // prefetchers, and gathers that miss wait one after the other (4096² grey rotated 17°:
  // 45 → 38.5 ms; a 1080p grey source, in cache, was 5 % slower with it, hence the bound).
  constexpr Index kAhead = 4;  // vectors
  const bool prefetch = double(s.stride < 0 ? -s.stride : s.stride) * double(s.h) > 4e6;
  const auto vstride = hn::Set(di, int32_t(s.stride));
  // The top row of a neighbourhood, so that it and the row below are both in the image.
  const auto last_x = hn::Set(di, int32_t(s.w - 1));
  const auto last_y = hn::Set(di, int32_t(std::max<Index>(s.h - 2, 0)));
  alignas(64) int32_t ahead[64];
  for (; x + lanes <= n; x += lanes) {
    hn::Vec<decltype(di)> X, Y;
    if (prefetch && x + (kAhead + 1) * lanes <= n) {
      // Clamped into the image (a prefetch is only a hint, but its address stays in bounds).
      vpos(di, x + kAhead * lanes, X, Y);
      const auto sx = hn::Min(hn::Max(hn::ShiftRight<5>(X), hn::Zero(di)), last_x);
      const auto sy = hn::Min(hn::Max(hn::ShiftRight<5>(Y), hn::Zero(di)), last_y);
      hn::Store(hn::Add(hn::Mul(sy, vstride), hn::Mul(sx, hn::Set(di, CH))), di, ahead);
      for (Index l = 0; l < lanes; l += 4) {
        hwy::Prefetch(s.data + ahead[l]);
        if (s.h > 1) hwy::Prefetch(s.data + ahead[l] + s.stride);
      }
    }
    vpos(di, x, X, Y);
    if (!LinearVector<CH>(di, s, X, Y, x, o)) add_run(o.runs, nruns, x, x + lanes);
  }
#else
  (void)s, (void)vpos;
#endif
  // The tail: positions only; the caller samples these pixels.
  if (x < n) add_run(o.runs, nruns, x, n);
  for (; x < n; ++x) {
    int X, Y;
    spos(x, X, Y);
    o.xy[2 * x] = clamp_s16(X >> 5);
    o.xy[2 * x + 1] = clamp_s16(Y >> 5);
    o.alpha[x] = (Y & 31) * 32 + (X & 31);
  }
  return nruns;
}

template <class VPos, class SPos>
Index LinearRowAnyChannels(const LinearU8Source& s, Index n, const LinearU8Out& o, const VPos& vpos,
                           const SPos& spos) {
  switch (s.ch) {
    case 1:
      return LinearRow<1>(s, n, o, vpos, spos);
    case 2:
      return LinearRow<2>(s, n, o, vpos, spos);
    case 3:
      return LinearRow<3>(s, n, o, vpos, spos);
    default:
      return LinearRow<4>(s, n, o, vpos, spos);
  }
}

Index WarpAffineLinearU8(const LinearU8Source& s, int X0, int Y0, int shift, const int* adelta,
                         const int* bdelta, Index n, const LinearU8Out& o) {
#if HWY_TARGET != HWY_SCALAR
  auto vpos = [&](auto di, Index x, auto& X, auto& Y) {
    X = hn::ShiftRightSame(hn::Add(hn::Set(di, X0), hn::LoadU(di, adelta + x)), shift);
    Y = hn::ShiftRightSame(hn::Add(hn::Set(di, Y0), hn::LoadU(di, bdelta + x)), shift);
  };
#else
  const auto vpos = nullptr;  // the scalar target has no vector path
#endif
  auto spos = [&](Index x, int& X, int& Y) {
    X = int(unsigned(X0) + unsigned(adelta[x])) >> shift;
    Y = int(unsigned(Y0) + unsigned(bdelta[x])) >> shift;
  };
  return LinearRowAnyChannels(s, n, o, vpos, spos);
}

// perspective_position in double lanes, two double vectors per int32 vector: the same
// operations in the same order (no fused multiply-add), so the same doubles; W = 0 gives
// the factor 0 and a NaN product the position 0, as round_to_int; clamping before or after
// rounding agrees (the bounds are integers).
Index WarpPerspectiveLinearU8(const LinearU8Source& s, const PerspectiveBlock& b, Index n,
                              const LinearU8Out& o) {
#if HWY_TARGET != HWY_SCALAR
  auto vpos = [&](auto di, Index x, auto& X, auto& Y) {
    const hn::Repartition<double, decltype(di)> dd;
    const hn::Rebind<int32_t, decltype(dd)> dh;
    const Index half = Index(hn::Lanes(dd));
    auto position = [&](Index x1, auto& xh, auto& yh) {
      const auto t = hn::Iota(dd, double(x1));
      const auto w = hn::Add(hn::Set(dd, b.W0), hn::Mul(hn::Set(dd, b.m6), t));
      const auto zero = hn::Zero(dd);
      const auto f = hn::IfThenElse(hn::Eq(w, zero), zero, hn::Div(hn::Set(dd, 32.0), w));
      auto to_int = [&](auto v) {
        v = hn::IfThenElseZero(hn::Eq(v, v), v);
        v = hn::Min(hn::Max(hn::Round(v), hn::Set(dd, double(INT_MIN))),
                    hn::Set(dd, double(INT_MAX)));
        return hn::DemoteTo(dh, v);
      };
      xh = to_int(hn::Mul(hn::Add(hn::Set(dd, b.X0), hn::Mul(hn::Set(dd, b.m0), t)), f));
      yh = to_int(hn::Mul(hn::Add(hn::Set(dd, b.Y0), hn::Mul(hn::Set(dd, b.m3), t)), f));
    };
    hn::Vec<decltype(dh)> x0, y0, x1, y1;
    position(x, x0, y0);
    position(x + half, x1, y1);
    X = hn::Combine(di, x1, x0);
    Y = hn::Combine(di, y1, y0);
  };
#else
  const auto vpos = nullptr;  // the scalar target has no vector path
#endif
  auto spos = [&](Index x, int& X, int& Y) { perspective_position(b, x, 32.0, X, Y); };
  return LinearRowAnyChannels(s, n, o, vpos, spos);
}

// remap_round(m · 32) in float lanes: the product is exact scaling; NaN gives INT_MIN,
// values from 2147483520 up INT_MAX, and the rest round to nearest even in range.
Index RemapLinearU8(const LinearU8Source& s, const f32* map_x, const f32* map_y, Index n,
                    const LinearU8Out& o) {
#if HWY_TARGET != HWY_SCALAR
  auto vpos = [&](auto di, Index x, auto& X, auto& Y) {
    const hn::Repartition<float, decltype(di)> df;
    auto to_int = [&](const f32* m) {
      const auto v = hn::Mul(hn::LoadU(df, m + x), hn::Set(df, 32.f));
      const auto top = hn::RebindMask(di, hn::Ge(v, hn::Set(df, 2147483520.f)));
      const auto nan = hn::RebindMask(di, hn::Ne(v, v));
      const auto c = hn::Min(hn::Max(v, hn::Set(df, -2147483648.f)), hn::Set(df, 2147483520.f));
      const auto r = hn::IfThenElse(top, hn::Set(di, INT_MAX), hn::NearestInt(c));
      return hn::IfThenElse(nan, hn::Set(di, INT_MIN), r);
    };
    X = to_int(map_x);
    Y = to_int(map_y);
  };
#else
  const auto vpos = nullptr;  // the scalar target has no vector path
#endif
  auto spos = [&](Index x, int& X, int& Y) {
    X = remap_round(map_x[x] * 32.f);
    Y = remap_round(map_y[x] * 32.f);
  };
  return LinearRowAnyChannels(s, n, o, vpos, spos);
}

}  // namespace vc::imgproc::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::imgproc::detail {
HWY_EXPORT(WarpAffineLinearU8);
HWY_EXPORT(WarpPerspectiveLinearU8);
HWY_EXPORT(RemapLinearU8);
Index warp_affine_linear_u8_row(const LinearU8Source& src, int X0, int Y0, int shift,
                                const int* adelta, const int* bdelta, Index n,
                                const LinearU8Out& out) {
  return HWY_DYNAMIC_DISPATCH(WarpAffineLinearU8)(src, X0, Y0, shift, adelta, bdelta, n, out);
}
Index warp_perspective_linear_u8_row(const LinearU8Source& src, const PerspectiveBlock& block,
                                     Index n, const LinearU8Out& out) {
  return HWY_DYNAMIC_DISPATCH(WarpPerspectiveLinearU8)(src, block, n, out);
}
Index remap_linear_u8_row(const LinearU8Source& src, const f32* map_x, const f32* map_y, Index n,
                          const LinearU8Out& out) {
  return HWY_DYNAMIC_DISPATCH(RemapLinearU8)(src, map_x, map_y, n, out);
}
}  // namespace vc::imgproc::detail
#endif
