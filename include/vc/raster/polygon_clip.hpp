#pragma once
// Sutherland–Hodgman polygon clipping (Sutherland and Hodgman 1974): the subject polygon is
// clipped against each edge of a convex clip region in turn; each pass keeps the vertices on
// the inside of that edge and inserts the intersection wherever an edge of the polygon crosses
// it. The subject may be concave; the result is one polygon (a concave subject that the
// window cuts into pieces comes back as one polygon joined along the window's edges, a known
// property of the method). Points on an edge count as inside.

#include <span>
#include <vector>

#include "vc/raster/geometry.hpp"

namespace vc::raster {

// Clips to an axis-aligned window. Returns an empty vector when nothing is inside.
std::vector<PointF> clip_polygon(std::span<const PointF> subject, const ClipWindow& w);

// Clips to a convex polygon given in either orientation (at least 3 vertices, non-zero area;
// InvalidArgument otherwise).
std::vector<PointF> clip_polygon_convex(std::span<const PointF> subject,
                                        std::span<const PointF> clip);

// The signed area of a polygon (shoelace formula): positive when the vertices run
// counter-clockwise in a y-up frame, which is clockwise on screen with y pointing down.
double signed_area(std::span<const PointF> polygon);

}  // namespace vc::raster
