// Error diffusion to a palette: Floyd–Steinberg (1976) and Atkinson (MacPaint, 1984), in
// integer sixteenths / eighths with one division per pixel, as Pillow's libImaging does it:
// errors are summed as they arrive and divided (toward zero) when the pixel is reached.
//
//   Floyd–Steinberg          Atkinson
//         *  7                     *  1  1
//      3  5  1                  1  1  1
//      (/16)                       1        (/8; a quarter of the error is dropped)
//
// With `serpentine`, odd rows run right to left and the kernel is mirrored.

#include <algorithm>
#include <array>
#include <string>

#include "checks.hpp"
#include "colour_pixels.hpp"
#include "vc/imgproc/dither.hpp"

namespace vc::imgproc {
namespace detail {

Image<u8> ordered_indices(ImageView<const u8> src, const Palette& palette, int n);

namespace {

inline int clip8(int v) {
  return v < 0 ? 0 : v > 255 ? 255 : v;
}

// One accumulator row per kernel row below (or at) the current one, indexed by column + 2 so
// that x - 2 .. x + 2 stay inside; each entry holds three channels.
using Row = std::vector<std::array<int, 3>>;

Image<u8> diffuse(ImageView<const u8> src, const Palette& palette, Dither method, bool serpentine) {
  const Index w = src.width();
  const int ch = src.channels();
  const bool atkinson = method == Dither::Atkinson;
  const int divisor = atkinson ? 8 : 16;
  Image<u8> out(w, src.height(), 1);
  Row here(std::size_t(w + 4)), next(std::size_t(w + 4)), after(std::size_t(w + 4));
  for (Index y = 0; y < src.height(); ++y) {
    const int dir = serpentine && (y % 2) ? -1 : 1;
    const u8* row = src.row(y);
    u8* o = out.row(y);
    for (Index i = 0; i < w; ++i) {
      const Index x = dir > 0 ? i : w - 1 - i;
      const Rgb8 c = rgb_at(row, x, ch);
      const std::size_t k = std::size_t(x + 2);
      int v[3];
      for (int j = 0; j < 3; ++j)
        v[j] = clip8(int(c[std::size_t(j)]) + here[k][std::size_t(j)] / divisor);
      const int index = nearest(palette, v[0], v[1], v[2]);
      o[x] = u8(index);
      const Rgb8& p = palette.colours[std::size_t(index)];
      for (int j = 0; j < 3; ++j) {
        const std::size_t cj = std::size_t(j);
        const int e = v[j] - int(p[cj]);
        auto at = [&](Row& r, Index dx) -> int& { return r[std::size_t(x + 2 + dx * dir)][cj]; };
        if (atkinson) {
          at(here, 1) += e, at(here, 2) += e;
          at(next, -1) += e, at(next, 0) += e, at(next, 1) += e;
          at(after, 0) += e;
        } else {
          at(here, 1) += 7 * e;
          at(next, -1) += 3 * e, at(next, 0) += 5 * e, at(next, 1) += e;
        }
      }
    }
    here.swap(next);
    next.swap(after);
    std::fill(after.begin(), after.end(), std::array<int, 3>{0, 0, 0});
  }
  return out;
}

}  // namespace
}  // namespace detail

Image<u8> dither_indices(ImageView<const u8> src, const Palette& palette, const DitherOptions& o) {
  constexpr std::string_view op = "dither_indices";
  detail::check_palette_source(op, src);
  detail::check_palette(op, palette);
  switch (o.method) {
    case Dither::None:
      return nearest_indices(src, palette);
    case Dither::FloydSteinberg:
    case Dither::Atkinson:
      return detail::diffuse(src, palette, o.method, o.serpentine);
    case Dither::Bayer2:
      return detail::ordered_indices(src, palette, 2);
    case Dither::Bayer4:
      return detail::ordered_indices(src, palette, 4);
    case Dither::Bayer8:
      return detail::ordered_indices(src, palette, 8);
  }
  throw_invalid(op, "options", "unknown dither method");
}

Image<u8> dither_to_palette(ImageView<const u8> src, const Palette& palette,
                            const DitherOptions& o) {
  const Image<u8> indices = dither_indices(src, palette, o);
  const int ch = src.channels();
  const bool grey = ch <= 2 && is_grey(palette);
  if (ch != 2 && ch != 4) return palette_colours(indices.cview(), palette, grey);
  Image<u8> alpha(src.width(), src.height(), 1);
  for (Index y = 0; y < src.height(); ++y)
    for (Index x = 0; x < src.width(); ++x) alpha.at(x, y) = src.row(y)[x * ch + ch - 1];
  return palette_colours(indices.cview(), palette, grey, alpha.cview());
}

}  // namespace vc::imgproc
