// cv::HoughCircles (OpenCV 4.6): the gradient method's fast path (votes by row bands and radii by
// centres over threads, the radius histograms in SIMD) and the reference (OpenCV's loops, one
// thread); the alternative method is in circle_alt.cpp.
#include "vc/imgproc/hough_circles.hpp"

#include <algorithm>
#include <string>

#include "hough/circle_gradient.hpp"
#include "hough/circle_radius_kernels.hpp"
#include "vc/core/parallel.hpp"

namespace vc::imgproc {

namespace {

using hough::CircleGradientPlan;
using hough::kCirclesOp;

void check_grey(ImageView<const u8> grey) {
  check_arg(!grey.empty(), kCirclesOp, "image", "is empty");
  check_arg(grey.channels() == 1, kCirclesOp, "image",
            "has " + std::to_string(grey.channels()) + " channels, needs 1 (grey)");
  if (grey.width() > (Index(1) << 20) || grey.height() > (Index(1) << 20))
    throw Error(ErrorCode::LimitExceeded, kCirclesOp, "image", "is more than 2^20 pixels a side");
}

hough::GradientEdges sobel_canny(ImageView<const u8> grey, const CircleGradientPlan& p) {
  return hough::gradient_edges(grey, 3, Border::Replicate, p.canny_low, p.canny_high, false);
}

// Rows [y0, y1) of the edges vote into acc; their voting pixels are marked in `voted`.
Index vote_rows(const hough::GradientEdges& g, const CircleGradientPlan& p, Index y0, Index y1,
                std::int32_t* acc, ImageView<u8> voted) {
  Index n = 0;
  for (Index y = y0; y < y1; ++y) {
    const u8* e = g.edges.row(y);
    const s16* dx = g.dx.row(y);
    const s16* dy = g.dy.row(y);
    u8* v = voted.row(y);
    for (Index x = 0; x < g.edges.width(); ++x) {
      if (!e[x]) continue;
      if (hough::vote_centres(int(x), int(y), dx[x], dy[x], p, acc)) {
        v[x] = 1;
        ++n;
      }
    }
  }
  return n;
}

// The voting pixels in raster order as floats; those of row y are [start[y], start[y + 1]).
struct PointRows {
  std::vector<float> xs, ys;
  std::vector<std::size_t> start;
};

PointRows point_rows(ImageView<const u8> voted) {
  PointRows pr;
  pr.start.reserve(std::size_t(voted.height()) + 1);
  for (Index y = 0; y < voted.height(); ++y) {
    pr.start.push_back(pr.xs.size());
    const u8* v = voted.row(y);
    for (Index x = 0; x < voted.width(); ++x)
      if (v[x]) {
        pr.xs.push_back(float(x));
        pr.ys.push_back(float(y));
      }
  }
  pr.start.push_back(pr.xs.size());
  return pr;
}

// The radius histogram of the centre (cx, cy) (hist: plan.bins + 1 ints). When there are more
// voting pixels than max_radius², only the rows and columns within max_radius + 1 of the
// centre are looked at (OpenCV's window, truncated to int as OpenCV's); else all of them.
void centre_histogram(const PointRows& pr, Index w, Index h, float cx, float cy,
                      const CircleGradientPlan& p, std::int32_t* hist) {
  const float lo = float(p.min_radius) * float(p.min_radius);
  const float hi = float(p.max_radius) * float(p.max_radius);
  const float min_r = float(p.min_radius);
  std::fill_n(hist, p.bins + 1, 0);
  const auto n = Index(pr.xs.size());
  if (double(n) < double(p.max_radius) * double(p.max_radius)) {
    hough::radius_histogram(pr.xs.data(), pr.ys.data(), n, cx, cy, lo, hi, min_r, p.dp, p.bins,
                            hist);
    return;
  }
  const float outer = float(p.max_radius + 1);
  const auto x0 = float(std::max<Index>(Index(cx - outer), 0));
  const auto x1 = float(std::min<Index>(Index(cx + outer), w));
  const Index y0 = std::max<Index>(Index(cy - outer), 0),
              y1 = std::min<Index>(Index(cy + outer), h);
  for (Index y = y0; y < y1; ++y) {
    const float* b = pr.xs.data() + pr.start[std::size_t(y)];
    const float* e = pr.xs.data() + pr.start[std::size_t(y) + 1];
    const float* first = std::lower_bound(b, e, x0);
    const float* last = std::lower_bound(first, e, x1);
    hough::radius_histogram(first, pr.ys.data() + (first - pr.xs.data()), last - first, cx, cy, lo,
                            hi, min_r, p.dp, p.bins, hist);
  }
}

std::vector<HoughCircle> gradient_fast(ImageView<const u8> grey, const HoughCirclesOptions& o) {
  const CircleGradientPlan p = hough::circle_gradient_plan(grey.width(), grey.height(), o);
  const hough::GradientEdges g = sobel_canny(grey, p);
  const Index w = grey.width(), h = grey.height();

  // Votes: one accumulator per band of rows, summed (integers: any split gives the same sums).
  std::vector<std::int32_t> acc(p.cells(), 0);
  Image<u8> voted = Image<u8>::zeros(w, h);
  const Index bands = std::clamp<Index>(threads(), 1, h);
  std::vector<std::vector<std::int32_t>> part(std::size_t(bands - 1));
  std::vector<Index> counts(std::size_t(bands), 0);
  parallel_for(0, bands, 1, [&](Index b0, Index b1) {
    for (Index b = b0; b < b1; ++b) {
      std::int32_t* a = acc.data();
      if (b > 0) {
        part[std::size_t(b - 1)].assign(p.cells(), 0);
        a = part[std::size_t(b - 1)].data();
      }
      counts[std::size_t(b)] = vote_rows(g, p, h * b / bands, h * (b + 1) / bands, a, voted.view());
    }
  });
  for (const auto& pa : part)
    for (std::size_t i = 0; i < acc.size(); ++i) acc[i] += pa[i];
  Index voters = 0;
  for (Index c : counts) voters += c;
  if (voters == 0) return {};

  std::vector<int> cells;
  hough::centre_cells(acc.data(), p, 1, p.arows + 1, cells);
  if (cells.empty()) return {};
  hough::sort_centre_cells(cells, acc.data());
  if (p.centres_only) return hough::centres_only(cells, acc.data(), p);

  // Radii, centre by centre in parallel; each centre's result has its own slot.
  const PointRows pr = point_rows(voted.view());
  const int astep = int(p.astep());
  std::vector<HoughCircle> est(cells.size());
  parallel_for(0, Index(cells.size()), 4, [&](Index c0, Index c1) {
    std::vector<std::int32_t> hist(std::size_t(p.bins) + 1);
    for (Index c = c0; c < c1; ++c) {
      const int cell = cells[std::size_t(c)];
      const float cx = hough::cell_centre(cell % astep, p.dp);
      const float cy = hough::cell_centre(cell / astep, p.dp);
      centre_histogram(pr, w, h, cx, cy, p, hist.data());
      float r = 0;
      const int support =
          hough::radius_from_histogram(std::span(hist.data(), std::size_t(p.bins)), p, r);
      est[std::size_t(c)] = {cx, cy, r, support};
    }
  });
  std::erase_if(est, [&](const HoughCircle& c) { return c.votes <= p.acc_threshold; });
  hough::order_and_suppress(est, p.min_dist);
  return est;
}

std::vector<HoughCircle> gradient_reference(ImageView<const u8> grey,
                                            const HoughCirclesOptions& o) {
  const CircleGradientPlan p = hough::circle_gradient_plan(grey.width(), grey.height(), o);
  const hough::GradientEdges g = sobel_canny(grey, p);
  std::vector<std::int32_t> acc(p.cells(), 0);
  std::vector<hough::EdgePoint> pts;  // the voting pixels, in raster order
  for (Index y = 0; y < grey.height(); ++y)
    for (Index x = 0; x < grey.width(); ++x)
      if (g.edges.at(x, y) &&
          hough::vote_centres(int(x), int(y), g.dx.at(x, y), g.dy.at(x, y), p, acc.data()))
        pts.push_back({std::int32_t(x), std::int32_t(y)});
  if (pts.empty()) return {};

  std::vector<int> cells;
  hough::centre_cells(acc.data(), p, 1, p.arows + 1, cells);
  hough::sort_centre_cells(cells, acc.data());
  if (p.centres_only) return hough::centres_only(cells, acc.data(), p);

  const float lo = float(p.min_radius) * float(p.min_radius);
  const float hi = float(p.max_radius) * float(p.max_radius);
  std::vector<float> r2, dist(pts.size());
  std::vector<int> bins(std::size_t(p.bins));
  std::vector<HoughCircle> circles;
  const int astep = int(p.astep());
  for (int cell : cells) {
    const float cx = hough::cell_centre(cell % astep, p.dp);
    const float cy = hough::cell_centre(cell / astep, p.dp);
    r2.clear();
    for (const auto& pt : pts) {
      const float d = hough::squared_distance(cx, cy, pt.x, pt.y);
      if (lo <= d && d <= hi) r2.push_back(d);
    }
    float r = 0;
    const int support = hough::estimate_radius(r2, p, bins, dist, r);
    if (support > p.acc_threshold) circles.push_back({cx, cy, r, support});
  }
  hough::order_and_suppress(circles, p.min_dist);
  return circles;
}

}  // namespace

std::vector<HoughCircle> hough_circles(ImageView<const u8> grey, const HoughCirclesOptions& o) {
  check_grey(grey);
  if (o.method == HoughCirclesMethod::GradientAlt) return hough::hough_circles_alt(grey, o, true);
  return gradient_fast(grey, o);
}

std::vector<HoughCircle> hough_circles_reference(ImageView<const u8> grey,
                                                 const HoughCirclesOptions& o) {
  check_grey(grey);
  if (o.method == HoughCirclesMethod::GradientAlt) return hough::hough_circles_alt(grey, o, false);
  return gradient_reference(grey, o);
}

}  // namespace vc::imgproc
