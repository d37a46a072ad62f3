// Median cut (Heckbert 1982) in the form Pillow's libImaging (Quant.c) gives it, so that the
// palettes agree: a histogram of distinct colours, boxes split by pixel count, mean colours.
//
//   1. histogram: distinct colours and their counts (with more than 65536, drop one low bit
//      of every channel at a time until there are at most 65536 cells);
//   2. a max-heap of boxes by pixel count; take the top box (boxes of one cell are dropped),
//      split it, push both halves; colours - 1 times or until no box can be split;
//   3. split: the axis of the largest range × luminance weight (77, 150, 29); walk the cells
//      sorted by that channel, highest first, until more than half the box's pixels are
//      passed; cells of the same value as the last one passed go with it; the rest are the
//      second half (or, when nothing is left, the cells of the lowest value);
//   4. palette: each leaf box (numbered depth first, the high half first) gets the mean of
//      its pixels, rounded to nearest;
//   5. each pixel: its own box's colour, unless another is strictly nearer.

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <string>

#include "checks.hpp"
#include "colour_pixels.hpp"

namespace vc::imgproc {
namespace {

struct Cell {
  std::uint8_t v[3];  // the colour with `scale` low bits dropped
  std::uint32_t count;
};

struct Box {
  std::vector<std::uint32_t> cells;  // indices into the cell list
  std::uint32_t pixels = 0;
  int left = -1, right = -1;  // children in the box list, when split
};

std::uint32_t packed(const Rgb8& c) {
  return std::uint32_t(c[0]) << 16 | std::uint32_t(c[1]) << 8 | std::uint32_t(c[2]);
}

// Pillow's binary heap (QuantHeap.c): the same sift-up and sift-down, so that boxes of equal
// pixel counts come out in the same order.
class BoxHeap {
 public:
  explicit BoxHeap(const std::vector<Box>& boxes) : boxes_(boxes), heap_(1) {}
  bool empty() const { return heap_.size() == 1; }
  void push(int b) {
    heap_.push_back(b);
    std::size_t k = heap_.size() - 1;
    while (k != 1) {
      if (cmp(b, heap_[k / 2]) <= 0) break;
      heap_[k] = heap_[k / 2];
      k >>= 1;
    }
    heap_[k] = b;
  }
  int pop() {
    const int top = heap_[1];
    const int v = heap_.back();
    heap_.pop_back();
    const std::size_t n = heap_.size() - 1;
    std::size_t k = 1;
    for (std::size_t l; k * 2 <= n; k = l) {
      l = k * 2;
      if (l < n && cmp(heap_[l], heap_[l + 1]) < 0) ++l;
      if (cmp(v, heap_[l]) > 0) break;
      heap_[k] = heap_[l];
    }
    if (n >= 1) heap_[k] = v;
    return top;
  }

 private:
  long long cmp(int a, int b) const {
    return (long long)boxes_[std::size_t(a)].pixels - (long long)boxes_[std::size_t(b)].pixels;
  }
  const std::vector<Box>& boxes_;
  std::vector<int> heap_;
};

}  // namespace

Quantised median_cut(ImageView<const u8> src, int colours) {
  constexpr std::string_view op = "median_cut";
  detail::check_palette_source(op, src);
  check_arg(colours >= 1 && colours <= 256, op, "colours",
            "must be in 1..256, not " + std::to_string(colours));
  const int ch = src.channels();
  const std::size_t n = std::size_t(src.width()) * std::size_t(src.height());

  // 1. Histogram, at the finest scale that has at most 65536 cells.
  std::vector<std::uint32_t> keys(n);
  std::size_t i = 0;
  for (Index y = 0; y < src.height(); ++y)
    for (Index x = 0; x < src.width(); ++x) keys[i++] = packed(detail::rgb_at(src.row(y), x, ch));
  int scale = 0;
  std::vector<Cell> cells;
  std::vector<std::uint32_t> sorted(n);
  for (;; ++scale) {
    // Packed keys of the scaled colours, sorted, so that equal cells are neighbours and the
    // cells come out in (r, g, b) order at this scale.
    for (i = 0; i < n; ++i) {
      const std::uint32_t k = keys[i];
      sorted[i] =
          ((k >> 16) >> scale) << 16 | (((k >> 8) & 255) >> scale) << 8 | ((k & 255) >> scale);
    }
    std::sort(sorted.begin(), sorted.end());
    cells.clear();
    for (std::uint32_t k : sorted) {
      const std::uint32_t r = k >> 16, g = (k >> 8) & 255, b = k & 255;
      if (!cells.empty() && cells.back().v[0] == r && cells.back().v[1] == g &&
          cells.back().v[2] == b) {
        ++cells.back().count;
      } else {
        cells.push_back({{std::uint8_t(r), std::uint8_t(g), std::uint8_t(b)}, 1});
      }
      if (cells.size() > 65536) break;
    }
    if (cells.size() <= 65536) break;
  }

  // 2.–3. Boxes.
  std::vector<Box> boxes(1);
  boxes[0].cells.resize(cells.size());
  std::iota(boxes[0].cells.begin(), boxes[0].cells.end(), 0u);
  boxes[0].pixels = std::uint32_t(n);
  BoxHeap heap(boxes);
  heap.push(0);
  auto range = [&](const Box& b, int axis, int& lo, int& hi) {
    lo = 255, hi = 0;
    for (std::uint32_t c : b.cells)
      lo = std::min<int>(lo, cells[c].v[axis]), hi = std::max<int>(hi, cells[c].v[axis]);
  };
  for (int splits = colours - 1; splits > 0; --splits) {
    int b = -1;
    while (!heap.empty()) {
      const int top = heap.pop();
      long long volume = 1;
      for (int a = 0; a < 3; ++a) {
        int lo, hi;
        range(boxes[std::size_t(top)], a, lo, hi);
        volume *= hi - lo + 1;
      }
      if (volume != 1) {
        b = top;
        break;
      }
    }
    if (b < 0) break;
    // The axis of the largest weighted range (the first of equal ones).
    static constexpr int weight[3] = {77, 150, 29};
    int axis = 0, best = -1;
    for (int a = 0; a < 3; ++a) {
      int lo, hi;
      range(boxes[std::size_t(b)], a, lo, hi);
      if ((hi - lo) * weight[a] > best) best = (hi - lo) * weight[a], axis = a;
    }
    std::vector<std::uint32_t> order = boxes[std::size_t(b)].cells;
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t p, std::uint32_t q) {
      return cells[p].v[axis] > cells[q].v[axis];
    });
    const std::uint32_t total = boxes[std::size_t(b)].pixels;
    std::size_t cut = 0;
    std::uint64_t left = 0;
    while (cut < order.size()) {
      left += cells[order[cut]].count;
      ++cut;
      if (left * 2 > total) break;
    }
    if (cut < order.size()) {
      const int value = cells[order[cut - 1]].v[axis];
      while (cut < order.size() && cells[order[cut]].v[axis] == value) ++cut;
    }
    if (cut == order.size()) {  // nothing on the right: the lowest value's cells go there
      const int value = cells[order.back()].v[axis];
      while (cut > 0 && cells[order[cut - 1]].v[axis] == value) --cut;
    }
    Box hi_half, lo_half;
    hi_half.cells.assign(order.begin(), order.begin() + std::ptrdiff_t(cut));
    lo_half.cells.assign(order.begin() + std::ptrdiff_t(cut), order.end());
    for (std::uint32_t c : hi_half.cells) hi_half.pixels += cells[c].count;
    lo_half.pixels = total - hi_half.pixels;
    boxes[std::size_t(b)].left = int(boxes.size());
    boxes[std::size_t(b)].right = int(boxes.size()) + 1;
    boxes[std::size_t(b)].cells.clear();
    boxes.push_back(std::move(hi_half));
    boxes.push_back(std::move(lo_half));
    heap.push(boxes[std::size_t(b)].left);
    heap.push(boxes[std::size_t(b)].right);
  }

  // 4. Leaves, depth first, high half first; each cell learns its palette entry.
  std::vector<std::uint8_t> entry_of_cell(cells.size(), 0);
  int entries = 0;
  std::vector<int> stack = {0};
  while (!stack.empty()) {
    const int b = stack.back();
    stack.pop_back();
    const Box& box = boxes[std::size_t(b)];
    if (box.left >= 0) {
      stack.push_back(box.right);
      stack.push_back(box.left);
      continue;
    }
    if (box.cells.empty()) continue;
    for (std::uint32_t c : box.cells) entry_of_cell[c] = std::uint8_t(entries);
    ++entries;
  }
  // Each pixel's cell: binary search of its scaled colour in the sorted cells.
  auto cell_of = [&](std::uint32_t key) {
    const Cell probe{{std::uint8_t((key >> 16) >> scale), std::uint8_t(((key >> 8) & 255) >> scale),
                      std::uint8_t((key & 255) >> scale)},
                     0};
    const auto it =
        std::lower_bound(cells.begin(), cells.end(), probe, [](const Cell& a, const Cell& b) {
          return std::lexicographical_compare(a.v, a.v + 3, b.v, b.v + 3);
        });
    return std::size_t(it - cells.begin());
  };
  std::vector<std::uint64_t> sum(static_cast<std::size_t>(entries) * 3, 0);
  std::vector<std::uint64_t> count(static_cast<std::size_t>(entries), 0);
  std::vector<std::uint8_t> box_of_pixel(n);
  for (i = 0; i < n; ++i) {
    const int e = entry_of_cell[cell_of(keys[i])];
    box_of_pixel[i] = std::uint8_t(e);
    sum[std::size_t(e) * 3 + 0] += keys[i] >> 16;
    sum[std::size_t(e) * 3 + 1] += (keys[i] >> 8) & 255;
    sum[std::size_t(e) * 3 + 2] += keys[i] & 255;
    ++count[std::size_t(e)];
  }
  Quantised q;
  q.palette.colours.resize(std::size_t(entries));
  for (int e = 0; e < entries; ++e)
    for (int c = 0; c < 3; ++c)
      q.palette.colours[std::size_t(e)][std::size_t(c)] = u8(int(
          0.5 + double(sum[std::size_t(e) * 3 + std::size_t(c)]) / double(count[std::size_t(e)])));

  // 5. Mapping: the own box's colour, then the others in order of their distance from it
  // (ties by index), as long as they can still be nearer (triangle inequality: d <= 4 d_own).
  const auto& pal = q.palette.colours;
  std::vector<std::vector<int>> by_distance(static_cast<std::size_t>(entries));
  for (int e = 0; e < entries; ++e) {
    auto& o = by_distance[std::size_t(e)];
    o.resize(std::size_t(entries));
    std::iota(o.begin(), o.end(), 0);
    std::stable_sort(o.begin(), o.end(), [&](int a, int b) {
      return detail::distance2(pal[std::size_t(e)], pal[std::size_t(a)]) <
             detail::distance2(pal[std::size_t(e)], pal[std::size_t(b)]);
    });
  }
  q.indices = Image<u8>(src.width(), src.height(), 1);
  i = 0;
  for (Index y = 0; y < src.height(); ++y) {
    u8* o = q.indices.row(y);
    for (Index x = 0; x < src.width(); ++x, ++i) {
      const Rgb8 c = detail::rgb_at(src.row(y), x, ch);
      const int own = box_of_pixel[i];
      int best = own, best_d = detail::distance2(c, pal[std::size_t(own)]);
      const int reach = best_d * 4;
      for (int e : by_distance[std::size_t(own)]) {
        if (detail::distance2(pal[std::size_t(own)], pal[std::size_t(e)]) > reach) break;
        const int d = detail::distance2(c, pal[std::size_t(e)]);
        if (d < best_d) best_d = d, best = e;
      }
      o[x] = u8(best);
    }
  }
  return q;
}

}  // namespace vc::imgproc
