#pragma once
// Pieces shared by the labelling paths: argument checks and the exact statistics
// accumulator (integer sums, so any order of runs gives the same centroid bits).
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>

#include "checks.hpp"
#include "vc/imgproc/connected_components.hpp"

namespace vc::imgproc::detail {

template <class L>
void check_components_args(const char* op, ImageView<const u8> src, ImageView<L> labels,
                           Connectivity connectivity) {
  static_assert(std::is_same_v<L, s32> || std::is_same_v<L, u16>, "labels are s32 or u16");
  check_not_empty(op, src);
  check_channels(op, src, 1, 1);
  check_dst(op, src, labels, 1);
  check_arg(connectivity == Connectivity::Four || connectivity == Connectivity::Eight, op,
            "connectivity", "must be 4 or 8");
  // Runs, pieces and labels are numbered in 32 bits.
  check_arg(src.width() < (Index(1) << 31) && src.width() * src.height() < (Index(1) << 31), op,
            "src", "has 2^31 pixels or more");
}

// count labels (background included) must fit the label type.
template <class L>
void check_label_count(const char* op, std::int64_t count) {
  if (count - 1 > std::int64_t(std::numeric_limits<L>::max()))
    throw Error(ErrorCode::LimitExceeded, op, "labels",
                std::to_string(count - 1) + " components do not fit " +
                    (std::is_same_v<L, u16> ? "u16" : "s32") + " labels");
}

// 40 bytes: one per piece of every component in the fast path, so it is kept small.
struct StatsAccumulator {
  std::int64_t area = 0, sum_x = 0, sum_y = 0;
  std::int32_t left = std::numeric_limits<std::int32_t>::max(), right = -1;
  std::int32_t top = std::numeric_limits<std::int32_t>::max(), bottom = -1;

  // The pixels x0..x1-1 of row y.
  void add_run(Index x0, Index x1, Index y) {
    const std::int64_t n = x1 - x0;
    area += n;
    sum_x += (x0 + x1 - 1) * n / 2;
    sum_y += y * n;
    left = std::min(left, std::int32_t(x0));
    right = std::max(right, std::int32_t(x1 - 1));
    top = std::min(top, std::int32_t(y));
    bottom = std::max(bottom, std::int32_t(y));
  }
  void add(const StatsAccumulator& o) {
    area += o.area;
    sum_x += o.sum_x;
    sum_y += o.sum_y;
    left = std::min(left, o.left);
    right = std::max(right, o.right);
    top = std::min(top, o.top);
    bottom = std::max(bottom, o.bottom);
  }
  ComponentStats finish() const {
    ComponentStats s;
    if (area == 0) {  // OpenCV 4.6's row for a label without pixels
      s.left = -1;
      s.top = std::numeric_limits<std::int32_t>::max();
      s.cx = s.cy = std::numeric_limits<double>::quiet_NaN();
      return s;
    }
    s.left = left;
    s.top = top;
    s.width = right - left + 1;
    s.height = bottom - top + 1;
    s.area = area;
    s.cx = double(sum_x) / double(area);
    s.cy = double(sum_y) / double(area);
    return s;
  }
};

}  // namespace vc::imgproc::detail
