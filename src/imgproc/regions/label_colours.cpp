// label_colours: a picture of a label image, one colour per label.
#include <cmath>

#include "checks.hpp"
#include "vc/core/parallel.hpp"
#include "vc/imgproc/connected_components.hpp"

namespace vc::imgproc {

namespace {
// Label l's colour: hue l · 137.5° (the golden angle, so neighbouring labels differ a lot),
// saturation and value alternating between two levels so that hues that come round again
// still differ.
void colour_of(std::int64_t l, u8* rgb) {
  const double hue = std::fmod(double(l) * 137.50776405003785, 360.0) / 60.0;
  const double s = l % 2 ? 0.85 : 0.55, v = l % 3 ? 1.0 : 0.8;
  const int sector = int(hue) % 6;
  const double f = hue - std::floor(hue);
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  const double table[6][3] = {{v, t, p}, {q, v, p}, {p, v, t}, {p, q, v}, {t, p, v}, {v, p, q}};
  for (int c = 0; c < 3; ++c) rgb[c] = u8(std::lround(table[sector][c] * 255));
}
}  // namespace

Image<u8> label_colours(ImageView<const s32> labels) {
  detail::check_not_empty("label_colours", labels);
  detail::check_channels("label_colours", labels, 1, 1);
  Image<u8> out(labels.width(), labels.height(), 3);
  parallel_rows(labels.height(), labels.width(), [&](Index y0, Index y1) {
    s32 last = 0;
    u8 colour[3] = {0, 0, 0};
    for (Index y = y0; y < y1; ++y) {
      const s32* l = labels.row(y);
      u8* d = out.row(y);
      for (Index x = 0; x < labels.width(); ++x) {
        if (l[x] != last) {
          last = l[x];
          if (last > 0)
            colour_of(last, colour);
          else
            colour[0] = colour[1] = colour[2] = 0;
        }
        d[3 * x] = colour[0];
        d[3 * x + 1] = colour[1];
        d[3 * x + 2] = colour[2];
      }
    }
  });
  return out;
}

}  // namespace vc::imgproc
