// Bilateral filter: precomputed spatial offsets/weights over the disc and a colour-weight table
// indexed by the (integer) colour distance.
#include "vc/imgproc/bilateral.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "bilateral_kernels.hpp"
#include "vc/core/parallel.hpp"
#include "vc/core/saturate.hpp"

namespace vc::imgproc {

namespace {

// The weight tables both paths share: colour weights by integer distance, and the taps of
// the disc (offsets and spatial weights) in row-major order.
struct BilateralPlan {
  int radius = 0;
  std::vector<float> colour_w;
  struct Tap {
    Index dx, dy;
    float w;
  };
  std::vector<Tap> taps;
};

BilateralPlan plan_bilateral(ImageView<const u8> src, int diameter, double sigma_colour,
                             double sigma_space) {
  const char* op = "bilateral_filter";
  check_arg(src.channels() == 1 || src.channels() == 3, op, "src", "must have 1 or 3 channels");
  check_arg(std::isfinite(sigma_colour) && std::isfinite(sigma_space), op, "sigma",
            "must be finite");
  check_arg(diameter <= 255, op, "diameter", "must be at most 255");
  if (sigma_colour <= 0) sigma_colour = 1;
  if (sigma_space <= 0) sigma_space = 1;
  BilateralPlan pl;
  pl.radius = diameter <= 0 ? int(std::nearbyint(sigma_space * 1.5))
                            : diameter / 2;  // cvRound: half to even
  check_arg(pl.radius <= 127, op, "sigma_space", "gives a radius above 127");
  const int ch = src.channels();
  const double gc = -0.5 / (sigma_colour * sigma_colour), gs = -0.5 / (sigma_space * sigma_space);
  pl.colour_w.resize(static_cast<std::size_t>(ch * 256));
  for (int i = 0; i < ch * 256; ++i) pl.colour_w[std::size_t(i)] = float(std::exp(i * i * gc));
  for (int j = -pl.radius; j <= pl.radius; ++j)
    for (int i = -pl.radius; i <= pl.radius; ++i) {
      const double r = std::sqrt(double(i * i + j * j));
      if (r > pl.radius) continue;
      pl.taps.push_back({i, j, float(std::exp(r * r * gs))});
    }
  return pl;
}

// The disc in row-major order is point-symmetric: tap n−1−k is −tap k (checked, not assumed).
bool symmetric_taps(const BilateralPlan& pl) {
  const std::size_t n = pl.taps.size();
  for (std::size_t k = 0; k < n; ++k)
    if (pl.taps[k].dx != -pl.taps[n - 1 - k].dx || pl.taps[k].dy != -pl.taps[n - 1 - k].dy ||
        pl.taps[k].w != pl.taps[n - 1 - k].w)
      return false;
  return n % 2 == 1;
}

// Block width of the grey pair-weight kernel, and the most weight floats a band may keep
// (16 MB; larger radii use the per-tap row kernel).
constexpr Index kBlockWidth = 256;
constexpr Index kMaxBlockWork = Index(1) << 22;

// One output pixel by the definition: the taps in the plan's order, outside taps mapped by
// the border (Constant: outside pixels do not take part).
void bilateral_pixel(ImageView<const u8> src, Index x, Index y, const BilateralPlan& pl,
                     Border border, u8* d) {
  const Index w = src.width(), h = src.height();
  const int ch = src.channels(), radius = pl.radius;
  const u8* p = &src.at(x, y);
  float sum[3] = {0, 0, 0}, wsum = 0;
  const bool inside = x >= radius && y >= radius && x + radius < w && y + radius < h;
  for (const BilateralPlan::Tap& t : pl.taps) {
    const u8* q;
    if (inside) {
      q = &src.at(x + t.dx, y + t.dy);
    } else {
      const Index qx = border_index(x + t.dx, w, border), qy = border_index(y + t.dy, h, border);
      if (qx < 0 || qy < 0) continue;  // Constant: outside pixels do not take part
      q = &src.at(qx, qy);
    }
    int delta = 0;
    for (int c = 0; c < ch; ++c) delta += std::abs(int(q[c]) - int(p[c]));
    const float wt = t.w * pl.colour_w[std::size_t(delta)];
    for (int c = 0; c < ch; ++c) sum[c] += float(q[c]) * wt;
    wsum += wt;
  }
  for (int c = 0; c < ch; ++c) d[c] = saturate<u8>(sum[c] / wsum);
}

}  // namespace

Image<u8> bilateral_filter_reference(ImageView<const u8> src, int diameter, double sigma_colour,
                                     double sigma_space, Border border) {
  const BilateralPlan pl = plan_bilateral(src, diameter, sigma_colour, sigma_space);
  Image<u8> dst(src.width(), src.height(), src.channels());
  const Index w = src.width(), h = src.height();
  parallel_rows(h, w * Index(pl.taps.size()), [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y)
      for (Index x = 0; x < w; ++x) bilateral_pixel(src, x, y, pl, border, &dst.at(x, y));
  });
  return dst;
}

// Bordered planes of the image (so every tap is one offset, the same in every plane) and the
// SIMD kernels. With a Constant border (which drops the outside taps) the kernels run on the
// interior, where every tap is inside the image, and the frame of width r takes the
// reference's per-pixel sum; the planes' border is then filled by replication, read only by
// weights that no interior output uses.
Image<u8> bilateral_filter(ImageView<const u8> src, int diameter, double sigma_colour,
                           double sigma_space, Border border) {
  const BilateralPlan pl = plan_bilateral(src, diameter, sigma_colour, sigma_space);
  const Index w = src.width(), h = src.height(), r = pl.radius;
  const bool constant = border == Border::Constant;
  const Index m = constant ? r : 0;  // the frame the kernels leave out
  if (w <= 2 * m || h <= 2 * m)
    return bilateral_filter_reference(src, diameter, sigma_colour, sigma_space, border);
  const Border fill = constant ? Border::Replicate : border;
  const int ch = src.channels();
  // r rows and 2r columns of border (the grey block kernel's weights reach 2r sideways).
  const Index bx = 2 * r;
  std::vector<Image<u8>> planes;
  for (int c = 0; c < ch; ++c) planes.emplace_back(w + 2 * bx, h + 2 * r, 1);
  parallel_rows(h + 2 * r, (w + 2 * bx) * ch, [&](Index y0, Index y1) {
    for (Index y = y0; y < y1; ++y) {
      const u8* s = src.row(border_index(y - r, h, fill));
      for (int c = 0; c < ch; ++c) {
        u8* d = planes[std::size_t(c)].row(y);
        for (Index x = 0; x < bx; ++x) {
          d[x] = s[border_index(x - bx, w, fill) * ch + c];
          d[bx + w + x] = s[border_index(w + x, w, fill) * ch + c];
        }
        if (ch == 1)
          std::copy(s, s + w, d + bx);
        else
          for (Index x = 0; x < w; ++x) d[bx + x] = s[x * ch + c];
      }
    }
  });
  const Index stride = planes[0].view().stride_bytes();  // u8: bytes are elements
  std::vector<Index> offsets;
  std::vector<float> space_w;
  for (const auto& t : pl.taps) {
    offsets.push_back(t.dy * stride + t.dx);
    space_w.push_back(t.w);
  }
  Image<u8> dst(w, h, ch);
  // The region the kernels compute: columns [m, w - m), rows [m, h - m).
  const Index iw = w - 2 * m, ih = h - 2 * m;
  const auto centre_at = [&](const u8** centre, Index x, Index y) {
    for (int c = 0; c < ch; ++c) centre[c] = planes[std::size_t(c)].row(y + r) + bx + x;
  };
  const int ntaps = int(pl.taps.size());
  if (symmetric_taps(pl) && ntaps <= detail::kBilateralBlockMaxTaps &&
      detail::bilateral_block_work_floats(kBlockWidth, pl.radius, ntaps) <= kMaxBlockWork) {
    // Blocks of kBlockWidth columns (the weight rows stay in cache) per band of rows.
    std::vector<Index> dx, dy;
    for (const auto& t : pl.taps) dx.push_back(t.dx), dy.push_back(t.dy);
    // At most 8 bands (each output is computed the same in any band, so the split does not
    // change a byte); each band allocates its weight rows once.
    const Index band = std::max<Index>(64, (ih + 7) / 8);
    parallel_for(0, (ih + band - 1) / band, 1, [&](Index b0, Index b1) {
      std::vector<float> work(std::size_t(
          detail::bilateral_block_work_floats(std::min(kBlockWidth, iw), pl.radius, ntaps)));
      for (Index b = b0; b < b1; ++b) {
        const Index y0 = m + b * band, y1 = std::min(h - m, y0 + band);
        for (Index x0 = m; x0 < w - m; x0 += kBlockWidth) {
          const u8* centre[3];
          centre_at(centre, x0, y0);
          detail::bilateral_block_simd(centre, ch, stride, dst.row(y0) + x0 * ch,
                                       dst.view().stride_bytes(), std::min(kBlockWidth, w - m - x0),
                                       y1 - y0, pl.radius, dx.data(), dy.data(), space_w.data(),
                                       ntaps, pl.colour_w.data(), work.data());
        }
      }
    });
  } else {
    parallel_rows(ih, iw * ch * Index(pl.taps.size()), [&](Index y0, Index y1) {
      for (Index y = m + y0; y < m + y1; ++y) {
        const u8* centre[3];
        centre_at(centre, m, y);
        detail::bilateral_row_simd(centre, ch, dst.row(y) + m * ch, iw, offsets.data(),
                                   space_w.data(), int(offsets.size()), pl.colour_w.data());
      }
    });
  }
  if (m > 0)  // the frame: every pixel within r of the image's edge
    parallel_rows(h, 4 * m * Index(pl.taps.size()), [&](Index y0, Index y1) {
      for (Index y = y0; y < y1; ++y) {
        const bool edge_row = y < m || y >= h - m;
        for (Index x = 0; x < w; ++x) {
          if (!edge_row && x == m) x = w - m;
          bilateral_pixel(src, x, y, pl, border, &dst.at(x, y));
        }
      }
    });
  return dst;
}

}  // namespace vc::imgproc
