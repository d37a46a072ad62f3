#pragma once
// The RGB of a pixel of a grey, grey+alpha, RGB or RGBA u8 row (alpha ignored), shared by the
// colour-reduction operations.

#include "vc/core/parallel.hpp"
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

// A 1-channel image of index_of(x, y, rgb) for every pixel of src, rows in parallel (each
// pixel on its own, so the result does not depend on the thread count).
template <class F>
Image<u8> map_pixels(ImageView<const u8> src, F index_of) {
  Image<u8> out(src.width(), src.height(), 1);
  const int ch = src.channels();
  parallel_rows(src.height(), src.width(), [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y) {
      const u8* row = src.row(y);
      u8* o = out.row(y);
      for (Index x = 0; x < src.width(); ++x) o[x] = u8(index_of(x, y, rgb_at(row, x, ch)));
    }
  });
  return out;
}

void check_palette_source(std::string_view op, ImageView<const u8> src);
void check_palette(std::string_view op, const Palette& palette);

}  // namespace vc::imgproc::detail
