// Image moments: exact integer sums (128-bit), central moments about an integer origin next to
// the centroid (so no cancellation), Hu's invariants and the moment-based shape measures.
#include "vc/imgproc/moments.hpp"

#include <cmath>
#include <type_traits>

#include "checks.hpp"

namespace vc::imgproc {

namespace {

__extension__ using i128 = __int128;

// Σ_{x=0}^{n-1} x^p for p = 0..3 (Faulhaber), exact.
void power_sums(i128 n, i128 out[4]) {
  out[0] = n;
  out[1] = n * (n - 1) / 2;
  out[2] = (n - 1) * n * (2 * n - 1) / 6;
  out[3] = out[1] * out[1];
}

// The ten spatial sums Σ x^a y^b v, exact.
struct RawSums {
  i128 m[4][4] = {};  // m[a][b], a + b <= 3

  // Adds a row y whose sums Σ_x x^a v are r[a].
  void add_row(const i128 r[4], Index y) {
    const i128 yy[4] = {1, y, i128(y) * y, i128(y) * y * y};
    for (int a = 0; a <= 3; ++a)
      for (int b = 0; a + b <= 3; ++b) m[a][b] += r[a] * yy[b];
  }
  // Adds the pixels x0..x1-1 of row y, each with weight 1.
  void add_run(Index x0, Index x1, Index y) {
    i128 s0[4], s1[4], r[4];
    power_sums(x0, s0);
    power_sums(x1, s1);
    for (int a = 0; a < 4; ++a) r[a] = s1[a] - s0[a];
    add_row(r, y);
  }
};

long double ld(i128 v) {
  return static_cast<long double>(v);
}

// The spatial moments as doubles, and the central ones from the exact sums shifted to an
// integer origin (ox, oy) at the floor of the centroid: there Σ (x - ox) v < m00, so the
// central moments lose nothing to cancellation.
Moments finish(const RawSums& s) {
  const i128 m00 = s.m[0][0];
  if (m00 == 0)  // (signed weights only) no centroid: OpenCV's completion about the origin
    return complete_moments(double(s.m[0][0]), double(s.m[1][0]), double(s.m[0][1]),
                            double(s.m[2][0]), double(s.m[1][1]), double(s.m[0][2]),
                            double(s.m[3][0]), double(s.m[2][1]), double(s.m[1][2]),
                            double(s.m[0][3]));
  Moments r;
  r.m00 = double(s.m[0][0]);
  r.m10 = double(s.m[1][0]);
  r.m01 = double(s.m[0][1]);
  r.m20 = double(s.m[2][0]);
  r.m11 = double(s.m[1][1]);
  r.m02 = double(s.m[0][2]);
  r.m30 = double(s.m[3][0]);
  r.m21 = double(s.m[2][1]);
  r.m12 = double(s.m[1][2]);
  r.m03 = double(s.m[0][3]);
  // Floor division of the centroid (sums may be negative only for s16 weights).
  auto floor_div = [](i128 a, i128 b) {
    if (b < 0) a = -a, b = -b;
    i128 q = a / b;
    if ((a % b != 0) && (a < 0)) --q;
    return q;
  };
  const i128 ox = floor_div(s.m[1][0], m00), oy = floor_div(s.m[0][1], m00);
  // Sums about (ox, oy): M[a][b] = Σ (x - ox)^a (y - oy)^b v, by the binomial theorem.
  static constexpr int binom[4][4] = {{1, 0, 0, 0}, {1, 1, 0, 0}, {1, 2, 1, 0}, {1, 3, 3, 1}};
  const i128 px[4] = {1, -ox, ox * ox, -ox * ox * ox}, py[4] = {1, -oy, oy * oy, -oy * oy * oy};
  i128 M[4][4] = {};
  for (int a = 0; a <= 3; ++a)
    for (int b = 0; a + b <= 3; ++b)
      for (int i = 0; i <= a; ++i)
        for (int j = 0; j <= b; ++j)
          M[a][b] += binom[a][i] * binom[b][j] * px[a - i] * py[b - j] * s.m[i][j];
  // Central moments from the shifted sums: dx = x̄ - ox in [0, 1).
  const long double n = ld(M[0][0]), dx = ld(M[1][0]) / n, dy = ld(M[0][1]) / n;
  const long double u20 = ld(M[2][0]) - dx * ld(M[1][0]);
  const long double u11 = ld(M[1][1]) - dx * ld(M[0][1]);
  const long double u02 = ld(M[0][2]) - dy * ld(M[0][1]);
  r.mu20 = double(u20);
  r.mu11 = double(u11);
  r.mu02 = double(u02);
  r.mu30 = double(ld(M[3][0]) - 3 * dx * ld(M[2][0]) + 2 * dx * dx * ld(M[1][0]));
  r.mu03 = double(ld(M[0][3]) - 3 * dy * ld(M[0][2]) + 2 * dy * dy * ld(M[0][1]));
  r.mu21 =
      double(ld(M[2][1]) - 2 * dx * ld(M[1][1]) - dy * ld(M[2][0]) + 2 * dx * dy * ld(M[1][0]));
  r.mu12 =
      double(ld(M[1][2]) - 2 * dy * ld(M[1][1]) - dx * ld(M[0][2]) + 2 * dx * dy * ld(M[0][1]));
  const double inv_m00 = 1.0 / r.m00, inv_sqrt_m00 = std::sqrt(std::abs(inv_m00));
  const double s2 = inv_m00 * inv_m00, s3 = s2 * inv_sqrt_m00;
  r.nu20 = r.mu20 * s2;
  r.nu11 = r.mu11 * s2;
  r.nu02 = r.mu02 * s2;
  r.nu30 = r.mu30 * s3;
  r.nu21 = r.mu21 * s3;
  r.nu12 = r.mu12 * s3;
  r.nu03 = r.mu03 * s3;
  return r;
}

// Σ_x x^a v over one row, exact: 64-pixel chunks summed in 64-bit integers with the chunk's
// local x (so v · x^3 stays small), then shifted to the chunk's position.
template <class T>
void row_sums_integer(const T* row, Index w, int step, bool binary, i128 r[4]) {
  constexpr Index kChunk = 64;
  for (int a = 0; a < 4; ++a) r[a] = 0;
  for (Index x0 = 0; x0 < w; x0 += kChunk) {
    const Index n = std::min(kChunk, w - x0);
    std::int64_t s[4] = {0, 0, 0, 0};
    for (Index i = 0; i < n; ++i) {
      const std::int64_t v =
          binary ? std::int64_t(row[(x0 + i) * step] != 0) : std::int64_t(row[(x0 + i) * step]);
      s[0] += v;
      s[1] += v * i;
      s[2] += v * i * i;
      s[3] += v * i * i * i;
    }
    // Σ v (x0 + i)^a = Σ_k C(a, k) x0^(a-k) s[k]
    const i128 X = x0;
    r[0] += s[0];
    r[1] += s[1] + X * s[0];
    r[2] += s[2] + 2 * X * s[1] + X * X * s[0];
    r[3] += s[3] + 3 * X * s[2] + 3 * X * X * s[1] + X * X * X * s[0];
  }
}

}  // namespace

Moments complete_moments(double m00, double m10, double m01, double m20, double m11, double m02,
                         double m30, double m21, double m12, double m03) {
  Moments r;
  r.m00 = m00;
  r.m10 = m10;
  r.m01 = m01;
  r.m20 = m20;
  r.m11 = m11;
  r.m02 = m02;
  r.m30 = m30;
  r.m21 = m21;
  r.m12 = m12;
  r.m03 = m03;
  double cx = 0, cy = 0, inv_m00 = 0;
  if (std::abs(m00) > 2.220446049250313e-16) {
    inv_m00 = 1.0 / m00;
    cx = m10 * inv_m00;
    cy = m01 * inv_m00;
  }
  r.mu20 = m20 - m10 * cx;
  r.mu11 = m11 - m10 * cy;
  r.mu02 = m02 - m01 * cy;
  r.mu30 = m30 - cx * (3 * r.mu20 + cx * m10);
  r.mu21 = m21 - cx * (2 * r.mu11 + cx * m01) - cy * r.mu20;
  r.mu12 = m12 - cy * (2 * r.mu11 + cy * m10) - cx * r.mu02;
  r.mu03 = m03 - cy * (3 * r.mu02 + cy * m01);
  const double inv_sqrt_m00 = std::sqrt(std::abs(inv_m00));
  const double s2 = inv_m00 * inv_m00, s3 = s2 * inv_sqrt_m00;
  r.nu20 = r.mu20 * s2;
  r.nu11 = r.mu11 * s2;
  r.nu02 = r.mu02 * s2;
  r.nu30 = r.mu30 * s3;
  r.nu21 = r.mu21 * s3;
  r.nu12 = r.mu12 * s3;
  r.nu03 = r.mu03 * s3;
  return r;
}

template <PixelType T>
Moments moments(ImageView<const T> src, bool binary) {
  const char* op = "moments";
  detail::check_not_empty(op, src);
  detail::check_channels(op, src, 1, 1);
  if constexpr (std::is_integral_v<T>) {
    RawSums s;
    i128 r[4];
    for (Index y = 0; y < src.height(); ++y) {
      row_sums_integer(src.row(y), src.width(), 1, binary, r);
      s.add_row(r, y);
    }
    return finish(s);
  } else {
    // Floating-point weights: double sums row by row (cv::moments sums floats in double too).
    if (binary) {
      RawSums s;
      for (Index y = 0; y < src.height(); ++y)
        for (Index x = 0; x < src.width(); ++x)
          if (src.at(x, y) != 0) s.add_run(x, x + 1, y);
      return finish(s);
    }
    double m[4][4] = {};
    for (Index y = 0; y < src.height(); ++y) {
      const T* row = src.row(y);
      double r[4] = {0, 0, 0, 0};
      for (Index x = 0; x < src.width(); ++x) {
        const double v = row[x], xd = double(x);
        r[0] += v;
        r[1] += v * xd;
        r[2] += v * xd * xd;
        r[3] += v * xd * xd * xd;
      }
      const double yd = double(y), yy[4] = {1, yd, yd * yd, yd * yd * yd};
      for (int a = 0; a <= 3; ++a)
        for (int b = 0; a + b <= 3; ++b) m[a][b] += r[a] * yy[b];
    }
    return complete_moments(m[0][0], m[1][0], m[0][1], m[2][0], m[1][1], m[0][2], m[3][0], m[2][1],
                            m[1][2], m[0][3]);
  }
}

std::vector<Moments> label_moments(ImageView<const s32> labels, Index count) {
  const char* op = "label_moments";
  detail::check_not_empty(op, labels);
  detail::check_channels(op, labels, 1, 1);
  check_arg(count >= 0, op, "count", "must be >= 0");
  std::vector<RawSums> sums(static_cast<std::size_t>(count));
  for (Index y = 0; y < labels.height(); ++y) {
    const s32* row = labels.row(y);
    for (Index x = 0; x < labels.width();) {
      const s32 l = row[x];
      Index e = x + 1;
      while (e < labels.width() && row[e] == l) ++e;
      if (l >= 0 && l < count) sums[std::size_t(l)].add_run(x, e, y);
      x = e;
    }
  }
  std::vector<Moments> out;
  out.reserve(sums.size());
  for (const RawSums& s : sums) out.push_back(finish(s));
  return out;
}

std::array<double, 7> hu_moments(const Moments& m) {
  // Hu's invariants in the factored form (the one cv::HuMoments evaluates).
  const double s = m.nu20 + m.nu02, d = m.nu20 - m.nu02, n4 = 4 * m.nu11;
  double t0 = m.nu30 + m.nu12, t1 = m.nu21 + m.nu03;
  double q0 = t0 * t0, q1 = t1 * t1;
  std::array<double, 7> h{};
  h[0] = s;
  h[1] = d * d + n4 * m.nu11;
  h[3] = q0 + q1;
  h[5] = d * (q0 - q1) + n4 * t0 * t1;
  t0 *= q0 - 3 * q1;
  t1 *= 3 * q0 - q1;
  q0 = m.nu30 - 3 * m.nu12;
  q1 = 3 * m.nu21 - m.nu03;
  h[2] = q0 * q0 + q1 * q1;
  h[4] = q0 * t0 + q1 * t1;
  h[6] = q1 * t0 - q0 * t1;
  return h;
}

double orientation(const Moments& m) {
  return 0.5 * std::atan2(2 * m.mu11, m.mu20 - m.mu02);
}

double eccentricity(const Moments& m) {
  // Eigenvalues of the second-moment matrix: (μ20 + μ02)/2 ± √(((μ20 − μ02)/2)² + μ11²).
  const double mean = 0.5 * (m.mu20 + m.mu02);
  const double half = std::hypot(0.5 * (m.mu20 - m.mu02), m.mu11);
  const double l1 = mean + half, l2 = mean - half;
  if (l1 <= 0) return 0;
  return std::sqrt(std::max(0.0, 1 - l2 / l1));
}

#define VC_MOMENTS(T) template Moments moments<T>(ImageView<const T>, bool);
VC_MOMENTS(u8)
VC_MOMENTS(u16)
VC_MOMENTS(s16)
VC_MOMENTS(f32)

}  // namespace vc::imgproc
