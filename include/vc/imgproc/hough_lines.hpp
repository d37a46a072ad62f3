#pragma once
// The standard Hough transform for lines (Duda and Hart, "Use of the Hough transformation to
// detect lines and curves in pictures", CACM 15(1), 1972), as OpenCV 4.6's cv::HoughLines and
// HoughLinesWithAccumulator: the same discretisation, so the same lines in the same order.
//
// A line is the set of points with  rho = x cos(theta) + y sin(theta)  (x right, y down, the
// origin at the centre of the top-left pixel; theta is the angle of the line's normal from the x
// axis towards y). Every non-zero pixel of the edge image votes once in each of `numangle` angle
// rows for the distance bin it lies in:
//   numangle = cvRound((max_theta - min_theta) / theta)       (theta_n = min_theta + n theta)
//   numrho   = cvRound((2 (width + height) + 1) / rho)
//   bin      = cvRound(x * cos_n / rho + y * sin_n / rho) + (numrho - 1) / 2
// in single precision, as OpenCV (cos_n and sin_n are the float table of OpenCV's, the angles
// summed in float). A line is a cell whose votes exceed `threshold` and are a local maximum:
// greater than the cells before it in rho and theta, not less than the cells after. Lines come
// out by votes, most first; equal votes by angle, then distance (the cell's index). Each line
// gives rho = (bin - (numrho - 1) / 2) * rho (negative for lines above the origin's diagonal)
// and theta = min_theta + n * theta, both as OpenCV's floats.
//
// The multi-scale variant (srn, stn > 0, OpenCV's HoughLinesSDiv) first votes into a coarse
// accumulator (rho x theta, angles over [0, 2 pi), 8-bit cells) and refines every coarse cell
// above the threshold with steps rho / srn and theta / stn, keeping the best refined cells;
// when more than 1 % of the coarse cells pass it falls back to the standard transform. Its
// thresholds are capped at 255, as OpenCV's, and min/max theta apply only in the fallback.
//
// Edge points: every non-zero pixel (any value, not only 255) of a one-channel u8 image. The
// accumulator is filled by angle rows in parallel (SIMD for the distances); the result does not
// depend on the thread count.

#include <cstdint>
#include <numbers>
#include <span>
#include <vector>

#include "vc/core/image.hpp"

namespace vc::imgproc {

struct PolarLine {
  float rho = 0;    // pixels
  float theta = 0;  // radians
  int votes = 0;    // the accumulator cell's value (as HoughLinesWithAccumulator)
  friend bool operator==(const PolarLine&, const PolarLine&) = default;
};

struct HoughLinesOptions {
  double rho = 1;                         // distance step, pixels, > 0
  double theta = std::numbers::pi / 180;  // angle step, radians, > 0
  int threshold = 100;                    // votes must exceed it; below w * h
  double srn = 0, stn = 0;                // multi-scale divisors (rounded); 0, 0: standard
  double min_theta = 0;                   // radians
  double max_theta = std::numbers::pi;    // radians, >= min_theta
};

// cv::HoughLines(edges, lines, rho, theta, threshold, srn, stn, min_theta, max_theta), with the
// votes of HoughLinesWithAccumulator. Throws InvalidArgument for an image that is not one-channel
// u8 or is empty, a step that is not a positive finite number, max_theta < min_theta, a threshold
// of w * h or more (no cell can pass it: there are only w * h pixels), srn/stn negative or only
// one of them zero, and LimitExceeded for an accumulator of more than 2^28 cells.
std::vector<PolarLine> hough_lines(ImageView<const u8> edges, const HoughLinesOptions& options);

// The accumulator of the standard transform: `angles` rows (theta_n) of `distances` cells
// (bin r at rho = (r - (distances - 1) / 2) * rho_step), row-major.
struct LineAccumulator {
  Index angles = 0, distances = 0;
  float rho_step = 1, theta_step = 0, min_theta = 0;  // as OpenCV uses them (floats)
  std::vector<std::int32_t> votes;

  std::int32_t at(Index angle, Index distance) const {
    return votes[std::size_t(angle * distances + distance)];
  }
  // The line of a cell, as OpenCV computes it.
  float rho_of(Index distance) const {
    return (float(distance) - float(distances - 1) * 0.5f) * rho_step;
  }
  float theta_of(Index angle) const { return min_theta + float(angle) * theta_step; }
};

// The accumulator that hough_lines (standard) finds its lines in; options.threshold, srn and stn
// are not used.
LineAccumulator hough_line_accumulator(ImageView<const u8> edges, const HoughLinesOptions& options);

// The lines of an accumulator: cells above `threshold` that are local maxima, sorted as
// hough_lines sorts them. hough_lines(e, o) == lines_in_accumulator(hough_line_accumulator(e, o),
// o.threshold) for the standard transform.
std::vector<PolarLine> lines_in_accumulator(const LineAccumulator& acc, int threshold);

// OpenCV's loops written plainly (every pixel, every angle, one cell at a time; no threads, no
// SIMD), for the standard and the multi-scale transform: the reference hough_lines is held to.
std::vector<PolarLine> hough_lines_reference(ImageView<const u8> edges,
                                             const HoughLinesOptions& options);

// The accumulator as a picture: theta across (one column per angle), rho down (one row per
// distance bin, the most negative at the top), brightness sqrt(votes / max) on a dark-blue to
// yellow scale, and a red ring around each of `marked` (lines of this accumulator). RGB u8.
Image<u8> accumulator_picture(const LineAccumulator& acc, std::span<const PolarLine> marked = {});

}  // namespace vc::imgproc
