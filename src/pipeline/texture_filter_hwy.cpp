// The sampler's SIMD kernel (see vc/pipeline/detail/texture_filter.hpp), compiled for every
// Highway target and chosen at run time. Quads go four at a time: the texel coordinates of
// their 16 fragments are computed in 16 lanes (one AVX-512 vector; lane 4q + k is fragment k
// of quad q), then each quad's four footprints are gathered into four vectors by texel
// position (t00, t10, t01, t11: each the RGBA bytes of fragments 0–3), so that one lane is one
// channel of one fragment and the filter is the scalar expression, lane-wise. The four quads'
// chains are independent, so the core overlaps them.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "texture_filter_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "vc/pipeline/detail/texture_filter.hpp"

HWY_BEFORE_NAMESPACE();
namespace vc::pipeline::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

#if HWY_TARGET == HWY_SCALAR
std::uint32_t BilinearQuadsRgba8(const QuadLevels*, int, bool, bool, const float*, float*, int) {
  return 0;  // one lane: the caller's per-fragment filter is the same work
}
#else
using D4 = hn::Full128<float>;
using D16 = hn::Full128<uint8_t>;
using DF = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<DF>;
constexpr int kLanes = int(hn::MaxLanes(DF()));
constexpr int kChunks = 16 / kLanes;  // vectors per 16 floats: a quad's output, a group's lanes
constexpr int kGroup = 4;             // quads per pass: 16 fragments

// floor_to_int of sampler.cpp: NaN -> 0, clamped to ±1e9, floored.
HWY_INLINE hn::Vec<DI> floor_to_int(hn::Vec<DF> v) {
  const DF d;
  const DI di;
  const auto clamped = hn::Min(hn::Max(v, hn::Set(d, -1.0e9f)), hn::Set(d, 1.0e9f));
  const auto i = hn::ConvertTo(di, hn::Floor(clamped));
  return hn::IfThenElseZero(hn::RebindMask(di, hn::Eq(v, v)), i);
}

// The four values at `four` spread over lanes first_lane .. first_lane + Lanes(d) of 16: lane
// 4k + c takes value k.
template <class D>
HWY_INLINE hn::Vec<D> per_fragment(D d, const hn::TFromD<D>* four, int first_lane) {
  alignas(64) static constexpr int32_t kFragmentOf[16] = {0, 0, 0, 0, 1, 1, 1, 1,
                                                          2, 2, 2, 2, 3, 3, 3, 3};
  return hn::TableLookupLanes(hn::LoadDup128(d, four),
                              hn::SetTableIndices(d, kFragmentOf + first_lane));
}

// One level per quad (lv[q]) for a group's 16 fragments, whose (s, t) pairs are at st: the
// index of each footprint's first texel t00, and its weights a, b. Returns the fragments whose
// footprint the kernel filters (bit 4q + k): inside the level, or under Repeat wrapping from
// the last texel column (row) to the first, which sets the fragment's bit in wrapped_s
// (wrapped_t).
HWY_INLINE unsigned group_coords(const Rgba8Level* const (&lv)[kGroup], bool repeat_s,
                                 bool repeat_t, const float* st, int32_t* first, float* a, float* b,
                                 hn::Vec<DF>& a_lanes, hn::Vec<DF>& b_lanes, unsigned& wrapped_s,
                                 unsigned& wrapped_t) {
  const DF d;
  const DI di;
  alignas(16) float wf[kGroup], hf[kGroup];
  alignas(16) int32_t wi[kGroup], hi[kGroup];
  bool pow2 = true, same = true;
  for (int q = 0; q < kGroup; ++q) {
    wi[q] = lv[q]->width;
    hi[q] = lv[q]->height;
    wf[q] = float(wi[q]);
    hf[q] = float(hi[q]);
    pow2 = pow2 && (wi[q] & (wi[q] - 1)) == 0 && (hi[q] & (hi[q] - 1)) == 0;
    same = same && wi[q] == wi[0] && hi[q] == hi[0];
  }
  // The level sizes per lane. When the group's quads share a level (the usual case) they are
  // broadcast from registers: reading the four just-stored values back as one vector would
  // stall on store forwarding.
  const auto sizes_of = [&](auto dd, const auto* four, int lane0) {
    return same ? hn::Set(dd, four[0]) : per_fragment(dd, four, lane0);
  };
  const auto half = hn::Set(d, 0.5f);
  const auto one = hn::Set(di, 1), minus1 = hn::Set(di, -1);
  unsigned inside_bits = 0;
  for (int c = 0; c < kChunks; ++c) {
    const int lane0 = c * kLanes;
    hn::Vec<DF> s, t;
    hn::LoadInterleaved2(d, st + 2 * lane0, s, t);
    const auto uu = hn::Sub(hn::Mul(s, sizes_of(d, wf, lane0)), half);
    const auto vv = hn::Sub(hn::Mul(t, sizes_of(d, hf, lane0)), half);
    const auto w = sizes_of(di, wi, lane0), h = sizes_of(di, hi, lane0);
    auto i0 = floor_to_int(uu), j0 = floor_to_int(vv);
    // The Repeat wrap of the first texel: a mask for power-of-two sides, else lane by lane.
    if ((repeat_s || repeat_t) && pow2) {
      if (repeat_s) i0 = hn::And(i0, hn::Sub(w, one));
      if (repeat_t) j0 = hn::And(j0, hn::Sub(h, one));
    } else if (repeat_s || repeat_t) {
      alignas(64) int32_t li[16], lj[16];
      hn::Store(i0, di, li);
      hn::Store(j0, di, lj);
      for (int k = 0; k < kLanes; ++k) {
        const int q = (lane0 + k) / 4;
        if (repeat_s) li[k] = repeat_index(li[k], wi[q]);
        if (repeat_t) lj[k] = repeat_index(lj[k], hi[q]);
      }
      i0 = hn::Load(di, li);
      j0 = hn::Load(di, lj);
    }
    // i >= 0 as i > -1 (Highway 1.0 has no integer Ge). A wrapped first texel is in
    // [0, n - 1]; the last one's footprint continues at texel 0.
    const auto last_s = hn::Eq(i0, hn::Sub(w, one)), last_t = hn::Eq(j0, hn::Sub(h, one));
    const auto in_s = hn::And(hn::Gt(i0, minus1), hn::Lt(i0, hn::Sub(w, one)));
    const auto in_t = hn::And(hn::Gt(j0, minus1), hn::Lt(j0, hn::Sub(h, one)));
    const auto ok_s = repeat_s ? hn::Or(in_s, last_s) : in_s;
    const auto ok_t = repeat_t ? hn::Or(in_t, last_t) : in_t;
    const auto bits_of = [&](auto m) {
      std::uint8_t bits[8] = {};
      hn::StoreMaskBits(di, m, bits);
      return (unsigned(bits[0]) | unsigned(bits[1]) << 8) << lane0;
    };
    inside_bits |= bits_of(hn::And(ok_s, ok_t));
    if (repeat_s) wrapped_s |= bits_of(last_s);
    if (repeat_t) wrapped_t |= bits_of(last_t);
    // j0 · w + i0 < 2^28 inside the level; outside, the value is not used.
    hn::Store(hn::Add(hn::Mul(j0, w), i0), di, first + lane0);
    a_lanes = hn::Sub(uu, hn::Floor(uu));
    b_lanes = hn::Sub(vv, hn::Floor(vv));
    if constexpr (kChunks > 1) {
      hn::Store(a_lanes, d, a + lane0);
      hn::Store(b_lanes, d, b + lane0);
    }
  }
  return inside_bits;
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

// One quad's bilinear filter in one level, its four footprints starting at texels first[k]
// with weights a4[k], b4[k] (inside the level, or wrapping to column (row) 0 where bit k of
// wrap_s (wrap_t) is set), into r.
HWY_INLINE void filter_quad(const Rgba8Level& level, const int32_t* first, const float* a4,
                            const float* b4, hn::Vec<DF> a_lanes, hn::Vec<DF> b_lanes, int q,
                            unsigned wrap_s, unsigned wrap_t, hn::Vec<DF> (&r)[kChunks]) {
  // Fragment k's footprint as four u32 texels [t00 t10 t01 t11], then a 4×4 transpose into
  // one vector per texel position, each the RGBA bytes of fragments 0–3.
  const D16 d16;
  const hn::Full64<uint8_t> d8x8;
  const hn::Full128<uint32_t> du32;
  const hn::Full128<uint64_t> du64;
  const std::ptrdiff_t row_bytes = std::ptrdiff_t(level.width) * 4;
  hn::Vec<decltype(du32)> x[4];
  for (int k = 0; k < 4; ++k) {
    const u8* row0 = level.texels + std::ptrdiff_t(first[k]) * 4;
    if (((wrap_s | wrap_t) >> k & 1u) == 0) {
      x[k] = hn::BitCast(
          du32, hn::Combine(d16, hn::LoadU(d8x8, row0 + row_bytes), hn::LoadU(d8x8, row0)));
      continue;
    }
    // The footprint wraps: its second column (row) is column (row) 0, texel by texel.
    const std::ptrdiff_t i0 = first[k] % level.width;
    const std::ptrdiff_t ds = (wrap_s >> k & 1u) ? -i0 * 4 : 4;
    const std::ptrdiff_t dt =
        (wrap_t >> k & 1u) ? -std::ptrdiff_t(first[k] / level.width) * row_bytes : row_bytes;
    alignas(16) uint32_t texel[4];
    std::memcpy(&texel[0], row0, 4);
    std::memcpy(&texel[1], row0 + ds, 4);
    std::memcpy(&texel[2], row0 + dt, 4);
    std::memcpy(&texel[3], row0 + dt + ds, 4);
    x[k] = hn::Load(du32, texel);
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
  const auto one = hn::Set(d, 1.f), k255 = hn::Set(d, 1.f / 255.f);
  for (int c = 0; c < kChunks; ++c) {
    hn::Vec<DF> wa, wb;
    if constexpr (kChunks == 1) {
      // The group's weights are in registers (a_lanes: lane 4q + k); quad q's spread over
      // their fragments' channels by one permute each.
      alignas(64) static constexpr int32_t kQuadFragment[kGroup][16] = {
          {0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3},
          {4, 4, 4, 4, 5, 5, 5, 5, 6, 6, 6, 6, 7, 7, 7, 7},
          {8, 8, 8, 8, 9, 9, 9, 9, 10, 10, 10, 10, 11, 11, 11, 11},
          {12, 12, 12, 12, 13, 13, 13, 13, 14, 14, 14, 14, 15, 15, 15, 15}};
      const auto idx = hn::SetTableIndices(d, kQuadFragment[q]);
      wa = hn::TableLookupLanes(a_lanes, idx);
      wb = hn::TableLookupLanes(b_lanes, idx);
    } else {
      wa = per_fragment(d, a4, c * kLanes);
      wb = per_fragment(d, b4, c * kLanes);
    }
    const auto oma = hn::Sub(one, wa), omb = hn::Sub(one, wb);
    // c · (1/255), as Texture2D::fetch expands a unorm8 channel.
    hn::Vec<DF> tx[4];
    for (int p = 0; p < 4; ++p)
      tx[p] = hn::Mul(unorm8_lanes(d, texels[p], bytes[p] + c * kLanes), k255);
    const auto top = hn::Add(hn::Mul(tx[0], oma), hn::Mul(tx[1], wa));
    const auto bottom = hn::Add(hn::Mul(tx[2], oma), hn::Mul(tx[3], wa));
    r[c] = hn::Add(hn::Mul(top, omb), hn::Mul(bottom, wb));
  }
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

std::uint32_t BilinearQuadsRgba8(const QuadLevels* quads, int n, bool repeat_s, bool repeat_t,
                                 const float* st, float* out, int st_stride) {
  const DF d;
  std::uint32_t done = 0;
  for (int g = 0; g < n; g += kGroup) {
    const int m = std::min(kGroup, n - g);
    const QuadLevels* gq = quads + g;
    // The group's lanes without a quad to filter take another quad's levels: computed, unused.
    int stand_in = -1;
    bool two = false;
    for (int q = 0; q < m; ++q)
      if (gq[q].count > 0) {
        if (stand_in < 0) stand_in = q;
        two = two || gq[q].count == 2;
      }
    if (stand_in < 0) continue;
    const Rgba8Level* lv0[kGroup];
    const Rgba8Level* lv1[kGroup];
    for (int q = 0; q < kGroup; ++q) {
      const QuadLevels& l = gq[q < m && gq[q].count > 0 ? q : stand_in];
      lv0[q] = &l.level[0];
      lv1[q] = &l.level[l.count == 2 ? 1 : 0];
    }
    // The group's (s, t) pairs, packed (read in place when they are, and the group is whole).
    const float* gst = st + std::ptrdiff_t(4 * g) * st_stride;
    alignas(64) float padded[8 * kGroup] = {};
    if (st_stride != 2) {
      for (int j = 0; j < 4 * m; ++j) {
        padded[2 * j] = gst[std::ptrdiff_t(j) * st_stride];
        padded[2 * j + 1] = gst[std::ptrdiff_t(j) * st_stride + 1];
      }
      gst = padded;
    } else if (m < kGroup) {
      std::memcpy(padded, gst, sizeof(float) * 8 * std::size_t(m));
      gst = padded;
    }
    alignas(64) int32_t first0[16], first1[16];
    alignas(64) float a0[16], b0[16], a1[16], b1[16];
    unsigned ws0 = 0, wt0 = 0, ws1 = 0, wt1 = 0;
    hn::Vec<DF> av0, bv0, av1 = hn::Zero(d), bv1 = hn::Zero(d);
    const unsigned in0 =
        group_coords(lv0, repeat_s, repeat_t, gst, first0, a0, b0, av0, bv0, ws0, wt0);
    const unsigned in1 =
        two ? group_coords(lv1, repeat_s, repeat_t, gst, first1, a1, b1, av1, bv1, ws1, wt1)
            : 0xffffu;
    for (int q = 0; q < m; ++q) {
      const QuadLevels& l = gq[q];
      if (l.count == 0 || (in0 >> 4 * q & 0xfu) != 0xfu) continue;
      if (l.count == 2 && (in1 >> 4 * q & 0xfu) != 0xfu) continue;
      hn::Vec<DF> r[kChunks];
      filter_quad(l.level[0], first0 + 4 * q, a0 + 4 * q, b0 + 4 * q, av0, bv0, q,
                  ws0 >> 4 * q & 0xfu, wt0 >> 4 * q & 0xfu, r);
      if (l.count == 2) {
        hn::Vec<DF> r1[kChunks];
        filter_quad(l.level[1], first1 + 4 * q, a1 + 4 * q, b1 + 4 * q, av1, bv1, q,
                    ws1 >> 4 * q & 0xfu, wt1 >> 4 * q & 0xfu, r1);
        // a · (1 - frac) + b · frac, as sample_lod blends two levels.
        const auto f = hn::Set(d, l.frac), omf = hn::Set(d, 1.f - l.frac);
        for (int c = 0; c < kChunks; ++c) r[c] = hn::Add(hn::Mul(r[c], omf), hn::Mul(r1[c], f));
      }
      float* o = out + 16 * (g + q);
      for (int c = 0; c < kChunks; ++c) store_fragments(d, r[c], o + c * kLanes);
      done |= 1u << (g + q);
    }
  }
  return done;
}
#endif

}  // namespace vc::pipeline::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::pipeline::detail {
HWY_EXPORT(BilinearQuadsRgba8);

std::uint32_t bilinear_quads_rgba8(const QuadLevels* quads, int n, bool repeat_s, bool repeat_t,
                                   const float* st, float* out, int st_stride) {
  return HWY_DYNAMIC_DISPATCH(BilinearQuadsRgba8)(quads, n, repeat_s, repeat_t, st, out, st_stride);
}
}  // namespace vc::pipeline::detail
#endif
