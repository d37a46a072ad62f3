// SIMD row kernel of the bilinear u8 affine warp (warp_kernels.hpp), compiled for every
// Highway target and chosen at run time. Same results as the sampler (sampler.cpp), bit for
// bit; the scalar tail and the pixels near the edges are left to it.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "warp_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>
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

template <int CH>
Index WarpLinearRow(const u8* src, Index stride, Index w, Index h, int X0, int Y0, int shift,
                    const int* adelta, const int* bdelta, Index n, const u8* border, u8* dst,
                    int* xy, int* alpha, Index* runs) {
  Index x = 0, nruns = 0;
#if HWY_TARGET != HWY_SCALAR
  const hn::ScalableTag<int32_t> di;
  const hn::Rebind<uint8_t, decltype(di)> d8;
  const Index lanes = Index(hn::Lanes(di));
  const auto vx0 = hn::Set(di, X0), vy0 = hn::Set(di, Y0);
  const auto m31 = hn::Set(di, 31), m255 = hn::Set(di, 255), v32 = hn::Set(di, 32);
  const auto lo16 = hn::Set(di, -32768), hi16 = hn::Set(di, 32767);
  // 32-bit gathers read 4 bytes from sx·CH: the columns whose reads stay in the row.
  constexpr int kSpan = CH == 1 ? 4 : CH == 3 ? 3 : 2;
  const auto xmax = hn::Set(di, int32_t(w - kSpan)), ymax = hn::Set(di, int32_t(h - 2));
  const auto zero = hn::Zero(di);
  const auto vstride = hn::Set(di, int32_t(stride));
  const auto* base = reinterpret_cast<const int32_t*>(src);
  alignas(64) int32_t packed[64];
  for (; x + lanes <= n; x += lanes) {
    const auto X = hn::ShiftRightSame(hn::Add(vx0, hn::LoadU(di, adelta + x)), shift);
    const auto Y = hn::ShiftRightSame(hn::Add(vy0, hn::LoadU(di, bdelta + x)), shift);
    // The sampler sees the positions clamped to int16: so do the tests and the gathers.
    const auto sx = hn::Min(hn::Max(hn::ShiftRight<5>(X), lo16), hi16);
    const auto sy = hn::Min(hn::Max(hn::ShiftRight<5>(Y), lo16), hi16);
    const auto fx = hn::And(X, m31), fy = hn::And(Y, m31);
    const auto a = hn::Add(hn::ShiftLeft<5>(fy), fx);
    hn::StoreInterleaved2(sx, sy, di, xy + 2 * x);
    hn::StoreU(a, di, alpha + x);
    const auto out = hn::Or(hn::Or(hn::Lt(sx, zero), hn::Lt(sy, zero)),
                            hn::Or(hn::Gt(sx, xmax), hn::Gt(sy, ymax)));
    if (!hn::AllFalse(di, out)) {
      // Constant border: a vector whose every 2 × 2 neighbourhood misses the image is the
      // border value (the sampler's first test); anything else goes to the sampler.
      if (border) {
        const auto gone =
            hn::Or(hn::Or(hn::Gt(sx, hn::Set(di, int32_t(w - 1))), hn::Lt(sx, hn::Set(di, -1))),
                   hn::Or(hn::Gt(sy, hn::Set(di, int32_t(h - 1))), hn::Lt(sy, hn::Set(di, -1))));
        if (hn::AllTrue(di, gone)) {
          u8* d = dst + CH * x;
          for (Index i = 0; i < lanes; ++i) std::memcpy(d + CH * i, border, CH);
          continue;
        }
      }
      add_run(runs, nruns, x, x + lanes);
      continue;
    }
    const auto off0 = hn::Add(hn::Mul(sy, vstride), hn::Mul(sx, hn::Set(di, CH)));
    const auto off1 = hn::Add(off0, vstride);
    const auto wx0 = hn::Sub(v32, fx), wy0 = hn::Sub(v32, fy);
    auto blend = [&](auto p00, auto p01, auto p10, auto p11) {
      const auto top = hn::Add(hn::Mul(p00, wx0), hn::Mul(p01, fx));
      const auto bottom = hn::Add(hn::Mul(p10, wx0), hn::Mul(p11, fx));
      return hn::ShiftRight<10>(
          hn::Add(hn::Add(hn::Mul(top, wy0), hn::Mul(bottom, fy)), hn::Set(di, 512)));
    };
    const auto g0 = hn::GatherOffset(di, base, off0);
    const auto g1 = hn::GatherOffset(di, base, off1);
    if constexpr (CH == 1) {
      const auto r = blend(hn::And(g0, m255), hn::And(hn::ShiftRight<8>(g0), m255),
                           hn::And(g1, m255), hn::And(hn::ShiftRight<8>(g1), m255));
      hn::StoreU(hn::DemoteTo(d8, r), d8, dst + x);
    } else if constexpr (CH == 2) {
      const auto r0 = blend(hn::And(g0, m255), hn::And(hn::ShiftRight<16>(g0), m255),
                            hn::And(g1, m255), hn::And(hn::ShiftRight<16>(g1), m255));
      // (ShiftRight of int32 is arithmetic: every byte is masked.)
      const auto r1 =
          blend(hn::And(hn::ShiftRight<8>(g0), m255), hn::And(hn::ShiftRight<24>(g0), m255),
                hn::And(hn::ShiftRight<8>(g1), m255), hn::And(hn::ShiftRight<24>(g1), m255));
      const auto v = hn::Or(r0, hn::ShiftLeft<8>(r1));
      hn::StoreU(hn::DemoteTo(hn::Rebind<uint16_t, decltype(di)>(), v),
                 hn::Rebind<uint16_t, decltype(di)>(), reinterpret_cast<uint16_t*>(packed));
      std::memcpy(dst + 2 * x, packed, std::size_t(2 * lanes));
    } else {
      // Pixel sx from the gather at sx·CH, pixel sx + 1 from one more at sx·CH + CH.
      const auto h0 = hn::GatherOffset(di, base, hn::Add(off0, hn::Set(di, CH)));
      const auto h1 = hn::GatherOffset(di, base, hn::Add(off1, hn::Set(di, CH)));
      auto byte = [&](auto v, int c) { return hn::And(hn::ShiftRightSame(v, 8 * c), m255); };
      auto v = blend(byte(g0, 0), byte(h0, 0), byte(g1, 0), byte(h1, 0));
      for (int c = 1; c < CH; ++c)
        v = hn::Or(
            v, hn::ShiftLeftSame(blend(byte(g0, c), byte(h0, c), byte(g1, c), byte(h1, c)), 8 * c));
      hn::Store(v, di, packed);
      if constexpr (CH == 4) {
        std::memcpy(dst + 4 * x, packed, std::size_t(4 * lanes));
      } else {
        u8* d = dst + 3 * x;
        for (Index i = 0; i < lanes; ++i) std::memcpy(d + 3 * i, &packed[i], 3);
      }
    }
  }
#else
  (void)src, (void)stride, (void)w, (void)h, (void)dst, (void)border;
#endif
  // The tail: positions only; the caller samples these pixels.
  if (x < n) add_run(runs, nruns, x, n);
  for (; x < n; ++x) {
    const int X = int(unsigned(X0) + unsigned(adelta[x])) >> shift;
    const int Y = int(unsigned(Y0) + unsigned(bdelta[x])) >> shift;
    xy[2 * x] = clamp_s16(X >> 5);
    xy[2 * x + 1] = clamp_s16(Y >> 5);
    alpha[x] = (Y & 31) * 32 + (X & 31);
  }
  return nruns;
}

Index WarpAffineLinearU8(const u8* src, Index stride, Index w, Index h, int ch, int X0, int Y0,
                         int shift, const int* adelta, const int* bdelta, Index n, const u8* border,
                         u8* dst, int* xy, int* alpha, Index* runs) {
  switch (ch) {
    case 1:
      return WarpLinearRow<1>(src, stride, w, h, X0, Y0, shift, adelta, bdelta, n, border, dst, xy,
                              alpha, runs);
    case 2:
      return WarpLinearRow<2>(src, stride, w, h, X0, Y0, shift, adelta, bdelta, n, border, dst, xy,
                              alpha, runs);
    case 3:
      return WarpLinearRow<3>(src, stride, w, h, X0, Y0, shift, adelta, bdelta, n, border, dst, xy,
                              alpha, runs);
    default:
      return WarpLinearRow<4>(src, stride, w, h, X0, Y0, shift, adelta, bdelta, n, border, dst, xy,
                              alpha, runs);
  }
}

}  // namespace vc::imgproc::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::imgproc::detail {
HWY_EXPORT(WarpAffineLinearU8);
Index warp_affine_linear_u8_row(const u8* src, Index stride, Index w, Index h, int ch, int X0,
                                int Y0, int shift, const int* adelta, const int* bdelta, Index n,
                                const u8* border, u8* dst, int* xy, int* alpha, Index* runs) {
  return HWY_DYNAMIC_DISPATCH(WarpAffineLinearU8)(src, stride, w, h, ch, X0, Y0, shift, adelta,
                                                  bdelta, n, border, dst, xy, alpha, runs);
}
}  // namespace vc::imgproc::detail
#endif
