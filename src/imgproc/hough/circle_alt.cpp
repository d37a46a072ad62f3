// cv::HoughCircles HOUGH_GRADIENT_ALT (OpenCV 4.6's HoughCirclesAlt) step by step: Scharr and L2
// Canny, bilinear votes along the gradients of the edge pixels traced as 8-connected arcs,
// centres as the maxima within min_dist, and per centre the arcs clustered by radius with their
// angular coverage as a 64-bit mask.
#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>

#include "hough/circle_gradient.hpp"
#include "vc/core/parallel.hpp"

namespace vc::imgproc::hough {

namespace {

constexpr int kMinCount = 10;
constexpr int kRayShift1 = 7, kRayShift2 = 3;  // 10 fractional bits, 3 kept for the weights
constexpr int kRayDelta1 = 1 << (kRayShift1 - 1);
constexpr int kAlphaOne = 1 << kRayShift2, kAlphaMask = kAlphaOne - 1;
constexpr double kArcDelta = 80, kArcEps = 0.03, kCircleAreaOffset = 4000;
constexpr double kArcToClusterEps = 0.06, kClusterMergeEps = 0.075;
constexpr double kFinalMergeDistEps = 0.01, kFinalMergeAreaEps = kClusterMergeEps;
constexpr int kBlock = 10, kMaxClusters = 10;

struct AltParams {
  double dp, idp, min_dist, min_radius, max_radius, canny, min_cos2;
  int min_r, max_r, acols, arows;
};

AltParams alt_params(Index w, Index h, const HoughCirclesOptions& o) {
  for (auto [arg, v] : {std::pair{"dp", o.dp}, {"min_dist", o.min_dist}, {"param1", o.param1}})
    check_arg(std::isfinite(v) && v > 0 && v < double(1 << 30), kCirclesOp, arg,
              "must be a positive number (at most 2^30)");
  check_arg(o.dp <= 1024, kCirclesOp, "dp", "is above 1024 pixels per accumulator cell");
  check_arg(std::isfinite(o.param2) && o.param2 < 1, kCirclesOp, "param2",
            "must be below 1 with GradientAlt (the circle's perfectness)");
  AltParams p{};
  const double half = double(std::min(w, h)) * 0.5;
  p.min_radius = o.min_radius;
  p.max_radius = o.max_radius;
  if (p.max_radius <= 0) p.max_radius = half;
  if (p.min_radius > p.max_radius) std::swap(p.min_radius, p.max_radius);
  p.max_radius = std::max(std::min(p.max_radius, half), 1.);
  p.min_radius = std::min(std::max(p.min_radius, 1.), p.max_radius);
  p.canny = std::max(o.param1, 1.);
  p.dp = std::max(o.dp, 1.);
  p.min_dist = o.min_dist;
  p.min_cos2 = o.param2;
  p.idp = 1. / p.dp;
  p.min_r = std::max(cv_floor(p.min_radius * p.idp), 1);
  p.max_r = std::max(cv_round(std::ceil(p.max_radius * p.idp)), 1);
  p.acols = cv_round(double(w) * p.idp);
  p.arows = cv_round(double(h) * p.idp);
  return p;
}

// An edge pixel (x, y) with its gradient (vx, vy); all four zero mark the end of a contour.
struct ArcPoint {
  float x, y, vx, vy;
  bool stop() const { return x == 0.f && y == 0.f && vx == 0.f && vy == 0.f; }
};

// The votes of one edge pixel: along the gradient both ways, each step's weight spread over
// the 2x2 cells around its position (3 fractional bits per axis).
void vote_bilinear(int x, int y, int vx, int vy, const AltParams& p, std::int32_t* acc, int astep) {
  const float mag = std::sqrt(float(vx) * float(vx) + float(vy) * float(vy));
  int sx = cv_round(float(vx * 1024) / mag), sy = cv_round(float(vy * 1024) / mag);
  const int x0 = cv_round(double(x) * p.idp * 1024), y0 = cv_round(double(y) * p.idp * 1024);
  for (int k = 0; k < 2; ++k) {
    std::int64_t x1 = x0 + std::int64_t(p.min_r) * sx, y1 = y0 + std::int64_t(p.min_r) * sy;
    for (int r = p.min_r; r <= p.max_r; x1 += sx, y1 += sy, ++r) {
      const std::int64_t x2a = (x1 + kRayDelta1) >> kRayShift1,
                         y2a = (y1 + kRayDelta1) >> kRayShift1;
      const std::int64_t x2 = x2a >> kRayShift2, y2 = y2a >> kRayShift2;
      if (x2 < 0 || x2 >= p.acols || y2 < 0 || y2 >= p.arows) break;
      std::int32_t* c = acc + y2 * astep + x2;
      const int a = int(x2a & kAlphaMask), b = int(y2a & kAlphaMask);
      c[0] += (kAlphaOne - a) * (kAlphaOne - b);
      c[1] += a * (kAlphaOne - b);
      c[astep] += (kAlphaOne - a) * b;
      c[astep + 1] += a * b;
    }
    sx = -sx;
    sy = -sy;
  }
}

// Traces the Canny contours depth first from each unvisited edge pixel in raster order (as
// OpenCV: a pixel without unvisited neighbours after another such is dropped, the backtrack),
// voting for each pixel; a stop marker ends each contour.
std::vector<ArcPoint> trace_and_vote(const GradientEdges& g, const AltParams& p,
                                     std::vector<std::int32_t>& acc, int astep) {
  const Index w = g.edges.width(), h = g.edges.height();
  const Index mstep = w + 2;
  std::vector<u8> seen(std::size_t(mstep * (h + 2)), 0);  // a border of 1s around the image
  for (Index x = 0; x < mstep; ++x)
    seen[std::size_t(x)] = seen[std::size_t((h + 1) * mstep + x)] = 1;
  for (Index y = 0; y < h + 2; ++y)
    seen[std::size_t(y * mstep)] = seen[std::size_t(y * mstep + w + 1)] = 1;
  auto visited = [&](Index x, Index y) -> u8& {
    return seen[std::size_t((y + 1) * mstep + x + 1)];
  };
  constexpr int kN8[8][2] = {{-1, -1}, {-1, 0}, {-1, 1}, {0, 1}, {1, 1}, {1, 0}, {1, -1}, {0, -1}};
  std::vector<ArcPoint> nz;
  std::vector<std::pair<Index, Index>> stack;
  for (Index y = 0; y < h; ++y) {
    for (Index x = 0; x < w; ++x) {
      if (!g.edges.at(x, y) || visited(x, y)) continue;
      visited(x, y) = 1;
      stack.push_back({x, y});
      bool backtrace = false;
      do {
        const auto [px, py] = stack.back();
        stack.pop_back();
        const int vx = g.dx.at(px, py), vy = g.dy.at(px, py);
        nz.push_back({float(px), float(py), float(vx), float(vy)});
        vote_bilinear(int(px), int(py), vx, vy, p, acc.data(), astep);
        int neighbours = 0;
        for (const auto& d : kN8) {
          const Index nx = px + d[1], ny = py + d[0];
          if (visited(nx, ny) || !g.edges.at(nx, ny)) continue;
          visited(nx, ny) = 1;
          stack.push_back({nx, ny});
          ++neighbours;
        }
        if (neighbours == 0) {
          if (backtrace) nz.pop_back();
          backtrace = true;
        } else {
          backtrace = false;
        }
      } while (!stack.empty());
      nz.push_back({0, 0, 0, 0});
    }
  }
  return nz;
}

// 1-D running maximum over [i - n, i + n] (clipped; values >= 0, so zeros pad), by van Herk's
// blocks: O(1) per element.
void window_max(const float* in, std::size_t len, std::size_t stride, int n, float* out,
                std::vector<float>& fwd, std::vector<float>& bwd) {
  const std::size_t k = std::size_t(2 * n + 1), padded = len + 2 * std::size_t(n);
  const std::size_t blocks = (padded + k - 1) / k * k;
  fwd.assign(blocks, 0.f);
  bwd.assign(blocks, 0.f);
  auto at = [&](std::size_t i) {
    return i >= std::size_t(n) && i < len + n ? in[(i - n) * stride] : 0.f;
  };
  for (std::size_t i = 0; i < blocks; ++i) fwd[i] = i % k ? std::max(fwd[i - 1], at(i)) : at(i);
  for (std::size_t i = blocks; i-- > 0;)
    bwd[i] = (i + 1) % k && i + 1 < blocks ? std::max(bwd[i + 1], at(i)) : at(i);
  for (std::size_t i = 0; i < len; ++i) out[i * stride] = std::max(bwd[i], fwd[i + k - 1]);
}

struct CircleData {
  double rw = 0;  // the sum of the radii of the pixels
  int weight = 0;
  std::uint64_t mask = 0;  // the 64 sectors of 5.625 degrees the pixels cover
};

// The angular sectors of the `count` pixels nz[last - count + 1 .. last] seen from (cx, cy).
std::uint64_t coverage(const std::vector<ArcPoint>& nz, int last, int count, float cx, float cy) {
  std::uint64_t m = 0;
  for (int d = 0; d < count; ++d) {
    const ArcPoint& u = nz[std::size_t(last - d)];
    float af = fast_atan2_deg(u.y - cy, u.x - cx) * (64.f / 360.f);
    const int a = cv_floor(af) & 63, b = (a + 1) & 63;
    af -= float(a);
    if (af <= 0.25f)
      m |= std::uint64_t(1) << a;
    else if (af > 0.75f)
      m |= std::uint64_t(1) << b;
    else
      m |= (std::uint64_t(1) << a) | (std::uint64_t(1) << b);
  }
  return m;
}

struct Centre {
  float x, y;
};

// The circles of up to kBlock centres cc[0..nc): every edge pixel within the radius range and
// close enough to the direction of the centre extends its arc; finished arcs join the cluster
// of a similar radius (or replace the worst covered); accepted clusters become circles.
void block_circles(const std::vector<ArcPoint>& nz, const Centre* cc, int nc, const AltParams& p,
                   std::vector<HoughCircle>& out) {
  CircleData clusters[kBlock * kMaxClusters];
  CircleData arc[kBlock];
  int prev_idx[kBlock];
  for (int j = 0; j < nc; ++j) {
    arc[j].weight = 1;
    prev_idx[j] = -2;  // no pixel of the current contour yet
  }
  const float min_r2 = float(p.min_radius * p.min_radius);
  const float max_r2 = float(p.max_radius * p.max_radius);
  const int nnz = int(nz.size());
  // A pixel farther than max_radius + 1 in x or y from every centre of the block is out of
  // range for all of them (OpenCV tests each and skips it alike): one test for the block.
  float bx0 = cc[0].x, bx1 = cc[0].x, by0 = cc[0].y, by1 = cc[0].y;
  for (int j = 1; j < nc; ++j) {
    bx0 = std::min(bx0, cc[j].x), bx1 = std::max(bx1, cc[j].x);
    by0 = std::min(by0, cc[j].y), by1 = std::max(by1, cc[j].y);
  }
  const float reach = float(p.max_radius + 1);
  bx0 -= reach, bx1 += reach, by0 -= reach, by1 += reach;
  for (int i = 0; i < nnz; ++i) {
    const ArcPoint v = nz[std::size_t(i)];
    if ((v.x < bx0 || v.x > bx1 || v.y < by0 || v.y > by1) && i < nnz - 1) continue;
    const float mag2 = v.vx * v.vx + v.vy * v.vy;
    const bool stop = v.stop();
    const bool last = i == nnz - 1;  // flushes every arc
    for (int j = 0; j < nc; ++j) {
      const float cx = cc[j].x, cy = cc[j].y;
      const float dx = v.x - cx, dy = v.y - cy;
      const float rij2 = dx * dx + dy * dy;
      if ((rij2 > max_r2 || rij2 < min_r2) && !last) continue;
      const float dv = dx * v.vx + dy * v.vy;
      // The gradient must point (nearly) along the line to the centre: cos^2 >= min_cos2.
      if (double(dv) * dv < p.min_cos2 * mag2 * rij2 && !last) continue;
      const float rij = std::sqrt(rij2);
      CircleData& a = arc[j];
      double r_arc = a.rw / a.weight;
      int di0 = 0;
      const int prev = prev_idx[j];
      prev_idx[j] = i;
      if (std::abs(rij - r_arc) < (r_arc + kArcDelta) * kArcEps && prev + 1 == i && !stop) {
        a.rw += rij;
        ++a.weight;
        di0 = 1;
        r_arc = a.rw / a.weight;
        if (!last) continue;
      }
      if (a.weight >= kMinCount && a.weight >= r_arc * 0.15) {
        const std::uint64_t mval = coverage(nz, prev + di0, a.weight, cx, cy);
        double min_eps = DBL_MAX;
        int min_mval = 65, k = 0, best_k = -1, subst_k = -1;
        CircleData* cj = &clusters[j * kMaxClusters];
        for (; k < kMaxClusters; ++k) {
          const CircleData& c = cj[k];
          if (c.weight == 0) break;
          const double rk = c.rw / c.weight;
          // Areas (r^2), weighted by the pixels of cluster and arc, compare more robustly
          // than radii (OpenCV's tuning).
          const double r2avg =
              (rk * rk * c.weight + r_arc * r_arc * a.weight) / (c.weight + a.weight);
          if (std::abs(rk * rk - r_arc * r_arc) < (r2avg + kCircleAreaOffset) * kArcToClusterEps) {
            const double eps = std::abs(rk - r_arc) / rk;
            if (eps < min_eps) {
              min_eps = eps;
              best_k = k;
            }
          } else {
            const int pcnt = std::popcount(c.mask);
            if (pcnt < min_mval) {
              min_mval = pcnt;
              subst_k = k;
            }
          }
        }
        if (best_k >= 0) {
          CircleData& c = cj[best_k];
          c.rw += a.rw;
          c.weight += a.weight;
          c.mask |= mval;
        } else {
          if (k < kMaxClusters) subst_k = k;
          cj[subst_k] = {a.rw, a.weight, mval};
        }
      }
      a.rw = stop ? 0. : rij;
      a.weight = 1;
    }
  }

  for (int j = 0; j < nc; ++j) {
    CircleData* cj = &clusters[j * kMaxClusters];
    for (int k = 0; k < kMaxClusters; ++k) {
      CircleData& c = cj[k];
      if (c.weight == 0) continue;
      // Small clusters are more likely noise.
      if (c.weight < c.rw / c.weight || std::popcount(c.mask) < 15) c.weight = 0;
    }
    // Merge clusters of similar areas, restarting the scan after each merge (as OpenCV).
    for (int k = 0; k < kMaxClusters; ++k) {
      CircleData& c = cj[k];
      if (c.weight == 0) continue;
      double rk = c.rw / c.weight;
      for (int l = k + 1; l < kMaxClusters; ++l) {
        CircleData& d = cj[l];
        if (l == k || d.weight == 0) continue;
        const double rl = d.rw / d.weight;
        if (std::abs(rk * rk - rl * rl) <
            (rk * rk + rl * rl + kCircleAreaOffset) * kClusterMergeEps) {
          c.rw += d.rw;
          c.weight += d.weight;
          c.mask |= d.mask;
          rk = c.rw / c.weight;
          d.weight = 0;
          l = -1;
        }
      }
    }
    for (int k = 0; k < kMaxClusters; ++k) {
      const CircleData& c = cj[k];
      if (c.weight == 0) continue;
      const double rk = c.rw / c.weight;
      // The covered sectors, and the longest run of them (around the wrap when not all are).
      std::uint64_t m = c.mask, m0 = (c.mask + 1) ^ c.mask;
      int count = 0, count0 = -1, run = 0, max_run = 0, prev_bit = 0;
      for (int b = 0; b < 64; ++b, m >>= 1, m0 >>= 1) {
        const int bit = (m & 1) != 0;
        count += bit;
        count0 += (m0 & 1) != 0;
        if (bit == prev_bit) {
          ++run;
          continue;
        }
        if (prev_bit == 1) max_run = std::max(max_run, run);
        run = 1;
        prev_bit = bit;
      }
      if (prev_bit == 1) max_run = std::max(max_run, run + (count < 64 ? count0 : 0));
      // OpenCV's tuned acceptance.
      if ((c.weight >= rk * 3 && count >= 35 && max_run >= 20) || count >= 55)
        out.push_back({cc[j].x, cc[j].y, float(rk), c.weight});
    }
  }
}

// Near-duplicates (centres within 10 % of the radii's sum, areas within 7.5 %): the one with
// more pixels stays, in the place of the first.
void merge_final(std::vector<HoughCircle>& circles) {
  std::size_t kept = 0;
  const std::size_t n = circles.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (circles[i].votes == 0) continue;
    HoughCircle& ci = circles[kept] = circles[i];
    for (std::size_t j = i + 1; j < n; ++j) {
      HoughCircle cj = circles[j];
      if (cj.votes == 0) continue;
      const float dx = ci.x - cj.x, dy = ci.y - cj.y;
      const float r2 = dx * dx + dy * dy, rs = ci.r + cj.r;
      if (r2 > rs * rs * kFinalMergeDistEps) continue;
      if (std::abs(ci.r * ci.r - cj.r * cj.r) <
          (ci.r * ci.r + cj.r * cj.r + kCircleAreaOffset) * kFinalMergeAreaEps) {
        if (ci.votes < cj.votes) std::swap(ci, cj);
        circles[j].votes = 0;
      }
    }
    ++kept;
  }
  circles.resize(kept);
}

}  // namespace

std::vector<HoughCircle> hough_circles_alt(ImageView<const u8> grey, const HoughCirclesOptions& o,
                                           bool threaded) {
  const AltParams p = alt_params(grey.width(), grey.height(), o);
  const GradientEdges g = gradient_edges(grey, -1, Border::Reflect101, p.canny / 2, p.canny, true);
  const int astep = p.acols + 1;
  std::vector<std::int32_t> acc(std::size_t(astep) * std::size_t(p.arows + 1), 0);
  const std::vector<ArcPoint> nz = trace_and_vote(g, p, acc, astep);
  if (nz.empty()) return {};

  // Maxima within min_dist: cells equal to the maximum of their (2n+1)^2 window (the float
  // accumulator, as OpenCV compares it) and above the cell below; a run of such cells in a row
  // is one centre, at its middle.
  const int n = std::max(cv_round(std::ceil(p.min_dist * p.idp)), 1);
  const std::size_t cells = acc.size();
  std::vector<float> af(cells), rows(cells), amax(cells), fwd, bwd;
  for (std::size_t i = 0; i < cells; ++i) af[i] = float(acc[i]);
  for (int y = 0; y <= p.arows; ++y)
    window_max(&af[std::size_t(y * astep)], std::size_t(astep), 1, n, &rows[std::size_t(y * astep)],
               fwd, bwd);
  for (int x = 0; x < astep; ++x)
    window_max(&rows[std::size_t(x)], std::size_t(p.arows + 1), std::size_t(astep), n,
               &amax[std::size_t(x)], fwd, bwd);
  std::vector<Centre> centres;
  for (int y = 0; y < p.arows; ++y) {
    const float* a = &af[std::size_t(y * astep)];
    const float* m = &amax[std::size_t(y * astep)];
    int left = -1;
    for (int x = 0; x < p.acols; ++x) {
      if (a[x] == m[x] && a[x] > a[x + astep]) {
        if (left < 0) left = x;
      } else if (left >= 0) {
        centres.push_back({float(double(left + x - 1) * p.dp * 0.5f), float(double(y) * p.dp)});
        left = -1;
      }
    }
  }
  if (centres.empty()) return {};

  // Blocks of kBlock centres, each into its own list, concatenated in order.
  const Index blocks = (Index(centres.size()) + kBlock - 1) / kBlock;
  std::vector<std::vector<HoughCircle>> found(static_cast<std::size_t>(blocks));
  auto run = [&](Index b0, Index b1) {
    for (Index b = b0; b < b1; ++b) {
      const Index j0 = b * kBlock;
      const int nc = int(std::min<Index>(kBlock, Index(centres.size()) - j0));
      block_circles(nz, &centres[std::size_t(j0)], nc, p, found[std::size_t(b)]);
    }
  };
  if (threaded)
    parallel_for(0, blocks, 1, run);
  else
    run(0, blocks);
  std::vector<HoughCircle> circles;
  for (const auto& f : found) circles.insert(circles.end(), f.begin(), f.end());
  merge_final(circles);
  order_and_suppress(circles, 0);  // OpenCV sorts them; it applies no min_dist here
  return circles;
}

}  // namespace vc::imgproc::hough
