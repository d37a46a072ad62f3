#pragma once
// Per-blob measurements of a label image (as skimage.measure.regionprops gathers them): the
// labelling's statistics, the blob's moments and the measures derived from them, and the
// perimeter of its outer boundary (Moore tracing, chain code E + √2·D).

#include <array>
#include <vector>

#include "vc/imgproc/connected_components.hpp"
#include "vc/imgproc/moments.hpp"
#include "vc/raster/geometry.hpp"

namespace vc::imgproc {

struct BlobProperties {
  Index label = 0;
  ComponentStats stats;
  Moments moments;
  raster::Point first_pixel;  // the blob's first pixel in a raster scan
  double perimeter = 0;       // of the outer boundary: E + √2·D of its chain code
  double orientation = 0;     // radians, ½·atan2(2μ11, μ20 − μ02)
  double eccentricity = 0;
  std::array<double, 7> hu{};
};

// One entry per label 1..count-1 of labels (background excluded), in label order. labels and
// stats as connected_components returns them.
std::vector<BlobProperties> blob_properties(ImageView<const s32> labels,
                                            const std::vector<ComponentStats>& stats);

}  // namespace vc::imgproc
