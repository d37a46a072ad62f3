// Mapping pixels to a palette (nearest colour) and back to colours.

#include <string>

#include "checks.hpp"
#include "colour_pixels.hpp"

namespace vc::imgproc {
namespace detail {

void check_palette_source(std::string_view op, ImageView<const u8> src) {
  check_not_empty(op, src);
  check_channels(op, src, 1, 4);
}

void check_palette(std::string_view op, const Palette& palette) {
  check_arg(!palette.colours.empty() && palette.colours.size() <= 256, op, "palette",
            "must hold 1..256 colours, not " + std::to_string(palette.colours.size()));
}

}  // namespace detail

Image<u8> nearest_indices(ImageView<const u8> src, const Palette& palette) {
  detail::check_palette_source("nearest_indices", src);
  detail::check_palette("nearest_indices", palette);
  return detail::map_pixels(
      src, [&](Index, Index, const Rgb8& c) { return detail::nearest(palette, c[0], c[1], c[2]); });
}

Image<u8> palette_colours(ImageView<const u8> indices, const Palette& palette, bool grey,
                          ImageView<const u8> alpha) {
  constexpr std::string_view op = "palette_colours";
  detail::check_not_empty(op, indices, "indices");
  detail::check_channels(op, indices, 1, 1, "indices");
  detail::check_palette(op, palette);
  const bool has_alpha = !alpha.empty();
  if (has_alpha)
    check_arg(alpha.size() == indices.size() && alpha.channels() == 1, op, "alpha",
              "must be one channel of the size of the indices");
  const int ch = (grey ? 1 : 3) + (has_alpha ? 1 : 0);
  Image<u8> out(indices.width(), indices.height(), ch);
  for (Index y = 0; y < indices.height(); ++y) {
    const u8* in = indices.row(y);
    u8* o = out.row(y);
    for (Index x = 0; x < indices.width(); ++x) {
      check_arg(in[x] < palette.colours.size(), op, "indices",
                "index " + std::to_string(in[x]) + " is past the palette's " +
                    std::to_string(palette.colours.size()) + " colours");
      const Rgb8& c = palette.colours[in[x]];
      u8* p = o + x * ch;
      if (grey) {
        p[0] = c[0];
      } else {
        p[0] = c[0], p[1] = c[1], p[2] = c[2];
      }
      if (has_alpha) p[ch - 1] = alpha.row(y)[x];
    }
  }
  return out;
}

bool is_grey(const Palette& palette) {
  for (const Rgb8& c : palette.colours)
    if (c[0] != c[1] || c[1] != c[2]) return false;
  return true;
}

}  // namespace vc::imgproc
