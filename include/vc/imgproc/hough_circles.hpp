#pragma once
// Circles by the Hough gradient method (Yuen, Princen, Illingworth and Kittler, "Comparative
// study of Hough transform methods for circle finding", Image and Vision Computing 8(1), 1990,
// the "21HT"), as OpenCV 4.6's cv::HoughCircles computes it (HOUGH_GRADIENT), and OpenCV's
// alternative (HOUGH_GRADIENT_ALT): the same circles, in the same order, as float (x, y, r).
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
// HoughCirclesMethod::GradientAlt, step by step:
//   1. Scharr derivatives (s16, reflected border) and their L2 Canny edges (param1, param1 / 2);
//   2. the edge pixels traced depth first as 8-connected contours; each votes along its
//      gradient both ways, from min_radius / dp to max_radius / dp cells, every step's weight
//      spread bilinearly over 2x2 cells (3 fractional bits a side);
//   3. centres: the runs of cells in a row equal to the maximum of their window of
//      ceil(min_dist / dp) cells either way and above the cell below, at the run's middle;
//   4. per centre, the edge pixels within the radius range whose gradient makes cos^2 >= param2
//      with the direction to the centre are followed in contour order as arcs of nearly
//      constant radius; arcs of 10 or more pixels join a cluster of similar area (up to 10 per
//      centre), with a 64-sector mask of the angles they cover; clusters of similar areas are
//      merged, and one is a circle (r = its mean radius, votes = its pixels) when it covers
//      enough sectors (55, or 35 with a run of 20 and 3 r pixels);
//   5. near-duplicate circles merged (the one with more pixels stays), sorted as above.
// param2 is the circle's "perfectness" (below 1; 0.9 is OpenCV's suggestion). The radii:
// max_radius <= 0 means min(w, h) / 2, the range is swapped if reversed and clamped to
// [1, min(w, h) / 2].
//
// The fast path splits the votes by row bands and the per-centre work by centres over threads,
// and gives the same circles as hough_circles_reference (one thread, OpenCV's loops written
// plainly) at any thread count.

#include <vector>

#include "vc/core/image.hpp"

namespace vc::imgproc {

enum class HoughCirclesMethod { Gradient, GradientAlt };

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
// dp, min_dist, param1 not positive finite numbers (or above 2^30; dp above 1024), param2 not
// positive (Gradient, at most 2^30) or not below 1 (GradientAlt), a min_radius above 2^30, and
// LimitExceeded for an image more than 2^20 pixels a side.
std::vector<HoughCircle> hough_circles(ImageView<const u8> grey,
                                       const HoughCirclesOptions& options);

// OpenCV's steps written plainly (one thread, every edge pixel, every candidate in turn): the
// reference hough_circles is held to.
std::vector<HoughCircle> hough_circles_reference(ImageView<const u8> grey,
                                                 const HoughCirclesOptions& options);

}  // namespace vc::imgproc
