// Edge points and the size checks shared by the Hough transforms.
#include "hough_common.hpp"

#include <cstdio>
#include <cstring>
#include <string>

namespace vc::imgproc::hough {

std::vector<EdgePoint> edge_points(ImageView<const u8> edges) {
  std::vector<EdgePoint> pts;
  for (Index y = 0; y < edges.height(); ++y) {
    const u8* row = edges.row(y);
    Index x = 0;
    const Index w = edges.width();
    // Eight bytes at a time past empty runs: edge maps are mostly zero.
    for (; x < w;) {
      if (x + 8 <= w) {
        std::uint64_t word;
        std::memcpy(&word, row + x, 8);
        if (word == 0) {
          x += 8;
          continue;
        }
      }
      if (row[x]) pts.push_back({std::int32_t(x), std::int32_t(y)});
      ++x;
    }
  }
  return pts;
}

void check_edge_image(std::string_view op, ImageView<const u8> edges) {
  check_arg(!edges.empty(), op, "edges", "image is empty");
  check_arg(edges.channels() == 1, op, "edges",
            "has " + std::to_string(edges.channels()) +
                " channels, needs 1 (an edge map: non-zero pixels are edge points)");
  check_arg(edges.width() <= (Index(1) << 24) && edges.height() <= (Index(1) << 24), op, "edges",
            "is more than 2^24 pixels wide or high");
}

void check_accumulator_size(std::string_view op, std::string_view arg, double rows, double cols) {
  if (!(rows * cols <= kMaxAccumulatorCells)) {
    char why[120];
    std::snprintf(why, sizeof why, "the accumulator would have %.4g x %.4g cells, more than 2^28",
                  rows, cols);
    throw Error(ErrorCode::LimitExceeded, op, arg, why);
  }
}

}  // namespace vc::imgproc::hough
