// The flat morphology engine (morph_filter.hpp).
//
// Every source row is padded once (its border columns filled through border_index) and, for
// windows longer than 3, turned into a table of minima over spans of 1, 2, 4, … pixels
// (level k+1 = min(level k, level k shifted by 2^k)): the minimum over any run of len pixels is
// then min(level k at x, level k at x + len − 2^k) with 2^k <= len < 2^(k+1).
//   - Rectangles: each source row's window minimum, from a table over spans of 1, 3, 9, …
//     (three lookups cover any length below three times a span: ⌈log3 w⌉ passes of three-way
//     minima), then down the columns: the direct minimum of the rows for heights up to
//     kDirectRows, else van Herk / Gil–Werman: the rows are cut into blocks of kh, each row gets
//     its suffix minimum within its block (S) and its prefix minimum (G), and the window
//     starting at row i is min(S[i], G[i + kh − 1]) (or S[i] alone when i starts a block):
//     three passes per row whatever kh is, streamed block by block (two blocks of rows kept).
//     3 × 3 has its own kernel: two output rows at a time from four padded rows, the middle
//     rows' minimum shared, no intermediate rows.
//   - Other elements: the element's rows are cut into runs of non-zero values; an output row is
//     the minimum over the runs of the lookups in the tables of the source rows they fall on.
//     The tables of the last kh source rows are kept in a ring.
// All passes are the SIMD row kernels of morph_rows_hwy.cpp. Output rows are split into one
// band per thread; each band recomputes the kh − 1 source rows it shares with the band above.
// Band rows live in the worker's scratch memory (scratch.hpp).
#include "morphology/morph_filter.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

#include "morphology/morph_rows.hpp"
#include "scratch.hpp"
#include "vc/core/parallel.hpp"

namespace vc::imgproc::detail {

namespace {

constexpr Index kDirectRows = 7;

struct ElementRun {
  Index row, x0, len;  // element row, first column, length (pixels)
};

int floor_log2(Index v) {
  int k = 0;
  while ((Index(2) << k) <= v) ++k;
  return k;
}

template <PixelType T>
class Engine {
 public:
  Engine(ImageView<const T> src, const StructuringElement& se, bool use_max, Border mode,
         T constant)
      : src_(src), max_(use_max), mode_(mode), constant_(constant) {
    ch_ = src.channels();
    w_ = src.width();
    h_ = src.height();
    kw_ = se.width;
    kh_ = se.height;
    ax_ = se.anchor.x;
    ay_ = se.anchor.y;
    padded_ = (w_ + kw_ - 1) * ch_;
    for (Index j = 0; j < kh_; ++j)
      for (Index i = 0; i < kw_;) {
        if (!se.at(i, j)) {
          ++i;
          continue;
        }
        Index e = i;
        while (e < kw_ && se.at(e, j)) ++e;
        runs_.push_back({j, i, e - i});
        max_len_ = std::max(max_len_, e - i);
        i = e;
      }
    levels_ = floor_log2(max_len_) + 1;
    rect_ = se.is_rectangle();
    // Outputs past the size of a large L2 are streamed (see rows_extreme3x3_pair).
    stream_ = w_ * h_ * ch_ * Index(sizeof(T)) > (Index(8) << 20);
    col_map_.resize(std::size_t(w_ + kw_ - 1));
    for (Index i = 0; i < w_ + kw_ - 1; ++i)
      col_map_[std::size_t(i)] = border_index(i - ax_, w_, mode_);
  }

  void run(ImageView<T> dst) const {
    // One band per thread, at least 4 kh rows (the shared rows stay under a quarter).
    const Index grain = std::max({Index(16), 4 * kh_, (h_ + threads() - 1) / threads()});
    parallel_for(0, h_, grain, [&](Index y0, Index y1) {
      if (rect_ && kw_ == 3 && kh_ == 3)
        band_3x3(dst, y0, y1);
      else if (rect_)
        band_rect(dst, y0, y1);
      else
        band_general(dst, y0, y1);
    });
  }

 private:
  void ext2(const T* a, const T* b, T* out, Index n) const { row_extreme2<T>(max_, a, b, out, n); }
  void ext3(const T* a, const T* b, const T* c, T* out, Index n) const {
    row_extreme3<T>(max_, a, b, c, out, n);
  }

  // Source row r (any integer) padded: padded_ elements, pixel i of it is src(i − ax, r).
  void pad_row(Index r, T* out) const {
    const Index sr = border_index(r, h_, mode_);
    if (sr < 0) {
      std::fill(out, out + padded_, constant_);
      return;
    }
    const T* s = src_.row(sr);
    std::memcpy(out + ax_ * ch_, s, std::size_t(w_ * ch_) * sizeof(T));
    for (Index i = 0; i < w_ + kw_ - 1; ++i) {
      if (i == ax_) i = ax_ + w_;
      if (i >= w_ + kw_ - 1) break;
      const Index sc = col_map_[std::size_t(i)];
      for (int c = 0; c < ch_; ++c) out[i * ch_ + c] = sc < 0 ? constant_ : s[sc * ch_ + c];
    }
  }

  // table[k] (k < levels_) holds the minima over 2^k pixels of the padded row table[0]; level
  // k is valid for the first padded_ − (2^k − 1)·ch elements.
  void build_table(T* const* table) const {
    for (int k = 1; k < levels_; ++k) {
      const Index span = Index(1) << (k - 1);
      ext2(table[k - 1], table[k - 1] + span * ch_, table[k], padded_ - (2 * span - 1) * ch_);
    }
  }

  // out[x] = ext over the run [x0, x0 + len) of the padded row's table, for W pixels.
  void lookup(T* const* table, Index x0, Index len, T* out) const {
    const int k = floor_log2(len);
    const Index span = Index(1) << k;
    ext2(table[k] + x0 * ch_, table[k] + (x0 + len - span) * ch_, out, w_ * ch_);
  }
  void lookup_into(T* const* table, Index x0, Index len, T* acc) const {
    const int k = floor_log2(len);
    const Index span = Index(1) << k;
    ext3(acc, table[k] + x0 * ch_, table[k] + (x0 + len - span) * ch_, acc, w_ * ch_);
  }

  // The window extreme of source row r over kw pixels, W pixels into out (rectangles): spans
  // of 3^k from the padded row, each level the three-way extreme of the one below.
  void window_row(Index r, T* out, T* pad, T* level_a, T* level_b) const {
    pad_row(r, pad);
    const Index n = w_ * ch_;
    if (kw_ == 1) {
      std::memcpy(out, pad, std::size_t(n) * sizeof(T));
      return;
    }
    if (kw_ == 2) {
      ext2(pad, pad + ch_, out, n);
      return;
    }
    const T* cur = pad;
    Index span = 1;
    T* next = level_a;
    while (3 * span <= kw_) {
      if (3 * span == kw_) {  // the last level is the answer
        ext3(cur, cur + span * ch_, cur + 2 * span * ch_, out, n);
        return;
      }
      ext3(cur, cur + span * ch_, cur + 2 * span * ch_, next, padded_ - (3 * span - 1) * ch_);
      cur = next;
      next = next == level_a ? level_b : level_a;
      span *= 3;
    }
    // span < kw < 3 · span: three windows of `span` cover [x, x + kw).
    const Index last = kw_ - span, mid = last / 2;
    ext3(cur, cur + mid * ch_, cur + last * ch_, out, n);
  }

  void band_rect(ImageView<T> dst, Index y0, Index y1) const {
    const Index n = w_ * ch_;
    const Index band = y1 - y0;
    const bool direct = kh_ <= kDirectRows;
    // Scratch: the padded row, two table levels, and kh rows (direct) or 2 kh + 1 (van Herk).
    const Index rows = direct ? kh_ : 2 * kh_ + 1;
    T* mem = thread_scratch<T>(kScratchMorphBand, std::size_t(3 * padded_ + rows * n));
    T *pad = mem, *la = mem + padded_, *lb = mem + 2 * padded_, *hbuf = mem + 3 * padded_;
    auto window = [&](Index t, T* out) { window_row(y0 - ay_ + t, out, pad, la, lb); };
    if (direct) {
      auto hrow = [&](Index t) { return hbuf + (t % kh_) * n; };
      for (Index t = 0; t < kh_ - 1; ++t) window(t, hrow(t));
      for (Index i = 0; i < band; ++i) {
        window(i + kh_ - 1, hrow(i + kh_ - 1));
        T* d = dst.row(y0 + i);
        if (kh_ == 1) {
          std::memcpy(d, hrow(i), std::size_t(n) * sizeof(T));
          continue;
        }
        Index j = 2;
        if (kh_ == 2) {
          ext2(hrow(i), hrow(i + 1), d, n);
        } else {
          ext3(hrow(i), hrow(i + 1), hrow(i + 2), d, n);
          j = 3;
        }
        for (; j + 1 < kh_; j += 2) ext3(d, hrow(i + j), hrow(i + j + 1), d, n);
        if (j < kh_) ext2(d, hrow(i + j), d, n);
      }
      return;
    }
    // van Herk / Gil–Werman, block by block: s = the current block's suffix extremes, h = the
    // next block's rows, g = the running prefix extreme of h.
    T* s = hbuf;
    T* h = hbuf + kh_ * n;
    T* g = hbuf + 2 * kh_ * n;
    auto suffix = [&](T* blk) {
      for (Index k = kh_ - 2; k >= 0; --k) ext2(blk + (k + 1) * n, blk + k * n, blk + k * n, n);
    };
    for (Index k = 0; k < kh_; ++k) window(k, s + k * n);
    suffix(s);
    for (Index b = 0; b * kh_ < band; ++b) {
      const Index base = (b + 1) * kh_;  // the next block's first window row
      for (Index k = 0; k < kh_; ++k) {
        const Index i = b * kh_ + k;  // output row in the band
        if (k > 0) {
          if (i >= band && base >= band) break;  // no later output needs the next block
          window(base + k - 1, h + (k - 1) * n);
          if (k == 1)
            std::memcpy(g, h, std::size_t(n) * sizeof(T));
          else
            ext2(g, h + (k - 1) * n, g, n);
        }
        if (i < band) {
          if (k == 0)
            std::memcpy(dst.row(y0 + i), s, std::size_t(n) * sizeof(T));
          else
            ext2(s + k * n, g, dst.row(y0 + i), n);
        }
      }
      if (base >= band) break;
      window(base + kh_ - 1, h + (kh_ - 1) * n);
      suffix(h);
      std::swap(s, h);
    }
  }

  // 3 × 3: two output rows per pass from a ring of four padded rows.
  void band_3x3(ImageView<T> dst, Index y0, Index y1) const {
    const Index n = w_ * ch_;
    T* mem = thread_scratch<T>(kScratchMorphBand, std::size_t(4 * padded_ + n));
    auto prow = [&](Index r) { return mem + ((r - y0 + 1) & 3) * padded_; };  // r >= y0 - 1
    T* spare = mem + 4 * padded_;
    pad_row(y0 - 1, prow(y0 - 1));
    pad_row(y0, prow(y0));
    for (Index y = y0; y < y1; y += 2) {
      pad_row(y + 1, prow(y + 1));
      const bool pair = y + 1 < y1;
      if (pair) pad_row(y + 2, prow(y + 2));
      rows_extreme3x3_pair<T>(max_, prow(y - 1), prow(y), prow(y + 1),
                              pair ? prow(y + 2) : prow(y + 1), dst.row(y),
                              pair ? dst.row(y + 1) : spare, n, ch_, stream_);
    }
  }

  void band_general(ImageView<T> dst, Index y0, Index y1) const {
    // A ring of kh tables: slot t % kh holds source row y0 − ay + t.
    const Index slot_el = padded_ * levels_;
    T* ring = thread_scratch<T>(kScratchMorphBand, std::size_t(slot_el * kh_));
    std::vector<T*> tables(static_cast<std::size_t>(levels_ * kh_));
    for (Index s = 0; s < kh_; ++s)
      for (int k = 0; k < levels_; ++k)
        tables[std::size_t(s * levels_ + k)] = ring + s * slot_el + k * padded_;
    auto table_of = [&](Index t) { return tables.data() + (t % kh_) * levels_; };
    auto fill = [&](Index t) {
      T* const* tab = table_of(t);
      pad_row(y0 - ay_ + t, tab[0]);
      build_table(tab);
    };
    for (Index t = 0; t < kh_ - 1; ++t) fill(t);
    for (Index y = y0; y < y1; ++y) {
      const Index t = y - y0;
      fill(t + kh_ - 1);
      T* d = dst.row(y);
      bool first = true;
      for (const ElementRun& r : runs_) {
        T* const* tab = table_of(t + r.row);
        if (first)
          lookup(tab, r.x0, r.len, d);
        else
          lookup_into(tab, r.x0, r.len, d);
        first = false;
      }
    }
  }

  ImageView<const T> src_;
  bool max_;
  Border mode_;
  T constant_;
  int ch_ = 1, levels_ = 1;
  Index w_ = 0, h_ = 0, kw_ = 1, kh_ = 1, ax_ = 0, ay_ = 0, padded_ = 0, max_len_ = 1;
  bool rect_ = false, stream_ = false;
  std::vector<ElementRun> runs_;
  std::vector<Index> col_map_;
};

}  // namespace

template <PixelType T>
void morph_filter(ImageView<const T> src, ImageView<T> dst, const StructuringElement& se,
                  bool use_max, Border mode, T constant) {
  Engine<T>(src, se, use_max, mode, constant).run(dst);
}

template void morph_filter<u8>(ImageView<const u8>, ImageView<u8>, const StructuringElement&, bool,
                               Border, u8);
template void morph_filter<u16>(ImageView<const u16>, ImageView<u16>, const StructuringElement&,
                                bool, Border, u16);
template void morph_filter<s16>(ImageView<const s16>, ImageView<s16>, const StructuringElement&,
                                bool, Border, s16);
template void morph_filter<f32>(ImageView<const f32>, ImageView<f32>, const StructuringElement&,
                                bool, Border, f32);

}  // namespace vc::imgproc::detail
