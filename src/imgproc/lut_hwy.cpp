// Row kernels of the u8 table look-up (lut_kernels.hpp), compiled for every Highway target
// and chosen at run time. With AVX-512 VBMI (Highway's AVX3_DL target) the 256-entry table
// sits in four 64-byte registers: vpermt2b looks 64 bytes up in a 128-byte table by their
// low 7 bits, so two of them (entries 0..127 and 128..255) and a blend on each byte's top
// bit give 64 results per step, which leaves the loop bound by memory instead of by two
// loads and a store per byte. The other targets have no byte permute wider than 16 bytes
// and keep the scalar loop. Highway 1.0.3 compiles AVX3_DL only when asked (below), and has
// no op for vpermt2b, hence the raw intrinsics on that target. Row ends use masked loads and
// stores, which never touch the bytes they leave out.
//
// The u16 look-up (65536 entries, 128 KiB: far too large for registers) is a scalar loop on
// every target, in blocks of 1024 elements; on AVX-512 (AVX3, AVX3_DL) a block whose values
// all lie within 256 of each other (measured first, exactly: its minimum and maximum) looks
// them up in the 64, 128 or 256 entries from its minimum on, held in two, four or eight
// registers, by one, two or four vpermt2w a vector; a wider block whose first vector spans
// less than 64 (smooth data) goes vector by vector, each narrow one from two table loads.
#ifndef HWY_WANT_AVX3_DL
#define HWY_WANT_AVX3_DL
#endif
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lut_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <hwy/cache_control.h>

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

// d[i] = tab[s[i]], i in [0, n): the scalar loop. Four independent look-ups per step keep the
// load ports busy; it runs at about one element per cycle, bound by its loads (a source and
// a table load per element) and, for a table spread over more than the L1 cache, by the
// table's L1 misses. An AVX-512 gather costs about as much per element (Zen 4, measured).
HWY_INLINE void LutU16Scalar(const u16* s, u16* d, Index n, const u16* tab) {
  Index i = 0;
  for (; i + 4 <= n; i += 4) {
    const u16 a = tab[s[i]], b = tab[s[i + 1]], c = tab[s[i + 2]], e = tab[s[i + 3]];
    d[i] = a, d[i + 1] = b, d[i + 2] = c, d[i + 3] = e;
  }
  for (; i < n; ++i) d[i] = tab[s[i]];
}

#if HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX3_DL

// The lanes 0..n-1 of a vector of 32 u16.
HWY_INLINE __mmask32 first_n16(Index n) {
  return n >= 32 ? ~__mmask32(0) : (__mmask32(1) << n) - 1;
}

// The smallest and largest lane of a vector of u16: halved down to eight lanes, then
// phminposuw (of the values, and of their complements for the maximum).
HWY_INLINE void min_max_lanes(__m512i lo, __m512i hi, unsigned* mn, unsigned* mx) {
  __m256i l = _mm256_min_epu16(_mm512_castsi512_si256(lo), _mm512_extracti64x4_epi64(lo, 1));
  __m256i h = _mm256_max_epu16(_mm512_castsi512_si256(hi), _mm512_extracti64x4_epi64(hi, 1));
  const __m128i l8 = _mm_min_epu16(_mm256_castsi256_si128(l), _mm256_extracti128_si256(l, 1));
  const __m128i h8 = _mm_max_epu16(_mm256_castsi256_si128(h), _mm256_extracti128_si256(h, 1));
  *mn = unsigned(_mm_cvtsi128_si32(_mm_minpos_epu16(l8))) & 0xFFFFu;
  *mx = 0xFFFFu -
        (unsigned(_mm_cvtsi128_si32(_mm_minpos_epu16(_mm_xor_si128(h8, _mm_set1_epi16(-1))))) &
         0xFFFFu);
}

// Whether all n elements of s (n >= 1) lie within 256 of each other; then *lo is their
// minimum and *span their maximum minus it. Gives up after the first vector when that one
// alone spans more (the usual case for data that uses the whole range), so the test costs
// little where it fails.
// *first: the first vector's maximum minus its minimum.
HWY_INLINE bool narrow_range(const u16* s, Index n, unsigned* lo, unsigned* span, unsigned* first) {
  __m512i vmin = _mm512_set1_epi16(-1), vmax = _mm512_setzero_si512();
  unsigned mn = 0, mx = 0;
  for (Index i = 0; i < n; i += 32) {
    const __mmask32 m = first_n16(n - i);
    const __m512i v = _mm512_maskz_loadu_epi16(m, s + i);
    vmin = _mm512_mask_min_epu16(vmin, m, vmin, v);
    vmax = _mm512_mask_max_epu16(vmax, m, vmax, v);
    if (i == 0) {
      min_max_lanes(vmin, vmax, &mn, &mx);
      *first = mx - mn;
      if (mx - mn > 255) return false;
    }
  }
  min_max_lanes(vmin, vmax, &mn, &mx);
  *lo = mn;
  *span = mx - mn;
  return mx - mn <= 255;
}

// The entries of idx (each below 64 · kPairs) in q[0 .. 2 · kPairs - 1], 32 entries a
// register: vpermt2w picks from a pair of registers (64 entries) by the low six bits; bit 6
// chooses between two pairs, bit 7 between two of those.
template <int kPairs>
HWY_INLINE __m512i lookup16(const __m512i* q, __m512i idx) {
  const __m512i a = _mm512_permutex2var_epi16(q[0], idx, q[1]);
  if constexpr (kPairs == 1) {
    return a;
  } else {
    const __mmask32 bit6 = _mm512_test_epi16_mask(idx, _mm512_set1_epi16(64));
    const __m512i ab = _mm512_mask_blend_epi16(bit6, a, _mm512_permutex2var_epi16(q[2], idx, q[3]));
    if constexpr (kPairs == 2) {
      return ab;
    } else {
      const __m512i c = _mm512_permutex2var_epi16(q[4], idx, q[5]);
      const __m512i e = _mm512_permutex2var_epi16(q[6], idx, q[7]);
      const __mmask32 bit7 = _mm512_test_epi16_mask(idx, _mm512_set1_epi16(128));
      return _mm512_mask_blend_epi16(bit7, ab, _mm512_mask_blend_epi16(bit6, c, e));
    }
  }
}

// d[i] = tab[s[i]] for a block whose values all lie in [lo, lo + 64 · kPairs): the
// 64 · kPairs entries from `base` on (within the table; they cover that range ∩ 0..65535)
// held in registers. Each vector is loaded before it is stored (s may be d).
template <int kPairs>
HWY_INLINE void LutU16Registers(const u16* s, u16* d, Index n, const u16* tab, unsigned lo) {
  constexpr unsigned kEntries = 64 * kPairs;
  const unsigned base = std::min(lo, 65536u - kEntries);
  __m512i q[2 * kPairs];
  for (int k = 0; k < 2 * kPairs; ++k) q[k] = _mm512_loadu_si512(tab + base + 32 * k);
  const __m512i vbase = _mm512_set1_epi16(short(base));
  Index i = 0;
  for (; i + 32 <= n; i += 32)
    _mm512_storeu_si512(d + i,
                        lookup16<kPairs>(q, _mm512_sub_epi16(_mm512_loadu_si512(s + i), vbase)));
  if (i < n) {
    const __mmask32 m = first_n16(n - i);
    const __m512i idx = _mm512_sub_epi16(_mm512_maskz_loadu_epi16(m, s + i), vbase);
    _mm512_mask_storeu_epi16(d + i, m, lookup16<kPairs>(q, idx));
  }
}

// d[i] = tab[s[i]] vector by vector, for a block too wide as a whole whose first vector is
// narrow (smooth data: a ramp across the block, little noise): a vector whose 32 values lie
// within 64 of each other is looked up in the 64 entries from its minimum on, two table
// loads instead of 32; any other vector by the scalar loop.
HWY_INLINE void LutU16Vectors(const u16* s, u16* d, Index n, const u16* tab) {
  for (Index i = 0; i < n; i += 32) {
    const __mmask32 m = first_n16(n - i);
    const __m512i v = _mm512_maskz_loadu_epi16(m, s + i);
    unsigned mn = 0, mx = 0;
    min_max_lanes(_mm512_mask_mov_epi16(_mm512_set1_epi16(-1), m, v), v, &mn, &mx);
    if (mx - mn >= 64) {
      LutU16Scalar(s + i, d + i, std::min<Index>(32, n - i), tab);
      continue;
    }
    const unsigned base = std::min(mn, 65536u - 64u);
    const __m512i idx = _mm512_sub_epi16(v, _mm512_set1_epi16(short(base)));
    const __m512i r = _mm512_permutex2var_epi16(_mm512_loadu_si512(tab + base), idx,
                                                _mm512_loadu_si512(tab + base + 32));
    _mm512_mask_storeu_epi16(d + i, m, r);
  }
}

// One block: the register look-up with as few registers as its values' spread allows; else,
// when its first vector is narrow, vector by vector; else the scalar loop.
HWY_INLINE void LutU16Block(const u16* s, u16* d, Index n, const u16* tab) {
  unsigned lo = 0, span = 0, first = 0;
  if (!narrow_range(s, n, &lo, &span, &first))
    return first < 64 ? LutU16Vectors(s, d, n, tab) : LutU16Scalar(s, d, n, tab);
  if (span < 64) return LutU16Registers<1>(s, d, n, tab, lo);
  if (span < 128) return LutU16Registers<2>(s, d, n, tab, lo);
  LutU16Registers<4>(s, d, n, tab, lo);
}

#else

HWY_INLINE void LutU16Block(const u16* s, u16* d, Index n, const u16* tab) {
  LutU16Scalar(s, d, n, tab);
}

#endif

// Blocks of 1024 elements. prefetch (destinations of 16 MiB or more): the source 4 KiB ahead
// is requested once per line, so that its misses do not queue behind the table loads
// (4096² u16 on one core: 2.2–2.35 → 2.6–2.85 elements/ns, noisy host); in the cache the
// extra instructions only cost.
void LutU16(const u16* s, u16* d, Index n, const u16* tab, bool prefetch) {
  constexpr Index kBlock = 1024, kAhead = 2048, kLine = 64 / Index(sizeof(u16));
  for (Index i = 0; i < n; i += kBlock) {
    const Index end = std::min(n, i + kBlock);
    if (prefetch)
      for (Index p = i + kAhead; p < std::min(n, end + kAhead); p += kLine) hwy::Prefetch(s + p);
    LutU16Block(s + i, d + i, end - i, tab);
  }
}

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
HWY_EXPORT(LutU16);
HWY_EXPORT(LutIsVector);

void lut_u8_row(const u8* s, u8* d, Index n, const u8* table, bool stream) {
  HWY_DYNAMIC_DISPATCH(LutU8)(s, d, n, table, stream);
}
void lut_u8_channels_row(const u8* s, u8* d, Index n, const u8* tables, int ch) {
  HWY_DYNAMIC_DISPATCH(LutU8Channels)(s, d, n, tables, ch);
}
void lut_u16_row(const u16* s, u16* d, Index n, const u16* table, bool prefetch) {
  HWY_DYNAMIC_DISPATCH(LutU16)(s, d, n, table, prefetch);
}
bool lut_u8_is_vector() {
  return HWY_DYNAMIC_DISPATCH(LutIsVector)();
}
}  // namespace vc::imgproc::detail
#endif
