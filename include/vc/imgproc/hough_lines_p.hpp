#pragma once
// The progressive probabilistic Hough transform for line segments (Matas, Galambos and
// Kittler, "Robust detection of lines using the progressive probabilistic Hough transform",
// CVIU 78(1), 2000), as OpenCV 4.6's cv::HoughLinesP.
//
// Edge points (the non-zero pixels of a one-channel u8 image) are taken in a random order, each
// once. A point still unclaimed votes in every angle row of the (rho, theta) accumulator (angles
// n theta for n < cvRound(pi / theta), distances as hough_lines.hpp); when its best cell has at
// least `threshold` votes the line through the point at that angle is walked both ways in 16.16
// fixed point, across gaps of at most max_gap pixels, to its last edge points. If the segment
// spans at least min_length pixels in x or in y it is kept: its points are unclaimed from the
// edge map and their votes withdrawn. Shorter ones only release their points.
//
// The order is OpenCV's random generator (cv::RNG, multiply-with-carry) from `seed`; with the
// default seed, OpenCV's own, the segments are OpenCV's, in its order. Another seed gives
// another order and slightly different segments over the same edge pixels. Results never depend
// on the thread count (the transform is sequential by nature).

#include <cstdint>
#include <numbers>
#include <vector>

#include "vc/core/image.hpp"

namespace vc::imgproc {

struct Segment {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // the two end points, pixels
  friend bool operator==(const Segment&, const Segment&) = default;
};

// cv::RNG((uint64)-1), the generator HoughLinesP starts from.
inline constexpr std::uint64_t kOpenCVSeed = ~std::uint64_t(0);

struct HoughLinesPOptions {
  double rho = 1;                         // distance step, pixels, > 0
  double theta = std::numbers::pi / 180;  // angle step, radians, > 0
  int threshold = 50;                     // votes needed; at most w * h
  double min_length = 0;                  // pixels (rounded), >= 0
  double max_gap = 0;                     // pixels (rounded), >= 0
  std::uint64_t seed = kOpenCVSeed;
};

// cv::HoughLinesP(edges, segments, rho, theta, threshold, min_length, max_gap). Throws
// InvalidArgument for an image that is not one-channel u8 or is empty, a step that is not a
// positive finite number, a threshold above w * h, a negative or non-finite length or gap, and
// LimitExceeded for an accumulator of more than 2^28 cells.
std::vector<Segment> hough_lines_p(ImageView<const u8> edges, const HoughLinesPOptions& options);

// OpenCV's loop written plainly (32-bit cells, one angle at a time): the reference of the
// fast path (16-bit cells where no cell can overflow them, SIMD bins).
std::vector<Segment> hough_lines_p_reference(ImageView<const u8> edges,
                                             const HoughLinesPOptions& options);

}  // namespace vc::imgproc
