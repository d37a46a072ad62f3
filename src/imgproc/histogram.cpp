// Histograms: counting per row chunk (integer counts merged in chunk order), cumulative sums
// and the plot.
#include "vc/imgproc/histogram.hpp"

#include "vc/raster/chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>

#include "checks.hpp"
#include "vc/core/parallel.hpp"

namespace vc::imgproc {
namespace {

struct Binning {
  int bins;
  double lo, hi, a, b;
  bool include_hi;  // the f32 default range [0, 1] counts 1 in the last bin
};

template <class T>
Binning make_binning(ImageView<const T> src, int bins, double lo, double hi) {
  detail::check_not_empty("histogram", src);
  check_arg(bins >= 1 && bins <= (1 << 20), "histogram", "bins", "must be in 1..1048576");
  detail::check_finite("histogram", "lo", lo);
  detail::check_finite("histogram", "hi", hi);
  bool include_hi = false;
  if (lo == 0 && hi == 0) {
    hi = std::is_same_v<T, f32> ? 1.0 : full_scale<T>() + 1;
    include_hi = std::is_same_v<T, f32>;
  }
  check_arg(lo < hi, "histogram", "range", "lo must be < hi");
  const double a = bins / (hi - lo);
  return {bins, lo, hi, a, -lo * a, include_hi};
}

template <class T>
inline int bin_of(const Binning& g, T v) {
  const double d = double(v);
  if (!(d >= g.lo && (d < g.hi || (g.include_hi && d == g.hi)))) return -1;
  const int i = int(std::floor(d * g.a + g.b));
  return std::clamp(i, 0, g.bins - 1);
}

// u8: counts per value in `kLanes` interleaved sub-histograms of 32-bit counters (element
// i of a row goes to lane i mod kLanes, whose channel is lane mod ch): consecutive equal
// values then increment different counters, which breaks the store-to-load dependency
// that serialises a single histogram. kLanes is a multiple of ch. Counters are flushed to
// the 64-bit result before they could overflow, and values are mapped to bins at the end.
template <int kLanes>
void count_u8_lanes(ImageView<const u8> src, const Binning& g, Index y0, Index y1,
                    std::vector<std::vector<std::uint64_t>>& counts) {
  const int ch = src.channels();
  const Index n = src.row_elements();
  std::vector<std::uint32_t> lanes(256 * std::size_t{kLanes}, 0);
  std::vector<std::uint64_t> per_value(std::size_t(ch) * 256, 0);
  auto flush = [&] {
    for (int l = 0; l < kLanes; ++l)
      for (int v = 0; v < 256; ++v) {
        per_value[std::size_t(l % ch) * 256 + std::size_t(v)] += lanes[std::size_t(l) * 256 + v];
        lanes[std::size_t(l) * 256 + v] = 0;
      }
  };
  Index pending = 0;
  for (Index y = y0; y < y1; ++y) {
    const u8* s = src.row(y);
    std::uint32_t* h = lanes.data();
    Index i = 0;
    for (; i + kLanes <= n; i += kLanes)
      for (int l = 0; l < kLanes; ++l) ++h[l * 256 + s[i + l]];
    for (int l = 0; i < n; ++i, ++l) ++h[l * 256 + s[i]];
    pending += n / kLanes + 1;
    if (pending > (Index(1) << 31)) flush(), pending = 0;
  }
  flush();
  for (int c = 0; c < ch; ++c)
    for (int v = 0; v < 256; ++v) {
      const int b = bin_of<double>(g, double(v));
      if (b >= 0) counts[std::size_t(c)][std::size_t(b)] += per_value[std::size_t(c) * 256 + v];
    }
}

// u8, one channel, large chunks: each pair of neighbouring pixels (s[i], s[i+1]) is one
// increment of a 65536-entry table of 32-bit counters (their joint histogram), so a row costs
// one counter store per two pixels instead of one per pixel; counting is bound by those
// stores (about one per cycle), and the table's hot part stays in L1 where neighbours are
// alike. The counts per value are then the table's row sums plus its column sums. Four pairs
// come from one 8-byte load; a word equal to the one before is only counted (`repeats`), so
// flat areas do not chain increments of one counter through memory. The 256 KiB table pays
// off from about 2^18 pixels (kPairMinElements: 512² counted 1.1 times as fast, 256² 0.65 times);
// smaller chunks use count_u8_lanes.
constexpr Index kPairMinElements = Index(1) << 18;
constexpr Index kPairMaxRow = Index(1) << 30;

void count_u8_pairs(ImageView<const u8> src, const Binning& g, Index y0, Index y1,
                    std::vector<std::vector<std::uint64_t>>& counts) {
  const Index n = src.row_elements();
  std::vector<std::uint32_t> pairs(std::size_t(1) << 16, 0);
  std::uint64_t per_value[256] = {};
  // The counters stay below 2^32: at most 2^31 pairs go in between flushes (rows are
  // shorter than 2^30 elements, kPairMaxRow).
  std::uint64_t pending = 0;
  auto flush = [&](bool clear) {
    std::uint32_t col[256] = {};
    for (std::size_t b = 0; b < 256; ++b) {
      std::uint32_t* row = pairs.data() + b * 256;
      std::uint32_t sum = 0;
      for (std::size_t a = 0; a < 256; ++a) sum += row[a], col[a] += row[a];
      per_value[b] += sum;
      if (clear) std::fill_n(row, 256, 0u);
    }
    for (std::size_t a = 0; a < 256; ++a) per_value[a] += col[a];
    pending = 0;
  };
  std::uint32_t* p = pairs.data();
  for (Index y = y0; y < y1; ++y) {
    if (pending + std::uint64_t(n / 2) > (std::uint64_t(1) << 31)) flush(true);
    pending += std::uint64_t(n / 2);
    const u8* s = src.row(y);
    Index i = 0;
    std::uint64_t last = 0, repeats = 0;
    const auto add_word = [p](std::uint64_t w, std::uint32_t k) {
      // Which byte of w is the pair's first pixel depends on the byte order; the sums below
      // count both pixels of every pair whichever it is.
      p[w & 0xffff] += k, p[(w >> 16) & 0xffff] += k, p[(w >> 32) & 0xffff] += k, p[w >> 48] += k;
    };
    if (n >= 8) std::memcpy(&last, s, 8), add_word(last, 1), i = 8;
    for (; i + 8 <= n; i += 8) {
      std::uint64_t w;
      std::memcpy(&w, s + i, 8);
      if (w == last) {
        ++repeats;
        continue;
      }
      if (repeats > 0) add_word(last, std::uint32_t(repeats)), repeats = 0;
      add_word(w, 1);
      last = w;
    }
    if (repeats > 0) add_word(last, std::uint32_t(repeats));
    for (; i < n; ++i) ++per_value[s[i]];
  }
  flush(false);
  for (int v = 0; v < 256; ++v) {
    const int b = bin_of<double>(g, double(v));
    if (b >= 0) counts[0][std::size_t(b)] += per_value[v];
  }
}

template <class T>
void count_rows(ImageView<const T> src, const Binning& g, Index y0, Index y1,
                std::vector<std::vector<std::uint64_t>>& counts) {
  const int ch = src.channels();
  if constexpr (std::is_same_v<T, u8>) {
    switch (ch) {
      case 1:
        if ((y1 - y0) * src.width() >= kPairMinElements && src.width() < kPairMaxRow)
          return count_u8_pairs(src, g, y0, y1, counts);
        return count_u8_lanes<4>(src, g, y0, y1, counts);
      case 2:
        return count_u8_lanes<4>(src, g, y0, y1, counts);
      case 3:
        return count_u8_lanes<6>(src, g, y0, y1, counts);
      default:
        return count_u8_lanes<4>(src, g, y0, y1, counts);
    }
  } else if constexpr (!std::is_same_v<T, f32>) {
    // Integer images: bin every possible value once.
    std::vector<int> tab(std::size_t(full_scale<T>()) + 1);
    for (std::size_t v = 0; v < tab.size(); ++v) tab[v] = bin_of<double>(g, double(v));
    for (Index y = y0; y < y1; ++y) {
      const T* s = src.row(y);
      for (Index x = 0; x < src.width(); ++x)
        for (int c = 0; c < ch; ++c) {
          const int b = tab[s[x * ch + c]];
          if (b >= 0) ++counts[std::size_t(c)][std::size_t(b)];
        }
    }
  } else {
    for (Index y = y0; y < y1; ++y) {
      const T* s = src.row(y);
      for (Index x = 0; x < src.width(); ++x)
        for (int c = 0; c < ch; ++c) {
          const int b = bin_of(g, s[x * ch + c]);
          if (b >= 0) ++counts[std::size_t(c)][std::size_t(b)];
        }
    }
  }
}

Histogram empty_histogram(const Binning& g, int channels) {
  Histogram h;
  h.bins = g.bins;
  h.lo = g.lo;
  h.hi = g.hi;
  h.counts.assign(std::size_t(channels), std::vector<std::uint64_t>(std::size_t(g.bins), 0));
  return h;
}

}  // namespace

template <class T>
Histogram histogram_reference(ImageView<const T> src, int bins, double lo, double hi) {
  const Binning g = make_binning(src, bins, lo, hi);
  Histogram h = empty_histogram(g, src.channels());
  for (Index y = 0; y < src.height(); ++y)
    for (Index x = 0; x < src.width(); ++x)
      for (int c = 0; c < src.channels(); ++c) {
        const int b = bin_of(g, src.at(x, y, c));
        if (b >= 0) ++h.counts[std::size_t(c)][std::size_t(b)];
      }
  return h;
}

template <class T>
Histogram histogram(ImageView<const T> src, int bins, double lo, double hi) {
  const Binning g = make_binning(src, bins, lo, hi);
  Histogram h = empty_histogram(g, src.channels());
  std::mutex m;
  // Chunks of 2^18 to 2^20 elements, one per thread where the image allows (a 1280 × 720 image
  // is two chunks at two threads, not one): each grey chunk pays for a 256 KiB pair table, so
  // they should be few, and large enough for it (kPairMinElements). The counts do not depend
  // on the split: integer sums are order independent, so merging under a lock is
  // deterministic.
  const Index elements = src.width() * src.channels() * src.height();
  const Index per_chunk = std::clamp<Index>(elements / threads(), kPairMinElements, Index(1) << 20);
  parallel_rows(
      src.height(), src.width() * src.channels(),
      [&](Index y0, Index y1) {
        Histogram part = empty_histogram(g, src.channels());
        count_rows(src, g, y0, y1, part.counts);
        std::lock_guard lock(m);
        for (std::size_t c = 0; c < h.counts.size(); ++c)
          for (std::size_t i = 0; i < h.counts[c].size(); ++i) h.counts[c][i] += part.counts[c][i];
      },
      per_chunk);
  return h;
}

Histogram cumulative(const Histogram& h) {
  Histogram out = h;
  for (auto& ch : out.counts)
    for (std::size_t i = 1; i < ch.size(); ++i) ch[i] += ch[i - 1];
  return out;
}

Image<u8> plot_histogram(const Histogram& h, const HistogramPlotOptions& o) {
  check_arg(h.bins >= 1 && h.channels() >= 1, "plot_histogram", "h", "histogram is empty");
  const int nch = std::min(h.channels(), 3);
  static constexpr double kColours[3][3] = {{220, 30, 30}, {30, 170, 30}, {40, 60, 230}};
  const double width = (h.hi - h.lo) / h.bins;
  std::uint64_t peak = 1;
  for (int c = 0; c < nch; ++c)
    for (auto v : h.counts[std::size_t(c)]) peak = std::max(peak, v);
  static constexpr const char* kNames[3] = {"red", "green", "blue"};
  std::vector<raster::ChartSeries> series;
  for (int c = 0; c < nch; ++c) {
    const auto& cnt = h.counts[std::size_t(c)];
    raster::ChartSeries bars;
    bars.style = raster::SeriesStyle::Bars;
    bars.bar_width = width;
    bars.colour = nch == 1 ? raster::Colour{90, 90, 90, 255}
                           : raster::Colour{kColours[c][0], kColours[c][1], kColours[c][2], 110};
    if (nch > 1) bars.name = kNames[c];
    for (int i = 0; i < h.bins; ++i)
      if (cnt[std::size_t(i)])
        bars.points.push_back({h.lo + (i + 0.5) * width, double(cnt[std::size_t(i)])});
    if (bars.points.empty()) bars.points.push_back({h.lo + 0.5 * width, 0.0});
    series.push_back(std::move(bars));
  }
  if (o.cumulative) {
    for (int c = 0; c < nch; ++c) {
      const auto& cnt = h.counts[std::size_t(c)];
      double total = 0;
      for (auto v : cnt) total += double(v);
      raster::ChartSeries cdf;
      cdf.style = raster::SeriesStyle::Line;
      cdf.colour = nch == 1 ? raster::Colour{0, 0, 0, 255}
                            : raster::Colour{kColours[c][0] / 2, kColours[c][1] / 2,
                                             kColours[c][2] / 2, 255};
      cdf.name = nch == 1 ? "cumulative (100 % at the top bar)" : "";
      double acc = 0;
      cdf.points.push_back({h.lo, 0.0});
      for (int i = 0; i < h.bins; ++i) {
        acc += double(cnt[std::size_t(i)]);
        cdf.points.push_back({h.lo + (i + 1) * width, acc / std::max(total, 1.0) * double(peak)});
      }
      series.push_back(std::move(cdf));
    }
  }
  raster::ChartOptions co;
  co.size = {o.width, o.height};
  co.title = o.title;
  co.x_label = "value";
  co.y_label = "pixels";
  co.x_min = h.lo;
  co.x_max = h.hi;
  co.y_min = 0;
  return raster::draw_chart(series, co);
}

#define VC_INSTANTIATE_HIST(T)                                              \
  template Histogram histogram<T>(ImageView<const T>, int, double, double); \
  template Histogram histogram_reference<T>(ImageView<const T>, int, double, double);
VC_INSTANTIATE_HIST(u8)
VC_INSTANTIATE_HIST(u16)
VC_INSTANTIATE_HIST(f32)

}  // namespace vc::imgproc
