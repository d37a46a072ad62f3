#pragma once
// Flood fill as cv::floodFill: from the seed, the 4- or 8-connected region of pixels "in
// range" is painted with new_value (and, with a mask, marked in the mask). A neighbour q of a
// pixel p of the region joins it when, in every channel,
//   floating range (default): p − lo <= q <= p + up  (p: the neighbour already in the region)
//   fixed range:              s − lo <= q <= s + up  (s: the seed's value)
// comparing original values (the painted ones never). The region is the set of pixels
// reachable from the seed that way, so it does not depend on the order of the fill; it equals
// OpenCV's, whose scanline fill compares only pixels not yet painted. For integer pixels lo and
// up are floored first (OpenCV's cvFloor); f32 compares q − p in float against them.
//
// mask (optional, u8, one channel, the size of the image — OpenCV's is 2 pixels larger, the
// frame being for its scanline only): non-zero pixels are barriers the fill never enters;
// filled pixels are set to mask_value. mask_only leaves the image untouched
// (FLOODFILL_MASK_ONLY). A seed on a barrier fills nothing.
//
// Pixel types u8, u16, s16, s32, f32 with 1–4 channels (OpenCV: u8, s32, f32 with 1 or 3).
// new_value and lo / up have one value for all channels or one per channel; lo, up >= 0.

#include <span>

#include "vc/core/image.hpp"
#include "vc/imgproc/connected_components.hpp"
#include "vc/raster/geometry.hpp"

namespace vc::imgproc {

struct FloodFillOptions {
  Connectivity connectivity = Connectivity::Four;
  bool fixed_range = false;
  std::span<const double> lo, up;  // empty: 0
  u8 mask_value = 1;
  bool mask_only = false;
};

struct FloodFillResult {
  Index area = 0;  // pixels filled
  Rect rect;       // their bounding box (all zero when none)
};

template <PixelType T>
FloodFillResult flood_fill(ImageView<T> image, raster::Point seed,
                           std::span<const double> new_value, const FloodFillOptions& options = {},
                           ImageView<u8> mask = {});

}  // namespace vc::imgproc
