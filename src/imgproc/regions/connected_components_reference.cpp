// The course's two-pass labelling: provisional labels with an equivalence table, then the
// final numbers (in OpenCV's order) and the statistics, pixel by pixel on one thread.
#include <algorithm>
#include <limits>
#include <numeric>
#include <string>

#include "checks.hpp"
#include "regions/component_stats.hpp"
#include "vc/imgproc/connected_components.hpp"

namespace vc::imgproc::detail {

namespace {

// The equivalence table: parent[l] is a smaller equivalent label, parent[l] == l for a class's
// representative (its smallest label).
struct Equivalences {
  std::vector<std::int64_t> parent{0};
  std::int64_t add() {
    parent.push_back(std::int64_t(parent.size()));
    return parent.back();
  }
  std::int64_t find(std::int64_t l) {
    while (parent[std::size_t(l)] != l) l = parent[std::size_t(l)];
    return l;
  }
  void join(std::int64_t a, std::int64_t b) {
    a = find(a);
    b = find(b);
    if (a < b) parent[std::size_t(b)] = a;
    if (b < a) parent[std::size_t(a)] = b;
  }
};

}  // namespace

template <class L>
Index connected_components_reference(ImageView<const u8> src, ImageView<L> labels,
                                     Connectivity connectivity,
                                     std::vector<ComponentStats>* stats) {
  const char* op = "connected_components";
  check_components_args(op, src, labels, connectivity);
  const Index w = src.width(), h = src.height();
  // Pass 1: each foreground pixel takes the smallest label among its neighbours already
  // scanned (W and N; with 8-connectivity also NW and NE), or a new one; the labels it sees
  // are recorded as equivalent.
  std::vector<std::int64_t> provisional(std::size_t(w * h), 0);
  auto at = [&](Index x, Index y) -> std::int64_t& { return provisional[std::size_t(y * w + x)]; };
  Equivalences eq;
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w; ++x) {
      if (!src.at(x, y)) continue;
      std::int64_t seen[4];
      int n = 0;
      auto look = [&](Index nx, Index ny) {
        if (nx >= 0 && nx < w && ny >= 0 && at(nx, ny)) seen[n++] = at(nx, ny);
      };
      look(x - 1, y);
      look(x, y - 1);
      if (connectivity == Connectivity::Eight) {
        look(x - 1, y - 1);
        look(x + 1, y - 1);
      }
      if (n == 0) {
        at(x, y) = eq.add();
        continue;
      }
      std::int64_t m = *std::min_element(seen, seen + n);
      for (int i = 0; i < n; ++i) eq.join(m, seen[i]);
      at(x, y) = m;
    }
  // Pass 2: final numbers, given to the classes in the order their first pixel (4) or first
  // 2×2 block (8) comes in a raster scan.
  std::vector<std::int64_t> final_label(eq.parent.size(), -1);
  final_label[0] = 0;
  std::int64_t next = 1;
  auto number = [&](Index x, Index y) {
    const std::int64_t p = at(x, y);
    if (!p) return;
    const std::int64_t r = eq.find(p);
    if (final_label[std::size_t(r)] < 0) final_label[std::size_t(r)] = next++;
  };
  if (connectivity == Connectivity::Eight) {
    for (Index by = 0; by < h; by += 2)
      for (Index bx = 0; bx < w; bx += 2)
        for (Index y = by; y < std::min(by + 2, h); ++y)
          for (Index x = bx; x < std::min(bx + 2, w); ++x) number(x, y);
  } else {
    for (Index y = 0; y < h; ++y)
      for (Index x = 0; x < w; ++x) number(x, y);
  }
  check_label_count<L>(op, next);
  std::vector<StatsAccumulator> acc(static_cast<std::size_t>(next));
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w; ++x) {
      const std::int64_t p = at(x, y);
      const std::int64_t l = p ? final_label[std::size_t(eq.find(p))] : 0;
      labels.at(x, y) = L(l);
      acc[std::size_t(l)].add_run(x, x + 1, y);
    }
  if (stats) {
    stats->resize(std::size_t(next));
    for (std::size_t l = 0; l < acc.size(); ++l) (*stats)[l] = acc[l].finish();
  }
  return Index(next);
}

template Index connected_components_reference<s32>(ImageView<const u8>, ImageView<s32>,
                                                   Connectivity, std::vector<ComponentStats>*);
template Index connected_components_reference<u16>(ImageView<const u8>, ImageView<u16>,
                                                   Connectivity, std::vector<ComponentStats>*);

}  // namespace vc::imgproc::detail
