#pragma once
// Circles by the Hough gradient method (Yuen, Princen, Illingworth and Kittler, "Comparative
// study of Hough transform methods for circle finding", Image and Vision Computing 8(1), 1990,
// the "21HT"), as OpenCV 4.6's cv::HoughCircles computes it (HOUGH_GRADIENT): the same circles,
// in the same order, as float (x, y, r).
//
// HoughCirclesMethod::Gradient, step by step:
//   1. Sobel 3x3 dx, dy (s16, replicated border) and their Canny edges (L1, high = param1,
//      low = max(1, param1 / 2), integers);
//   2. every edge pixel with a gradient votes along its gradient line, both ways, for the
//      centres at distances min_radius..max_radius: the line is walked in 22.10 fixed point in
//      an accumulator of ceil(w / dp) x ceil(h / dp) cells (a dp-scaled image), one vote per
//      step, until it leaves the accumulator;
//   3. centre candidates: cells with more than param2 votes, greater than their left and upper
//      neighbours and not less than their right and lower ones, sorted by votes (most first;
//      equal votes by raster order);
//   4. per candidate, the distances of all edge pixels in [min_radius, max_radius] go into a
//      histogram of 10 bins per dp; scanning down from the largest distance, each run of
//      10 bins is a radius candidate and the one with the most votes per unit radius wins;
//      a circle needs more than param2 supporting pixels;
//   5. circles sorted by support (most first), then larger radius, smaller x, smaller y; a
//      circle whose centre is closer than min_dist to a kept one is dropped.
// Centres are at ((cx + 0.5) dp, (cy + 0.5) dp) for accumulator cell (cx, cy), in pixels with
// the origin at the top-left pixel's centre. As OpenCV: max_radius <= 0 means max(w, h), a
// max_radius <= min_radius becomes min_radius + 2, a negative min_radius is 0, and a negative
// max_radius returns only the centres (r = 0, step 4 skipped, min_dist still applied).
//
// The fast path splits the votes by row bands and the per-centre work by centres over threads,
// and gives the same circles as hough_circles_reference (one thread, OpenCV's loops written
// plainly) at any thread count.

#include <vector>

#include "vc/core/image.hpp"

namespace vc::imgproc {

enum class HoughCirclesMethod { Gradient };

struct HoughCircle {
  float x = 0, y = 0, r = 0;  // pixels
  int votes = 0;              // the supporting edge pixels
  friend bool operator==(const HoughCircle&, const HoughCircle&) = default;
};

struct HoughCirclesOptions {
  HoughCirclesMethod method = HoughCirclesMethod::Gradient;
  double dp = 1;         // image pixels per accumulator cell, > 0 (below 1 counts as 1)
  double min_dist = 20;  // pixels between centres, > 0
  double param1 = 100;   // Canny's high threshold, > 0
  double param2 = 100;   // votes, > 0
  int min_radius = 0;    // pixels
  int max_radius = 0;    // pixels; <= 0: the default (see above), < 0 with Gradient: centres only
};

// cv::HoughCircles(grey, circles, method, dp, min_dist, param1, param2, min_radius,
// max_radius). Throws InvalidArgument for an image that is not one-channel u8 or is empty,
// dp, min_dist, param1 or param2 not positive finite numbers (or above 2^30; dp above 1024),
// a min_radius above 2^30, and LimitExceeded for an image more than 2^20 pixels a side.
std::vector<HoughCircle> hough_circles(ImageView<const u8> grey,
                                       const HoughCirclesOptions& options);

// OpenCV's steps written plainly (one thread, every edge pixel, every candidate in turn): the
// reference hough_circles is held to.
std::vector<HoughCircle> hough_circles_reference(ImageView<const u8> grey,
                                                 const HoughCirclesOptions& options);

}  // namespace vc::imgproc
