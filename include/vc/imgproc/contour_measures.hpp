#pragma once
// Measures of a contour, a closed polygon given by its vertices (find_contours' points), as
// OpenCV computes them for integer point vectors:
//   contour_area      cv::contourArea: the shoelace sum ½ Σ (x_{i-1} y_i − y_{i-1} x_i), the
//                     last vertex joined to the first; with oriented, signed (positive when the
//                     vertices run clockwise on the screen, y down), else its absolute value.
//   arc_length        cv::arcLength: the sum of the edge lengths, the closing edge included when
//                     closed. Edges are measured in float and summed in double, as OpenCV does.
//   bounding_rect     cv::boundingRect: the smallest rectangle of pixels holding every vertex
//                     (empty for no vertices).
//   contour_moments   cv::moments of a point vector: the moments of the polygon's area by
//                     Green's theorem (Steger's formulas), made positive whatever the
//                     orientation; all zero when the area is below FLT_EPSILON.
//   point_polygon_test cv::pointPolygonTest: where pt lies against the closed polygon, by the
//                     parity of its crossings of a ray to +x: +1 inside, −1 outside, 0 on an
//                     edge; with measure_dist, the distance to the nearest edge with that sign.
//                     Vertices and pt are taken in float, as OpenCV does.
#include <span>

#include "vc/core/image.hpp"
#include "vc/imgproc/moments.hpp"
#include "vc/raster/geometry.hpp"

namespace vc::imgproc {

double contour_area(std::span<const raster::Point> contour, bool oriented = false);
double arc_length(std::span<const raster::Point> curve, bool closed);
Rect bounding_rect(std::span<const raster::Point> points);
Moments contour_moments(std::span<const raster::Point> contour);
double point_polygon_test(std::span<const raster::Point> contour, raster::PointF pt,
                          bool measure_dist);

}  // namespace vc::imgproc
