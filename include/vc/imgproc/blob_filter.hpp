#pragma once
// Blob filtering on binary images (non-zero pixels are foreground; results are 0 / 255, u8,
// one channel):
//   - filter_blobs keeps the connected components whose pixel count lies in
//     [min_area, max_area]; with max_area unbounded it is
//     skimage.morphology.remove_small_objects(mask, min_size=min_area, connectivity) — 4-
//     connectivity is skimage's connectivity=1, 8 is 2.
//   - fill_holes sets every hole to foreground: a hole is a component of the background (with
//     the given connectivity, 4 by default) that does not touch the image's edge, as
//     scipy.ndimage.binary_fill_holes(mask, structure) with the cross (4) or the 3 × 3 square
//     (8) as structure.
// Both label once (connected_components, run-based and threaded) and decide per component from
// its statistics (area; bounding box against the image's edge), then write the mask.

#include <limits>

#include "vc/core/image.hpp"
#include "vc/imgproc/connected_components.hpp"

namespace vc::imgproc {

Image<u8> filter_blobs(ImageView<const u8> src, Index min_area,
                       Index max_area = std::numeric_limits<Index>::max(),
                       Connectivity connectivity = Connectivity::Eight);

Image<u8> fill_holes(ImageView<const u8> src, Connectivity background = Connectivity::Four);

}  // namespace vc::imgproc
