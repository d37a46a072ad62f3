// OpenCV's anti-aliased line (cv::LINE_AA), see drawing_kernels.hpp. Along the long axis, in
// 16.16 fixed point, each step weights three pixels across the line by a Gaussian of their
// distance from it (in 1/32 pixel), scaled by a slope correction (a diagonal line crosses a
// column over sqrt(1 + m^2) pixels) and, in the first and last two steps, by how much of the
// end pixels the segment covers (in 1/16 pixel).
#include <array>
#include <cmath>
#include <utility>

#include "drawing_kernels.hpp"

namespace vc::raster::detail {
namespace {

// filter[d] for the distance d in 1/32 pixel: 0..31 is the centre pixel (the line at
// d = 15.5 is through its middle), 32..63 a neighbour; 255 exp(-((d - 15.5) / 24)^2).
const std::array<int, 64>& gaussian_filter() {
  static const std::array<int, 64> table = [] {
    std::array<int, 64> t{};
    for (int d = 0; d < 64; ++d)
      t[std::size_t(d)] = int(std::floor(255 * std::exp(-std::pow((d - 15.5) / 24, 2))));
    return t;
  }();
  return table;
}

// The slope correction 256 sqrt((1 + m^2) / 2) for |m| in [k/32, (k+1)/32), at its middle.
int slope_correction(int k) {
  if (k >= 32) return 256;
  const double m = (k + 0.5) / 32;
  return int(std::floor(256 * std::sqrt((1 + m * m) / 2)));
}

}  // namespace

template <PixelType T>
void aa_line(const Canvas<T>& canvas, Point a, Point b) {
  // Clipped to the image first (the rounded-down intersection starts the line, as OpenCV's);
  // the pixels of the three-pixel footprint that fall outside are skipped.
  if (!clip_segment(canvas.width() << kShift, canvas.height() << kShift, a, b)) return;
  const std::array<int, 64>& filter = gaussian_filter();

  const bool x_major = std::abs(b.x - a.x) > std::abs(b.y - a.y);
  // u is the long axis, v the short one; trace u upwards.
  auto u = [&](Point& p) -> Index& { return x_major ? p.x : p.y; };
  auto v = [&](Point& p) -> Index& { return x_major ? p.y : p.x; };
  if (u(b) < u(a)) std::swap(a, b);
  const Index du = u(b) - u(a), dv = v(b) - v(a);
  const Index v_step = (dv << kShift) / (du | 1);
  u(b) += kOne;
  Index count = (u(b) >> kShift) - (u(a) >> kShift);  // steps after the first
  // v at the centre of the first column, plus half a pixel so that >> rounds.
  v(a) += ((v_step * -(u(a) & (kOne - 1))) >> kShift) + kHalf;
  int slope = int((v_step >> (kShift - 5)) & 0x3f);
  if (v_step < 0) slope ^= 0x3f;
  slope = (slope & 0x20) ? 0x100 : slope_correction(slope);
  // The end points' fractions along u, in 1/16 pixel (times 8).
  const int fa = int((u(a) >> (kShift - 7)) & 0x78), fb = int((u(b) >> (kShift - 7)) & 0x78);

  // Weights of the first (s), second and later steps against the last (e) ones: index
  // 3 min(s, 2) + min(e, 2) for s steps done and e to go.
  int ends[9];
  ends[0] = 0;
  ends[8] = slope;
  ends[1] = ends[3] = ((((fb - fa) & 0x78) | 4) * slope >> 8) & 0x1ff;
  ends[2] = ((((0x78 - fa) | 4) * slope) >> 8) & 0x1ff;
  ends[4] = ((((fb - fa) + 0x80) | 4) * slope >> 8) & 0x1ff;
  ends[5] = ((((0x78 - fa) | 4) * slope + (slope << 7)) >> 8) & 0x1ff;
  ends[6] = (((fb | 4) * slope) >> 8) & 0x1ff;
  ends[7] = (((fb | 4) * slope + (slope << 7)) >> 8) & 0x1ff;

  const Index w = canvas.width(), h = canvas.height();
  Index pu = u(a) >> kShift, pv = v(a);
  for (Index s = 0; count >= 0; ++s, --count, ++pu, pv += v_step) {
    const int corr = ends[3 * int(std::min<Index>(s, 2)) + int(std::min<Index>(count, 2))];
    const int d = int((pv >> (kShift - 5)) & 31);
    const Index c = pv >> kShift;
    const int weight[3] = {(corr * filter[std::size_t(d + 32)] >> 8) & 0xff,
                           (corr * filter[std::size_t(d)] >> 8) & 0xff,
                           (corr * filter[std::size_t(63 - d)] >> 8) & 0xff};
    // The three pixels across, c - 1 .. c + 1; when all are inside, without further checks.
    if (pu >= 0 && pu < (x_major ? w : h) && c >= 1 && c + 1 < (x_major ? h : w)) {
      if (x_major) {
        canvas.blend_at(canvas.pixel(pu, c - 1), weight[0]);
        canvas.blend_at(canvas.pixel(pu, c), weight[1]);
        canvas.blend_at(canvas.pixel(pu, c + 1), weight[2]);
      } else {
        T* px = canvas.pixel(c - 1, pu);
        canvas.blend_at(px, weight[0]);
        canvas.blend_at(px + canvas.channels(), weight[1]);
        canvas.blend_at(px + 2 * canvas.channels(), weight[2]);
      }
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      const Index across = c - 1 + k;
      if (x_major)
        canvas.blend(pu, across, weight[k]);
      else
        canvas.blend(across, pu, weight[k]);
    }
  }
}

#define VC_INSTANTIATE(T) template void aa_line<T>(const Canvas<T>&, Point, Point);
VC_RASTER_FOR_EACH_TYPE(VC_INSTANTIATE)
#undef VC_INSTANTIATE

}  // namespace vc::raster::detail
