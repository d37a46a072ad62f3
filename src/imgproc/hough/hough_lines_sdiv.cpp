// The multi-scale line transform, OpenCV 4.6's HoughLinesSDiv, step for step: a coarse
// accumulator of 8-bit cells over distance (0 .. the diagonal) and angle (0 .. 2 pi), voted by
// walking each point's sinusoid with an angle step of at most rho / r; then each coarse cell
// above the threshold re-voted on an srn x stn grid, the best fine cells kept in a list sorted
// by votes. Points are measured from the pixel corner (x + 0.5, y + 0.5) and their angle by
// cv::fastAtan2, so the float arithmetic below is OpenCV's (8-bit cells wrap, as OpenCV's).
// Only one implementation: the transform is not a hot path, and the reference and hough_lines
// run this same code.
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "hough/line_grid.hpp"

namespace vc::imgproc::hough {

namespace {

struct IndexedLine {
  int value;
  float rho, theta;
};

constexpr double kPi = 3.14159265358979323846;

}  // namespace

std::vector<PolarLine> hough_lines_sdiv(ImageView<const u8> edges, const HoughLinesOptions& o,
                                        bool reference) {
  constexpr const char* op = "hough_lines";
  const int srn = cv_round(o.srn), stn = cv_round(o.stn);
  const float rho = float(o.rho), theta = float(o.theta);
  const int threshold = std::min(o.threshold, 255);
  const Index w = edges.width(), h = edges.height();

  const float irho = 1 / rho, itheta = 1 / theta;
  const float srho = rho / float(srn), stheta = theta / float(stn);
  const float isrho = 1 / srho, istheta = 1 / stheta;
  const double rn_d = std::sqrt(double(w) * double(w) + double(h) * double(h)) * double(irho);
  const double tn_d = 2 * kPi * double(itheta);
  check_accumulator_size(op, "rho, theta", rn_d, tn_d);
  check_accumulator_size(op, "theta, stn", tn_d * 5, double(stn));
  const int rn = cv_floor(rn_d), tn = cv_floor(tn_d);
  const int sfn = srn * stn;
  const float d2r = float(kPi / 180);

  std::vector<IndexedLine> lst{{threshold, -1.f, 0.f}};
  std::vector<float> sin_table(std::size_t(5) * std::size_t(tn) * std::size_t(stn));
  for (std::size_t index = 0; index < sin_table.size(); ++index)
    sin_table[index] = std::cos(stheta * float(index) * 0.2f);

  std::vector<u8> caccum(std::size_t(rn) * std::size_t(tn), 0);
  const std::vector<EdgePoint> pts = edge_points(edges);
  const auto cells = Index(caccum.size());

  // The coarse transform.
  for (const EdgePoint& p : pts) {
    const float yc = float(p.y) + 0.5f, xc = float(p.x) + 0.5f;
    const float t = std::fabs(fast_atan2_deg(yc, xc) * d2r);
    const float r = float(std::sqrt(double(xc) * xc + double(yc) * yc));
    const float r0 = r * irho;
    const int ti0 = cv_floor((double(t) + kPi * 0.5) * double(itheta));
    if (ti0 >= 0 && ti0 < cells) ++caccum[std::size_t(ti0)];
    float theta_it = rho / r;
    theta_it = theta_it < theta ? theta_it : theta;
    const float scale_factor = theta_it * itheta;
    const int halftn = cv_floor(kPi / double(theta_it));
    int iprev = -1;
    float phi = theta_it - float(kPi * 0.5), phi1 = (theta_it + t) * itheta;
    for (int ti1 = 1; ti1 < halftn; ++ti1, phi += theta_it, phi1 += scale_factor) {
      const float rv = r0 * std::cos(phi);
      const int i = int(rv) * tn + cv_floor(phi1);
      if (i < 0 || i >= cells) continue;  // never for OpenCV's grid; no write outside it
      caccum[std::size_t(i)] = u8(caccum[std::size_t(i)] + ((i ^ iprev) != 0));
      iprev = i;
    }
  }

  Index count = 0;
  for (const u8 c : caccum) count += c > threshold;
  if (count * 100 > Index(rn) * tn) {
    // Too many candidates: OpenCV's fallback, with the capped threshold.
    HoughLinesOptions standard = o;
    standard.threshold = threshold;
    standard.srn = standard.stn = 0;
    return reference ? hough_lines_reference(edges, standard) : hough_lines(edges, standard);
  }

  // The fine transform of each candidate cell; mcaccum[-1] and mcaccum[sfn] catch the bins
  // outside the cell (never reset, never read, as OpenCV's).
  std::vector<u8> buffer(std::size_t(sfn) + 2, 0);
  u8* mcaccum = buffer.data() + 1;
  for (int ri = 0; ri < rn; ++ri)
    for (int ti = 0; ti < tn; ++ti) {
      if (caccum[std::size_t(ri) * std::size_t(tn) + std::size_t(ti)] <= threshold) continue;
      std::fill(mcaccum, mcaccum + sfn, u8(0));
      for (const EdgePoint& p : pts) {
        const float yc = float(p.y) + 0.5f, xc = float(p.x) + 0.5f;
        const float t = std::fabs(fast_atan2_deg(yc, xc) * d2r);
        const float r = float(std::sqrt(double(xc) * xc + double(yc) * yc)) * isrho;
        const int ti0 = cv_floor((double(t) + kPi * 0.5) * double(istheta));
        int ti2 = (ti * stn - ti0) * 5;
        const float r0 = float(ri) * float(srn);
        for (int ti1 = 0; ti1 < stn; ++ti1, ti2 += 5) {
          const std::size_t k = std::min(std::size_t(std::abs(ti2)), sin_table.size() - 1);
          const float rv = r * sin_table[k] - r0;
          const int i = std::clamp(cv_floor(rv) * stn + ti1, -1, sfn);
          ++mcaccum[i];
        }
      }
      // The fine cells that beat the weakest listed one, inserted before their equals.
      for (int index = 0; index < sfn; ++index) {
        int pos = int(lst.size()) - 1;
        if (pos < 0 || lst[std::size_t(pos)].value < mcaccum[index]) {
          const IndexedLine vi{mcaccum[index], float(index / stn) * srho + float(ri) * rho,
                               float(index % stn) * stheta + float(ti) * theta - float(kPi * 0.5)};
          lst.push_back(vi);
          for (; pos >= 0; --pos) {
            if (lst[std::size_t(pos)].value > vi.value) break;
            lst[std::size_t(pos) + 1] = lst[std::size_t(pos)];
          }
          lst[std::size_t(pos + 1)] = vi;
        }
      }
    }

  std::vector<PolarLine> lines;
  for (const IndexedLine& l : lst)
    if (l.rho >= 0) lines.push_back({l.rho, l.theta, l.value});
  return lines;
}

}  // namespace vc::imgproc::hough
