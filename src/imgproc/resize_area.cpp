// Area resize when shrinking (cv::INTER_AREA): each destination pixel is the mean of the
// source pixels under its footprint. Integer factors: block sums, rounded. Other factors:
// fractional coverage weights in float, applied as OpenCV does (a horizontal pass per
// source row, then each destination row the weighted sum of the rows under it).
#include <algorithm>
#include <cmath>
#include <vector>

#include "resize_kernels.hpp"
#include "resize_plan.hpp"
#include "vc/core/parallel.hpp"
#include "vc/core/saturate.hpp"

namespace vc::imgproc::detail {
namespace {

// One destination pixel of an fx × fy block average, by its definition: the sum of the
// block (rows outer, columns inner) times 1 / (fx fy); u8/u16 sums are integers, and 2 × 2
// rounds half up as OpenCV's (sum + 2) >> 2.
template <class T>
T block_mean(const ImageView<const T>& src, Index x, Index y, int c, int fx, int fy) {
  const int ch = src.channels();
  using W = std::conditional_t<std::is_same_v<T, f32>, float, int>;
  W sum = 0;
  for (int j = 0; j < fy; ++j) {
    const T* s = src.row(y * fy + j) + x * fx * ch + c;
    for (int i = 0; i < fx; ++i) sum += s[i * ch];
  }
  if constexpr (std::is_same_v<T, f32>) {
    return fx == 2 && fy == 2 ? sum * 0.25f : sum * (1.f / float(fx * fy));
  } else {
    if (fx == 2 && fy == 2) return T((sum + 2) >> 2);
    return saturate<T>(float(sum) * (1.f / float(fx * fy)));
  }
}

// Integer types: the column sums of the fy rows of a block row first (a plain vector loop),
// then each destination element the sum of its fx column sums. Integer sums in any order
// are the same sums.
template <class T, int CH>
void block_row_int(const ImageView<const T>& src, Index y, int fx, int fy, Index dw, T* d,
                   std::vector<int>& cols) {
  const Index n = dw * fx * CH;
  cols.assign(std::size_t(n), 0);
  for (int j = 0; j < fy; ++j) {
    const T* s = src.row(y * fy + j);
    for (Index i = 0; i < n; ++i) cols[std::size_t(i)] += s[i];
  }
  const float scale = 1.f / float(fx * fy);
  for (Index x = 0; x < dw; ++x)
    for (int c = 0; c < CH; ++c) {
      int sum = 0;
      for (int i = 0; i < fx; ++i) sum += cols[std::size_t((x * fx + i) * CH + c)];
      d[x * CH + c] = fx == 2 && fy == 2 ? T((sum + 2) >> 2) : saturate<T>(float(sum) * scale);
    }
}

template <class T>
void block_row(const ImageView<const T>& src, Index y, int fx, int fy, Index dw, T* d,
               std::vector<int>& cols) {
  const int ch = src.channels();
  if constexpr (std::is_same_v<T, f32>) {
    (void)cols;
    for (Index x = 0; x < dw; ++x)
      for (int c = 0; c < ch; ++c) d[x * ch + c] = block_mean(src, x, y, c, fx, fy);
  } else {
    switch (ch) {
      case 1:
        return block_row_int<T, 1>(src, y, fx, fy, dw, d, cols);
      case 2:
        return block_row_int<T, 2>(src, y, fx, fy, dw, d, cols);
      case 3:
        return block_row_int<T, 3>(src, y, fx, fy, dw, d, cols);
      default:
        return block_row_int<T, 4>(src, y, fx, fy, dw, d, cols);
    }
  }
}

// Fractional shrink: each destination cell [d s, (d + 1) s) covers whole source pixels with
// weight 1/s and partial ones with their covered fraction / s. Taps in order of d, then s.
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

// The taps grouped by destination index: those of d are [begin[d], begin[d + 1]).
struct AreaAxis {
  std::vector<Index> src;
  std::vector<float> w;
  std::vector<std::size_t> begin;
};
AreaAxis area_axis(Index src_n, Index dst_n) {
  const auto taps = area_taps(src_n, dst_n);
  AreaAxis a;
  a.begin.assign(std::size_t(dst_n) + 1, taps.size());
  for (std::size_t j = taps.size(); j-- > 0;) a.begin[std::size_t(taps[j].d)] = j;
  for (Index d = dst_n; d-- > 0;)
    a.begin[std::size_t(d)] = std::min(a.begin[std::size_t(d)], a.begin[std::size_t(d) + 1]);
  for (const auto& t : taps) {
    a.src.push_back(t.s);
    a.w.push_back(t.w);
  }
  return a;
}

// The horizontal pass of one source row: buf[d ch + c] = 0 + the sum, tap by tap in order,
// of s[src ch + c] × w — the reference for any channel count, the fast one for CH.
template <class T>
void area_horizontal(const T* s, int ch, const AreaAxis& ax, Index dw, float* buf) {
  for (Index d = 0; d < dw; ++d)
    for (int c = 0; c < ch; ++c) {
      float sum = 0;
      for (std::size_t k = ax.begin[std::size_t(d)]; k < ax.begin[std::size_t(d) + 1]; ++k)
        sum += float(s[ax.src[k] * ch + c]) * ax.w[k];
      buf[d * ch + c] = sum;
    }
}
template <class T, int CH>
void area_horizontal_ch(const T* s, const AreaAxis& ax, Index dw, float* buf) {
  const Index* src = ax.src.data();
  const float* w = ax.w.data();
  std::size_t k = ax.begin[0];
  for (Index d = 0; d < dw; ++d) {
    const std::size_t end = ax.begin[std::size_t(d) + 1];
    float sum[CH] = {};
    for (; k < end; ++k) {
      const T* p = s + src[k] * CH;
      for (int c = 0; c < CH; ++c) sum[c] += float(p[c]) * w[k];
    }
    for (int c = 0; c < CH; ++c) buf[d * CH + c] = sum[c];
  }
}
template <class T>
void area_horizontal_fast(const T* s, int ch, const AreaAxis& ax, Index dw, float* buf) {
  switch (ch) {
    case 1:
      return area_horizontal_ch<T, 1>(s, ax, dw, buf);
    case 2:
      return area_horizontal_ch<T, 2>(s, ax, dw, buf);
    case 3:
      return area_horizontal_ch<T, 3>(s, ax, dw, buf);
    default:
      return area_horizontal_ch<T, 4>(s, ax, dw, buf);
  }
}

}  // namespace

template <class T>
void resize_area_blocks(ImageView<const T> src, ImageView<T> dst, int fx, int fy, bool simd) {
  const Index dw = dst.width(), dh = dst.height();
  const int ch = src.channels();
  if (!simd) {
    for (Index y = 0; y < dh; ++y)
      for (Index x = 0; x < dw; ++x)
        for (int c = 0; c < ch; ++c) dst.row(y)[x * ch + c] = block_mean(src, x, y, c, fx, fy);
    return;
  }
  if constexpr (std::is_same_v<T, u8>) {
    if (fx == 2 && fy == 2) {  // the common halving: SIMD rows, same rounding as above
      // Memory-bound and fast (about 0.03 ns a source byte): chunks of 256 K source bytes
      // (9 for 1920 × 1080 grey, as many as OpenCV's stripes), as smaller ones cost more
      // in task hand-offs between the threads than the second thread gains.
      parallel_rows(
          dh, dw * ch * 4,
          [&](Index y0, Index y1) {
            for (Index y = y0; y < y1; ++y)
              area2x2_u8_row(src.row(2 * y), src.row(2 * y + 1), dst.row(y), dw, ch);
          },
          Index(1) << 18);
      return;
    }
  }
  parallel_rows(dh, dw * ch * fx * fy, [&](Index y0, Index y1) {
    thread_local std::vector<int> cols;
    for (Index y = y0; y < y1; ++y) block_row(src, y, fx, fy, dw, dst.row(y), cols);
  });
}

template <class T>
void resize_area_fractional(ImageView<const T> src, ImageView<T> dst, bool simd) {
  const int ch = src.channels();
  const Index dw = dst.width(), dh = dst.height();
  const AreaAxis ax = area_axis(src.width(), dw), ay = area_axis(src.height(), dh);
  const Index n = dw * ch;
  // Destination rows [y0, y1): each the weighted sum of its source rows' horizontal passes,
  // sum = b0 B0, then sum += b B for the others in order (OpenCV's order). A source row
  // under two destination rows is passed once when both are in the band.
  auto band = [&](Index y0, Index y1) {
    thread_local std::vector<float> scratch;
    scratch.resize(std::max(scratch.size(), std::size_t(2 * n)));
    float *buf = scratch.data(), *sum = buf + n;
    Index held = -1;
    for (Index y = y0; y < y1; ++y) {
      for (std::size_t j = ay.begin[std::size_t(y)]; j < ay.begin[std::size_t(y) + 1]; ++j) {
        const Index r = ay.src[j];
        if (r != held || !simd) {
          if (simd)
            area_horizontal_fast(src.row(r), ch, ax, dw, buf);
          else
            area_horizontal(src.row(r), ch, ax, dw, buf);
          held = r;
        }
        const bool first = j == ay.begin[std::size_t(y)];
        if (simd) {
          area_accumulate_row(buf, ay.w[j], first, n, sum);
        } else {
          for (Index x = 0; x < n; ++x)
            sum[x] = first ? ay.w[j] * buf[x] : sum[x] + ay.w[j] * buf[x];
        }
      }
      T* d = dst.row(y);
      if (simd)
        store_float_row(sum, n, d);
      else
        for (Index x = 0; x < n; ++x) d[x] = saturate<T>(sum[x]);
    }
  };
  if (!simd) return band(0, dh);
  for_each_band(dh, n * 4, band);
}

template void resize_area_blocks<u8>(ImageView<const u8>, ImageView<u8>, int, int, bool);
template void resize_area_blocks<u16>(ImageView<const u16>, ImageView<u16>, int, int, bool);
template void resize_area_blocks<f32>(ImageView<const f32>, ImageView<f32>, int, int, bool);
template void resize_area_fractional<u8>(ImageView<const u8>, ImageView<u8>, bool);
template void resize_area_fractional<u16>(ImageView<const u16>, ImageView<u16>, bool);
template void resize_area_fractional<f32>(ImageView<const f32>, ImageView<f32>, bool);

}  // namespace vc::imgproc::detail
