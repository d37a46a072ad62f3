#pragma once
// What the resize paths share (private to vc::imgproc): the per-axis tap tables, the ring of
// horizontal results a destination row needs, and the paths resize.cpp chooses from. Each
// path takes `simd`: false is the reference (the passes as their definitions, on the calling
// thread), true the fast path (SIMD kernels, threads), held to it bit for bit.
#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "vc/core/image.hpp"
#include "vc/core/parallel.hpp"
#include "vc/imgproc/interpolation.hpp"

namespace vc::imgproc::detail {

// Source index of each destination index's first tap and the tap weights, along one axis.
struct Axis {
  int taps = 2;
  std::vector<Index> start;  // first tap's source index (may be < 0 or beyond the edge)
  std::vector<float> wf;     // taps weights per destination index
  std::vector<int> wi;       // the same in 11-bit fixed point (u8)
};

// cv::resize's tables for Linear, Cubic, Lanczos4 and enlarging Area (bilinear weights).
// clamp_edges: OpenCV pins the position to the edge pixel (weight 0 on the neighbour) for
// the linear and area kernels along x; along y it leaves the fraction and clamps row indices.
Axis make_axis(Index src_n, Index dst_n, Interpolation interp, bool clamp_edges);

// The horizontal results of the last `k` source rows a band of destination rows used, one
// slot per row (slot r mod k): the source rows of one destination row are consecutive, so
// they never share a slot, and each is computed once while the band moves down.
template <class W>
class RowRing {
 public:
  // stride: values per slot (at least the row's values).
  RowRing(std::vector<W>& scratch, int k, Index stride) : k_(k), stride_(stride) {
    scratch.resize(std::max(scratch.size(), std::size_t(k) * std::size_t(stride)));
    data_ = scratch.data();
    held_.fill(-1);
  }
  // The horizontal result of source row r, made by fill(r, out) unless the ring holds it.
  template <class Fill>
  const W* row(Index r, const Fill& fill) {
    const std::size_t slot = std::size_t(r % k_);
    W* p = data_ + slot * std::size_t(stride_);
    if (held_[slot] != r) {
      fill(r, p);
      held_[slot] = r;
    }
    return p;
  }

 private:
  int k_;
  Index stride_;
  W* data_ = nullptr;
  std::array<Index, 8> held_;  // k <= 8 (Lanczos4)
};

// Runs band(y0, y1) over the destination rows [0, dh) in bands: one on one thread, else four
// a thread (so that a slow thread is not waited on for long), none under 2^15 values. Each
// band starts with an empty ring and so passes the source rows it shares with the band
// above again: few bands cost little of that. The result does not depend on the split.
template <class F>
void for_each_band(Index dh, Index values_per_row, const F& band) {
  const Index t = threads();
  Index rows = t <= 1 ? dh : (dh + 4 * t - 1) / (4 * t);
  rows = std::max<Index>(rows, (Index(1) << 15) / std::max<Index>(values_per_row, 1));
  parallel_for(0, dh, std::max<Index>(rows, 1), band);
}

// The paths (resize.cpp validates and chooses; dst never aliases src).
template <class T>
void resize_separable(ImageView<const T> src, ImageView<T> dst, Interpolation interp, bool simd);
template <class T>
void resize_nearest(ImageView<const T> src, ImageView<T> dst, bool simd);
// Area shrinking by integer factors fx, fy (block averages).
template <class T>
void resize_area_blocks(ImageView<const T> src, ImageView<T> dst, int fx, int fy, bool simd);
// Area shrinking by other factors (fractional coverage weights).
template <class T>
void resize_area_fractional(ImageView<const T> src, ImageView<T> dst, bool simd);

}  // namespace vc::imgproc::detail
