#pragma once
// Scan conversion of line segments between pixel centres.

#include <vector>

#include "vc/raster/geometry.hpp"

namespace vc::raster {

// Bresenham's integer line (Bresenham 1965): the 8-connected pixels from a to b, both
// included, in order from a. The axis with the larger extent (the gradient decides) steps by
// one pixel each time; the other axis steps when the exact line is more than half a pixel
// away. At an exact tie (the line passes halfway between two pixels) the pixel nearer the
// left endpoint's row (or column, for steep lines) is kept, as OpenCV's LINE_8 does; that
// makes the pixel set of a-b equal to that of b-a. Returns max(|dx|, |dy|) + 1 points.
// Throws InvalidArgument when a coordinate exceeds kMaxCoord and LimitExceeded when the line
// has more than kMaxShapePixels pixels.
std::vector<Point> bresenham_line(Point a, Point b);

// The course's floating-point DDA, the reference Bresenham is tested against: step the long
// axis by one, add the slope m (in double) to the other coordinate and round it (half away
// from zero). It agrees with bresenham_line except where the exact line passes exactly
// halfway between two pixels; there the rounding of the accumulated float sum decides.
std::vector<Point> dda_line(Point a, Point b);

// A pixel of an anti-aliased line and how much of it the line covers, in (0, 1].
struct AaSample {
  Index x = 0;
  Index y = 0;
  double coverage = 0;
};

// Xiaolin Wu's anti-aliased line (Wu 1991): along the long axis, each column (row, for steep
// lines) gets the two pixels that straddle the exact line, weighted 1 - f and f where f is
// the fractional distance of the line from the first; the end columns are further weighted
// by how much of the pixel the segment covers along the long axis. Samples with zero weight
// are left out, so a zero-length segment gives none. Columns are in order from the endpoint with
// the smaller long-axis coordinate. Throws InvalidArgument for non-finite or too large coordinates
// and LimitExceeded for more than kMaxShapePixels columns.
std::vector<AaSample> wu_line(PointF a, PointF b);

}  // namespace vc::raster
