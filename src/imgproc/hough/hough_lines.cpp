// The standard Hough transform for lines as cv::HoughLines (OpenCV 4.6): the grid, the votes
// (parallel by angle rows, SIMD bins), the local maxima and their order; and the reference.
#include "vc/imgproc/hough_lines.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "hough/hough_lines_kernels.hpp"
#include "hough/line_grid.hpp"
#include "vc/core/parallel.hpp"

namespace vc::imgproc {
namespace hough {

namespace {

constexpr const char* kOp = "hough_lines";

void check_step(std::string_view op, std::string_view arg, double v) {
  check_arg(std::isfinite(v) && v > 0 && float(v) > 0, op, arg, "must be a positive number");
}

}  // namespace

LineGrid line_grid(std::string_view op, Index width, Index height, const HoughLinesOptions& o) {
  check_step(op, "rho", o.rho);
  check_step(op, "theta", o.theta);
  check_arg(std::isfinite(o.min_theta) && std::isfinite(o.max_theta), op, "min_theta, max_theta",
            "must be finite");
  check_arg(o.max_theta >= o.min_theta, op, "max_theta", "must be at least min_theta");
  check_arg(double(o.threshold) < double(width) * double(height), op, "threshold",
            std::to_string(o.threshold) + " is not below the number of pixels (" +
                std::to_string(width * height) + "): no line can have more votes");
  LineGrid g;
  g.rho = float(o.rho);
  g.theta = float(o.theta);
  g.irho = 1 / g.rho;
  g.min_theta = o.min_theta;
  const double angles = (o.max_theta - o.min_theta) / double(g.theta);
  // OpenCV divides the int 2 (w + h) + 1 by the float rho in float.
  const float distances = float(2 * (width + height) + 1) / g.rho;
  check_accumulator_size(op, "rho, theta", angles + 2, double(distances) + 2);
  check_arg(distances < float(1 << 22), op, "rho", "is too small: more than 2^22 distance bins");
  g.numangle = cv_round(angles);
  g.numrho = cv_round(distances);
  g.cos_irho.resize(std::size_t(std::max(g.numangle, 0)));
  g.sin_irho.resize(g.cos_irho.size());
  float ang = float(o.min_theta);
  for (int n = 0; n < g.numangle; ang += g.theta, ++n) {
    g.sin_irho[std::size_t(n)] = float(std::sin(double(ang)) * g.irho);
    g.cos_irho[std::size_t(n)] = float(std::cos(double(ang)) * g.irho);
  }
  return g;
}

std::vector<std::int32_t> vote_lines(const std::vector<EdgePoint>& pts, const LineGrid& g) {
  std::vector<std::int32_t> acc(g.cells(), 0);
  if (pts.empty() || g.numangle <= 0 || g.numrho <= 0) return acc;
  std::vector<float> xs(pts.size()), ys(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) xs[i] = float(pts[i].x), ys[i] = float(pts[i].y);
  const int last = g.numrho + 1;
  // Each chunk of angle rows writes only its own rows: the votes do not depend on the threads.
  parallel_for(0, g.numangle, 4, [&](Index n0, Index n1) {
    std::vector<std::int32_t> scratch(static_cast<std::size_t>(kVoteBlock));
    vote_angle_rows(xs.data(), ys.data(), Index(pts.size()), g.cos_irho.data(), g.sin_irho.data(),
                    int(n0), int(n1), g.offset(), last, acc.data(), g.stride(), scratch.data());
  });
  return acc;
}

std::vector<PolarLine> padded_maxima(const std::int32_t* acc, const LineGrid& g, int threshold,
                                     bool simd) {
  std::vector<std::int32_t> found;
  const Index stride = g.stride();
  if (g.numangle > 0 && g.numrho > 0) {
    if (simd) {
      // Rows in chunks, each chunk's cells in index order, the chunks concatenated in order.
      const Index rows = g.numangle, grain = 16;
      std::vector<std::vector<std::int32_t>> parts(std::size_t((rows + grain - 1) / grain));
      parallel_for(0, rows, grain, [&](Index a, Index b) {
        local_maxima_rows(acc, stride, a + 1, b + 1, threshold, parts[std::size_t(a / grain)]);
      });
      for (const auto& p : parts) found.insert(found.end(), p.begin(), p.end());
    } else {
      // OpenCV's loop: distances outside, angles inside.
      for (int r = 0; r < g.numrho; ++r)
        for (int n = 0; n < g.numangle; ++n) {
          const Index base = (n + 1) * stride + r + 1;
          const std::int32_t a = acc[base];
          if (a > threshold && a > acc[base - 1] && a >= acc[base + 1] && a > acc[base - stride] &&
              a >= acc[base + stride])
            found.push_back(std::int32_t(base));
        }
    }
  }
  std::sort(found.begin(), found.end(), [acc](std::int32_t l1, std::int32_t l2) {
    return acc[l1] > acc[l2] || (acc[l1] == acc[l2] && l1 < l2);
  });
  std::vector<PolarLine> lines;
  lines.reserve(found.size());
  for (const std::int32_t idx : found) {
    const int n = int(idx / stride) - 1;
    const int r = int(idx - (n + 1) * stride) - 1;
    lines.push_back({(float(r) - float(g.numrho - 1) * 0.5f) * g.rho,
                     float(g.min_theta) + float(n) * g.theta, acc[idx]});
  }
  return lines;
}

namespace {

void check_scales(const HoughLinesOptions& o) {
  for (const auto& [v, name] : {std::pair{o.srn, "srn"}, std::pair{o.stn, "stn"}})
    check_arg(std::isfinite(v) && v >= 0, kOp, name, "must be a finite number >= 0");
  if (o.srn != 0 || o.stn != 0) {
    check_arg(cv_round(o.srn) >= 1 && cv_round(o.stn) >= 1, kOp, "srn, stn",
              "must both round to at least 1 for the multi-scale transform (both 0: standard)");
    check_arg(o.srn <= 4096 && o.stn <= 4096, kOp, "srn, stn", "must be at most 4096");
  }
}

LineAccumulator public_accumulator(const std::vector<std::int32_t>& padded, const LineGrid& g) {
  LineAccumulator a;
  a.angles = std::max(g.numangle, 0);
  a.distances = std::max(g.numrho, 0);
  a.rho_step = g.rho;
  a.theta_step = g.theta;
  a.min_theta = float(g.min_theta);
  a.votes.resize(std::size_t(a.angles * a.distances));
  for (Index n = 0; n < a.angles; ++n)
    std::copy_n(padded.data() + (n + 1) * g.stride() + 1, a.distances,
                a.votes.data() + n * a.distances);
  return a;
}

}  // namespace
}  // namespace hough

std::vector<PolarLine> hough_lines(ImageView<const u8> edges, const HoughLinesOptions& options) {
  hough::check_edge_image(hough::kOp, edges);
  const hough::LineGrid g = hough::line_grid(hough::kOp, edges.width(), edges.height(), options);
  hough::check_scales(options);
  if (options.srn != 0 || options.stn != 0) return hough::hough_lines_sdiv(edges, options, false);
  const auto acc = hough::vote_lines(hough::edge_points(edges), g);
  return hough::padded_maxima(acc.data(), g, options.threshold, true);
}

LineAccumulator hough_line_accumulator(ImageView<const u8> edges,
                                       const HoughLinesOptions& options) {
  constexpr const char* op = "hough_line_accumulator";
  hough::check_edge_image(op, edges);
  HoughLinesOptions o = options;
  o.threshold = 0;  // not used
  const hough::LineGrid g = hough::line_grid(op, edges.width(), edges.height(), o);
  return hough::public_accumulator(hough::vote_lines(hough::edge_points(edges), g), g);
}

std::vector<PolarLine> lines_in_accumulator(const LineAccumulator& acc, int threshold) {
  check_arg(acc.angles >= 0 && acc.distances >= 0 &&
                acc.votes.size() == std::size_t(acc.angles * acc.distances),
            "lines_in_accumulator", "acc", "votes must hold angles x distances cells");
  hough::LineGrid g;
  g.rho = acc.rho_step;
  g.theta = acc.theta_step;
  g.min_theta = double(acc.min_theta);
  g.numangle = int(acc.angles);
  g.numrho = int(acc.distances);
  std::vector<std::int32_t> padded(g.cells(), 0);
  for (Index n = 0; n < acc.angles; ++n)
    std::copy_n(acc.votes.data() + n * acc.distances, acc.distances,
                padded.data() + (n + 1) * g.stride() + 1);
  return hough::padded_maxima(padded.data(), g, threshold, true);
}

std::vector<PolarLine> hough_lines_reference(ImageView<const u8> edges,
                                             const HoughLinesOptions& options) {
  hough::check_edge_image(hough::kOp, edges);
  const hough::LineGrid g = hough::line_grid(hough::kOp, edges.width(), edges.height(), options);
  hough::check_scales(options);
  if (options.srn != 0 || options.stn != 0) return hough::hough_lines_sdiv(edges, options, true);
  // OpenCV's stage 1: every pixel, every angle.
  std::vector<std::int32_t> acc(g.cells(), 0);
  const Index stride = g.stride();
  for (Index i = 0; i < edges.height(); ++i)
    for (Index j = 0; j < edges.width(); ++j) {
      if (edges.at(j, i) == 0) continue;
      for (int n = 0; n < g.numangle; ++n) {
        int r = hough::cv_round(float(j) * g.cos_irho[std::size_t(n)] +
                                float(i) * g.sin_irho[std::size_t(n)]);
        r = std::clamp(r + g.offset(), 0, g.numrho + 1);
        ++acc[std::size_t((n + 1) * stride + r)];
      }
    }
  return hough::padded_maxima(acc.data(), g, options.threshold, false);
}

}  // namespace vc::imgproc
