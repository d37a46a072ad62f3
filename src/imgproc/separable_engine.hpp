#pragma once
// The separable-filter engine (private to vc::imgproc): OpenCV's FilterEngine idea. It owns
// border handling for every separable filter: for each output row band (vc::parallel_rows,
// fixed chunks, so any thread count gives the same bytes) it pads each needed source row
// horizontally (border_index per column), runs a row pass into a wider intermediate type W,
// keeps the last kh filtered rows in a ring, and runs a column pass over them into D.
// Rows above/below the image are mapped with border_index too; Constant borders use a row
// of border_value.
//
// RowOp:  row_op(const P* padded, W* out, Index n)          n = width × channels outputs,
//         out[i] = Σ_t kx[t] · padded[i + t · channels]
// ColOp:  col_op(const W* const* rows, D* out, Index n)     rows[t] is the row for tap t.
// ToPad:  to_pad(const S* src, P* pad, Index n)             element conversion S -> P.

#include <algorithm>
#include <vector>

#include "vc/core/border.hpp"
#include "vc/core/image.hpp"
#include "vc/core/parallel.hpp"

namespace vc::imgproc::detail {

struct SeparableGeometry {
  Index kw = 1, kh = 1;  // taps of the row and column passes
  Index ax = 0, ay = 0;  // anchors
  Border border = Border::Reflect101;
};

// Elements between ring rows of n elements of W: whole cache lines, an odd number of them.
template <class W>
Index ring_row_stride(Index n) {
  constexpr Index line = 64 / Index(sizeof(W));
  Index lines = (n + line - 1) / line;
  if (lines % 2 == 0) ++lines;
  return lines * line;
}

template <class S, class P, class W, class D, class ToPad, class RowOp, class ColOp>
void run_separable(ImageView<const S> src, ImageView<D> dst, const SeparableGeometry& g,
                   P border_value, const ToPad& to_pad, const RowOp& row_op, const ColOp& col_op) {
  const Index width = src.width(), height = src.height();
  const int ch = src.channels();
  const Index n = width * ch;
  const Index pad_len = (width + g.kw - 1) * ch;
  // Column map of the padded row: padded column j holds source column border_index(j - ax).
  std::vector<Index> col_map(static_cast<std::size_t>(width + g.kw - 1));
  for (Index j = 0; j < width + g.kw - 1; ++j)
    col_map[std::size_t(j)] = border_index(j - g.ax, width, g.border);
  const Index left = std::min(g.ax, width + g.kw - 1);

  // Bands of at least 8·kh rows keep the kh - 1 extra row passes per band below 1/8.
  const Index grain = std::max({Index(16), 8 * g.kh, (Index(1) << 16) / std::max(n, Index(1))});
  parallel_for(0, height, grain, [&](Index y0, Index y1) {
    std::vector<P> pad(static_cast<std::size_t>(pad_len));
    // Ring rows an odd number of cache lines apart: rows a multiple of 4 KiB apart (a 4096-wide
    // u16 row) map to the same L1 sets, and the column pass reads kh of them at once.
    const Index ring_stride = ring_row_stride<W>(n);
    std::vector<W> ring(static_cast<std::size_t>(ring_stride * g.kh));
    std::vector<const W*> rows(static_cast<std::size_t>(g.kh));
    auto filter_row = [&](Index r, W* out) {
      const Index sr = border_index(r, height, g.border);
      if (sr < 0) {
        std::fill(pad.begin(), pad.end(), border_value);
      } else {
        // Interior: converted straight into place; the few border columns through the map.
        P* mid = pad.data() + left * ch;
        to_pad(src.row(sr), mid, n);
        for (Index j = 0; j < width + g.kw - 1; ++j) {
          if (j >= left && j < left + width) {
            j = left + width - 1;
            continue;
          }
          const Index sc = col_map[std::size_t(j)];
          for (int c = 0; c < ch; ++c)
            pad[std::size_t(j * ch + c)] = sc < 0 ? border_value : mid[sc * ch + c];
        }
      }
      row_op(pad.data(), out, n);
    };
    // Source row r lives in ring slot r mod kh (r may be negative: shift to non-negative).
    const Index shift = g.kh * (1 + (g.ay + g.kh) / g.kh);
    auto slot = [&](Index r) { return ring.data() + ((r + shift) % g.kh) * ring_stride; };
    for (Index t = 0; t < g.kh - 1; ++t) filter_row(y0 - g.ay + t, slot(y0 - g.ay + t));
    for (Index y = y0; y < y1; ++y) {
      const Index last = y - g.ay + g.kh - 1;
      filter_row(last, slot(last));
      for (Index t = 0; t < g.kh; ++t) rows[std::size_t(t)] = slot(y - g.ay + t);
      col_op(rows.data(), dst.row(y), n);
    }
  });
}

}  // namespace vc::imgproc::detail
