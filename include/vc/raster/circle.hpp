#pragma once
// Midpoint circle (Bresenham 1977; Pitteway 1967): in the octant from the top of the circle
// to the 45 degree diagonal, x steps by one and the decision variable d = f(midpoint),
// f(x, y) = x^2 + y^2 - r^2, says whether y steps too; the other seven octants are mirror
// images. For each x in that octant it picks y = round(sqrt(r^2 - x^2)) (integer arithmetic
// only; the exact value is never a tie).

#include <vector>

#include "vc/raster/geometry.hpp"

namespace vc::raster {

// The outline pixels of the circle of integer radius r >= 0 around centre, each once,
// sorted by (y, x). r = 0 is the centre pixel.
std::vector<Point> circle_outline(Point centre, Index r);

// The filled disc: on each row, the pixels between the outline's leftmost and rightmost
// pixel of that row, both included (one span per row, y increasing).
std::vector<Span> circle_spans(Point centre, Index r);

}  // namespace vc::raster
