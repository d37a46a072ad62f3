// Ordered dithering (Bayer, "An optimum method for two-level rendition of continuous-tone
// pictures", 1973): a threshold pattern tiled over the image. The n×n Bayer matrix is built
// recursively, M_2n = [[4M, 4M + 2], [4M + 3, 4M + 1]] from M_1 = [0]; entry m gives the
// offset ((m + 0.5) / n² - 0.5) × s added to every channel before the nearest palette colour
// is taken, where s is the palette's spacing: 255 / (cbrt(colours) - 1) for a colour palette
// spread over the cube, 255 / (colours - 1) for a grey one (the distance between levels). For
// two colours black and white this is the classic threshold map.

#include <algorithm>
#include <cmath>

#include "colour_pixels.hpp"

namespace vc::imgproc::detail {

std::vector<int> bayer_matrix(int n) {
  std::vector<int> m = {0};
  for (int size = 1; size < n; size *= 2) {
    std::vector<int> next(std::size_t(4 * size * size));
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        const int v = 4 * m[std::size_t(y * size + x)];
        const int s2 = 2 * size;
        next[std::size_t(y * s2 + x)] = v;
        next[std::size_t(y * s2 + x + size)] = v + 2;
        next[std::size_t((y + size) * s2 + x)] = v + 3;
        next[std::size_t((y + size) * s2 + x + size)] = v + 1;
      }
    m = std::move(next);
  }
  return m;
}

Image<u8> ordered_indices(ImageView<const u8> src, const Palette& palette, int n) {
  const std::vector<int> m = bayer_matrix(n);
  const double k = double(palette.colours.size());
  const double levels =
      std::max(2.0, is_grey(palette) ? k : std::cbrt(k));  // 1 colour: no spread to divide
  const double spread = 255.0 / (levels - 1.0);
  std::vector<int> offset(m.size());
  for (std::size_t i = 0; i < m.size(); ++i)
    offset[i] = int(std::lround(((double(m[i]) + 0.5) / double(n * n) - 0.5) * spread));
  return map_pixels(src, [&](Index x, Index y, const Rgb8& c) {
    const int d = offset[std::size_t((y % n) * n + x % n)];
    return nearest(palette, std::clamp(c[0] + d, 0, 255), std::clamp(c[1] + d, 0, 255),
                   std::clamp(c[2] + d, 0, 255));
  });
}

}  // namespace vc::imgproc::detail
