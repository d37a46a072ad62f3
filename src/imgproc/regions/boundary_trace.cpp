// Moore-neighbour tracing with Jacob's stopping criterion (boundary_trace.hpp).
#include "vc/imgproc/boundary_trace.hpp"

#include "checks.hpp"
#include "vc/core/error.hpp"

namespace vc::imgproc {

namespace {

// The 8 neighbours clockwise on the screen from "up": the course's chain-code directions.
constexpr Index kDx[8] = {0, 1, 1, 1, 0, -1, -1, -1};
constexpr Index kDy[8] = {-1, -1, 0, 1, 1, 1, 0, -1};

int direction_of(Index dx, Index dy) {
  for (int d = 0; d < 8; ++d)
    if (kDx[d] == dx && kDy[d] == dy) return d;
  return -1;
}

// The tracer's state is (c, b): the current pixel and the background neighbour it was entered
// from. Jacob's criterion stops when the state that led from s to the second pixel comes round
// again. The starting state (s, west neighbour) is the raster scan's, not one the trace itself
// produces: when the trace re-enters s from another background neighbour that leads on to the
// same second pixel (a blob of two pixels side by side), that is the same manner of entry, so
// the test is on the move out of s: stop when s is left for the second pixel from the same
// backtrack as the first time. When the plain test (back at s with the west neighbour as b)
// ends at all, it ends at the same step.
template <class Inside>
std::vector<raster::Point> moore_trace(raster::Point s, Index max_steps, Inside&& inside) {
  std::vector<raster::Point> out{s};
  raster::Point c = s, b{s.x - 1, s.y};  // entered s from the west
  // One step: from (c, b) to the first foreground neighbour clockwise after b; false for an
  // isolated pixel.
  auto step = [&](raster::Point& c, raster::Point& b) {
    const int bdir = direction_of(b.x - c.x, b.y - c.y);
    for (int k = 1; k <= 8; ++k) {
      const int t = (bdir + k) % 8;
      if (inside(c.x + kDx[t], c.y + kDy[t])) {
        const int before = (t + 7) % 8;  // the background neighbour visited just before
        b = {c.x + kDx[before], c.y + kDy[before]};
        c = {c.x + kDx[t], c.y + kDy[t]};
        return true;
      }
    }
    return false;
  };
  if (!step(c, b)) return out;
  const raster::Point c1 = c, b1 = b;  // the first move's result
  for (Index n = 0; n < max_steps; ++n) {
    out.push_back(c);
    step(c, b);
    if (c == s) {
      raster::Point nc = c, nb = b;
      step(nc, nb);
      if (nc == c1 && nb == b1) return out;
    }
  }
  throw Error(ErrorCode::LimitExceeded, "trace_boundary", "blob",
              "the boundary did not close (internal error)");
}

template <class V>
void check_start(const char* op, const V& img, raster::Point start) {
  detail::check_not_empty(op, img);
  detail::check_channels(op, img, 1, 1);
  check_arg(start.x >= 0 && start.y >= 0 && start.x < img.width() && start.y < img.height(), op,
            "start", "is outside the image");
}

}  // namespace

std::vector<raster::Point> trace_boundary(ImageView<const u8> mask, raster::Point start) {
  const char* op = "trace_boundary";
  check_start(op, mask, start);
  check_arg(mask.at(start.x, start.y) != 0, op, "start", "is not a foreground pixel");
  check_arg(start.x == 0 || mask.at(start.x - 1, start.y) == 0, op, "start",
            "its west neighbour must be background");
  return moore_trace(start, 8 * mask.width() * mask.height() + 8, [&](Index x, Index y) {
    return x >= 0 && y >= 0 && x < mask.width() && y < mask.height() && mask.at(x, y) != 0;
  });
}

std::vector<raster::Point> trace_label_boundary(ImageView<const s32> labels, raster::Point start) {
  const char* op = "trace_label_boundary";
  check_start(op, labels, start);
  const s32 l = labels.at(start.x, start.y);
  check_arg(start.x == 0 || labels.at(start.x - 1, start.y) != l, op, "start",
            "its west neighbour must be outside the blob");
  return moore_trace(start, 8 * labels.width() * labels.height() + 8, [&](Index x, Index y) {
    return x >= 0 && y >= 0 && x < labels.width() && y < labels.height() && labels.at(x, y) == l;
  });
}

}  // namespace vc::imgproc
