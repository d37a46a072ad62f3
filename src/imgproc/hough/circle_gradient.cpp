// The steps of the Hough gradient method for circles shared by hough_circles and its reference:
// OpenCV 4.6's HoughCirclesGradient, its parameters, votes, candidates and radius histogram.
#include "hough/circle_gradient.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <string>

#include "vc/imgproc/canny.hpp"
#include "vc/imgproc/gradient.hpp"

namespace vc::imgproc::hough {

namespace {

int cv_ceil(float v) {
  const int i = cv_round(v);
  return i + (float(i) < v);
}

void check_positive(std::string_view arg, double v) {
  check_arg(std::isfinite(v) && v > 0, kCirclesOp, arg, "must be a positive number");
  check_arg(v < double(1 << 30), kCirclesOp, arg, "is too large (at most 2^30)");
}

}  // namespace

CircleGradientPlan circle_gradient_plan(Index width, Index height, const HoughCirclesOptions& o) {
  check_positive("dp", o.dp);
  check_arg(o.dp <= 1024, kCirclesOp, "dp", "is above 1024 pixels per accumulator cell");
  check_positive("min_dist", o.min_dist);
  check_positive("param1", o.param1);
  check_positive("param2", o.param2);
  check_arg(o.min_radius <= (1 << 30), kCirclesOp, "min_radius", "is too large (at most 2^30)");
  CircleGradientPlan p;
  p.dp = std::max(float(o.dp), 1.f);
  p.idp = 1.f / p.dp;
  p.min_dist = float(o.min_dist);
  p.canny_high = cv_round(o.param1);
  p.canny_low = std::max(1, p.canny_high / 2);
  p.acc_threshold = cv_round(o.param2);
  p.min_radius = std::max(0, o.min_radius);
  p.centres_only = o.max_radius < 0;
  p.max_radius = o.max_radius;
  if (p.max_radius <= 0)
    p.max_radius = int(std::max(width, height));
  else if (p.max_radius <= p.min_radius)
    p.max_radius = p.min_radius + 2;
  p.acols = cv_ceil(float(width) * p.idp);
  p.arows = cv_ceil(float(height) * p.idp);
  // OpenCV's 10 bins per dp over [min_radius, max_radius]; distances within the image reach
  // only the first few, and bins no distance reaches change nothing (the scan skips them).
  const int bins = cv_round(float(p.max_radius - p.min_radius) / p.dp * 10.f);
  const double reach = std::hypot(double(width), double(height)) + 4 * double(p.dp) + 2;
  const double reachable = std::max(0.0, (reach - p.min_radius) / p.dp * 10) + 2;
  p.bins = std::max(1, std::min(bins, int(std::min(reachable, double(1 << 30)))));
  if (p.bins >= (1 << 22))
    throw Error(ErrorCode::LimitExceeded, kCirclesOp, "dp",
                "the radius histogram would have more than 2^22 bins (a larger dp needs fewer)");
  return p;
}

GradientEdges gradient_edges(ImageView<const u8> grey, int ksize, Border border, double low,
                             double high, bool l2) {
  GradientEdges g;
  const DerivOptions d{.border = border};
  g.dx = sobel<s16>(grey, 1, 0, ksize, d);
  g.dy = sobel<s16>(grey, 0, 1, ksize, d);
  g.edges = canny(g.dx.view(), g.dy.view(), low, high, l2);
  return g;
}

bool vote_centres(int x, int y, int vx, int vy, const CircleGradientPlan& p, std::int32_t* acc) {
  if (vx == 0 && vy == 0) return false;
  const float fx = float(vx), fy = float(vy);
  const float mag = std::sqrt(fx * fx + fy * fy);
  if (mag < 1.0f) return false;
  // Steps of one pixel along the gradient, in 1/1024 of an accumulator cell.
  std::int64_t sx = cv_round(fx * p.idp * 1024.f / mag);
  std::int64_t sy = cv_round(fy * p.idp * 1024.f / mag);
  const std::int64_t x0 = cv_round(float(x) * p.idp * 1024.f);
  const std::int64_t y0 = cv_round(float(y) * p.idp * 1024.f);
  const Index astep = p.astep();
  for (int k = 0; k < 2; ++k) {
    std::int64_t x1 = x0 + p.min_radius * sx, y1 = y0 + p.min_radius * sy;
    for (std::int64_t r = p.min_radius; r <= p.max_radius; x1 += sx, y1 += sy, ++r) {
      const std::int64_t x2 = x1 >> 10, y2 = y1 >> 10;
      if (x2 < 0 || x2 >= p.acols || y2 < 0 || y2 >= p.arows) break;
      ++acc[y2 * astep + x2];
    }
    sx = -sx;
    sy = -sy;
  }
  return true;
}

void centre_cells(const std::int32_t* acc, const CircleGradientPlan& p, int y0, int y1,
                  std::vector<int>& out) {
  const int astep = int(p.astep());
  for (int y = std::max(y0, 1); y < std::min(y1, p.arows + 1); ++y) {
    for (int x = 1; x < astep - 1; ++x) {
      const int i = y * astep + x;
      const std::int32_t v = acc[i];
      if (v > p.acc_threshold && v > acc[i - 1] && v >= acc[i + 1] && v > acc[i - astep] &&
          v >= acc[i + astep])
        out.push_back(i);
    }
  }
}

void sort_centre_cells(std::vector<int>& cells, const std::int32_t* acc) {
  std::sort(cells.begin(), cells.end(),
            [acc](int a, int b) { return acc[a] > acc[b] || (acc[a] == acc[b] && a < b); });
}

int estimate_radius(std::span<const float> r2, const CircleGradientPlan& p, std::span<int> bins,
                    std::span<float> dist, float& r) {
  r = 0;
  if (r2.empty()) return 0;
  constexpr int kBinsPerDp = 10;
  const int nbins = p.bins;
  const float min_r = float(p.min_radius);
  for (std::size_t k = 0; k < r2.size(); ++k) dist[k] = std::sqrt(r2[k]);
  std::fill(bins.begin(), bins.begin() + nbins, 0);
  for (std::size_t k = 0; k < r2.size(); ++k) {
    const int bin = cv_round((dist[k] - min_r) / p.dp * float(kBinsPerDp));
    ++bins[std::size_t(std::max(0, std::min(nbins - 1, bin)))];
  }
  return radius_from_histogram(bins, p, r);
}

int radius_from_histogram(std::span<const int> bins, const CircleGradientPlan& p, float& r) {
  constexpr int kBinsPerDp = 10;
  const int nbins = p.bins;
  const float min_r = float(p.min_radius);
  // From the largest distance down, each run of kBinsPerDp bins starting at an occupied bin is
  // a radius; the best has the most pixels per unit radius. As OpenCV, the bin below a run is
  // skipped, and bin 0 never starts one.
  int best = 0;
  float r_best = 0;
  for (int j = nbins - 1; j > 0; --j) {
    if (!bins[std::size_t(j)]) continue;
    const int up = j;
    int count = 0;
    for (; j > up - kBinsPerDp && j >= 0; --j) count += bins[std::size_t(j)];
    const float r_cur = float(up + j) / 2.f / float(kBinsPerDp) * p.dp + min_r;
    if (float(count) * r_best >= float(best) * r_cur || (r_best < FLT_EPSILON && count >= best)) {
      r_best = r_cur;
      best = count;
    }
  }
  r = r_best;
  return best;
}

namespace {

// Whether c is at least min_dist (squared: d2) from every circle of kept.
bool far_from(std::span<const HoughCircle> kept, const HoughCircle& c, float d2) {
  for (const HoughCircle& k : kept) {
    const float dx = c.x - k.x, dy = c.y - k.y;
    if (dx * dx + dy * dy < d2) return false;
  }
  return true;
}

}  // namespace

void order_and_suppress(std::vector<HoughCircle>& circles, float min_dist) {
  std::sort(circles.begin(), circles.end(), [](const HoughCircle& a, const HoughCircle& b) {
    if (a.votes != b.votes) return a.votes > b.votes;
    if (a.r != b.r) return a.r > b.r;
    if (a.x != b.x) return a.x < b.x;
    return a.y < b.y;
  });
  const float d2 = min_dist * min_dist;
  std::size_t kept = circles.empty() ? 0 : 1;
  for (std::size_t i = 1; i < circles.size(); ++i)
    if (far_from(std::span(circles.data(), kept), circles[i], d2)) circles[kept++] = circles[i];
  circles.resize(kept);
}

std::vector<HoughCircle> centres_only(const std::vector<int>& cells, const std::int32_t* acc,
                                      const CircleGradientPlan& p) {
  std::vector<HoughCircle> out;
  const float d2 = p.min_dist * p.min_dist;
  const int astep = int(p.astep());
  for (int cell : cells) {
    const HoughCircle c{cell_centre(cell % astep, p.dp), cell_centre(cell / astep, p.dp), 0,
                        acc[cell]};
    if (far_from(out, c, d2)) out.push_back(c);
  }
  return out;
}

}  // namespace vc::imgproc::hough
