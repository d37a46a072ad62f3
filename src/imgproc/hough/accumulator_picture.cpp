// The line accumulator as a picture: theta across, rho down, sqrt-scaled votes on a colour
// ramp, rings around chosen lines.
#include <algorithm>
#include <cmath>

#include "vc/imgproc/hough_lines.hpp"
#include "vc/raster/drawing.hpp"

namespace vc::imgproc {

namespace {

// Dark blue -> purple -> orange -> pale yellow, for t in [0, 1].
void ramp(double t, u8* rgb) {
  static constexpr double stops[4][3] = {
      {8, 8, 32}, {110, 30, 140}, {235, 100, 40}, {255, 240, 150}};
  const double s = std::clamp(t, 0.0, 1.0) * 3;
  const int k = std::min(int(s), 2);
  const double f = s - k;
  for (int c = 0; c < 3; ++c)
    rgb[c] = u8(std::lround(stops[k][c] + (stops[k + 1][c] - stops[k][c]) * f));
}

}  // namespace

Image<u8> accumulator_picture(const LineAccumulator& acc, std::span<const PolarLine> marked) {
  constexpr const char* op = "accumulator_picture";
  check_arg(acc.angles > 0 && acc.distances > 0 &&
                acc.votes.size() == std::size_t(acc.angles * acc.distances),
            op, "acc", "must hold angles x distances > 0 cells");
  // At most about 720 rows: each shows the largest of `gy` distance bins (peaks survive), and
  // each angle is `sx` columns wide so that the picture is about 1.5 times as wide as high.
  const Index gy = std::max<Index>(1, (acc.distances + 719) / 720);
  const Index rows = (acc.distances + gy - 1) / gy;
  const Index sx =
      std::clamp<Index>(Index(std::lround(double(rows) * 1.5 / double(acc.angles))), 1, 64);
  Image<u8> img(acc.angles * sx, rows, 3);
  const std::int32_t top =
      std::max<std::int32_t>(1, *std::max_element(acc.votes.begin(), acc.votes.end()));
  for (Index y = 0; y < rows; ++y)
    for (Index n = 0; n < acc.angles; ++n) {
      std::int32_t v = 0;
      for (Index r = y * gy; r < std::min(acc.distances, (y + 1) * gy); ++r)
        v = std::max(v, acc.at(n, r));
      u8 rgb[3];
      ramp(std::sqrt(double(std::max(v, 0)) / top), rgb);
      for (Index k = 0; k < sx; ++k)
        for (int c = 0; c < 3; ++c) img.at(n * sx + k, y, c) = rgb[c];
    }
  const raster::Colour red{255, 40, 40, 255};
  for (const PolarLine& l : marked) {
    const double n = (double(l.theta) - acc.min_theta) / acc.theta_step;
    const double r = double(l.rho) / acc.rho_step + double(acc.distances - 1) * 0.5;
    if (!std::isfinite(n) || !std::isfinite(r)) continue;
    const raster::Point centre{Index(std::lround(std::clamp(n + 0.5, -1e6, 1e6) * double(sx))),
                               Index(std::lround(std::clamp(r / double(gy), -1e6, 1e6)))};
    raster::circle<u8>(img.view(), centre, 6, red, {2, raster::LineType::AntiAliased, 0});
  }
  return img;
}

}  // namespace vc::imgproc
