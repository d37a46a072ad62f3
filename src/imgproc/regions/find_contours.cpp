// Suzuki–Abe border following with OpenCV 4.6's conventions (find_contours.hpp).
//
// The paper's working image f holds 0, 1, or ±NBD, the number of the border that last marked
// the pixel (negative when that border found the pixel's east neighbour to be 0). Here it is
// split in two: a signed byte per pixel of the mask with a frame of 0 around it (0, 1, 2 =
// marked, −126 = marked with a 0 to the east: what the scan looks at, as in OpenCV), and, for
// the nested modes, the full index of the border that last marked each pixel (what the parent
// step looks at).
//
// OpenCV keeps the number in the byte's 7 bits, so numbers repeat after 125 borders, and it
// finds the border a pixel names by following again the borders of that number whose box holds
// the pixel, newest first, accepting one that passes a pixel marked −NBD only on the visit that
// saw the 0 to its east. That is the border that last marked the pixel, or, for a pixel marked
// +NBD (where only a hole can start), another border of the same blob, which gives the same
// parent. So the full index gives OpenCV's parents in one read, however many borders there are.
#include "vc/imgproc/find_contours.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <memory>

#include "checks.hpp"
#include "vc/core/error.hpp"
#include "vc/core/parallel.hpp"

namespace vc::imgproc {

namespace {

using s8 = std::int8_t;
using Offset = std::ptrdiff_t;

// Directions as OpenCV's chain code numbers them: 0 = east, counter-clockwise on the screen
// (1 north-east, 2 north, …, 7 south-east).
constexpr Index kCodeDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr Index kCodeDy[8] = {0, -1, -1, -1, 0, 1, 1, 1};

struct Neighbours {
  Offset d[16];  // the 8 neighbour offsets, twice, so that a search may run past direction 7
  explicit Neighbours(Offset stride) {
    for (int s = 0; s < 16; ++s) d[s] = kCodeDx[s & 7] + kCodeDy[s & 7] * stride;
  }
};

// Follows the border through img[i0] (steps 3.1–3.5 of the paper). The search starts at the
// known 0-neighbour: west for an outer border, east for a hole. The first non-zero neighbour
// clockwise from it is i1 (none: a single pixel, and false is returned). Then from each border
// pixel i3, entered from i2, its neighbours are searched counter-clockwise from the one after
// i2; the first non-zero one is the next pixel i4. visit(i3, s, east_is_zero) is called for each
// border pixel with the direction s of the step to i4, and whether the search examined the
// east neighbour and found it 0; it returns true to stop early. Following ends when the step
// from i1 would be taken again (i3 = i1 and i4 = i0).
template <class Visit>
bool follow_border(const s8* img, const Neighbours& n, Offset i0, bool hole, int* first_s,
                   Visit&& visit) {
  const int s_zero = hole ? 0 : 4;
  int s = s_zero;
  Offset i1;
  do {
    s = (s - 1) & 7;
    i1 = i0 + n.d[s];
  } while (img[i1] == 0 && s != s_zero);
  if (s == s_zero) return false;
  *first_s = s;
  Offset i3 = i0;
  for (;;) {
    const int s_back = s;  // the direction from i3 to i2, which is non-zero
    Offset i4;
    do i4 = i3 + n.d[++s];
    while (img[i4] == 0);
    s &= 7;
    // Directions s_back + 1 .. s were 0; the east one (0 = 8) among them when 1 <= s <= s_back.
    if (visit(i3, s, unsigned(s - 1) < unsigned(s_back))) return true;
    if (i4 == i0 && i3 == i1) return true;
    i3 = i4;
    s = (s + 4) & 7;
  }
}

struct Border {
  bool hole = false;
  int parent = -1;  // index of the parent border, −1 for the frame
};

class Scanner {
 public:
  Scanner(ImageView<const u8> mask, ContourMode mode, ContourApprox approx, raster::Point offset)
      : mode_(mode),
        approx_(approx),
        w_(mask.width() + 2),
        h_(mask.height() + 2),
        // 8 bytes of slack: the scan reads the rows 8 bytes at a time.
        img_(new s8[std::size_t(w_ * h_ + 8)]),
        // Read only where a border has written it: left uninitialised.
        named_(mode == ContourMode::CComp || mode == ContourMode::Tree
                   ? new int[std::size_t(w_ * h_)]
                   : nullptr),
        n_(w_),
        offset_{offset.x - 1, offset.y - 1} {
    // Non-zero pixels are 1, inside a frame of 0.
    s8* img = img_.get();
    std::memset(img, 0, std::size_t(w_));
    std::memset(img + (h_ - 1) * w_, 0, std::size_t(w_ + 8));
    parallel_rows(mask.height(), mask.width(), [&](Index y0, Index y1) {
      for (Index y = y0; y < y1; ++y) {
        const u8* src = mask.row(y);
        s8* dst = img + (y + 1) * w_;
        dst[0] = dst[w_ - 1] = 0;
        for (Index x = 0; x < mask.width(); ++x) dst[x + 1] = s8(src[x] != 0);
      }
    });
  }

  // The raster scan (step 1 and 4 of the paper).
  void scan() {
    s8* img = img_.get();
    for (Index y = 1; y < h_ - 1; ++y) {
      s8* row = img + y * w_;
      Index lnbd = 0;  // x of the last marked pixel passed in this row; 0: the frame
      int prev = 0;
      for (Index x = 1;; ++x) {
        x = next_change(row, x, w_ - 1, prev);
        if (x >= w_ - 1) break;
        const int p = row[x];
        const bool outer = prev == 0 && p == 1;
        const bool hole = !outer && p == 0 && prev >= 1;
        if (outer || hole) {
          if (hole && prev >= 2) lnbd = x - 1;
          const bool skip = mode_ == ContourMode::External && (hole || row[lnbd] > 0);
          if (!skip) {
            follow(y, x - Index(hole), hole, y * w_ + lnbd);
            lnbd = x - Index(hole);
            prev = row[x];
            continue;
          }
        }
        prev = p;
        if (p != 0 && p != 1) lnbd = x;
      }
    }
  }

  Contours result();

 private:
  // The first x' >= x (below end) with row[x'] != value, else end; 8 pixels at a time.
  static Index next_change(const s8* row, Index x, Index end, int value) {
    if constexpr (std::endian::native == std::endian::little) {
      const std::uint64_t pattern = 0x0101010101010101ull * u8(value);
      for (; x < end; x += 8) {
        std::uint64_t v;
        std::memcpy(&v, row + x, 8);
        v ^= pattern;
        if (v != 0) return std::min(end, x + std::countr_zero(v) / 8);
      }
      return end;
    }
    while (x < end && row[x] == value) ++x;
    return x;
  }

  bool nested() const { return mode_ == ContourMode::CComp || mode_ == ContourMode::Tree; }

  // The parent of a border met in the scan with LNBD at img[lnbd] (step 2 of the paper).
  int parent_of(bool hole, Index lnbd_x, Offset lnbd) const {
    if (!nested() || (mode_ == ContourMode::CComp && !hole) || lnbd_x <= 0) return -1;
    const Border& b = borders_[std::size_t(named_[lnbd])];
    // The same kind (outer in outer's region, hole in hole's): a sibling; else the parent.
    return b.hole == hole ? b.parent : named_[lnbd];
  }

  // Follows the border starting at padded pixel (x, y), marks it and records it (step 3).
  void follow(Index y, Index x, bool hole, Offset lnbd) {
    const int parent = parent_of(hole, lnbd % w_, lnbd);
    Border b;
    b.hole = hole;
    b.parent = parent;
    const Offset origin = y * w_ + x;
    const int id = int(borders_.size());
    int* named = named_.get();
    std::vector<raster::Point>& pts = scratch_;  // grown once, copied out at its final size
    pts.clear();
    raster::Point pt{x, y};
    s8* img = img_.get();
    constexpr s8 mark = 2, mark_east = s8(2 | 0x80);
    int first_s = 0, prev_s = -1;
    bool started = false;
    const bool simple = approx_ == ContourApprox::Simple;
    const bool more =
        follow_border(img, n_, origin, hole, &first_s, [&](Offset i3, int s, bool east_zero) {
          if (!started) {
            prev_s = first_s ^ 4;  // OpenCV's start: a first step back along i1 → i0 is no turn
            started = true;
          }
          if (east_zero || img[i3] == 1) {
            img[i3] = east_zero ? mark_east : mark;
            if (named) named[i3] = id;
          }
          if (!simple || s != prev_s) pts.push_back({pt.x + offset_.x, pt.y + offset_.y});
          prev_s = s;
          pt.x += kCodeDx[s];
          pt.y += kCodeDy[s];
          return false;
        });
    if (!more) {  // a single pixel
      img[origin] = mark_east;
      if (named) named[origin] = id;
      pts.push_back({pt.x + offset_.x, pt.y + offset_.y});
    }
    borders_.push_back(b);
    points_.emplace_back(pts.begin(), pts.end());
  }

  ContourMode mode_;
  ContourApprox approx_;
  Index w_, h_;
  std::unique_ptr<s8[]> img_;
  std::unique_ptr<int[]> named_;  // per marked pixel: the border that last marked it
  Neighbours n_;
  raster::Point offset_;
  std::vector<Border> borders_;
  std::vector<std::vector<raster::Point>> points_;
  std::vector<raster::Point> scratch_;
};

// OpenCV's contour tree: each border is put first among its parent's children (the frame's for
// the top level), and the tree is listed depth first, a border before its children.
Contours Scanner::result() {
  const int n = int(borders_.size());
  // Node 0 is the frame, border k is node k + 1.
  std::vector<int> first_child(std::size_t(n + 1), -1), next(std::size_t(n + 1), -1),
      prev(std::size_t(n + 1), -1);
  for (int k = 0; k < n; ++k) {
    const int node = k + 1, par = borders_[std::size_t(k)].parent + 1;
    next[std::size_t(node)] = first_child[std::size_t(par)];
    if (next[std::size_t(node)] >= 0) prev[std::size_t(next[std::size_t(node)])] = node;
    first_child[std::size_t(par)] = node;
  }
  std::vector<int> order;  // nodes, depth first
  std::vector<int> index(std::size_t(n + 1), -1);
  order.reserve(std::size_t(n));
  for (int v = first_child[0]; v > 0;) {
    index[std::size_t(v)] = int(order.size());
    order.push_back(v);
    if (first_child[std::size_t(v)] > 0) {
      v = first_child[std::size_t(v)];
      continue;
    }
    while (v > 0 && next[std::size_t(v)] < 0) v = borders_[std::size_t(v - 1)].parent + 1;
    if (v > 0) v = next[std::size_t(v)];
  }
  Contours out;
  out.contours.reserve(std::size_t(n));
  out.hierarchy.reserve(std::size_t(n));
  out.is_hole.reserve(std::size_t(n));
  auto idx = [&](int node) { return node > 0 ? index[std::size_t(node)] : -1; };
  for (int v : order) {
    const Border& b = borders_[std::size_t(v - 1)];
    out.contours.push_back(std::move(points_[std::size_t(v - 1)]));
    out.hierarchy.push_back({idx(next[std::size_t(v)]), idx(prev[std::size_t(v)]),
                             idx(first_child[std::size_t(v)]), idx(b.parent + 1)});
    out.is_hole.push_back(b.hole);
  }
  return out;
}

}  // namespace

std::optional<ContourMode> parse_contour_mode(std::string_view name) {
  if (name == "external") return ContourMode::External;
  if (name == "list") return ContourMode::List;
  if (name == "ccomp") return ContourMode::CComp;
  if (name == "tree") return ContourMode::Tree;
  return std::nullopt;
}

std::optional<ContourApprox> parse_contour_approx(std::string_view name) {
  if (name == "none") return ContourApprox::None;
  if (name == "simple") return ContourApprox::Simple;
  return std::nullopt;
}

Contours find_contours(ImageView<const u8> mask, ContourMode mode, ContourApprox approx,
                       raster::Point offset) {
  const char* op = "find_contours";
  detail::check_not_empty(op, mask, "mask");
  detail::check_channels(op, mask, 1, 1, "mask");
  check_arg(mask.width() < (Index(1) << 30) / mask.height(), op, "mask", "has 2^30 pixels or more");
  Scanner scanner(mask, mode, approx, offset);
  scanner.scan();
  return scanner.result();
}

}  // namespace vc::imgproc
