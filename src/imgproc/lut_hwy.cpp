// Row kernels of the u8 table look-up (lut_kernels.hpp), compiled for every Highway target
// and chosen at run time. With AVX-512 VBMI (Highway's AVX3_DL target) the 256-entry table
// sits in four 64-byte registers: vpermt2b looks 64 bytes up in a 128-byte table by their
// low 7 bits, so two of them (entries 0..127 and 128..255) and a blend on each byte's top
// bit give 64 results per step, which leaves the loop bound by memory instead of by two
// loads and a store per byte. The other targets have no byte permute wider than 16 bytes
// and keep the scalar loop. Highway 1.0.3 compiles AVX3_DL only when asked (below), and has
// no op for vpermt2b, hence the raw intrinsics on that target. Row ends use masked loads and
// stores, which never touch the bytes they leave out.
#ifndef HWY_WANT_AVX3_DL
#define HWY_WANT_AVX3_DL
#endif
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lut_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>
#include <cstdint>

#include "lut_kernels.hpp"

HWY_BEFORE_NAMESPACE();
namespace vc::imgproc::detail::HWY_NAMESPACE {

#if HWY_TARGET == HWY_AVX3_DL

struct Table256 {
  __m512i q[4];  // entries 0..63, 64..127, 128..191, 192..255
};

HWY_INLINE Table256 load_table(const u8* t) {
  Table256 r;
  for (int k = 0; k < 4; ++k) r.q[k] = _mm512_loadu_si512(t + 64 * k);
  return r;
}

HWY_INLINE __m512i lookup(const Table256& t, __m512i v) {
  const __m512i lo = _mm512_permutex2var_epi8(t.q[0], v, t.q[1]);
  const __m512i hi = _mm512_permutex2var_epi8(t.q[2], v, t.q[3]);
  return _mm512_mask_blend_epi8(_mm512_movepi8_mask(v), lo, hi);
}

// The lanes 0..n-1 of a 64-byte vector.
HWY_INLINE __mmask64 first_n(Index n) {
  return n >= 64 ? ~__mmask64(0) : (__mmask64(1) << n) - 1;
}

void LutU8(const u8* s, u8* d, Index n, const u8* table, bool stream) {
  const Table256 t = load_table(table);
  Index i = 0;
  if (stream) {
    // A masked head up to the first 64-byte aligned destination byte, then streaming
    // stores (they need the alignment).
    i = std::min<Index>(n, Index((64 - reinterpret_cast<std::uintptr_t>(d) % 64) % 64));
    if (i > 0) {
      const __mmask64 m = first_n(i);
      _mm512_mask_storeu_epi8(d, m, lookup(t, _mm512_maskz_loadu_epi8(m, s)));
    }
    for (; i + 128 <= n; i += 128) {
      const __m512i a = _mm512_loadu_si512(s + i), b = _mm512_loadu_si512(s + i + 64);
      _mm512_stream_si512(reinterpret_cast<__m512i*>(d + i), lookup(t, a));
      _mm512_stream_si512(reinterpret_cast<__m512i*>(d + i + 64), lookup(t, b));
    }
  }
  // Two vectors per step, both loaded before either is stored (s may be d).
  for (; i + 128 <= n; i += 128) {
    const __m512i a = _mm512_loadu_si512(s + i), b = _mm512_loadu_si512(s + i + 64);
    _mm512_storeu_si512(d + i, lookup(t, a));
    _mm512_storeu_si512(d + i + 64, lookup(t, b));
  }
  for (; i < n; i += 64) {
    const __mmask64 m = first_n(n - i);
    _mm512_mask_storeu_epi8(d + i, m, lookup(t, _mm512_maskz_loadu_epi8(m, s + i)));
  }
}

// Every channel's table looks the whole vector up; a mask per channel keeps its lanes. Lane
// j of the vector at element 64k holds channel (64k + j) mod ch: with ch = 2 or 4 that is
// j mod ch in every vector, with ch = 3 the pattern moves on by one per vector (64 = 1 mod
// 3) and repeats every three vectors.
template <int kCh>
void LutChannels(const u8* s, u8* d, Index n, const u8* tables) {
  constexpr int kPhases = 64 % kCh == 0 ? 1 : kCh;
  Table256 t[kCh];
  for (int c = 0; c < kCh; ++c) t[c] = load_table(tables + 256 * c);
  __mmask64 keep[kPhases][kCh] = {};
  for (int p = 0; p < kPhases; ++p)
    for (int j = 0; j < 64; ++j) keep[p][(p + j) % kCh] |= __mmask64(1) << j;
  int p = 0;
  for (Index i = 0; i < n; i += 64) {
    const __mmask64 m = first_n(n - i);
    const __m512i v = _mm512_maskz_loadu_epi8(m, s + i);
    __m512i r = lookup(t[0], v);
    for (int c = 1; c < kCh; ++c) r = _mm512_mask_blend_epi8(keep[p][c], r, lookup(t[c], v));
    _mm512_mask_storeu_epi8(d + i, m, r);
    p = p + 1 == kPhases ? 0 : p + 1;
  }
}

#else  // no byte permute across a whole table: the scalar loop

void LutU8(const u8* s, u8* d, Index n, const u8* table, bool /*stream*/) {
  Index i = 0;
  // Four independent loads per step keep the load ports busy.
  for (; i + 4 <= n; i += 4) {
    const u8 a = table[s[i]], b = table[s[i + 1]], c = table[s[i + 2]], e = table[s[i + 3]];
    d[i] = a, d[i + 1] = b, d[i + 2] = c, d[i + 3] = e;
  }
  for (; i < n; ++i) d[i] = table[s[i]];
}

template <int kCh>
void LutChannels(const u8* s, u8* d, Index n, const u8* tables) {
  Index i = 0;
  for (; i + kCh <= n; i += kCh)
    for (int c = 0; c < kCh; ++c) d[i + c] = tables[256 * c + s[i + c]];
  for (int c = 0; i < n; ++i, ++c) d[i] = tables[256 * c + s[i]];
}

#endif

void LutU8Channels(const u8* s, u8* d, Index n, const u8* tables, int ch) {
  switch (ch) {
    case 2:
      return LutChannels<2>(s, d, n, tables);
    case 3:
      return LutChannels<3>(s, d, n, tables);
    default:
      return LutChannels<4>(s, d, n, tables);
  }
}

bool LutIsVector() {
  return HWY_TARGET == HWY_AVX3_DL;
}

}  // namespace vc::imgproc::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::imgproc::detail {
HWY_EXPORT(LutU8);
HWY_EXPORT(LutU8Channels);
HWY_EXPORT(LutIsVector);

void lut_u8_row(const u8* s, u8* d, Index n, const u8* table, bool stream) {
  HWY_DYNAMIC_DISPATCH(LutU8)(s, d, n, table, stream);
}
void lut_u8_channels_row(const u8* s, u8* d, Index n, const u8* tables, int ch) {
  HWY_DYNAMIC_DISPATCH(LutU8Channels)(s, d, n, tables, ch);
}
bool lut_u8_is_vector() {
  return HWY_DYNAMIC_DISPATCH(LutIsVector)();
}
}  // namespace vc::imgproc::detail
#endif
