// The sampler's SIMD kernel (see vc/pipeline/detail/texture_filter.hpp), compiled for every
// Highway target and chosen at run time. The coordinates of the quad's four fragments are
// computed in four lanes; the texels of the four footprints are gathered into four vectors
// by texel position (t00, t10, t01, t11: each the RGBA bytes of fragments 0–3), so that one
// lane is one channel of one fragment and the filter is the scalar expression, lane-wise.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "texture_filter_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <cstdint>

#include "vc/pipeline/detail/texture_filter.hpp"

HWY_BEFORE_NAMESPACE();
namespace vc::pipeline::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

#if HWY_TARGET == HWY_SCALAR
bool BilinearQuadRgba8(const Rgba8Level*, int, float, bool, bool, const float*, float*) {
  return false;  // one lane: the caller's per-fragment filter is the same work
}
#else
using D4 = hn::Full128<float>;
using DI4 = hn::Full128<int32_t>;
using D16 = hn::Full128<uint8_t>;
// The output: 16 floats, lane 4k + c = channel c of fragment k, in vectors of the target.
using DF = hn::ScalableTag<float>;
constexpr int kChunks = 16 / int(hn::MaxLanes(DF()));

// floor_to_int of sampler.cpp: NaN -> 0, clamped to ±1e9, floored.
HWY_INLINE hn::Vec<DI4> floor_to_int(hn::Vec<D4> v) {
  const D4 d;
  const DI4 di;
  const auto clamped = hn::Min(hn::Max(v, hn::Set(d, -1.0e9f)), hn::Set(d, 1.0e9f));
  const auto i = hn::ConvertTo(di, hn::Floor(clamped));
  return hn::IfThenElseZero(hn::RebindMask(di, hn::Eq(v, v)), i);
}

// The first texel of each footprint along one axis, wrapped under Repeat as the scalar filter
// wraps it (a mask for a power-of-two side, else repeat_index lane by lane).
HWY_INLINE hn::Vec<DI4> first_texel(hn::Vec<DI4> i, int n, bool repeat) {
  const DI4 di;
  if (!repeat) return i;
  if ((n & (n - 1)) == 0) return hn::And(i, hn::Set(di, n - 1));
  alignas(16) int32_t lane[4];
  hn::Store(i, di, lane);
  for (int32_t& x : lane) x = repeat_index(x, n);
  return hn::Load(di, lane);
}

// Lanes c .. c + Lanes(d) of 16 bytes as floats: from the vector itself when it fills DF, else
// from its copy in memory.
template <class D>  // a template, so that the branch not taken is not compiled
HWY_INLINE hn::Vec<D> unorm8_lanes(D d, hn::Vec<D16> v, const u8* copy_at_c) {
  const hn::RebindToSigned<D> di;
  if constexpr (hn::MaxLanes(D()) == 16)
    return hn::ConvertTo(d, hn::PromoteTo(di, v));
  else
    return hn::ConvertTo(d, hn::PromoteTo(di, hn::LoadU(hn::Rebind<uint8_t, D>(), copy_at_c)));
}

// The four values at `four` spread over the 16 outputs: lane 4k + c takes value k.
HWY_INLINE hn::Vec<DF> per_fragment(const float* four, int c) {
  const DF d;
  alignas(64) static constexpr int32_t kFragmentOf[16] = {0, 0, 0, 0, 1, 1, 1, 1,
                                                          2, 2, 2, 2, 3, 3, 3, 3};
  return hn::TableLookupLanes(hn::LoadDup128(d, four), hn::SetTableIndices(d, kFragmentOf + c));
}

// One level's bilinear filter of the four fragments into r; false when a footprint leaves it.
HWY_INLINE bool filter_level(const Rgba8Level& level, bool repeat_s, bool repeat_t, hn::Vec<D4> s,
                             hn::Vec<D4> t, hn::Vec<DF> (&r)[kChunks]) {
  const D4 d4;
  const DI4 di4;
  const int w = level.width, h = level.height;
  const auto half = hn::Set(d4, 0.5f);
  const auto uu = hn::Sub(hn::Mul(s, hn::Set(d4, float(w))), half);
  const auto vv = hn::Sub(hn::Mul(t, hn::Set(d4, float(h))), half);
  const auto i0 = first_texel(floor_to_int(uu), w, repeat_s);
  const auto j0 = first_texel(floor_to_int(vv), h, repeat_t);
  const auto minus1 = hn::Set(di4, -1);  // i >= 0 as i > -1 (Highway 1.0 has no integer Ge)
  const auto inside = hn::And(hn::And(hn::Gt(i0, minus1), hn::Lt(i0, hn::Set(di4, w - 1))),
                              hn::And(hn::Gt(j0, minus1), hn::Lt(j0, hn::Set(di4, h - 1))));
  if (!hn::AllTrue(di4, inside)) return false;
  alignas(16) int32_t first[4];  // texel index of t00 (j0 · w + i0 < 2^28)
  hn::Store(hn::Add(hn::Mul(j0, hn::Set(di4, w)), i0), di4, first);
  alignas(16) float a4[4], b4[4];
  hn::Store(hn::Sub(uu, hn::Floor(uu)), d4, a4);
  hn::Store(hn::Sub(vv, hn::Floor(vv)), d4, b4);

  // Fragment k's footprint as four u32 texels [t00 t10 t01 t11], then a 4×4 transpose into
  // one vector per texel position, each the RGBA bytes of fragments 0–3.
  const D16 d16;
  const hn::Full64<uint8_t> d8x8;
  const hn::Full128<uint32_t> du32;
  const hn::Full128<uint64_t> du64;
  const std::ptrdiff_t row_bytes = std::ptrdiff_t(w) * 4;
  hn::Vec<decltype(du32)> x[4];
  for (int k = 0; k < 4; ++k) {
    const u8* row0 = level.texels + std::ptrdiff_t(first[k]) * 4;
    x[k] = hn::BitCast(du32,
                       hn::Combine(d16, hn::LoadU(d8x8, row0 + row_bytes), hn::LoadU(d8x8, row0)));
  }
  const auto l01 = hn::BitCast(du64, hn::InterleaveLower(du32, x[0], x[1]));
  const auto h01 = hn::BitCast(du64, hn::InterleaveUpper(du32, x[0], x[1]));
  const auto l23 = hn::BitCast(du64, hn::InterleaveLower(du32, x[2], x[3]));
  const auto h23 = hn::BitCast(du64, hn::InterleaveUpper(du32, x[2], x[3]));
  const hn::Vec<D16> texels[4] = {hn::BitCast(d16, hn::InterleaveLower(du64, l01, l23)),   // t00
                                  hn::BitCast(d16, hn::InterleaveUpper(du64, l01, l23)),   // t10
                                  hn::BitCast(d16, hn::InterleaveLower(du64, h01, h23)),   // t01
                                  hn::BitCast(d16, hn::InterleaveUpper(du64, h01, h23))};  // t11
  alignas(16) u8 bytes[4][16];
  if constexpr (kChunks > 1)
    for (int p = 0; p < 4; ++p) hn::Store(texels[p], d16, bytes[p]);

  const DF d;
  const int lanes = int(hn::Lanes(d));
  const auto one = hn::Set(d, 1.f), k255 = hn::Set(d, 1.f / 255.f);
  for (int c = 0; c < kChunks; ++c) {
    const auto wa = per_fragment(a4, c * lanes), wb = per_fragment(b4, c * lanes);
    const auto oma = hn::Sub(one, wa), omb = hn::Sub(one, wb);
    // c · (1/255), as Texture2D::fetch expands a unorm8 channel.
    hn::Vec<DF> tx[4];
    for (int p = 0; p < 4; ++p)
      tx[p] = hn::Mul(unorm8_lanes(d, texels[p], bytes[p] + c * lanes), k255);
    const auto top = hn::Add(hn::Mul(tx[0], oma), hn::Mul(tx[1], wa));
    const auto bottom = hn::Add(hn::Mul(tx[2], oma), hn::Mul(tx[3], wa));
    r[c] = hn::Add(hn::Mul(top, omb), hn::Mul(bottom, wb));
  }
  return true;
}

// Stores v one fragment (four floats) at a time, as the caller reads it back.
template <class D>
HWY_INLINE void store_fragments(D d, hn::Vec<D> v, float* out) {
  const D4 d4;
  if constexpr (hn::MaxLanes(D()) == 16) {
    const hn::Half<D> dh;
    const auto lo = hn::LowerHalf(dh, v), hi = hn::UpperHalf(dh, v);
    hn::StoreU(hn::LowerHalf(d4, lo), d4, out);
    hn::StoreU(hn::UpperHalf(d4, lo), d4, out + 4);
    hn::StoreU(hn::LowerHalf(d4, hi), d4, out + 8);
    hn::StoreU(hn::UpperHalf(d4, hi), d4, out + 12);
  } else if constexpr (hn::MaxLanes(D()) == 8) {
    hn::StoreU(hn::LowerHalf(d4, v), d4, out);
    hn::StoreU(hn::UpperHalf(d4, v), d4, out + 4);
  } else {
    hn::StoreU(v, d, out);
  }
}

bool BilinearQuadRgba8(const Rgba8Level* levels, int count, float frac, bool repeat_s,
                       bool repeat_t, const float* st, float* out) {
  // The coordinates were written as four (s, t) pairs: read them as such (a wider load
  // spanning two narrower stores would wait for the stores to reach the cache).
  const D4 d4;
  const hn::Full64<float> d2;
  const auto lo = hn::Combine(d4, hn::LoadU(d2, st + 2), hn::LoadU(d2, st));
  const auto hi = hn::Combine(d4, hn::LoadU(d2, st + 6), hn::LoadU(d2, st + 4));
  const auto s = hn::ConcatEven(d4, hi, lo), t = hn::ConcatOdd(d4, hi, lo);
  hn::Vec<DF> r[kChunks];
  if (!filter_level(levels[0], repeat_s, repeat_t, s, t, r)) return false;
  const DF d;
  const int lanes = int(hn::Lanes(d));
  if (count == 2) {
    hn::Vec<DF> r1[kChunks];
    if (!filter_level(levels[1], repeat_s, repeat_t, s, t, r1)) return false;
    // a · (1 - frac) + b · frac, as sample_lod blends two levels.
    const auto f = hn::Set(d, frac), omf = hn::Set(d, 1.f - frac);
    for (int c = 0; c < kChunks; ++c) r[c] = hn::Add(hn::Mul(r[c], omf), hn::Mul(r1[c], f));
  }
  for (int c = 0; c < kChunks; ++c) store_fragments(d, r[c], out + c * lanes);
  return true;
}
#endif

}  // namespace vc::pipeline::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::pipeline::detail {
HWY_EXPORT(BilinearQuadRgba8);

bool bilinear_quad_rgba8(const Rgba8Level* levels, int count, float frac, bool repeat_s,
                         bool repeat_t, const float* st, float* out) {
  return HWY_DYNAMIC_DISPATCH(BilinearQuadRgba8)(levels, count, frac, repeat_s, repeat_t, st, out);
}
}  // namespace vc::pipeline::detail
#endif
