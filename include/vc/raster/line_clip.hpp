#pragma once
// Clipping line segments to an axis-aligned window. Both functions compute the same thing,
// the part of segment a-b inside the closed window, by two classic methods; they return
// nullopt when nothing is inside. The clipped segment keeps the direction of a-b.

#include <optional>

#include "vc/raster/geometry.hpp"

namespace vc::raster {

// Cohen–Sutherland outcode bits of a point (Sproull and Sutherland 1968).
enum OutCode : unsigned { kInside = 0, kLeft = 1, kRight = 2, kBottom = 4, kTop = 8 };
// kTop is y < ymin (the top edge with y pointing down), kBottom is y > ymax.
unsigned outcode(PointF p, const ClipWindow& w);

// Cohen–Sutherland: trivially accept when both outcodes are 0, trivially reject when they
// share a bit, else move an outside endpoint onto the edge of one of its bits and repeat.
std::optional<Segment> clip_line_cohen_sutherland(PointF a, PointF b, const ClipWindow& w);

// Liang–Barsky (1984): with P(t) = a + t (b - a), each window edge bounds t from one side;
// the segment inside is [max of the entering t, min of the leaving t] when that is not empty.
std::optional<Segment> clip_line_liang_barsky(PointF a, PointF b, const ClipWindow& w);

}  // namespace vc::raster
