#pragma once
// The steps of the Hough gradient method for circles (hough_circles.hpp) that the fast path and
// the reference share, private to vc::imgproc: the parameters as OpenCV resolves them, the
// edges and derivatives, one edge pixel's votes, the centre candidates, one centre's radius and
// the final order. All arithmetic is OpenCV's, in its types (float where it uses float).
#include <cstdint>
#include <span>
#include <vector>

#include "hough_common.hpp"
#include "vc/core/border.hpp"
#include "vc/imgproc/hough_circles.hpp"

namespace vc::imgproc::hough {

inline constexpr const char* kCirclesOp = "hough_circles";

struct CircleGradientPlan {
  float dp = 1, idp = 1;  // dp >= 1 and its float inverse
  float min_dist = 1;
  int canny_low = 1, canny_high = 1;
  int acc_threshold = 1;
  int min_radius = 0, max_radius = 0;
  bool centres_only = false;
  int acols = 0, arows = 0;  // accumulator cells voted in; the array has 2 more of each
  int bins = 1;              // radius histogram bins (10 per dp), capped where none are reachable

  Index astep() const { return Index(acols) + 2; }
  std::size_t cells() const { return std::size_t(astep()) * std::size_t(arows + 2); }
};

// The checks and OpenCV's resolution of the options (HOUGH_GRADIENT) for a w x h image.
CircleGradientPlan circle_gradient_plan(Index width, Index height, const HoughCirclesOptions& o);

// Derivatives (Sobel of `ksize`, -1 for Scharr, in s16 with `border`) and their Canny edges:
// Sobel 3x3 replicated and L1 for HOUGH_GRADIENT, Scharr reflected and L2 for the alternative.
struct GradientEdges {
  Image<s16> dx, dy;
  Image<u8> edges;
};
GradientEdges gradient_edges(ImageView<const u8> grey, int ksize, Border border, double low,
                             double high, bool l2);

// The votes of the edge pixel (x, y) with derivatives (vx, vy) along its gradient, both ways,
// for the radii min_radius..max_radius, into acc (plan.cells() cells, row stride astep).
// Returns false (no votes) for a zero gradient.
bool vote_centres(int x, int y, int vx, int vy, const CircleGradientPlan& p, std::int32_t* acc);

// The candidate cells (index y * astep + x) of rows [y0, y1) of the accumulator: above the
// threshold, > left and upper neighbour, >= right and lower, in raster order.
void centre_cells(const std::int32_t* acc, const CircleGradientPlan& p, int y0, int y1,
                  std::vector<int>& out);

// Sorts candidate cells as OpenCV: votes descending, then cell index.
void sort_centre_cells(std::vector<int>& cells, const std::int32_t* acc);

// The centre of a cell, in pixels.
inline float cell_centre(int cell_coord, float dp) {
  return (float(cell_coord) + 0.5f) * dp;
}

// The radius of one centre from the squared distances (in [min_radius², max_radius²]) of the
// edge pixels to it: the histogram scan. `bins` is scratch of plan.bins ints, `dist` scratch of
// r2.size() floats. Returns the support (0 when none) and sets r.
int estimate_radius(std::span<const float> r2, const CircleGradientPlan& p, std::span<int> bins,
                    std::span<float> dist, float& r);

// The squared distance of pixel (x, y) to the centre (cx, cy), as OpenCV (floats, no fma).
inline float squared_distance(float cx, float cy, int x, int y) {
  const float dx = cx - float(x), dy = cy - float(y);
  return dx * dx + dy * dy;
}

// The radius scan alone, over a filled histogram of plan.bins bins (the result as above).
int radius_from_histogram(std::span<const int> bins, const CircleGradientPlan& p, float& r);

// OpenCV's final order (support, larger r, smaller x, smaller y) and its min_dist suppression:
// a circle closer than min_dist to one kept before it is dropped.
void order_and_suppress(std::vector<HoughCircle>& circles, float min_dist);

// Only the centres (max_radius < 0): the sorted cells as circles of radius 0 (their votes the
// cell's), a centre closer than min_dist to one kept before it dropped.
std::vector<HoughCircle> centres_only(const std::vector<int>& cells, const std::int32_t* acc,
                                      const CircleGradientPlan& p);

// The alternative method (HOUGH_GRADIENT_ALT, circle_alt.cpp); `threaded` splits its
// per-centre work over threads (the same circles either way).
std::vector<HoughCircle> hough_circles_alt(ImageView<const u8> grey, const HoughCirclesOptions& o,
                                           bool threaded);

}  // namespace vc::imgproc::hough
