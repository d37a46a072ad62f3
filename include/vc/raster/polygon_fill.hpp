#pragma once
// Scanline polygon fill. A polygon is one or more closed contours (the last vertex joins the
// first); contours may be concave, self-intersecting, and nested (holes are contours inside).
//
// Sampling rule: pixel (x, y) is filled when its centre, the point (x, y), is inside by the
// fill rule. A centre exactly on the boundary is decided half-open, as the top-left rule of
// rasterisers: an edge counts on row y when ymin <= y < ymax (horizontal edges never count),
// and a pixel counts as right of a crossing at xc when x >= xc. So an axis-aligned rectangle
// with corners (x0, y0), (x1, y1) fills exactly (x1 - x0) * (y1 - y0) pixels, and polygons
// that share an edge neither overlap nor leave a gap. (OpenCV's fillPoly instead also paints
// the boundary lines, so it fills a superset of these pixels.)

#include <span>
#include <vector>

#include "vc/core/image.hpp"
#include "vc/raster/geometry.hpp"

namespace vc::raster {

using Contour = std::vector<PointF>;

// The filled spans, row by row (y increasing, x increasing within a row), restricted to the
// pixels of `clip`. Work is proportional to clip rows × edges. Throws InvalidArgument for
// non-finite or too large coordinates.
std::vector<Span> polygon_spans(std::span<const Contour> contours, FillRule rule, Rect clip);

// The reference: whether the centre (x, y) is inside, by the same rule, computed directly
// from every edge (winding number counted to the left of the point).
bool polygon_contains(std::span<const Contour> contours, FillRule rule, Index x, Index y);

}  // namespace vc::raster
