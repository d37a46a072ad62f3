#pragma once
// Connected-component labelling of a binary image (non-zero pixels are foreground), 4- or
// 8-connected, with per-component statistics, as cv::connectedComponents and
// cv::connectedComponentsWithStats: label 0 is the background, components are 1..n-1, and they
// are numbered in the order OpenCV 4.6's default algorithm numbers them:
//   - 8-connectivity: in the raster order of 2×2 blocks (block (bx, by) covers pixels
//     2bx..2bx+1 × 2by..2by+1; blocks row by row of blocks, left to right): the component whose
//     first block comes first is 1. A pixel at (0, 1) is in block (0, 0) and comes before a
//     pixel at (10, 0), in block (5, 0). (All pixels of a block are 8-adjacent, so a block
//     never holds two components.)
//   - 4-connectivity: in pixel raster order of each component's first pixel.
// The labels and the statistics are the same whatever the thread count.
//
// The fast path (connected_components.cpp) labels runs of foreground pixels rather than
// pixels (He, Chao & Suzuki, "A run-based two-scan labeling algorithm", IEEE TIP 17, 2008):
// rows become runs (found 64 pixels at a time from a bit mask), each run is joined to the runs
// it touches in the row above by union-find, horizontal stripes are labelled in parallel and
// stitched, and the statistics are summed per run, not per pixel. The reference
// (detail::connected_components_reference) is the course's two-pass algorithm: provisional
// labels and an equivalence table (union-find) in a raster scan of pixels, then a second
// scan that replaces each label by its class's final number.

#include <vector>

#include "vc/core/image.hpp"

namespace vc::imgproc {

enum class Connectivity { Four = 4, Eight = 8 };

// Statistics of one label, as cv::connectedComponentsWithStats's stats and centroids rows:
// the bounding box (left, top, width, height), the pixel count, and the centroid (the mean of
// the pixels' x and y). A label with no pixels (the background of an all-foreground image)
// has OpenCV's values: left -1, top 2^31 - 1, width = height = area = 0, centroid NaN.
struct ComponentStats {
  Index left = 0, top = 0, width = 0, height = 0;
  Index area = 0;
  double cx = 0, cy = 0;
  friend bool operator==(const ComponentStats&, const ComponentStats&) = default;
};

struct Components {
  Image<s32> labels;                  // the size of the source, 0 = background
  Index count = 0;                    // labels including the background: n components + 1
  std::vector<ComponentStats> stats;  // one per label, stats[0] for the background
};

// Labels src (u8, one channel, non-empty) into labels (s32 or u16, one channel, same size);
// returns the number of labels including the background. With u16 labels, more than 65535
// labels is a LimitExceeded error (OpenCV's CV_16U labels wrap silently, opencv#23490) and
// labels is left untouched. stats, when not null, receives one entry per label.
template <class L>
Index connected_components(ImageView<const u8> src, ImageView<L> labels,
                           Connectivity connectivity = Connectivity::Eight,
                           std::vector<ComponentStats>* stats = nullptr);

Components connected_components(ImageView<const u8> src,
                                Connectivity connectivity = Connectivity::Eight);

namespace detail {
// The two-pass reference: one thread, pixel by pixel.
template <class L>
Index connected_components_reference(ImageView<const u8> src, ImageView<L> labels,
                                     Connectivity connectivity,
                                     std::vector<ComponentStats>* stats = nullptr);
}  // namespace detail

// A colour picture of a label image: background black, label l a fixed, well-separated
// colour (the golden-angle hue sequence), RGB u8.
Image<u8> label_colours(ImageView<const s32> labels);

}  // namespace vc::imgproc
