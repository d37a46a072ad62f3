// Run-based connected-component labelling (He, Chao & Suzuki 2008) in parallel stripes, with
// OpenCV 4.6's label order and statistics summed per run.
//
// 1. Stripes of kStripeRows rows (an even number, so no 2×2 block straddles two stripes), in
//    parallel: each row becomes runs [x0, x1) of foreground pixels (from a bit mask, 64 pixels
//    per word); each run is joined by union-find to the runs of the row above that it touches
//    (8-connectivity: overlapping or diagonally adjacent; 4: overlapping). Parents always
//    point to smaller indices, so one forward pass numbers the stripe's pieces ("slots", in
//    the raster order of their first run) and sums each slot's statistics.
// 2. One thread: the pieces that touch across each stripe boundary are joined (union-find over
//    all slots, smaller slot wins), then one forward pass points every slot at its root. A
//    component's root is its first piece in raster order, which lies in its first stripe.
// 3. In parallel: each stripe numbers the components whose root it holds, in OpenCV's order
//    (first 2×2 block, or first pixel), from a base given by the counts of the stripes above;
//    then writes the label rows. The numbering depends on nothing but the image, so the labels
//    are the same at any thread count (and equal the reference's).
#include <algorithm>
#include <bit>
#include <cstdint>
#include <vector>

#include "regions/component_stats.hpp"
#include "regions/nonzero_bits.hpp"
#include "vc/core/parallel.hpp"
#include "vc/imgproc/connected_components.hpp"

namespace vc::imgproc {

namespace {

constexpr Index kStripeRows = 128;

struct Run {
  std::int32_t x0, x1;
};

struct Stripe {
  Index y0 = 0, y1 = 0;
  std::vector<Run> runs;
  std::vector<std::int32_t> row_start;  // runs of row y0 + r: [row_start[r], row_start[r + 1])
  std::vector<std::int32_t> slot;       // run -> its piece (local slot)
  std::vector<std::uint64_t> bits;      // one row's foreground mask
  std::vector<detail::StatsAccumulator> slot_stats;
  detail::StatsAccumulator background;
  std::int32_t slots = 0;
  std::int32_t slot_base = 0;  // global index of slot 0
  std::int32_t label_base = 0, labels = 0;
};

// The working memory of a call, kept by the calling thread for its next call: freed at the end
// of every call, glibc handed it back to the kernel and the next call page-faulted it in again
// (30 % of the time of a call on 1080p noise). Results never depend on it; a workspace grown
// past kKeepBytes is freed after the call.
struct Workspace {
  std::vector<Stripe> stripes;
  std::vector<std::int32_t> root, lab;  // per slot, global numbering
  std::vector<detail::StatsAccumulator> acc;
  std::size_t bytes() const {
    std::size_t b =
        (root.capacity() + lab.capacity()) * 4 + acc.capacity() * sizeof(detail::StatsAccumulator);
    for (const Stripe& s : stripes)
      b += s.runs.capacity() * sizeof(Run) + (s.row_start.capacity() + s.slot.capacity()) * 4 +
           s.slot_stats.capacity() * sizeof(detail::StatsAccumulator);
    return b;
  }
};
constexpr std::size_t kKeepBytes = std::size_t(256) << 20;

// Union-find over indices whose parents are never larger than themselves.
template <class I>
I find_root(std::vector<I>& parent, I i) {
  while (parent[std::size_t(i)] != i) {
    const I p = parent[std::size_t(i)];
    parent[std::size_t(i)] = parent[std::size_t(p)];  // path halving
    i = p;
  }
  return i;
}
template <class I>
void unite(std::vector<I>& parent, I a, I b) {
  a = find_root(parent, a);
  b = find_root(parent, b);
  if (a < b) parent[std::size_t(b)] = a;
  if (b < a) parent[std::size_t(a)] = b;
}

// Calls touch(i, j) for every run i of `cur` and run j of `prev` that are connected.
// reach = 1 for 8-connectivity (diagonal neighbours), 0 for 4.
template <class F>
void for_each_touching(const Run* prev, std::int32_t np, const Run* cur, std::int32_t nc,
                       std::int32_t reach, F&& touch) {
  std::int32_t j = 0;
  for (std::int32_t i = 0; i < nc; ++i) {
    const std::int32_t lo = cur[i].x0 - reach, hi = cur[i].x1 + reach;
    while (j < np && prev[j].x1 <= lo) ++j;
    std::int32_t k = j;
    while (k < np && prev[k].x0 < hi) touch(i, k++);
    if (k > j) j = k - 1;  // the last one may touch the next run of cur too
  }
}

// The background pixels of row y (every pixel not in one of its n runs) into background.
void add_background(const Run* runs, std::size_t n, Index width, Index y,
                    detail::StatsAccumulator& background) {
  Index fg = 0;
  std::int64_t fg_sum_x = 0;
  for (std::size_t i = 0; i < n; ++i) {
    fg += runs[i].x1 - runs[i].x0;
    fg_sum_x += std::int64_t(runs[i].x0 + runs[i].x1 - 1) * (runs[i].x1 - runs[i].x0) / 2;
  }
  const Index bg = width - fg;
  if (bg == 0) return;
  background.area += bg;
  background.sum_x += std::int64_t(width - 1) * width / 2 - fg_sum_x;
  background.sum_y += std::int64_t(y) * bg;
  const Index left = n && runs[0].x0 == 0 ? runs[0].x1 : 0;
  const Index right = n && runs[n - 1].x1 == width ? runs[n - 1].x0 - 1 : width - 1;
  background.left = std::min(background.left, std::int32_t(left));
  background.right = std::max(background.right, std::int32_t(right));
  background.top = std::min(background.top, std::int32_t(y));
  background.bottom = std::max(background.bottom, std::int32_t(y));
}

// Appends the runs of one row: the transitions of its bit mask, 64 pixels per word.
void runs_of_row(const u8* row, Index width, std::vector<std::uint64_t>& bits,
                 std::vector<Run>& runs, detail::StatsAccumulator* background, Index y) {
  detail::nonzero_bits(row, width, bits.data());
  const std::size_t first = runs.size();
  bool in = false;
  std::uint64_t carry = 0;
  std::int32_t start = 0;
  const Index words = (width + 63) / 64;
  for (Index k = 0; k < words; ++k) {
    const std::uint64_t w = bits[std::size_t(k)];
    std::uint64_t t = w ^ ((w << 1) | carry);
    carry = w >> 63;
    while (t) {
      const std::int32_t x = std::int32_t(k * 64 + std::countr_zero(t));
      if (in)
        runs.push_back({start, x});
      else
        start = x;
      in = !in;
      t &= t - 1;
    }
  }
  if (in) runs.push_back({start, std::int32_t(width)});
  if (background) add_background(runs.data() + first, runs.size() - first, width, y, *background);
}

void label_stripe_runs(ImageView<const u8> src, Stripe& s, std::int32_t reach, bool want_stats) {
  const Index w = src.width();
  s.bits.resize(std::size_t((w + 63) / 64));
  s.runs.clear();
  s.row_start.assign(1, 0);
  s.background = {};
  s.slots = 0;
  s.labels = 0;
  for (Index y = s.y0; y < s.y1; ++y) {
    runs_of_row(src.row(y), w, s.bits, s.runs, want_stats ? &s.background : nullptr, y);
    s.row_start.push_back(std::int32_t(s.runs.size()));
  }
  // Union-find in the slot array itself: parent[i] <= i always.
  std::vector<std::int32_t>& parent = s.slot;
  parent.resize(s.runs.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = std::int32_t(i);
  for (Index r = 1; r < s.y1 - s.y0; ++r) {
    const std::int32_t pb = s.row_start[std::size_t(r - 1)], cb = s.row_start[std::size_t(r)];
    const std::int32_t ce = s.row_start[std::size_t(r + 1)];
    for_each_touching(s.runs.data() + pb, cb - pb, s.runs.data() + cb, ce - cb, reach,
                      [&](std::int32_t i, std::int32_t j) { unite(parent, cb + i, pb + j); });
  }
  // Forward pass, in place: entries before i already hold slots, and parent[i] < i unless i is
  // a root, so the slot of parent[i] is its root's.
  for (std::size_t i = 0; i < parent.size(); ++i) {
    const std::int32_t p = parent[i];
    parent[i] = p == std::int32_t(i) ? s.slots++ : parent[std::size_t(p)];
  }
  if (!want_stats) return;
  s.slot_stats.assign(std::size_t(s.slots), {});
  for (Index r = 0; r < s.y1 - s.y0; ++r)
    for (std::int32_t i = s.row_start[std::size_t(r)]; i < s.row_start[std::size_t(r + 1)]; ++i)
      s.slot_stats[std::size_t(s.slot[std::size_t(i)])].add_run(
          s.runs[std::size_t(i)].x0, s.runs[std::size_t(i)].x1, s.y0 + r);
}

// Calls f(run index) for the runs of the stripe in the order of their first 2×2 block: row
// pairs top to bottom, and within a pair the runs of both rows merged by x0 / 2.
template <class F>
void for_each_run_by_block(const Stripe& s, F&& f) {
  const Index rows = s.y1 - s.y0;
  for (Index r = 0; r < rows; r += 2) {
    std::int32_t a = s.row_start[std::size_t(r)], ae = s.row_start[std::size_t(r + 1)];
    std::int32_t b = ae, be = s.row_start[std::size_t(std::min(r + 2, rows))];
    while (a < ae || b < be) {
      if (b >= be || (a < ae && s.runs[std::size_t(a)].x0 / 2 <= s.runs[std::size_t(b)].x0 / 2))
        f(a++);
      else
        f(b++);
    }
  }
}

template <class L>
void write_label_rows(ImageView<L> labels, const Stripe& s, const std::vector<std::int32_t>& lab) {
  const Index w = labels.width();
  for (Index r = 0; r < s.y1 - s.y0; ++r) {
    L* d = labels.row(s.y0 + r);
    Index x = 0;
    for (std::int32_t i = s.row_start[std::size_t(r)]; i < s.row_start[std::size_t(r + 1)]; ++i) {
      const Run run = s.runs[std::size_t(i)];
      std::fill(d + x, d + run.x0, L(0));
      std::fill(d + run.x0, d + run.x1, L(lab[std::size_t(s.slot_base + s.slot[std::size_t(i)])]));
      x = run.x1;
    }
    std::fill(d + x, d + w, L(0));
  }
}

}  // namespace

template <class L>
Index connected_components(ImageView<const u8> src, ImageView<L> labels, Connectivity connectivity,
                           std::vector<ComponentStats>* stats) {
  const char* op = "connected_components";
  detail::check_components_args(op, src, labels, connectivity);
  const Index h = src.height();
  const std::int32_t reach = connectivity == Connectivity::Eight ? 1 : 0;
  thread_local Workspace ws;
  std::vector<Stripe>& stripes = ws.stripes;
  stripes.resize(std::size_t((h + kStripeRows - 1) / kStripeRows));
  for (std::size_t i = 0; i < stripes.size(); ++i) {
    stripes[i].y0 = Index(i) * kStripeRows;
    stripes[i].y1 = std::min(h, stripes[i].y0 + kStripeRows);
  }
  parallel_for(0, Index(stripes.size()), 1, [&](Index b, Index e) {
    for (Index i = b; i < e; ++i)
      label_stripe_runs(src, stripes[std::size_t(i)], reach, stats != nullptr);
  });

  // 2. Stitch the stripes: union-find over every piece, smaller (earlier) piece wins. Slots are
  // fewer than half the pixels, and images of 2^31 pixels or more are refused, so int32 holds
  // their numbers.
  std::int32_t total = 0;
  for (Stripe& s : stripes) {
    s.slot_base = total;
    total += s.slots;
  }
  std::vector<std::int32_t>& root = ws.root;
  root.resize(std::size_t(total));
  for (std::size_t i = 0; i < root.size(); ++i) root[i] = std::int32_t(i);
  for (std::size_t k = 1; k < stripes.size(); ++k) {
    const Stripe &up = stripes[k - 1], &down = stripes[k];
    const std::int32_t ub = up.row_start[up.row_start.size() - 2];
    const std::int32_t nu = up.row_start.back() - ub, nd = down.row_start[1];
    for_each_touching(up.runs.data() + ub, nu, down.runs.data(), nd, reach,
                      [&](std::int32_t i, std::int32_t j) {
                        unite(root, down.slot_base + down.slot[std::size_t(i)],
                              up.slot_base + up.slot[std::size_t(ub + j)]);
                      });
  }
  for (std::size_t i = 0; i < root.size(); ++i) root[i] = root[std::size_t(root[i])];

  // 3. Number the components whose root each stripe holds, in OpenCV's order.
  for (Stripe& s : stripes)
    for (std::int32_t g = s.slot_base; g < s.slot_base + s.slots; ++g)
      s.labels += root[std::size_t(g)] == g;
  std::int64_t count = 1;
  for (Stripe& s : stripes) {
    s.label_base = std::int32_t(count);
    count += s.labels;
  }
  detail::check_label_count<L>(op, count);
  std::vector<std::int32_t>& lab = ws.lab;  // at roots first, then at every slot
  lab.assign(std::size_t(total), 0);
  parallel_for(0, Index(stripes.size()), 1, [&](Index b, Index e) {
    for (Index k = b; k < e; ++k) {
      const Stripe& s = stripes[std::size_t(k)];
      std::int32_t next = s.label_base;
      if (connectivity == Connectivity::Eight) {
        // A component's first block may be in a piece other than its root piece (a U open
        // at the top joins in a later row): number at the first run of any of its pieces.
        for_each_run_by_block(s, [&](std::int32_t i) {
          const std::int32_t r = root[std::size_t(s.slot_base + s.slot[std::size_t(i)])];
          if (r >= s.slot_base && lab[std::size_t(r)] == 0) lab[std::size_t(r)] = next++;
        });
      } else {  // slots are in the raster order of their first run
        for (std::int32_t g = s.slot_base; g < s.slot_base + s.slots; ++g)
          if (root[std::size_t(g)] == g) lab[std::size_t(g)] = next++;
      }
    }
  });
  parallel_for(0, Index(stripes.size()), 1, [&](Index b, Index e) {
    for (Index k = b; k < e; ++k) {
      const Stripe& s = stripes[std::size_t(k)];
      for (std::int32_t g = s.slot_base; g < s.slot_base + s.slots; ++g)
        if (root[std::size_t(g)] != g) lab[std::size_t(g)] = lab[std::size_t(root[std::size_t(g)])];
      write_label_rows(labels, s, lab);
    }
  });

  if (stats) {
    std::vector<detail::StatsAccumulator>& acc = ws.acc;
    acc.assign(std::size_t(count), {});
    for (const Stripe& s : stripes) {
      acc[0].add(s.background);
      for (std::int32_t i = 0; i < s.slots; ++i)
        acc[std::size_t(lab[std::size_t(s.slot_base + i)])].add(s.slot_stats[std::size_t(i)]);
    }
    stats->resize(std::size_t(count));
    for (std::size_t l = 0; l < acc.size(); ++l) (*stats)[l] = acc[l].finish();
  }
  if (ws.bytes() > kKeepBytes) ws = Workspace{};
  return Index(count);
}

Components connected_components(ImageView<const u8> src, Connectivity connectivity) {
  detail::check_not_empty("connected_components", src);
  Components c;
  c.labels = Image<s32>(src.width(), src.height(), 1);
  c.count = connected_components<s32>(src, c.labels.view(), connectivity, &c.stats);
  return c;
}

template Index connected_components<s32>(ImageView<const u8>, ImageView<s32>, Connectivity,
                                         std::vector<ComponentStats>*);
template Index connected_components<u16>(ImageView<const u8>, ImageView<u16>, Connectivity,
                                         std::vector<ComponentStats>*);

}  // namespace vc::imgproc
