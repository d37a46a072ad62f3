// The progressive probabilistic Hough transform as cv::HoughLinesP (OpenCV 4.6), step for step:
// OpenCV's generator, its accumulator, its fixed-point walks. The reference and the fast path
// share the walks; they differ in how a point's bins are found (one angle at a time, or a SIMD
// row of angles) and in the cell type (the fast path uses 16 bits when no cell can leave them).
#include "vc/imgproc/hough_lines_p.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "hough/hough_common.hpp"
#include "hough/hough_lines_kernels.hpp"

namespace vc::imgproc {
namespace hough {
namespace {

constexpr const char* kOp = "hough_lines_p";
constexpr double kPi = 3.14159265358979323846;

// cv::RNG: multiply-with-carry, state = (state mod 2^32) * 4164903690 + (state >> 32); the
// low 32 bits are the output. uniform(a, b) = a + next() mod (b - a).
class OpenCVRng {
 public:
  explicit OpenCVRng(std::uint64_t seed) : state_(seed ? seed : 0xffffffffu) {}
  std::uint32_t next() {
    state_ = std::uint64_t(std::uint32_t(state_)) * 4164903690u + std::uint32_t(state_ >> 32);
    return std::uint32_t(state_);
  }
  int uniform(int a, int b) { return a == b ? a : int(next() % std::uint32_t(b - a)) + a; }

 private:
  std::uint64_t state_;
};

struct PGrid {
  int numangle = 0, numrho = 0;
  std::vector<float> cos_irho, sin_irho;
  int offset() const { return (numrho - 1) / 2; }
};

PGrid probabilistic_grid(Index w, Index h, const HoughLinesPOptions& o) {
  for (const auto& [v, name] : {std::pair{o.rho, "rho"}, std::pair{o.theta, "theta"}})
    check_arg(std::isfinite(v) && v > 0 && float(v) > 0, kOp, name, "must be a positive number");
  check_arg(double(o.threshold) <= double(w) * double(h), kOp, "threshold",
            std::to_string(o.threshold) + " is above the number of pixels (" +
                std::to_string(w * h) + "): no segment can have that many votes");
  for (const auto& [v, name] :
       {std::pair{o.min_length, "min_length"}, std::pair{o.max_gap, "max_gap"}})
    check_arg(std::isfinite(v) && v >= 0 && v <= double(1 << 30), kOp, name,
              "must be a number from 0 to 2^30");
  const float rho = float(o.rho), theta = float(o.theta), irho = 1 / rho;
  const double angles = kPi / double(theta);
  const float distances = float(2 * (w + h) + 1) / rho;
  check_accumulator_size(kOp, "rho, theta", angles, double(distances));
  check_arg(distances < float(1 << 22), kOp, "rho", "is too small: more than 2^22 distance bins");
  PGrid g;
  g.numangle = cv_round(angles);
  g.numrho = cv_round(distances);
  g.cos_irho.resize(std::size_t(g.numangle));
  g.sin_irho.resize(std::size_t(g.numangle));
  for (int n = 0; n < g.numangle; ++n) {
    g.cos_irho[std::size_t(n)] = float(std::cos(double(n) * double(theta)) * irho);
    g.sin_irho[std::size_t(n)] = float(std::sin(double(n) * double(theta)) * irho);
  }
  return g;
}

// The bins of point (x, y) in every angle row: cells n * numrho + clamp(cvRound(...) + offset).
template <bool kSimd>
void point_bins(const PGrid& g, int x, int y, std::int32_t* idx) {
  if constexpr (kSimd) {
    point_bins_row(g.cos_irho.data(), g.sin_irho.data(), g.numangle, float(x), float(y), g.offset(),
                   g.numrho, idx);
  } else {
    for (int n = 0; n < g.numangle; ++n) {
      const int r =
          cv_round(float(x) * g.cos_irho[std::size_t(n)] + float(y) * g.sin_irho[std::size_t(n)]) +
          g.offset();
      idx[n] = n * g.numrho + std::clamp(r, 0, g.numrho - 1);
    }
  }
}

template <class Cell, bool kSimd>
std::vector<Segment> progressive(ImageView<const u8> image, const PGrid& g, int threshold,
                                 int line_length, int line_gap, std::uint64_t seed) {
  const int width = int(image.width()), height = int(image.height());
  std::vector<Cell> accum(std::size_t(g.numangle) * std::size_t(g.numrho), Cell(0));
  std::vector<u8> mask(std::size_t(width) * std::size_t(height), 0);
  std::vector<EdgePoint> nzloc = edge_points(image);
  for (const EdgePoint& p : nzloc)
    mask[std::size_t(p.y) * std::size_t(width) + std::size_t(p.x)] = 1;
  std::vector<std::int32_t> idx(std::size_t(g.numangle) + 16);
  std::vector<Segment> lines;
  if (g.numangle <= 0 || g.numrho <= 0) return lines;
  OpenCVRng rng(seed);
  constexpr int shift = 16;

  for (int count = int(nzloc.size()); count > 0; --count) {
    // A random point of the remaining ones, "removed" by the last one taking its place.
    const int k = rng.uniform(0, count);
    const EdgePoint point = nzloc[std::size_t(k)];
    nzloc[std::size_t(k)] = nzloc[std::size_t(count - 1)];
    const int i = point.y, j = point.x;
    // Claimed already by another line.
    if (!mask[std::size_t(i) * std::size_t(width) + std::size_t(j)]) continue;

    // Its votes, and the first angle with the most.
    int max_val = threshold - 1, max_n = 0;
    point_bins<kSimd>(g, j, i, idx.data());
    for (int n = 0; n < g.numangle; ++n) {
      const int val = ++accum[std::size_t(idx[std::size_t(n)])];
      if (max_val < val) {
        max_val = val;
        max_n = n;
      }
    }
    if (max_val < threshold) continue;

    // Walk from the point both ways along the line at that angle, in 16.16 fixed point along
    // the minor axis.
    const float a = -g.sin_irho[std::size_t(max_n)], b = g.cos_irho[std::size_t(max_n)];
    std::int64_t x0 = j, y0 = i, dx0, dy0;
    const bool xflag = std::fabs(a) > std::fabs(b);
    if (xflag) {
      dx0 = a > 0 ? 1 : -1;
      dy0 = cv_round(b * float(1 << shift) / std::fabs(a));  // in float, as OpenCV
      y0 = (y0 << shift) + (1 << (shift - 1));
    } else {
      dy0 = b > 0 ? 1 : -1;
      dx0 = cv_round(a * float(1 << shift) / std::fabs(b));
      x0 = (x0 << shift) + (1 << (shift - 1));
    }
    auto pixel = [&](std::int64_t x, std::int64_t y, std::int64_t& j1, std::int64_t& i1) {
      j1 = xflag ? x : x >> shift;
      i1 = xflag ? y >> shift : y;
    };
    EdgePoint line_end[2] = {};
    for (int side = 0; side < 2; ++side) {
      int gap = 0;
      std::int64_t x = x0, y = y0, dx = side ? -dx0 : dx0, dy = side ? -dy0 : dy0;
      for (;; x += dx, y += dy) {
        std::int64_t j1, i1;
        pixel(x, y, j1, i1);
        if (j1 < 0 || j1 >= width || i1 < 0 || i1 >= height) break;
        if (mask[std::size_t(i1) * std::size_t(width) + std::size_t(j1)]) {
          gap = 0;
          line_end[side] = {std::int32_t(j1), std::int32_t(i1)};
        } else if (++gap > line_gap) {
          break;
        }
      }
    }
    const bool good_line = std::abs(line_end[1].x - line_end[0].x) >= line_length ||
                           std::abs(line_end[1].y - line_end[0].y) >= line_length;

    // Walk again to the ends: release the points (and, for a kept segment, their votes).
    for (int side = 0; side < 2; ++side) {
      std::int64_t x = x0, y = y0, dx = side ? -dx0 : dx0, dy = side ? -dy0 : dy0;
      for (;; x += dx, y += dy) {
        std::int64_t j1, i1;
        pixel(x, y, j1, i1);
        u8& m = mask[std::size_t(i1) * std::size_t(width) + std::size_t(j1)];
        if (m) {
          if (good_line) {
            point_bins<kSimd>(g, int(j1), int(i1), idx.data());
            for (int n = 0; n < g.numangle; ++n) --accum[std::size_t(idx[std::size_t(n)])];
          }
          m = 0;
        }
        if (i1 == line_end[side].y && j1 == line_end[side].x) break;
      }
    }
    if (good_line) lines.push_back({line_end[0].x, line_end[0].y, line_end[1].x, line_end[1].y});
  }
  return lines;
}

}  // namespace
}  // namespace hough

std::vector<Segment> hough_lines_p(ImageView<const u8> edges, const HoughLinesPOptions& options) {
  hough::check_edge_image(hough::kOp, edges);
  const hough::PGrid g = hough::probabilistic_grid(edges.width(), edges.height(), options);
  const int length = hough::cv_round(options.min_length), gap = hough::cv_round(options.max_gap);
  // A cell holds the points of a strip rho wide (at most ceil(rho sqrt 2) + 2 a row or column),
  // and loses at most as many: 16 bits suffice when that times the longer side fits.
  const double strip = std::ceil(double(float(options.rho)) * std::sqrt(2.0)) + 2;
  if (strip * double(std::max(edges.width(), edges.height())) <= 32767)
    return hough::progressive<std::int16_t, true>(edges, g, options.threshold, length, gap,
                                                  options.seed);
  return hough::progressive<std::int32_t, true>(edges, g, options.threshold, length, gap,
                                                options.seed);
}

std::vector<Segment> hough_lines_p_reference(ImageView<const u8> edges,
                                             const HoughLinesPOptions& options) {
  hough::check_edge_image(hough::kOp, edges);
  const hough::PGrid g = hough::probabilistic_grid(edges.width(), edges.height(), options);
  return hough::progressive<std::int32_t, false>(edges, g, options.threshold,
                                                 hough::cv_round(options.min_length),
                                                 hough::cv_round(options.max_gap), options.seed);
}

}  // namespace vc::imgproc
