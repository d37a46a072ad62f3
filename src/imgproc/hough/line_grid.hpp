#pragma once
// OpenCV's discretisation of the (rho, theta) plane for the standard line transform, and the
// stages every form of it shares (private to vc::imgproc). The accumulator is OpenCV's padded
// one: numangle + 2 rows of numrho + 2 cells, the line cells at rows 1..numangle, columns
// 1..numrho, a frame of zeros around them for the local-maximum test.
#include <cstdint>
#include <string_view>
#include <vector>

#include "hough_common.hpp"
#include "vc/imgproc/hough_lines.hpp"

namespace vc::imgproc::hough {

struct LineGrid {
  float rho = 1, theta = 0, irho = 1;  // the steps as OpenCV's floats, irho = 1 / rho
  double min_theta = 0;
  int numangle = 0, numrho = 0;
  std::vector<float> cos_irho, sin_irho;  // cos(theta_n) / rho, sin(theta_n) / rho, as floats

  Index stride() const { return Index(numrho) + 2; }
  std::size_t cells() const { return std::size_t(numangle + 2) * std::size_t(numrho + 2); }
  // The column of bin 0 of a row in the padded accumulator, plus the offset (numrho - 1) / 2.
  int offset() const { return (numrho - 1) / 2 + 1; }
};

// Validates the options for an image of w x h and builds the grid (angles summed in float from
// min_theta, as OpenCV's table). Throws as hough_lines documents.
LineGrid line_grid(std::string_view op, Index width, Index height, const HoughLinesOptions& o);

// The padded accumulator filled from the edge points, by angle rows in parallel (SIMD).
std::vector<std::int32_t> vote_lines(const std::vector<EdgePoint>& pts, const LineGrid& g);

// Cells of the padded accumulator above threshold that are local maxima, sorted by votes, then
// index (OpenCV's hough_cmp_gt), as lines.
std::vector<PolarLine> padded_maxima(const std::int32_t* acc, const LineGrid& g, int threshold,
                                     bool simd);

// The multi-scale transform (srn, stn >= 1), OpenCV's HoughLinesSDiv (hough_lines_sdiv.cpp).
std::vector<PolarLine> hough_lines_sdiv(ImageView<const u8> edges, const HoughLinesOptions& o,
                                        bool reference);

}  // namespace vc::imgproc::hough
