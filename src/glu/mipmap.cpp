#include "vc/glu/mipmap.hpp"

#include <algorithm>
#include <cmath>

#include "vc/core/error.hpp"

namespace vc::glu {

Index glu_power_of_two(Index n) {
  check_arg(n >= 1, "glu::glu_power_of_two", "n", "must be >= 1");
  // Mesa libGLU's nearestPower: shift down, but 3 (binary 11) rounds up to 4.
  Index p = 1;
  while (n != 1) {
    if (n == 3) return p * 4;
    n >>= 1;
    p *= 2;
  }
  return p;
}

namespace {

// The input as a tight image of 1, 2 or 4 channels.
Image<u8> to_texture_channels(ImageView<const u8> in) {
  const int c = in.channels() == 3 ? 4 : in.channels();
  Image<u8> out(in.width(), in.height(), c);
  for (Index y = 0; y < in.height(); ++y)
    for (Index x = 0; x < in.width(); ++x)
      for (int k = 0; k < c; ++k) out.at(x, y, k) = k < in.channels() ? in.at(x, y, k) : u8(255);
  return out;
}

// gluScaleImage's area-weighted box filter: output texel (x, y) averages the source area
// [x·sx, (x+1)·sx) × [y·sy, (y+1)·sy), sx = w_in / w_out, each source texel weighted by the
// part of it inside; truncated, as libGLU's scale_internal_ubyte (checked against it).
Image<u8> scale_box(ImageView<const u8> in, Index ow, Index oh) {
  const int c = in.channels();
  Image<u8> out(ow, oh, c);
  const double sx = double(in.width()) / double(ow), sy = double(in.height()) / double(oh);
  std::vector<double> acc(static_cast<std::size_t>(c));
  for (Index y = 0; y < oh; ++y) {
    const double y0 = double(y) * sy, y1 = double(y + 1) * sy;
    for (Index x = 0; x < ow; ++x) {
      const double x0 = double(x) * sx, x1 = double(x + 1) * sx;
      std::fill(acc.begin(), acc.end(), 0.0);
      double area = 0;
      for (Index j = Index(std::floor(y0)); j < Index(std::ceil(y1)) && j < in.height(); ++j) {
        const double wy = std::min(y1, double(j + 1)) - std::max(y0, double(j));
        for (Index i = Index(std::floor(x0)); i < Index(std::ceil(x1)) && i < in.width(); ++i) {
          const double w = wy * (std::min(x1, double(i + 1)) - std::max(x0, double(i)));
          if (w <= 0) continue;
          area += w;
          for (int k = 0; k < c; ++k) acc[std::size_t(k)] += w * in.at(i, j, k);
        }
      }
      for (int k = 0; k < c; ++k)
        out.at(x, y, k) = u8(std::clamp(std::floor(acc[std::size_t(k)] / area), 0.0, 255.0));
    }
  }
  return out;
}

// One level down: the 2×2 (or 2×1 once a side is 1) box average, rounded as libGLU does
// (halveImage_ubyte rounds, halve1Dimage_ubyte truncates; checked against it).
Image<u8> halve(ImageView<const u8> in) {
  const int c = in.channels();
  const Index w = in.width(), h = in.height();
  Image<u8> out(std::max<Index>(1, w / 2), std::max<Index>(1, h / 2), c);
  for (Index y = 0; y < out.height(); ++y)
    for (Index x = 0; x < out.width(); ++x)
      for (int k = 0; k < c; ++k) {
        if (w > 1 && h > 1) {
          const unsigned s = unsigned(in.at(2 * x, 2 * y, k)) + in.at(2 * x + 1, 2 * y, k) +
                             in.at(2 * x, 2 * y + 1, k) + in.at(2 * x + 1, 2 * y + 1, k);
          out.at(x, y, k) = u8((s + 2) / 4);
        } else if (w > 1) {
          out.at(x, y, k) = u8((unsigned(in.at(2 * x, y, k)) + in.at(2 * x + 1, y, k)) / 2);
        } else {
          out.at(x, y, k) = u8((unsigned(in.at(x, 2 * y, k)) + in.at(x, 2 * y + 1, k)) / 2);
        }
      }
  return out;
}

}  // namespace

std::vector<Image<u8>> build_2d_mipmap_levels(ImageView<const u8> image) {
  constexpr const char* op = "glu::build_2d_mipmaps";
  check_arg(!image.empty(), op, "image", "is empty");
  check_arg(image.channels() >= 1 && image.channels() <= 4, op, "image", "needs 1 to 4 channels");
  check_arg(
      image.width() <= pipeline::kMaxTextureSide && image.height() <= pipeline::kMaxTextureSide, op,
      "image", "side above 16384");
  std::vector<Image<u8>> levels;
  Image<u8> base = to_texture_channels(image);
  const Index pw = std::min(glu_power_of_two(base.width()), pipeline::kMaxTextureSide);
  const Index ph = std::min(glu_power_of_two(base.height()), pipeline::kMaxTextureSide);
  if (pw != base.width() || ph != base.height()) base = scale_box(base.cview(), pw, ph);
  levels.push_back(std::move(base));
  while (levels.back().width() > 1 || levels.back().height() > 1)
    levels.push_back(halve(levels.back().cview()));
  return levels;
}

pipeline::Texture2D build_2d_mipmaps(ImageView<const u8> image) {
  std::vector<Image<u8>> levels = build_2d_mipmap_levels(image);
  pipeline::Texture2D t = pipeline::Texture2D::from_image(levels[0].cview());
  std::vector<u8> tight;
  for (std::size_t l = 1; l < levels.size(); ++l) {
    const Image<u8>& im = levels[l];
    const std::size_t row = std::size_t(im.width() * im.channels());
    tight.resize(row * std::size_t(im.height()));
    for (Index y = 0; y < im.height(); ++y)
      std::copy_n(im.row(y), row, tight.data() + row * std::size_t(y));
    t.set_level(int(l), tight.data(), tight.size());
  }
  return t;
}

}  // namespace vc::glu
