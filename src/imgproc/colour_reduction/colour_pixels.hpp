#pragma once
// The RGB of a pixel of a grey, grey+alpha, RGB or RGBA u8 row (alpha ignored), shared by the
// colour-reduction operations.

#include "vc/imgproc/palette.hpp"

namespace vc::imgproc::detail {

inline Rgb8 rgb_at(const u8* row, Index x, int channels) {
  const u8* p = row + x * channels;
  return channels <= 2 ? Rgb8{p[0], p[0], p[0]} : Rgb8{p[0], p[1], p[2]};
}

inline int distance2(const Rgb8& a, const Rgb8& b) {
  const int dr = int(a[0]) - int(b[0]), dg = int(a[1]) - int(b[1]), db = int(a[2]) - int(b[2]);
  return dr * dr + dg * dg + db * db;
}

inline int distance2(int r, int g, int b, const Rgb8& c) {
  const int dr = r - int(c[0]), dg = g - int(c[1]), db = b - int(c[2]);
  return dr * dr + dg * dg + db * db;
}

// The nearest palette entry (ties to the lower index).
inline int nearest(const Palette& p, int r, int g, int b) {
  int best = 0, best_d = distance2(r, g, b, p.colours[0]);
  for (std::size_t i = 1; i < p.colours.size(); ++i) {
    const int d = distance2(r, g, b, p.colours[i]);
    if (d < best_d) best_d = d, best = int(i);
  }
  return best;
}

void check_palette_source(std::string_view op, ImageView<const u8> src);
void check_palette(std::string_view op, const Palette& palette);

}  // namespace vc::imgproc::detail
