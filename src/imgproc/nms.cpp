// Non-maximum suppression (f32) and hysteresis thresholding.
#include "vc/imgproc/nms.hpp"

#include <cmath>
#include <vector>

namespace vc::imgproc {

Image<f32> non_maximum_suppression(ImageView<const f32> mag, ImageView<const f32> gx,
                                   ImageView<const f32> gy) {
  const char* op = "non_maximum_suppression";
  check_same_shape(op, mag, gx);
  check_same_shape(op, mag, gy);
  check_arg(mag.channels() == 1, op, "magnitude", "must have one channel");
  const Index w = mag.width(), h = mag.height();
  auto at = [&](Index x, Index y) -> float {
    return x < 0 || y < 0 || x >= w || y >= h ? 0.f : mag.at(x, y);
  };
  const double tan22 = std::tan(M_PI / 8), tan67 = std::tan(3 * M_PI / 8);
  Image<f32> out(w, h, 1);
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w; ++x) {
      const float m = mag.at(x, y);
      const double ax = std::abs(double(gx.at(x, y))), ay = std::abs(double(gy.at(x, y)));
      bool keep;
      if (ay < tan22 * ax) {
        keep = m > at(x - 1, y) && m >= at(x + 1, y);
      } else if (ay > tan67 * ax) {
        keep = m > at(x, y - 1) && m >= at(x, y + 1);
      } else {
        const Index s = (gx.at(x, y) < 0) != (gy.at(x, y) < 0) ? -1 : 1;
        keep = m > at(x - s, y - 1) && m > at(x + s, y + 1);
      }
      out.at(x, y) = keep ? m : 0.f;
    }
  return out;
}

Image<u8> hysteresis_threshold(ImageView<const f32> s, double low, double high) {
  const char* op = "hysteresis_threshold";
  check_arg(s.channels() == 1, op, "strength", "must have one channel");
  check_arg(std::isfinite(low) && std::isfinite(high) && low <= high, op, "low, high",
            "must be finite with low <= high");
  const Index w = s.width(), h = s.height();
  Image<u8> out = Image<u8>::zeros(w, h, 1);
  std::vector<std::pair<Index, Index>> stack;
  for (Index y = 0; y < h; ++y)
    for (Index x = 0; x < w; ++x)
      if (s.at(x, y) > high) out.at(x, y) = 255, stack.push_back({x, y});
  while (!stack.empty()) {
    const auto [x, y] = stack.back();
    stack.pop_back();
    for (Index dy = -1; dy <= 1; ++dy)
      for (Index dx = -1; dx <= 1; ++dx) {
        const Index u = x + dx, v = y + dy;
        if (u < 0 || v < 0 || u >= w || v >= h || out.at(u, v)) continue;
        if (s.at(u, v) > low) out.at(u, v) = 255, stack.push_back({u, v});
      }
  }
  return out;
}

}  // namespace vc::imgproc
