// cv::clipLine's integer Cohen–Sutherland clip (drawing.hpp): intersections by integer division,
// rounded toward zero, which is how OpenCV's lines meet the image border.
#include "drawing_kernels.hpp"
#include "vc/core/error.hpp"

namespace vc::raster {
namespace detail {

bool clip_segment(Index width, Index height, Point& a, Point& b) {
  if (width <= 0 || height <= 0) return false;
  const Index right = width - 1, bottom = height - 1;
  auto code = [&](Point p) {
    return int(p.x < 0) + int(p.x > right) * 2 + int(p.y < 0) * 4 + int(p.y > bottom) * 8;
  };
  int ca = code(a), cb = code(b);
  if ((ca & cb) != 0 || (ca | cb) == 0) return (ca | cb) == 0;
  // First onto the top or bottom edge, each endpoint in turn (the second uses the moved first);
  // the products need 128 bits for 16.16 coordinates.
  if (ca & 12) {
    const Index e = ca < 8 ? 0 : bottom;
    a.x += Index(Wide(e - a.y) * (b.x - a.x) / (b.y - a.y));
    a.y = e;
    ca = int(a.x < 0) + int(a.x > right) * 2;
  }
  if (cb & 12) {
    const Index e = cb < 8 ? 0 : bottom;
    b.x += Index(Wide(e - b.y) * (b.x - a.x) / (b.y - a.y));
    b.y = e;
    cb = int(b.x < 0) + int(b.x > right) * 2;
  }
  if ((ca & cb) == 0 && (ca | cb) != 0) {
    if (ca) {
      const Index e = ca == 1 ? 0 : right;
      a.y += Index(Wide(e - a.x) * (b.y - a.y) / (b.x - a.x));
      a.x = e;
      ca = 0;
    }
    if (cb) {
      const Index e = cb == 1 ? 0 : right;
      b.y += Index(Wide(e - b.x) * (b.y - a.y) / (b.x - a.x));
      b.x = e;
      cb = 0;
    }
  }
  return (ca | cb) == 0;
}

}  // namespace detail

bool clip_line(Size2 size, Point& a, Point& b) {
  detail::check_point("clip_line", "a", a);
  detail::check_point("clip_line", "b", b);
  check_arg(
      size.width >= 0 && size.height >= 0 && size.width <= kMaxCoord && size.height <= kMaxCoord,
      "clip_line", "size", "must be in 0..2^29");
  return detail::clip_segment(size.width, size.height, a, b);
}

}  // namespace vc::raster
