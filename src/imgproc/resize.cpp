// Resize (resize.hpp): per-column and per-row source indices and weights computed once,
// then a horizontal pass per source row and a vertical pass per destination row.
#include "vc/imgproc/resize.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <vector>

#include "checks.hpp"
#include "resize_kernels.hpp"
#include "vc/core/parallel.hpp"
#include "vc/core/saturate.hpp"

namespace vc::imgproc {
namespace {

constexpr int kCoefScale = 1 << kResizeCoefBits;

// Source index of each tap's first sample and the tap weights, along one axis.
struct Axis {
  int taps = 2;
  std::vector<Index> start;  // first tap's source index (may be < 0 or beyond the edge)
  std::vector<float> wf;     // taps weights per output index
  std::vector<int> wi;       // the same in 11-bit fixed point
};

// clamp_edges: OpenCV pins the position to the edge pixel (weight 0 on the neighbour) for
// the linear and area kernels along x; along y it leaves the fraction and clamps row indices.
Axis make_axis(Index src_n, Index dst_n, Interpolation interp, bool clamp_edges) {
  Axis a;
  a.taps = kernel_taps(interp == Interpolation::Area ? Interpolation::Linear : interp);
  const int k = a.taps, half = k / 2;
  const double scale = 1.0 / (double(dst_n) / double(src_n));
  const double inv_scale = double(dst_n) / double(src_n);
  a.start.resize(std::size_t(dst_n));
  a.wf.resize(std::size_t(dst_n) * k);
  a.wi.resize(a.wf.size());
  const bool pin = interp == Interpolation::Linear || interp == Interpolation::Area;
  for (Index d = 0; d < dst_n; ++d) {
    Index s;
    float f;
    if (interp == Interpolation::Area) {
      s = Index(std::floor(double(d) * scale));
      f = float(double(d + 1) - double(s + 1) * inv_scale);
      f = f <= 0 ? 0.f : f - std::floor(f);
    } else {
      f = float((double(d) + 0.5) * scale - 0.5);
      s = Index(std::floor(f));
      f -= float(s);
    }
    if (clamp_edges && pin) {
      if (s < 0) f = 0, s = 0;
      if (s >= src_n - 1) f = 0, s = src_n - 1;
    }
    float* w = &a.wf[std::size_t(d) * k];
    if (interp == Interpolation::Cubic)
      cubic_weights(f, w);
    else if (interp == Interpolation::Lanczos4)
      lanczos4_weights(f, w);
    else
      linear_weights(f, w);
    for (int t = 0; t < k; ++t) a.wi[std::size_t(d) * k + t] = saturate<s16>(w[t] * kCoefScale);
    a.start[std::size_t(d)] = s - (half - 1);
  }
  return a;
}

// Horizontal pass of one source row into `out` (dst_w × ch values of W): out = sum over
// taps t, in order, of s[x0 + t] × w[t], the source index clamped to the row.
template <class T, class W>
void horizontal(const T* s, Index sw, int ch, const Axis& ax, Index dw, W* out) {
  const int k = ax.taps;
  for (Index d = 0; d < dw; ++d) {
    const Index x0 = ax.start[std::size_t(d)];
    const bool inside = x0 >= 0 && x0 + k <= sw;
    for (int c = 0; c < ch; ++c) {
      W sum = 0;
      for (int t = 0; t < k; ++t) {
        const Index x = inside ? x0 + t : std::clamp<Index>(x0 + t, 0, sw - 1);
        if constexpr (std::is_same_v<W, int>)
          sum += int(s[x * ch + c]) * ax.wi[std::size_t(d) * k + t];
        else
          sum += float(s[x * ch + c]) * ax.wf[std::size_t(d) * k + t];
      }
      out[d * ch + c] = sum;
    }
  }
}

// The same sums with the tap count and channel count known at compile time, so the tap
// loop unrolls and the in-row case needs no clamping. Same order of additions.
template <class T, class W, int K, int CH>
void horizontal_fixed(const T* s, Index sw, const Axis& ax, Index d_begin, Index d_end, W* out) {
  const Index* start = ax.start.data();
  const W* wts;
  if constexpr (std::is_same_v<W, int>)
    wts = ax.wi.data();
  else
    wts = ax.wf.data();
  for (Index d = d_begin; d < d_end; ++d) {
    const Index x0 = start[d];
    const W* w = wts + d * K;
    W* o = out + d * CH;
    if (x0 >= 0 && x0 + K <= sw) {
      const T* p = s + x0 * CH;
      for (int c = 0; c < CH; ++c) {
        W sum = 0;
        for (int t = 0; t < K; ++t) sum += W(p[t * CH + c]) * w[t];
        o[c] = sum;
      }
    } else {
      for (int c = 0; c < CH; ++c) {
        W sum = 0;
        for (int t = 0; t < K; ++t)
          sum += W(s[std::clamp<Index>(x0 + t, 0, sw - 1) * CH + c]) * w[t];
        o[c] = sum;
      }
    }
  }
}

template <class T, class W, int K>
void horizontal_k(const T* s, Index sw, int ch, const Axis& ax, Index dw, W* out) {
  switch (ch) {
    case 1:
      return horizontal_fixed<T, W, K, 1>(s, sw, ax, 0, dw, out);
    case 2:
      return horizontal_fixed<T, W, K, 2>(s, sw, ax, 0, dw, out);
    case 3:
      return horizontal_fixed<T, W, K, 3>(s, sw, ax, 0, dw, out);
    default:
      return horizontal_fixed<T, W, K, 4>(s, sw, ax, 0, dw, out);
  }
}

template <class T, class W>
void horizontal_fast(const T* s, Index sw, int ch, const Axis& ax, Index dw, W* out) {
  switch (ax.taps) {
    case 2:
      return horizontal_k<T, W, 2>(s, sw, ch, ax, dw, out);
    case 4:
      return horizontal_k<T, W, 4>(s, sw, ch, ax, dw, out);
    case 8:
      return horizontal_k<T, W, 8>(s, sw, ch, ax, dw, out);
    default:
      return horizontal<T, W>(s, sw, ch, ax, dw, out);
  }
}

// For the SIMD u8 horizontal pass (2 or 4 taps): per output element j = d·ch + c its first
// source byte off[j] = start[d]·ch + c, its weights planar (w[t·n + j]), and the elements
// [lo, hi) whose gathers (resize_kernels.hpp) stay inside the source row.
struct Elements {
  std::vector<int32_t> off, w;
  Index lo = 0, hi = 0;
  // The shuffle blocks of [lo, hi) (resize_kernels.hpp's HorizontalPlan).
  Index blocks = 0;
  std::vector<int32_t> base;
  std::vector<u8> masks, ok;
  std::vector<int16_t> wpairs;
};

// Cuts [lo, hi) into blocks of 16 / taps elements whose tap bytes lie within 16 bytes of
// the block's lowest source byte (true of every block when enlarging), and writes each
// block's shuffle masks and paired weights.
void plan_blocks(Elements& e, Index src_n, int ch, int k) {
  const Index L = 16 / k, row = src_n * ch;
  const Index n = Index(e.off.size());
  e.blocks = (e.hi - e.lo) / L;
  e.base.assign(std::size_t(e.blocks), 0);
  e.ok.assign(std::size_t(e.blocks), 0);
  e.masks.assign(std::size_t(e.blocks) * 32, 0x80);
  e.wpairs.assign(std::size_t(e.blocks) * 16, 0);
  for (Index b = 0; b < e.blocks; ++b) {
    const Index j0 = e.lo + b * L;
    int32_t base = e.off[std::size_t(j0)];
    for (Index i = 1; i < L; ++i) base = std::min(base, e.off[std::size_t(j0 + i)]);
    bool ok = base + 16 <= row;
    for (int h = 0; h < 2; ++h)
      for (int m = 0; m < 8; ++m) {
        // Lane m of half h: element i's tap t (2 taps: elements 4h.., 4 taps: taps 2h..).
        const Index i = k == 2 ? 4 * h + m / 2 : m / 2;
        const int t = k == 2 ? m % 2 : 2 * h + m % 2;
        const Index j = j0 + i;
        const Index idx = e.off[std::size_t(j)] + t * ch - base;
        ok = ok && idx < 16;
        e.masks[std::size_t(32 * b + 16 * h + 2 * m)] = u8(std::min<Index>(idx, 15));
        e.wpairs[std::size_t(16 * b + 8 * h + m)] = int16_t(e.w[std::size_t(t * n + j)]);
      }
    e.base[std::size_t(b)] = base;
    e.ok[std::size_t(b)] = ok;
  }
}

Elements make_elements(const Axis& a, Index src_n, int ch) {
  Elements e;
  const int k = a.taps;
  const Index n = Index(a.start.size()) * ch;
  const Index span = 4 * (((k - 1) * ch) / 4 + 1), row = src_n * ch;
  e.off.resize(std::size_t(n));
  e.w.resize(std::size_t(n) * k);
  // Whole pixels (all their channels) so that the run is one interval.
  const Index dn = Index(a.start.size());
  auto fits = [&](Index d) {
    const Index x0 = a.start[std::size_t(d)];
    return x0 >= 0 && x0 * ch + (ch - 1) + span <= row;
  };
  Index lo = 0, hi = dn;
  while (lo < hi && !fits(lo)) ++lo;
  while (hi > lo && !fits(hi - 1)) --hi;
  for (Index d = lo; d < hi; ++d)
    if (!fits(d)) hi = lo;  // not one run: leave it all to the scalar pass
  lo *= ch, hi *= ch;
  e.lo = lo, e.hi = hi;
  for (Index j = 0; j < n; ++j) {
    const std::size_t d = std::size_t(j / ch);
    e.off[std::size_t(j)] = int32_t(std::clamp<Index>(a.start[d], 0, src_n) * ch + j % ch);
    for (int t = 0; t < k; ++t) e.w[std::size_t(t * n + j)] = a.wi[d * k + t];
  }
  plan_blocks(e, src_n, ch, k);
  return e;
}

// The u8 horizontal pass by its definition over output elements [j0, j1): the sum over taps
// of source × 11-bit weight, source indices clamped to the row. W = int16_t keeps sum >> 4,
// all that the 2-tap vertical pass uses of it.
template <class W>
void horizontal_u8_elements(const u8* s, Index sw, int ch, const Axis& ax, Index j0, Index j1,
                            W* out) {
  const int k = ax.taps;
  for (Index j = j0; j < j1; ++j) {
    const Index d = j / ch, c = j % ch, x0 = ax.start[std::size_t(d)];
    int sum = 0;
    for (int t = 0; t < k; ++t)
      sum += int(s[std::clamp<Index>(x0 + t, 0, sw - 1) * ch + c]) * ax.wi[std::size_t(d * k + t)];
    out[j] = std::is_same_v<W, int16_t> ? W(sum >> 4) : W(sum);
  }
}

// One source row's horizontal pass: the reference, or the fast paths (SIMD gathers inside
// the row for u8 with 2 or 4 taps, the unrolled scalar passes otherwise).
template <class T, class W>
void horizontal_row(const T* s, Index sw, int ch, const Axis& ax, const Elements* el, Index dw,
                    W* out, bool simd) {
  if constexpr (std::is_same_v<T, u8>) {
    const Index n = dw * ch;
    if (!simd) return horizontal_u8_elements<W>(s, sw, ch, ax, 0, n, out);
    if (el) {
      const int32_t* w[4] = {};
      for (int t = 0; t < ax.taps; ++t) w[t] = el->w.data() + std::size_t(t) * n;
      detail::HorizontalPlan plan;
      plan.off = el->off.data(), plan.w = w, plan.lo = el->lo, plan.hi = el->hi;
      plan.blocks = el->blocks, plan.base = el->base.data(), plan.masks = el->masks.data();
      plan.wpairs = el->wpairs.data(), plan.ok = el->ok.data();
      horizontal_u8_elements<W>(s, sw, ch, ax, 0, el->lo, out);
      if constexpr (std::is_same_v<W, int16_t>)
        detail::horizontal_u8_row(s, plan, ax.taps, ch, nullptr, out);
      else
        detail::horizontal_u8_row(s, plan, ax.taps, ch, out, nullptr);
      horizontal_u8_elements<W>(s, sw, ch, ax, el->hi, n, out);
      return;
    }
    if constexpr (std::is_same_v<W, int>)
      horizontal_fast<T, W>(s, sw, ch, ax, dw, out);
    else
      horizontal_u8_elements<W>(s, sw, ch, ax, 0, n, out);
  } else {
    if (simd)
      horizontal_fast<T, W>(s, sw, ch, ax, dw, out);
    else
      horizontal<T, W>(s, sw, ch, ax, dw, out);
  }
}

// The 2-tap u8 vertical pass (linear, and area when enlarging) from the int16 sums >> 4:
// ((r0 b0) >> 16) + ((r1 b1) >> 16), rounded from 2 more bits, as cv::resize for every column.
void vertical2_u8(const int16_t* r0, const int16_t* r1, const int* b, Index n, u8* d, bool simd) {
  if (simd) return detail::vertical2_s16_u8_row(r0, r1, b[0], b[1], n, d);
  for (Index x = 0; x < n; ++x) {
    const int v = ((r0[x] * b[0]) >> 16) + ((r1[x] * b[1]) >> 16);
    d[x] = u8(std::clamp((v + 2) >> 2, 0, 255));
  }
}

// Vertical pass of u8 (4 and 8 taps) from 11-bit × 11-bit integers, as cv::resize computes
// it. Cubic: OpenCV's vector code (8 values at
// a time) sums in float, S0 b0 + (S1 b1 + (S2 b2 + S3 b3)), rounded to nearest; its scalar
// tail rounds the exact 22-bit sum. Both are reproduced, split at the same column. Lanczos:
// the exact 22-bit sum throughout.
void vertical_u8(const int* const* rows, const int* b, int k, Index n, u8* d, Interpolation interp,
                 bool simd) {
  Index x = 0;
  if (interp == Interpolation::Cubic && !simd) {
    const float scale = 1.f / float(kCoefScale * kCoefScale);
    const float f[4] = {float(b[0]) * scale, float(b[1]) * scale, float(b[2]) * scale,
                        float(b[3]) * scale};
    for (; x < n / 8 * 8; ++x) {
      const float v =
          float(rows[0][x]) * f[0] +
          (float(rows[1][x]) * f[1] + (float(rows[2][x]) * f[2] + float(rows[3][x]) * f[3]));
      d[x] = v <= 0 ? u8(0) : v >= 255 ? u8(255) : u8(std::nearbyint(v));
    }
  } else if (interp == Interpolation::Cubic) {
    const float scale = 1.f / float(kCoefScale * kCoefScale);
    const float f[4] = {float(b[0]) * scale, float(b[1]) * scale, float(b[2]) * scale,
                        float(b[3]) * scale};
    // SIMD row of S0 f0 + (S1 f1 + (S2 f2 + S3 f3)), rounded, over OpenCV's vector columns.
    x = n / 8 * 8;
    detail::vertical4_float_u8_row(rows, f, x, d);
  }
  for (; x < n; ++x) {
    long long v = 0;
    for (int t = 0; t < k; ++t) v += (long long)rows[t][x] * b[t];
    d[x] = saturate<u8>((v + (1LL << (2 * kResizeCoefBits - 1))) >> (2 * kResizeCoefBits));
  }
}

// Vertical pass in float (u16, f32). Cubic follows OpenCV's vector order for the first
// n / 8 × 8 columns and its scalar order for the rest.
template <class T>
void vertical_float(const float* const* rows, const float* b, int k, Index n, T* d) {
  Index x = 0;
  if (k == 4)
    for (const Index vec_end = n / 8 * 8; x < vec_end; ++x)
      d[x] = saturate<T>(rows[0][x] * b[0] +
                         (rows[1][x] * b[1] + (rows[2][x] * b[2] + rows[3][x] * b[3])));
  for (; x < n; ++x) {
    float v = rows[0][x] * b[0];
    for (int t = 1; t < k; ++t) v += rows[t][x] * b[t];
    d[x] = saturate<T>(v);
  }
}

// The separable kernels. W: the horizontal results (int16 sums >> 4 for 2-tap u8, int for
// other u8, float for u16/f32). simd = false is the reference: the scalar passes by their
// definitions, on the calling thread.
template <class T, class W>
void resize_separable_as(ImageView<const T> src, ImageView<T> dst, Interpolation interp,
                         bool simd) {
  const Index sw = src.width(), sh = src.height(), dw = dst.width(), dh = dst.height();
  const int ch = src.channels();
  const Axis ax = make_axis(sw, dw, interp, true);
  const Axis ay = make_axis(sh, dh, interp, false);
  const int k = ay.taps;
  const Index n = dw * ch;
  Elements el;
  const bool gathers = std::is_same_v<T, u8> && simd && (k == 2 || k == 4);
  if (gathers) el = make_elements(ax, sw, ch);
  auto band = [&](Index y0, Index y1) {
    // Horizontal results of the source rows this chunk needs, computed once each.
    const Index r0 = std::clamp<Index>(ay.start[std::size_t(y0)], 0, sh - 1);
    const Index r1 = std::clamp<Index>(ay.start[std::size_t(y1 - 1)] + k - 1, 0, sh - 1);
    // Per-thread scratch kept between calls: a fresh buffer of this size would come from
    // mmap and page-fault on every chunk.
    thread_local std::vector<W> scratch;
    scratch.resize(std::max(scratch.size(), std::size_t((r1 - r0 + 1) * n)));
    W* buf = scratch.data();
    for (Index r = r0; r <= r1; ++r)
      horizontal_row<T, W>(src.row(r), sw, ch, ax, gathers ? &el : nullptr, dw,
                           &buf[std::size_t((r - r0) * n)], simd);
    const W* rows[8];
    for (Index y = y0; y < y1; ++y) {
      for (int t = 0; t < k; ++t) {
        const Index r = std::clamp<Index>(ay.start[std::size_t(y)] + t, 0, sh - 1);
        rows[t] = &buf[std::size_t((r - r0) * n)];
      }
      T* d = dst.row(y);
      const std::size_t wy = std::size_t(y) * k;
      if constexpr (std::is_same_v<W, int16_t>)
        vertical2_u8(rows[0], rows[1], &ay.wi[wy], n, d, simd);
      else if constexpr (std::is_same_v<T, u8>)
        vertical_u8(rows, &ay.wi[wy], k, n, d, interp, simd);
      else
        vertical_float<T>(rows, &ay.wf[wy], k, n, d);
    }
  };
  if (!simd) return band(0, dh);
  // Chunks of ~2^17 values: few enough chunks that the source rows two chunks share (and
  // so compute twice) cost little. The result does not depend on the split.
  parallel_rows(dh, n * k, band, Index(1) << 17);
}

template <class T>
void resize_separable(ImageView<const T> src, ImageView<T> dst, Interpolation interp,
                      bool simd = true) {
  if constexpr (std::is_same_v<T, u8>) {
    if (kernel_taps(interp == Interpolation::Area ? Interpolation::Linear : interp) == 2)
      return resize_separable_as<u8, int16_t>(src, dst, interp, simd);
    return resize_separable_as<u8, int>(src, dst, interp, simd);
  } else {
    resize_separable_as<T, float>(src, dst, interp, simd);
  }
}

template <class T>
void resize_nearest(ImageView<const T> src, ImageView<T> dst) {
  const Index sw = src.width(), sh = src.height(), dw = dst.width(), dh = dst.height();
  const int ch = src.channels();
  const double fx = 1.0 / (double(dw) / double(sw)), fy = 1.0 / (double(dh) / double(sh));
  std::vector<Index> xs(static_cast<std::size_t>(dw));
  for (Index x = 0; x < dw; ++x)
    xs[std::size_t(x)] = std::min<Index>(Index(std::floor(double(x) * fx)), sw - 1);
  parallel_rows(dh, dw * ch, [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y) {
      const T* s = src.row(std::min<Index>(Index(std::floor(double(y) * fy)), sh - 1));
      T* d = dst.row(y);
      for (Index x = 0; x < dw; ++x)
        for (int c = 0; c < ch; ++c) d[x * ch + c] = s[xs[std::size_t(x)] * ch + c];
    }
  });
}

// Integer shrink factors: the plain block average.
template <class T>
void resize_area_blocks(ImageView<const T> src, ImageView<T> dst, int fx, int fy) {
  const Index dw = dst.width(), dh = dst.height();
  const int ch = src.channels();
  if constexpr (std::is_same_v<T, u8>) {
    if (fx == 2 && fy == 2) {  // the common halving: SIMD rows, same rounding as below
      // Memory-bound and fast (about 0.03 ns a source byte): chunks of 256 K source bytes
      // (9 for 1920 × 1080 grey, as many as OpenCV's stripes), as smaller ones cost more
      // in task hand-offs between the threads than the second thread gains.
      parallel_rows(
          dh, dw * ch * 4,
          [&](Index y0, Index y1) {
            for (Index y = y0; y < y1; ++y)
              detail::area2x2_u8_row(src.row(2 * y), src.row(2 * y + 1), dst.row(y), dw, ch);
          },
          Index(1) << 18);
      return;
    }
  }
  const float scale = 1.f / float(fx * fy);
  parallel_rows(dh, dw * ch * fx * fy, [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y) {
      T* d = dst.row(y);
      for (Index x = 0; x < dw; ++x)
        for (int c = 0; c < ch; ++c) {
          using W = std::conditional_t<std::is_same_v<T, f32>, float, int>;
          W sum = 0;
          for (int j = 0; j < fy; ++j) {
            const T* s = src.row(y * fy + j) + x * fx * ch + c;
            for (int i = 0; i < fx; ++i) sum += s[i * ch];
          }
          if constexpr (std::is_same_v<T, f32>) {
            d[x * ch + c] = fx == 2 && fy == 2 ? sum * 0.25f : sum * scale;
          } else if (fx == 2 && fy == 2) {
            d[x * ch + c] = T((sum + 2) >> 2);  // OpenCV's 2 × 2 rounding: half up
          } else {
            d[x * ch + c] = saturate<T>(float(sum) * scale);
          }
        }
    }
  });
}

// Fractional shrink: each destination cell [d s, (d + 1) s) covers whole source pixels with
// weight 1/s and partial ones with their covered fraction / s.
struct AreaTap {
  Index d, s;
  float w;
};
std::vector<AreaTap> area_taps(Index src_n, Index dst_n) {
  const double scale = double(src_n) / double(dst_n);
  std::vector<AreaTap> taps;
  for (Index d = 0; d < dst_n; ++d) {
    const double f1 = double(d) * scale, f2 = f1 + scale;
    const double cell = std::min(scale, double(src_n) - f1);
    Index s1 = Index(std::ceil(f1)), s2 = Index(std::floor(f2));
    s2 = std::min(s2, src_n - 1);
    s1 = std::min(s1, s2);
    if (double(s1) - f1 > 1e-3) taps.push_back({d, s1 - 1, float((double(s1) - f1) / cell)});
    for (Index s = s1; s < s2; ++s) taps.push_back({d, s, float(1.0 / cell)});
    if (f2 - double(s2) > 1e-3)
      taps.push_back({d, s2, float(std::min(std::min(f2 - double(s2), 1.0), cell) / cell)});
  }
  return taps;
}

template <class T>
void resize_area_fractional(ImageView<const T> src, ImageView<T> dst) {
  const int ch = src.channels();
  const Index dw = dst.width(), dh = dst.height();
  const auto xt = area_taps(src.width(), dw);
  const auto yt = area_taps(src.height(), dh);
  // Rows are independent: split the y taps at destination-row boundaries.
  std::vector<std::size_t> row_begin(std::size_t(dh) + 1, yt.size());
  for (std::size_t j = yt.size(); j-- > 0;) row_begin[std::size_t(yt[j].d)] = j;
  for (Index y = dh; y-- > 0;)
    row_begin[std::size_t(y)] = std::min(row_begin[std::size_t(y)], row_begin[std::size_t(y) + 1]);
  const Index n = dw * ch;
  parallel_rows(dh, n * 4, [&](Index y0, Index y1) {
    std::vector<float> buf(static_cast<std::size_t>(n)), sum(static_cast<std::size_t>(n));
    for (Index y = y0; y < y1; ++y) {
      bool first = true;
      for (std::size_t j = row_begin[std::size_t(y)]; j < row_begin[std::size_t(y) + 1]; ++j) {
        std::fill(buf.begin(), buf.end(), 0.f);
        const T* s = src.row(yt[j].s);
        for (const auto& t : xt)
          for (int c = 0; c < ch; ++c)
            buf[std::size_t(t.d * ch + c)] += float(s[t.s * ch + c]) * t.w;
        const float beta = yt[j].w;
        for (Index x = 0; x < n; ++x) {
          if (first)
            sum[std::size_t(x)] = beta * buf[std::size_t(x)];
          else
            sum[std::size_t(x)] += beta * buf[std::size_t(x)];
        }
        first = false;
      }
      T* d = dst.row(y);
      for (Index x = 0; x < n; ++x) d[x] = saturate<T>(sum[std::size_t(x)]);
    }
  });
}

template <class T>
void resize_as(ImageView<const T> src, ImageView<T> dst, Interpolation interp, bool simd) {
  detail::check_not_empty("resize", src);
  detail::check_channels("resize", src, 1, 4);
  check_arg(!dst.empty() && dst.channels() == src.channels(), "resize", "dst",
            "must be non-empty with the source's channels");
  check_arg(dst.width() <= 65536 && dst.height() <= 65536, "resize", "size",
            "must be at most 65536 each way");
  check_arg(src.data() != dst.data(), "resize", "dst", "must not be the source (not in place)");
  const Index sw = src.width(), sh = src.height(), dw = dst.width(), dh = dst.height();
  const bool int_x = sw % dw == 0, int_y = sh % dh == 0;
  if (interp == Interpolation::Nearest) return resize_nearest(src, dst);
  if (interp == Interpolation::Linear && int_x && int_y && sw == 2 * dw && sh == 2 * dh)
    return resize_area_blocks(src, dst, 2, 2);
  if (interp == Interpolation::Area && sw >= dw && sh >= dh) {
    if (int_x && int_y) return resize_area_blocks(src, dst, int(sw / dw), int(sh / dh));
    return resize_area_fractional(src, dst);
  }
  resize_separable(src, dst, interp, simd);
}

}  // namespace

template <class T>
void resize(ImageView<const T> src, ImageView<T> dst, Interpolation interp) {
  resize_as<T>(src, dst, interp, true);
}

namespace detail {
template <class T>
void resize_reference(ImageView<const T> src, ImageView<T> dst, Interpolation interp) {
  resize_as<T>(src, dst, interp, false);
}
template void resize_reference<u8>(ImageView<const u8>, ImageView<u8>, Interpolation);
template void resize_reference<u16>(ImageView<const u16>, ImageView<u16>, Interpolation);
template void resize_reference<f32>(ImageView<const f32>, ImageView<f32>, Interpolation);
}  // namespace detail

template <class T>
Image<T> resize(ImageView<const T> src, Size2 size, Interpolation interp) {
  check_arg(size.width >= 1 && size.height >= 1 && size.width <= 65536 && size.height <= 65536,
            "resize", "size", "must be within 1..65536 each way");
  Image<T> out(size.width, size.height, src.channels());
  resize<T>(src, out.view(), interp);
  return out;
}

template void resize<u8>(ImageView<const u8>, ImageView<u8>, Interpolation);
template void resize<u16>(ImageView<const u16>, ImageView<u16>, Interpolation);
template void resize<f32>(ImageView<const f32>, ImageView<f32>, Interpolation);
template Image<u8> resize<u8>(ImageView<const u8>, Size2, Interpolation);
template Image<u16> resize<u16>(ImageView<const u16>, Size2, Interpolation);
template Image<f32> resize<f32>(ImageView<const f32>, Size2, Interpolation);

}  // namespace vc::imgproc
