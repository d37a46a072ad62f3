// Cohen–Sutherland line clipping (Sproull and Sutherland 1968), see line_clip.hpp.
#include "vc/raster/line_clip.hpp"

#include "vc/core/error.hpp"

namespace vc::raster {

static void check_window(const char* op, const ClipWindow& w) {
  check_arg(std::isfinite(w.xmin) && std::isfinite(w.xmax) && std::isfinite(w.ymin) &&
                std::isfinite(w.ymax) && w.xmin <= w.xmax && w.ymin <= w.ymax,
            op, "window", "must be finite with xmin <= xmax and ymin <= ymax");
}

unsigned outcode(PointF p, const ClipWindow& w) {
  unsigned code = kInside;
  if (p.x < w.xmin)
    code |= kLeft;
  else if (p.x > w.xmax)
    code |= kRight;
  if (p.y < w.ymin)
    code |= kTop;
  else if (p.y > w.ymax)
    code |= kBottom;
  return code;
}

std::optional<Segment> clip_line_cohen_sutherland(PointF a, PointF b, const ClipWindow& w) {
  check_window("clip_line_cohen_sutherland", w);
  check_arg(std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(b.x) && std::isfinite(b.y),
            "clip_line_cohen_sutherland", "a-b", "coordinates must be finite");
  unsigned ca = outcode(a, w), cb = outcode(b, w);
  // Each pass puts one endpoint on one edge line, clearing that bit for good; rounding can
  // set another bit, so allow a few passes more than the four edges.
  for (int pass = 0; pass < 12; ++pass) {
    if ((ca | cb) == 0) return Segment{a, b};
    if (ca & cb) return std::nullopt;
    const unsigned c = ca ? ca : cb;
    PointF p;
    // The intersection with the edge line; the divisions are safe because the segment
    // crosses that line (the endpoints' codes differ in this bit).
    if (c & kTop) {
      p = {a.x + (b.x - a.x) * (w.ymin - a.y) / (b.y - a.y), w.ymin};
    } else if (c & kBottom) {
      p = {a.x + (b.x - a.x) * (w.ymax - a.y) / (b.y - a.y), w.ymax};
    } else if (c & kRight) {
      p = {w.xmax, a.y + (b.y - a.y) * (w.xmax - a.x) / (b.x - a.x)};
    } else {
      p = {w.xmin, a.y + (b.y - a.y) * (w.xmin - a.x) / (b.x - a.x)};
    }
    if (c == ca) {
      a = p;
      ca = outcode(a, w);
    } else {
      b = p;
      cb = outcode(b, w);
    }
  }
  return std::nullopt;  // only reachable for segments grazing a corner within rounding
}

}  // namespace vc::raster
