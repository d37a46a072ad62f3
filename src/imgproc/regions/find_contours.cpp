// Suzuki–Abe border following with OpenCV 4.6's conventions (find_contours.hpp).
//
// The working image is the mask with a frame of 0 around it, one signed byte per pixel:
// 0 background, 1 foreground not yet on a followed border, and the border number NBD of the
// border that first passed the pixel (the paper's NBD), negative (bit 7 set) when that pass
// found the pixel's east neighbour to be 0 (the paper's −NBD). As in OpenCV the number is kept
// in 7 bits (2..127, then 3..127 again), so the border that a label names is found by the
// label, the bounding box of the candidates and, among several, by following the candidate's
// border again to see whether it passes the pixel. With one number per border this is the
// paper's rule; where numbers repeat it is OpenCV's, so the parents agree in every case.
#include "vc/imgproc/find_contours.hpp"

#include <cstdint>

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
  Offset origin = 0;
  Index x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // bounding box in the padded image
  int next_same_label = -1;              // the previous border with the same 7-bit number
};

class Scanner {
 public:
  Scanner(ImageView<const u8> mask, ContourMode mode, ContourApprox approx, raster::Point offset)
      : mode_(mode),
        approx_(approx),
        w_(mask.width() + 2),
        h_(mask.height() + 2),
        img_(std::size_t(w_ * h_), 0),
        n_(w_),
        offset_{offset.x - 1, offset.y - 1} {
    // Non-zero pixels are 1, inside a frame of 0.
    parallel_rows(mask.height(), mask.width(), [&](Index y0, Index y1) {
      for (Index y = y0; y < y1; ++y) {
        const u8* src = mask.row(y);
        s8* dst = img_.data() + (y + 1) * w_ + 1;
        for (Index x = 0; x < mask.width(); ++x) dst[x] = s8(src[x] != 0);
      }
    });
    head_.fill(-1);
  }

  // The raster scan (step 1 and 4 of the paper).
  void scan() {
    s8* img = img_.data();
    for (Index y = 1; y < h_ - 1; ++y) {
      s8* row = img + y * w_;
      Index lnbd = 0;  // x of the last marked pixel passed in this row; 0: the frame
      int prev = 0;
      for (Index x = 1; x < w_ - 1; ++x) {
        const int p = row[x];
        if (p == prev) continue;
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

  Contours result() const;

 private:
  bool nested() const { return mode_ == ContourMode::CComp || mode_ == ContourMode::Tree; }

  // The parent of a border met in the scan with LNBD at img[lnbd] (step 2 of the paper).
  int parent_of(bool hole, Index lnbd_x, Offset lnbd) const {
    if (!nested() || (mode_ == ContourMode::CComp && !hole) || lnbd_x <= 0) return -1;
    const Index lx = lnbd % w_, ly = lnbd / w_;
    int par = -1;
    bool found = false;
    for (int c = head_[u8(img_[std::size_t(lnbd)]) & 0x7f]; c >= 0;
         c = borders_[std::size_t(c)].next_same_label) {
      const Border& b = borders_[std::size_t(c)];
      if (lx < b.x0 || lx > b.x1 || ly < b.y0 || ly > b.y1) continue;
      if (found && passes(borders_[std::size_t(par)], lnbd)) break;
      par = c;
      found = true;
    }
    if (!found) return -1;  // unreachable: the pixel was marked by a border of its number
    const Border& b = borders_[std::size_t(par)];
    // The same kind (outer in outer's region, hole in hole's): a sibling; else the parent.
    return b.hole == hole ? b.parent : par;
  }

  // Whether border b passes the pixel img[target] (OpenCV's re-tracing of a candidate).
  bool passes(const Border& b, Offset target) const {
    int s1 = 0;
    bool hit = false;
    const bool more =
        follow_border(img_.data(), n_, b.origin, b.hole, &s1, [&](Offset i3, int, bool) {
          hit = i3 == target;
          return hit;
        });
    return more ? hit : b.origin == target;
  }

  // Follows the border starting at padded pixel (x, y), marks it and records it (step 3).
  void follow(Index y, Index x, bool hole, Offset lnbd) {
    const int parent = parent_of(hole, lnbd % w_, lnbd);
    const int nbd = nested() ? nbd_ : 2;
    if (nested()) {
      nbd_ = (nbd_ + 1) & 127;
      if (nbd_ == 0) nbd_ = 3;
    }
    Border b;
    b.hole = hole;
    b.parent = parent;
    b.origin = y * w_ + x;
    b.x0 = b.x1 = x;
    b.y0 = b.y1 = y;
    std::vector<raster::Point> pts;
    raster::Point pt{x, y};
    s8* img = img_.data();
    const s8 mark = s8(nbd), mark_east = s8(nbd | 0x80);
    int first_s = 0, prev_s = -1;
    bool started = false;
    const bool simple = approx_ == ContourApprox::Simple;
    const bool more =
        follow_border(img, n_, b.origin, hole, &first_s, [&](Offset i3, int s, bool east_zero) {
          if (!started) {
            prev_s = first_s ^ 4;  // OpenCV's start: a first step back along i1 → i0 is no turn
            started = true;
          }
          if (east_zero)
            img[i3] = mark_east;
          else if (img[i3] == 1)
            img[i3] = mark;
          if (!simple || s != prev_s) {
            pts.push_back({pt.x + offset_.x, pt.y + offset_.y});
            b.x0 = std::min(b.x0, pt.x);
            b.x1 = std::max(b.x1, pt.x);
            b.y0 = std::min(b.y0, pt.y);
            b.y1 = std::max(b.y1, pt.y);
          }
          prev_s = s;
          pt.x += kCodeDx[s];
          pt.y += kCodeDy[s];
          return false;
        });
    if (!more) {  // a single pixel
      img[b.origin] = mark_east;
      pts.push_back({pt.x + offset_.x, pt.y + offset_.y});
    }
    const int id = int(borders_.size());
    if (nested()) {
      b.next_same_label = head_[std::size_t(nbd)];
      head_[std::size_t(nbd)] = id;
    }
    borders_.push_back(b);
    points_.push_back(std::move(pts));
  }

  ContourMode mode_;
  ContourApprox approx_;
  Index w_, h_;
  std::vector<s8> img_;
  Neighbours n_;
  raster::Point offset_;
  int nbd_ = 2;
  std::array<int, 128> head_{};  // the last border given each 7-bit number
  std::vector<Border> borders_;
  std::vector<std::vector<raster::Point>> points_;
};

// OpenCV's contour tree: each border is put first among its parent's children (the frame's for
// the top level), and the tree is listed depth first, a border before its children.
Contours Scanner::result() const {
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
    out.contours.push_back(points_[std::size_t(v - 1)]);
    out.hierarchy.push_back({idx(next[std::size_t(v)]), idx(prev[std::size_t(v)]),
                             idx(first_child[std::size_t(v)]), idx(b.parent + 1)});
    out.is_hole.push_back(b.hole);
  }
  return out;
}

}  // namespace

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
