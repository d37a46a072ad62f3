#pragma once
// Per-channel minimum, maximum and mean of an image, for `viscomp info` and the demo captions.
#include <vector>

#include "vc/core/any_image.hpp"

namespace vc::cli {

struct ChannelStats {
  double min = 0;
  double max = 0;
  double mean = 0;
};

// One entry per channel. Integer images are summed exactly in 64-bit integers, so the mean
// does not depend on summation order; f32 sums are in double, row by row. Empty images give
// zeros.
std::vector<ChannelStats> channel_stats(const AnyImage& image);

}  // namespace vc::cli
