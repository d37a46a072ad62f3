#pragma once
// SIMD kernels of the line transforms (hough_lines_hwy.cpp, chosen at run time). Private to
// vc::imgproc; the scalar references are hough_lines_reference and hough_lines_p_reference.
#include <cstdint>
#include <vector>

#include "vc/core/pixel.hpp"

namespace vc::imgproc::hough {

// For each angle row n in [n0, n1): every point (xs[i], ys[i]), i < count, adds one vote to
// cell  clamp(cvRound(xs[i] * cos_irho[n] + ys[i] * sin_irho[n]) + offset, 0, last)  of the
// row at acc + (n + 1) * stride. The sum is the float sum of two float products, rounded to
// nearest even, as OpenCV's. scratch holds kVoteBlock ints.
inline constexpr Index kVoteBlock = 2048;
void vote_angle_rows(const float* xs, const float* ys, Index count, const float* cos_irho,
                     const float* sin_irho, int n0, int n1, int offset, int last, std::int32_t* acc,
                     Index stride, std::int32_t* scratch);

// Appends to out the indices (in acc) of the cells of rows [r0, r1) of the padded accumulator
// (1 <= r0 <= r1 <= rows - 1), columns 1 .. stride - 2, that are above threshold and local
// maxima: a > left, a >= right, a > up, a >= down. In increasing index order.
void local_maxima_rows(const std::int32_t* acc, Index stride, Index r0, Index r1, int threshold,
                       std::vector<std::int32_t>& out);

// The cells of one point in every angle row of HoughLinesP's accumulator (numangle rows of
// numrho cells): idx[n] = n * numrho + clamp(cvRound(x * cos_irho[n] + y * sin_irho[n]) + offset,
// 0, numrho - 1), in the arithmetic of vote_angle_rows. idx holds numangle ints.
void point_bins_row(const float* cos_irho, const float* sin_irho, int numangle, float x, float y,
                    int offset, int numrho, std::int32_t* idx);

}  // namespace vc::imgproc::hough
