#pragma once
// Moore-neighbour boundary tracing with Jacob's stopping criterion, as the course gives it:
//   1. start at the blob's first pixel s in a raster scan; its west neighbour b is background
//      ("we entered s from the west");
//   2. from the current pixel c, visit its 8 neighbours clockwise (on the screen) starting just
//      after b; the first foreground one becomes c, and the background neighbour visited just
//      before it becomes b;
//   3. stop when s is entered again in the same manner as at the start (Jacob's criterion: the
//      simpler "stop when s is reached again" cuts off blobs whose boundary passes through s
//      twice, such as a pixel joining two branches). The manner is tested on the way out of s,
//      as the course's "O0 followed by O1": stop at s when the next move would be the first
//      move again (to the same second pixel, from the same backtrack). The raster scan's
//      entry from the west is not always one the trace makes itself (two pixels side by side
//      re-enter s from the south), and a test of b alone would then never end.
// The result is the outer boundary of the 8-connected blob containing s, each boundary pixel
// listed once per visit, clockwise on the screen. A single pixel gives {s}.

#include <vector>

#include "vc/core/image.hpp"
#include "vc/raster/geometry.hpp"

namespace vc::imgproc {

// The boundary of the blob of non-zero pixels of mask (u8, one channel) that contains start;
// start must be a foreground pixel whose west neighbour is background or outside the image
// (for example the blob's first pixel in a raster scan).
std::vector<raster::Point> trace_boundary(ImageView<const u8> mask, raster::Point start);

// The same on a label image: the blob is the pixels equal to labels(start).
std::vector<raster::Point> trace_label_boundary(ImageView<const s32> labels, raster::Point start);

}  // namespace vc::imgproc
