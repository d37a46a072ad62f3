// Bilateral filter: precomputed spatial offsets/weights over the disc and a colour-weight table
// indexed by the (integer) colour distance.
#include "vc/imgproc/bilateral.hpp"

#include <cmath>
#include <vector>

#include "vc/core/parallel.hpp"
#include "vc/core/saturate.hpp"

namespace vc::imgproc {

Image<u8> bilateral_filter(ImageView<const u8> src, int diameter, double sigma_colour,
                           double sigma_space, Border border) {
  const char* op = "bilateral_filter";
  check_arg(src.channels() == 1 || src.channels() == 3, op, "src", "must have 1 or 3 channels");
  check_arg(std::isfinite(sigma_colour) && std::isfinite(sigma_space), op, "sigma",
            "must be finite");
  check_arg(diameter <= 255, op, "diameter", "must be at most 255");
  if (sigma_colour <= 0) sigma_colour = 1;
  if (sigma_space <= 0) sigma_space = 1;
  const int radius = diameter <= 0 ? int(std::nearbyint(sigma_space * 1.5))
                                   : diameter / 2;  // cvRound: half to even
  check_arg(radius <= 127, op, "sigma_space", "gives a radius above 127");
  const int ch = src.channels();
  const double gc = -0.5 / (sigma_colour * sigma_colour), gs = -0.5 / (sigma_space * sigma_space);
  std::vector<float> colour_w(static_cast<std::size_t>(ch * 256));
  for (int i = 0; i < ch * 256; ++i) colour_w[std::size_t(i)] = float(std::exp(i * i * gc));
  struct Tap {
    Index dx, dy;
    float w;
  };
  std::vector<Tap> taps;
  for (int j = -radius; j <= radius; ++j)
    for (int i = -radius; i <= radius; ++i) {
      const double r = std::sqrt(double(i * i + j * j));
      if (r > radius) continue;
      taps.push_back({i, j, float(std::exp(r * r * gs))});
    }
  Image<u8> dst(src.width(), src.height(), ch);
  const Index w = src.width(), h = src.height();
  parallel_rows(h, w * Index(taps.size()), [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y)
      for (Index x = 0; x < w; ++x) {
        const u8* p = &src.at(x, y);
        float sum[3] = {0, 0, 0}, wsum = 0;
        const bool inside = x >= radius && y >= radius && x + radius < w && y + radius < h;
        for (const Tap& t : taps) {
          const u8* q;
          if (inside) {
            q = &src.at(x + t.dx, y + t.dy);
          } else {
            const Index qx = border_index(x + t.dx, w, border),
                        qy = border_index(y + t.dy, h, border);
            if (qx < 0 || qy < 0) continue;  // Constant: outside pixels do not take part
            q = &src.at(qx, qy);
          }
          int delta = 0;
          for (int c = 0; c < ch; ++c) delta += std::abs(int(q[c]) - int(p[c]));
          const float wt = t.w * colour_w[std::size_t(delta)];
          for (int c = 0; c < ch; ++c) sum[c] += float(q[c]) * wt;
          wsum += wt;
        }
        u8* d = &dst.at(x, y);
        for (int c = 0; c < ch; ++c) d[c] = saturate<u8>(sum[c] / wsum);
      }
  });
  return dst;
}

}  // namespace vc::imgproc
