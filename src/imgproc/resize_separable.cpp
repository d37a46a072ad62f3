// The separable resize (Linear, Cubic, Lanczos4, enlarging Area): per-column and per-row
// source indices and weights computed once, then for each destination row a vertical pass
// over the horizontal results of the source rows it needs, each source row's horizontal pass
// done once per band of rows (RowRing) and only for rows some destination row uses.
#include <algorithm>
#include <cmath>
#include <vector>

#include "resize_kernels.hpp"
#include "resize_plan.hpp"
#include "vc/core/parallel.hpp"
#include "vc/core/saturate.hpp"

namespace vc::imgproc::detail {
namespace {

constexpr int kCoefScale = 1 << kResizeCoefBits;

// Horizontal pass of one source row into `out` (dst_w × ch values of W), by its definition:
// out = the sum over taps t, from the left, of s[x0 + t] × w[t] (as OpenCV writes it,
// s0 w0 + s1 w1 + ...), the source index clamped to the row.
template <class T, class W>
void horizontal(const T* s, Index sw, int ch, const Axis& ax, Index dw, W* out) {
  const int k = ax.taps;
  for (Index d = 0; d < dw; ++d) {
    const Index x0 = ax.start[std::size_t(d)];
    for (int c = 0; c < ch; ++c) {
      auto term = [&](int t) {
        const Index x = std::clamp<Index>(x0 + t, 0, sw - 1);
        if constexpr (std::is_same_v<W, int>)
          return int(s[x * ch + c]) * ax.wi[std::size_t(d) * k + t];
        else
          return float(s[x * ch + c]) * ax.wf[std::size_t(d) * k + t];
      };
      W sum = term(0);
      for (int t = 1; t < k; ++t) sum += term(t);
      out[d * ch + c] = sum;
    }
  }
}

// The same sums with the tap count and channel count known at compile time, so the tap
// loop unrolls and the in-row case needs no clamping. Same order of additions.
template <class T, class W, int K, int CH>
void horizontal_fixed(const T* s, Index sw, const Axis& ax, Index d0, Index d1, W* out) {
  const Index* start = ax.start.data();
  const W* wts;
  if constexpr (std::is_same_v<W, int>)
    wts = ax.wi.data();
  else
    wts = ax.wf.data();
  for (Index d = d0; d < d1; ++d) {
    const Index x0 = start[d];
    const W* w = wts + d * K;
    W* o = out + d * CH;
    if (x0 >= 0 && x0 + K <= sw) {
      const T* p = s + x0 * CH;
      for (int c = 0; c < CH; ++c) {
        W sum = W(p[c]) * w[0];
        for (int t = 1; t < K; ++t) sum += W(p[t * CH + c]) * w[t];
        o[c] = sum;
      }
    } else {
      for (int c = 0; c < CH; ++c) {
        W sum = W(s[std::clamp<Index>(x0, 0, sw - 1) * CH + c]) * w[0];
        for (int t = 1; t < K; ++t)
          sum += W(s[std::clamp<Index>(x0 + t, 0, sw - 1) * CH + c]) * w[t];
        o[c] = sum;
      }
    }
  }
}

template <class T, class W, int K>
void horizontal_k(const T* s, Index sw, int ch, const Axis& ax, Index d0, Index d1, W* out) {
  switch (ch) {
    case 1:
      return horizontal_fixed<T, W, K, 1>(s, sw, ax, d0, d1, out);
    case 2:
      return horizontal_fixed<T, W, K, 2>(s, sw, ax, d0, d1, out);
    case 3:
      return horizontal_fixed<T, W, K, 3>(s, sw, ax, d0, d1, out);
    default:
      return horizontal_fixed<T, W, K, 4>(s, sw, ax, d0, d1, out);
  }
}

template <class T, class W>
void horizontal_unrolled(const T* s, Index sw, int ch, const Axis& ax, Index d0, Index d1, W* out) {
  switch (ax.taps) {
    case 2:
      return horizontal_k<T, W, 2>(s, sw, ch, ax, d0, d1, out);
    case 4:
      return horizontal_k<T, W, 4>(s, sw, ch, ax, d0, d1, out);
    default:
      return horizontal_k<T, W, 8>(s, sw, ch, ax, d0, d1, out);
  }
}

// The float horizontal pass (u16, f32): SIMD (resize_kernels.hpp) for the pixels whose taps
// and loads stay in the row, the unrolled scalar pass for the others (at the ends) and for 2
// channels.
template <class T>
void horizontal_float_fast(const T* s, Index sw, int ch, const Axis& ax, Index dw, float* out) {
  Index lo = 0, hi = 0;
  if (ch != 2) {
    const int k = ax.taps;
    const Index load = ch == 1 ? 1 : 4;  // values loaded from the last tap
    auto inside = [&](Index d) {
      const Index x0 = ax.start[std::size_t(d)];
      return x0 >= 0 && (x0 + k - 1) * ch + load <= sw * ch;
    };
    hi = dw;
    while (lo < hi && !inside(lo)) ++lo;
    while (hi > lo && !inside(hi - 1)) --hi;
    horizontal_float_pixels(s, ch, k, ax.start.data(), ax.wf.data(), lo, hi, out);
  }
  horizontal_unrolled<T, float>(s, sw, ch, ax, 0, lo, out);
  horizontal_unrolled<T, float>(s, sw, ch, ax, hi, dw, out);
}

// The u8 horizontal pass by its definition over output elements [j0, j1) (element
// j = channel j % ch of output pixel j / ch): the sum over taps of source × 11-bit weight,
// source indices clamped to the row. W = int16_t keeps sum >> 4, all that the 2-tap
// vertical pass uses of it.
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

// The block plan of the SIMD u8 horizontal pass (resize_kernels.hpp's HorizontalPlan) and
// the arrays it points into.
struct Blocks {
  std::vector<int32_t> off, w, base;
  std::vector<u8> masks, ok;
  std::vector<int16_t> wpairs;
  HorizontalPlan plan;
};

// Cuts the interior elements (whole output pixels whose taps all lie inside the row) into
// blocks of 8 elements from the first, two halves of 4 each. A half loads 16 source bytes at
// its lowest first-tap byte (moved on by 2 ch bytes per pair of taps) and picks each
// element's pair of tap bytes by a byte shuffle; it is usable ("ok") when those bytes lie
// within the 16 and the last load stays inside the row (true of nearly all halves up to a
// shrink by 4; the others are summed element by element).
Blocks make_blocks(const Axis& a, Index src_n, int ch) {
  Blocks e;
  const int k = a.taps;
  const Index dn = Index(a.start.size()), n = dn * ch, row = src_n * ch;
  e.off.resize(std::size_t(n));
  e.w.resize(std::size_t(n) * k);
  for (Index j = 0; j < n; ++j) {
    const std::size_t d = std::size_t(j / ch);
    e.off[std::size_t(j)] = int32_t(std::clamp<Index>(a.start[d], 0, src_n) * ch + j % ch);
    for (int t = 0; t < k; ++t) e.w[std::size_t(t * n + j)] = a.wi[d * k + t];
  }
  Index lo = 0, hi = dn;
  auto inside = [&](Index d) {
    const Index x0 = a.start[std::size_t(d)];
    return x0 >= 0 && x0 + k <= src_n;
  };
  while (lo < hi && !inside(lo)) ++lo;
  while (hi > lo && !inside(hi - 1)) --hi;
  lo *= ch, hi *= ch;
  const Index blocks = (hi - lo) / 8;
  e.base.assign(std::size_t(blocks) * 2, 0);
  e.ok.assign(std::size_t(blocks), 0);
  e.masks.assign(std::size_t(blocks) * 32, 0x80);
  e.wpairs.assign(std::size_t(blocks) * 8 * std::size_t(k), 0);
  const int pairs = k / 2;
  for (Index b = 0; b < blocks; ++b)
    for (int h = 0; h < 2; ++h) {
      const Index j0 = lo + 8 * b + 4 * h;
      // Offsets need not grow within a half: enlarging, pixel p + 1 may start where p does.
      int32_t base = e.off[std::size_t(j0)];
      for (Index i = 1; i < 4; ++i) base = std::min(base, e.off[std::size_t(j0 + i)]);
      bool ok = base + (k - 2) * ch + 16 <= row;
      for (int m = 0; m < 8; ++m) {
        const Index j = j0 + m / 2;
        const Index idx = e.off[std::size_t(j)] + (m % 2) * ch - base;
        ok = ok && idx < 16;
        e.masks[std::size_t(32 * b + 16 * h + 2 * m)] = u8(std::min<Index>(idx, 15));
        for (int p = 0; p < pairs; ++p)
          e.wpairs[std::size_t((b * pairs + p) * 16 + 8 * h + m)] =
              int16_t(e.w[std::size_t((2 * p + m % 2) * n + j)]);
      }
      e.base[std::size_t(2 * b + h)] = base;
      if (ok) e.ok[std::size_t(b)] |= u8(1 << h);
    }
  HorizontalPlan& p = e.plan;
  p.taps = k, p.ch = ch, p.n = n, p.lo = lo, p.blocks = blocks;
  p.off = e.off.data(), p.w = e.w.data(), p.base = e.base.data(), p.masks = e.masks.data();
  p.wpairs = e.wpairs.data(), p.ok = e.ok.data();
  return e;
}

// One source row's horizontal pass: the reference, or the fast paths (SIMD blocks inside the
// row for u8, the unrolled scalar passes otherwise).
template <class T, class W>
void horizontal_row(const T* s, Index sw, int ch, const Axis& ax, const Blocks* bl, Index dw,
                    W* out, bool simd) {
  if constexpr (std::is_same_v<T, u8>) {
    const Index n = dw * ch;
    if (!bl) return horizontal_u8_elements<W>(s, sw, ch, ax, 0, n, out);
    const HorizontalPlan& p = bl->plan;
    const Index end = p.lo + 8 * p.blocks;
    horizontal_u8_elements<W>(s, sw, ch, ax, 0, p.lo, out);
    if constexpr (std::is_same_v<W, int16_t>)
      horizontal_u8_blocks(s, p, nullptr, out);
    else
      horizontal_u8_blocks(s, p, out, nullptr);
    horizontal_u8_elements<W>(s, sw, ch, ax, end, n, out);
  } else {
    if (simd)
      horizontal_float_fast<T>(s, sw, ch, ax, dw, out);
    else
      horizontal<T, W>(s, sw, ch, ax, dw, out);
  }
}

// The 2-tap u8 vertical pass (linear, and area when enlarging) from the int16 sums >> 4:
// ((r0 b0) >> 16) + ((r1 b1) >> 16), rounded from 2 more bits, as cv::resize for every column.
void vertical2_u8(const int16_t* r0, const int16_t* r1, const int* b, Index n, u8* d, bool simd) {
  if (simd) return vertical2_s16_u8_row(r0, r1, b[0], b[1], n, d);
  for (Index x = 0; x < n; ++x) {
    const int v = ((r0[x] * b[0]) >> 16) + ((r1[x] * b[1]) >> 16);
    d[x] = u8(std::clamp((v + 2) >> 2, 0, 255));
  }
}

// Vertical pass of u8 (4 and 8 taps) from 11-bit × 11-bit integers, as cv::resize computes
// it. Cubic: OpenCV's vector code (8 values at a time) sums in float,
// S0 b0 + (S1 b1 + (S2 b2 + S3 b3)), rounded to nearest; its scalar tail rounds the exact
// 22-bit sum. Both are reproduced, split at the same column. Lanczos: the exact 22-bit sum
// throughout (it fits in 32 bits: |sum| < 255 × 2048² × 1.3²).
void vertical_u8(const int* const* rows, const int* b, int k, Index n, u8* d, Interpolation interp,
                 bool simd) {
  Index x = 0;
  if (interp == Interpolation::Cubic) {
    const float scale = 1.f / float(kCoefScale * kCoefScale);
    const float f[4] = {float(b[0]) * scale, float(b[1]) * scale, float(b[2]) * scale,
                        float(b[3]) * scale};
    if (simd) {
      x = n / 8 * 8;
      vertical4_float_u8_row(rows, f, x, d);
    } else {
      for (; x < n / 8 * 8; ++x) {
        const float v =
            float(rows[0][x]) * f[0] +
            (float(rows[1][x]) * f[1] + (float(rows[2][x]) * f[2] + float(rows[3][x]) * f[3]));
        d[x] = v <= 0 ? u8(0) : v >= 255 ? u8(255) : u8(std::nearbyint(v));
      }
    }
  } else if (simd && k == 8) {
    return vertical8_i32_u8_row(rows, b, n, d);
  }
  for (; x < n; ++x) {
    long long v = 0;
    for (int t = 0; t < k; ++t) v += (long long)rows[t][x] * b[t];
    d[x] = saturate<u8>((v + (1LL << (2 * kResizeCoefBits - 1))) >> (2 * kResizeCoefBits));
  }
}

// Vertical pass in float (u16, f32). Cubic follows OpenCV's vector order for the first
// n / 8 × 8 columns and its scalar order for the rest; the others sum left to right.
template <class T>
void vertical_float(const float* const* rows, const float* b, int k, Index n, T* d, bool simd) {
  if (simd) return vertical_float_row(rows, b, k, n, d);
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

// W: the horizontal results (int16 sums >> 4 for 2-tap u8, int for other u8, float for
// u16/f32).
template <class T, class W>
void resize_separable_as(ImageView<const T> src, ImageView<T> dst, Interpolation interp,
                         bool simd) {
  const Index sw = src.width(), sh = src.height(), dw = dst.width(), dh = dst.height();
  const int ch = src.channels();
  const Axis ax = make_axis(sw, dw, interp, true);
  const Axis ay = make_axis(sh, dh, interp, false);
  const int k = ay.taps;
  const Index n = dw * ch;
  // Slots padded to whole cache lines (and room for the kernels' last vector).
  const Index stride = (n + 64) / 64 * 64;
  Blocks bl;
  const bool blocks = std::is_same_v<T, u8> && simd;
  if (blocks) bl = make_blocks(ax, sw, ch);
  auto band = [&](Index y0, Index y1) {
    // Per-thread scratch kept between calls, so that a call page-faults none of it.
    thread_local std::vector<W> scratch;
    RowRing<W> ring(scratch, k, stride);
    auto fill = [&](Index r, W* out) {
      horizontal_row<T, W>(src.row(r), sw, ch, ax, blocks ? &bl : nullptr, dw, out, simd);
    };
    const W* rows[8];
    for (Index y = y0; y < y1; ++y) {
      for (int t = 0; t < k; ++t)
        rows[t] = ring.row(std::clamp<Index>(ay.start[std::size_t(y)] + t, 0, sh - 1), fill);
      T* d = dst.row(y);
      const std::size_t wy = std::size_t(y) * k;
      if constexpr (std::is_same_v<W, int16_t>)
        vertical2_u8(rows[0], rows[1], &ay.wi[wy], n, d, simd);
      else if constexpr (std::is_same_v<T, u8>)
        vertical_u8(rows, &ay.wi[wy], k, n, d, interp, simd);
      else
        vertical_float<T>(rows, &ay.wf[wy], k, n, d, simd);
    }
  };
  if (!simd) return band(0, dh);
  for_each_band(dh, n * k, band);
}

}  // namespace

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

template <class T>
void resize_separable(ImageView<const T> src, ImageView<T> dst, Interpolation interp, bool simd) {
  if constexpr (std::is_same_v<T, u8>) {
    if (kernel_taps(interp == Interpolation::Area ? Interpolation::Linear : interp) == 2)
      return resize_separable_as<u8, int16_t>(src, dst, interp, simd);
    return resize_separable_as<u8, int>(src, dst, interp, simd);
  } else {
    resize_separable_as<T, float>(src, dst, interp, simd);
  }
}

template void resize_separable<u8>(ImageView<const u8>, ImageView<u8>, Interpolation, bool);
template void resize_separable<u16>(ImageView<const u16>, ImageView<u16>, Interpolation, bool);
template void resize_separable<f32>(ImageView<const f32>, ImageView<f32>, Interpolation, bool);

}  // namespace vc::imgproc::detail
