// Vector median: straight-line selection networks for 3×3 and 5×5 (median_networks_inl.hpp),
// forgetful selection otherwise.
// Vector median by forgetful selection (Paeth, Graphics Gems, 1990): keep n/2 + 2 candidates,
// repeatedly drop the smallest and largest (neither can be the median) and take in the next
// value; min/max on vectors, so every lane is an independent pixel. Exact: only min and max.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "median_hwy.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>
#include <cstdint>

#include "median_kernels.hpp"

HWY_BEFORE_NAMESPACE();
namespace vc::imgproc::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Moves the minimum of v[0..k) to v[0] and the maximum to v[k-1] (other values permuted).
template <class V>
HWY_INLINE void min_max_to_ends(V* v, int k) {
  for (int i = 1; i < k; ++i) {
    const V a = v[0], b = v[i];
    v[0] = hn::Min(a, b);
    v[i] = hn::Max(a, b);
  }
  for (int i = 1; i < k - 1; ++i) {
    const V a = v[i], b = v[k - 1];
    v[i] = hn::Min(a, b);
    v[k - 1] = hn::Max(a, b);
  }
}

// Median of the n = k·k values (odd n) in vals (destroyed).
template <class V>
HWY_INLINE V forgetful_median(V* vals, int n) {
  int m = n / 2 + 2;
  V* w = vals;  // working set w[0..m)
  int next = m;
  while (true) {
    min_max_to_ends(w, m);
    // Drop min (w[0]) and max (w[m-1]): shift the window start by one, shrink by two.
    ++w;
    m -= 2;
    if (next < n) {
      w[m] = vals[next++];  // w[m] is the slot just past the working set
      ++m;
    }
    if (m == 1) return w[0];
  }
}

#include "median_networks_inl.hpp"

// One vector of outputs at `at` for a compile-time window size: the loads unroll into
// separate registers (no array in memory) and feed the straight-line network.
template <int K, class D, class T>
HWY_INLINE void median_vector(D d, const T* const* rows, T* HWY_RESTRICT out, Index at,
                              Index step) {
  hn::Vec<D> v[K * K];
  for (int j = 0; j < K; ++j)
    for (int t = 0; t < K; ++t) v[j * K + t] = hn::LoadU(d, rows[j] + at + t * step);
  if constexpr (K == 3)
    hn::StoreU(median9_network(v), d, out + at);
  else
    hn::StoreU(median25_network(v), d, out + at);
}

template <int K, class T>
void MedianRowK(const T* const* rows, T* HWY_RESTRICT out, Index n, Index step) {
  const hn::ScalableTag<T> d;
  const Index L = Index(hn::Lanes(d));
  Index i = 0;
  for (; i + L <= n; i += L) median_vector<K>(d, rows, out, i, step);
  // The tail as one more vector ending at n (overlapping outputs get the same values again).
  if (i < n && n >= L) {
    median_vector<K>(d, rows, out, n - L, step);
    i = n;
  }
  constexpr int cnt = K * K;
  for (; i < n; ++i) {
    T vals[cnt];
    int c = 0;
    for (int j = 0; j < K; ++j)
      for (int t = 0; t < K; ++t) vals[c++] = rows[j][i + t * step];
    std::nth_element(vals, vals + cnt / 2, vals + cnt);
    out[i] = vals[cnt / 2];
  }
}

// 3×3 for two output rows at once (rows[0..4) are the padded source rows y - 1 .. y + 2;
// out0 is row y, out1 row y + 1). The network above first sorts each row's horizontal
// triple into low, mid, high, then takes the median of (largest low, median of mids,
// smallest high) over its three rows (Devillard's opt_med9 pruning of Paeth's network);
// the two output rows share the sorts of their two common source rows and the max/min of
// those rows' lows/highs. Integer lanes only: min/max there are exact and associative.
// stream: whole vectors go out by streaming stores (the caller fences, hwy::FlushStream).
template <class T>
void Median3Rows2(const T* const* rows, T* HWY_RESTRICT out0, T* HWY_RESTRICT out1, Index n,
                  Index step, bool stream) {
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const Index L = Index(hn::Lanes(d));
  if (n < L) {
    MedianRowK<3>(rows, out0, n, step);
    MedianRowK<3>(rows + 1, out1, n, step);
    return;
  }
  const auto med3 = [](V a, V b, V c) { return hn::Max(hn::Min(a, b), hn::Min(hn::Max(a, b), c)); };
  const auto two = [&](Index at, bool st) {
    V lo[4], mi[4], hi[4];
    for (int j = 0; j < 4; ++j) {
      const V a = hn::LoadU(d, rows[j] + at), b = hn::LoadU(d, rows[j] + at + step),
              c = hn::LoadU(d, rows[j] + at + 2 * step);
      const V bc_lo = hn::Min(b, c), bc_hi = hn::Max(b, c);
      const V a_hi = hn::Max(a, bc_lo);
      lo[j] = hn::Min(a, bc_lo);
      mi[j] = hn::Min(a_hi, bc_hi);
      hi[j] = hn::Max(a_hi, bc_hi);
    }
    const V lo12 = hn::Max(lo[1], lo[2]), hi12 = hn::Min(hi[1], hi[2]);
    const V r0 = med3(hn::Max(lo[0], lo12), med3(mi[0], mi[1], mi[2]), hn::Min(hi[0], hi12));
    const V r1 = med3(hn::Max(lo12, lo[3]), med3(mi[1], mi[2], mi[3]), hn::Min(hi12, hi[3]));
    if (st) {
      hn::Stream(r0, d, out0 + at);
      hn::Stream(r1, d, out1 + at);
    } else {
      hn::StoreU(r0, d, out0 + at);
      hn::StoreU(r1, d, out1 + at);
    }
  };
  Index i = 0;
  if (stream) {
    // Streaming stores need aligned addresses: one ordinary vector covers the elements
    // before the first aligned one; rows that do not align together are stored ordinarily.
    const auto a0 = reinterpret_cast<std::uintptr_t>(out0);
    const auto a1 = reinterpret_cast<std::uintptr_t>(out1);
    const std::uintptr_t bytes = std::uintptr_t(L) * sizeof(T);
    if (a0 % sizeof(T) == 0 && (a1 - a0) % bytes == 0) {
      const Index head = Index((bytes - a0 % bytes) % bytes / sizeof(T));
      if (head > 0) two(0, false);
      for (i = head; i + L <= n; i += L) two(i, true);
    }
  }
  for (; i + L <= n; i += L) two(i, false);
  // The tail as one more vector ending at n (overlapping outputs get the same values again).
  if (i < n) two(n - L, false);
}

// Other odd sizes up to 5 (none today): forgetful selection.
template <class T>
void MedianRow(const T* const* rows, T* HWY_RESTRICT out, Index n, Index step, int k) {
  if (k == 3) return MedianRowK<3>(rows, out, n, step);
  if (k == 5) return MedianRowK<5>(rows, out, n, step);
  const hn::ScalableTag<T> d;
  using V = hn::Vec<decltype(d)>;
  const Index L = Index(hn::Lanes(d));
  const int cnt = k * k;
  Index i = 0;
  for (; i + L <= n; i += L) {
    V vals[25];
    int c = 0;
    for (int j = 0; j < k; ++j)
      for (int t = 0; t < k; ++t) vals[c++] = hn::LoadU(d, rows[j] + i + t * step);
    hn::StoreU(forgetful_median(vals, cnt), d, out + i);
  }
  for (; i < n; ++i) {
    T vals[25];
    int c = 0;
    for (int j = 0; j < k; ++j)
      for (int t = 0; t < k; ++t) vals[c++] = rows[j][i + t * step];
    std::nth_element(vals, vals + cnt / 2, vals + cnt);
    out[i] = vals[cnt / 2];
  }
}

void MedianU8(const u8* const* r, u8* o, Index n, Index s, int k) {
  MedianRow(r, o, n, s, k);
}
void MedianU16(const u16* const* r, u16* o, Index n, Index s, int k) {
  MedianRow(r, o, n, s, k);
}
void MedianS16(const s16* const* r, s16* o, Index n, Index s, int k) {
  MedianRow(r, o, n, s, k);
}
void MedianF32(const f32* const* r, f32* o, Index n, Index s, int k) {
  MedianRow(r, o, n, s, k);
}

void Median3Rows2U8(const u8* const* r, u8* o0, u8* o1, Index n, Index s, bool st) {
  Median3Rows2(r, o0, o1, n, s, st);
}
void Median3Rows2U16(const u16* const* r, u16* o0, u16* o1, Index n, Index s, bool st) {
  Median3Rows2(r, o0, o1, n, s, st);
}
void Median3Rows2S16(const s16* const* r, s16* o0, s16* o1, Index n, Index s, bool st) {
  Median3Rows2(r, o0, o1, n, s, st);
}

}  // namespace vc::imgproc::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace vc::imgproc::detail {
HWY_EXPORT(MedianU8);
HWY_EXPORT(MedianU16);
HWY_EXPORT(MedianS16);
HWY_EXPORT(MedianF32);
void median_row_simd(const u8* const* r, u8* o, Index n, Index s, int k) {
  HWY_DYNAMIC_DISPATCH(MedianU8)(r, o, n, s, k);
}
void median_row_simd(const u16* const* r, u16* o, Index n, Index s, int k) {
  HWY_DYNAMIC_DISPATCH(MedianU16)(r, o, n, s, k);
}
void median_row_simd(const s16* const* r, s16* o, Index n, Index s, int k) {
  HWY_DYNAMIC_DISPATCH(MedianS16)(r, o, n, s, k);
}
void median_row_simd(const f32* const* r, f32* o, Index n, Index s, int k) {
  HWY_DYNAMIC_DISPATCH(MedianF32)(r, o, n, s, k);
}
HWY_EXPORT(Median3Rows2U8);
HWY_EXPORT(Median3Rows2U16);
HWY_EXPORT(Median3Rows2S16);
void median3_rows2_simd(const u8* const* r, u8* o0, u8* o1, Index n, Index s, bool st) {
  HWY_DYNAMIC_DISPATCH(Median3Rows2U8)(r, o0, o1, n, s, st);
}
void median3_rows2_simd(const u16* const* r, u16* o0, u16* o1, Index n, Index s, bool st) {
  HWY_DYNAMIC_DISPATCH(Median3Rows2U16)(r, o0, o1, n, s, st);
}
void median3_rows2_simd(const s16* const* r, s16* o0, s16* o1, Index n, Index s, bool st) {
  HWY_DYNAMIC_DISPATCH(Median3Rows2S16)(r, o0, o1, n, s, st);
}
}  // namespace vc::imgproc::detail
#endif
