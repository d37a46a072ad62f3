// One-sided Jacobi SVD, Cholesky and the pseudo-inverse (linalg.hpp).
#include "linalg.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace vc::calib::detail {

Svd svd(const DenseMatrix& a_in) {
  const Index m0 = a_in.rows(), n = a_in.cols();
  const Index m = std::max(m0, n);
  // Work on the columns of a (padded to m rows): rotate pairs until they are orthogonal.
  DenseMatrix a(m, n);
  for (Index r = 0; r < m0; ++r)
    for (Index c = 0; c < n; ++c) a(r, c) = a_in(r, c);
  DenseMatrix v = DenseMatrix::identity(n);
  const double eps = std::numeric_limits<double>::epsilon();
  for (int sweep = 0; sweep < 60; ++sweep) {
    bool rotated = false;
    for (Index i = 0; i + 1 < n; ++i)
      for (Index j = i + 1; j < n; ++j) {
        double alpha = 0, beta = 0, gamma = 0;
        for (Index r = 0; r < m; ++r) {
          const double x = a(r, i), y = a(r, j);
          alpha += x * x;
          beta += y * y;
          gamma += x * y;
        }
        if (gamma == 0 || std::abs(gamma) <= eps * std::sqrt(alpha * beta)) continue;
        rotated = true;
        const double zeta = (beta - alpha) / (2 * gamma);
        const double t = std::copysign(1.0, zeta) / (std::abs(zeta) + std::sqrt(1 + zeta * zeta));
        const double c = 1 / std::sqrt(1 + t * t), s = c * t;
        for (Index r = 0; r < m; ++r) {
          const double x = a(r, i), y = a(r, j);
          a(r, i) = c * x - s * y;
          a(r, j) = s * x + c * y;
        }
        for (Index r = 0; r < n; ++r) {
          const double x = v(r, i), y = v(r, j);
          v(r, i) = c * x - s * y;
          v(r, j) = s * x + c * y;
        }
      }
    if (!rotated) break;
  }
  std::vector<double> norms(static_cast<std::size_t>(n));
  for (Index c = 0; c < n; ++c) {
    double s2 = 0;
    for (Index r = 0; r < m; ++r) s2 += a(r, c) * a(r, c);
    norms[std::size_t(c)] = std::sqrt(s2);
  }
  std::vector<Index> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), Index(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](Index x, Index y) { return norms[std::size_t(x)] > norms[std::size_t(y)]; });
  Svd out;
  out.u = DenseMatrix(m0, n);
  out.v = DenseMatrix(n, n);
  out.s.resize(std::size_t(n));
  for (Index k = 0; k < n; ++k) {
    const Index c = order[std::size_t(k)];
    const double s = norms[std::size_t(c)];
    out.s[std::size_t(k)] = s;
    for (Index r = 0; r < m0; ++r) out.u(r, k) = s > 0 ? a(r, c) / s : 0;
    for (Index r = 0; r < n; ++r) out.v(r, k) = v(r, c);
  }
  return out;
}

std::vector<double> null_vector(const DenseMatrix& a) {
  const Svd d = svd(a);
  const Index n = a.cols();
  std::vector<double> x(static_cast<std::size_t>(n));
  for (Index r = 0; r < n; ++r) x[std::size_t(r)] = d.v(r, n - 1);
  return x;
}

bool cholesky_solve(DenseMatrix& a, std::span<double> b) {
  const Index n = a.rows();
  // a = L Lᵀ in the lower triangle.
  for (Index j = 0; j < n; ++j) {
    double d = a(j, j);
    for (Index k = 0; k < j; ++k) d -= a(j, k) * a(j, k);
    if (!(d > 0) || !std::isfinite(d)) return false;
    const double l = std::sqrt(d);
    a(j, j) = l;
    for (Index i = j + 1; i < n; ++i) {
      double s = a(i, j);
      for (Index k = 0; k < j; ++k) s -= a(i, k) * a(j, k);
      a(i, j) = s / l;
    }
  }
  for (Index i = 0; i < n; ++i) {
    double s = b[std::size_t(i)];
    for (Index k = 0; k < i; ++k) s -= a(i, k) * b[std::size_t(k)];
    b[std::size_t(i)] = s / a(i, i);
  }
  for (Index i = n - 1; i >= 0; --i) {
    double s = b[std::size_t(i)];
    for (Index k = i + 1; k < n; ++k) s -= a(k, i) * b[std::size_t(k)];
    b[std::size_t(i)] = s / a(i, i);
  }
  return true;
}

DenseMatrix pseudo_inverse(const DenseMatrix& a, double rel_eps) {
  const Svd d = svd(a);
  const Index n = a.cols();
  const double cut = d.s.empty() ? 0 : d.s[0] * rel_eps;
  DenseMatrix out(n, a.rows());
  for (Index k = 0; k < n; ++k) {
    const double s = d.s[std::size_t(k)];
    if (!(s > cut)) continue;
    for (Index r = 0; r < n; ++r) {
      const double vr = d.v(r, k) / s;
      for (Index c = 0; c < a.rows(); ++c) out(r, c) += vr * d.u(c, k);
    }
  }
  return out;
}

std::vector<double> least_squares(const DenseMatrix& a, std::span<const double> b) {
  const Svd d = svd(a);
  const Index n = a.cols();
  const double cut = d.s.empty() ? 0 : d.s[0] * 1e-15 * double(std::max(a.rows(), n));
  std::vector<double> x(std::size_t(n), 0.0);
  for (Index k = 0; k < n; ++k) {
    const double s = d.s[std::size_t(k)];
    if (!(s > cut)) continue;
    double ub = 0;
    for (Index r = 0; r < a.rows(); ++r) ub += d.u(r, k) * b[std::size_t(r)];
    for (Index r = 0; r < n; ++r) x[std::size_t(r)] += d.v(r, k) * ub / s;
  }
  return x;
}

DenseMatrix gram(const DenseMatrix& a) {
  const Index n = a.cols();
  DenseMatrix g(n, n);
  for (Index r = 0; r < a.rows(); ++r) {
    const double* row = a.row(r);
    for (Index i = 0; i < n; ++i) {
      const double ri = row[i];
      if (ri == 0) continue;
      for (Index j = i; j < n; ++j) g(i, j) += ri * row[j];
    }
  }
  for (Index i = 0; i < n; ++i)
    for (Index j = 0; j < i; ++j) g(i, j) = g(j, i);
  return g;
}

}  // namespace vc::calib::detail
