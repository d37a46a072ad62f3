// The test card of the demo gallery (demo.hpp): content with known structure at every scale.
#include <cmath>
#include <numbers>

#include "demo.hpp"
#include "vc/core/error.hpp"

namespace vc::cli {

Image<u8> demo_test_card(Index width, Index height) {
  check_arg(width >= 64 && height >= 64 && width <= 16384 && height <= 16384, "demo_test_card",
            "size", "width and height must be in 64..16384");
  Image<u8> img(width, height, 3);
  auto set = [&](Index x, Index y, u8 r, u8 g, u8 b) {
    u8* p = &img.at(x, y, 0);
    p[0] = r, p[1] = g, p[2] = b;
  };
  const Index bars_h = height / 4, ramps_h = height / 4, lower = bars_h + ramps_h;
  // Colour bars: white, yellow, cyan, green, magenta, red, blue, black (SMPTE order, full scale).
  static const u8 bars[8][3] = {{255, 255, 255}, {255, 255, 0}, {0, 255, 255}, {0, 255, 0},
                                {255, 0, 255},   {255, 0, 0},   {0, 0, 255},   {0, 0, 0}};
  for (Index y = 0; y < bars_h; ++y)
    for (Index x = 0; x < width; ++x) {
      const auto& c = bars[x * 8 / width];
      set(x, y, c[0], c[1], c[2]);
    }
  // Ramps 0..255 left to right: grey, then red, green and blue.
  for (Index y = bars_h; y < lower; ++y) {
    const Index band = (y - bars_h) * 4 / ramps_h;
    for (Index x = 0; x < width; ++x) {
      const u8 v = u8(x * 255 / (width - 1));
      set(x, y, band == 0 || band == 1 ? v : 0, band == 0 || band == 2 ? v : 0,
          band == 0 || band == 3 ? v : 0);
    }
  }
  // Lower half: a zone plate on the left, checkerboards on the right.
  const Index zone_w = width / 2, lh = height - lower;
  const double cx = double(zone_w) / 2, cy = double(lower) + double(lh) / 2;
  const double rim = std::min(double(zone_w), double(lh)) / 2;
  for (Index y = lower; y < height; ++y)
    for (Index x = 0; x < zone_w; ++x) {
      const double dx = double(x) - cx, dy = double(y) - cy;
      const double v = 127.5 + 127.5 * std::cos(std::numbers::pi * (dx * dx + dy * dy) / (2 * rim));
      const u8 g = u8(std::lround(v));
      set(x, y, g, g, g);
    }
  for (Index y = lower; y < height; ++y)
    for (Index x = zone_w; x < width; ++x) {
      const Index u = x - zone_w, v = y - lower;
      // Top half of the region: 16 px squares; bottom: 4 px on the left, 1 px on the right.
      const Index cell = v < lh / 2 ? 16 : (u < (width - zone_w) / 2 ? 4 : 1);
      const bool on = ((u / cell) + (v / cell)) % 2 == 0;
      const u8 g = on ? 235 : 16;
      set(x, y, g, g, g);
    }
  return img;
}

}  // namespace vc::cli
