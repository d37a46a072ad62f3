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
}  // namespace vc::imgproc::detail
#endif
