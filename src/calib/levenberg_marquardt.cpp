// The Levenberg–Marquardt solver (levenberg_marquardt.hpp).
#include "levenberg_marquardt.hpp"

#include <algorithm>
#include <cmath>

#include "linalg.hpp"

namespace vc::calib::detail {

double DenseLmProblem::evaluate(std::span<const double> params, NormalEquations* ne) {
  fn_(params, r_, ne ? &j_ : nullptr);
  double err = 0;
  for (double v : r_) err += v * v;
  if (ne) {
    const Index n = j_.cols();
    ne->jtj = gram(j_);
    for (Index c = 0; c < n; ++c) {
      double s = 0;
      for (Index r = 0; r < j_.rows(); ++r) s += j_(r, c) * r_[std::size_t(r)];
      ne->jte[std::size_t(c)] = s;
    }
  }
  return err;
}

LmResult levenberg_marquardt(LmProblem& problem, std::span<double> params,
                             std::span<const unsigned char> mask, const TermCriteria& criteria) {
  const Index n = Index(params.size());
  std::vector<Index> free;
  for (Index i = 0; i < n; ++i)
    if (mask.empty() || mask[std::size_t(i)]) free.push_back(i);
  const Index nf = Index(free.size());
  NormalEquations ne{DenseMatrix(n, n), std::vector<double>(std::size_t(n))};
  LmResult result;
  result.error = problem.evaluate(params, &ne);
  if (nf == 0 || !std::isfinite(result.error)) return result;
  const int max_count = criteria.max_count ? *criteria.max_count : 1000;
  const double eps = criteria.epsilon ? *criteria.epsilon : 0.0;
  std::vector<double> trial(params.begin(), params.end()), rhs(static_cast<std::size_t>(nf));
  int lambda_lg10 = -3;
  while (result.iterations < max_count) {
    bool taken = false;
    double change = 0;
    while (lambda_lg10 <= 16) {
      const double lambda = std::pow(10.0, lambda_lg10);
      DenseMatrix a(nf, nf);
      for (Index i = 0; i < nf; ++i) {
        for (Index j = 0; j < nf; ++j) a(i, j) = ne.jtj(free[std::size_t(i)], free[std::size_t(j)]);
        a(i, i) *= 1 + lambda;
        rhs[std::size_t(i)] = ne.jte[std::size_t(free[std::size_t(i)])];
      }
      std::vector<double> dx = rhs;
      DenseMatrix chol = a;
      if (!cholesky_solve(chol, dx)) dx = least_squares(a, rhs);  // singular: as OpenCV's SVD
      std::copy(params.begin(), params.end(), trial.begin());
      double step2 = 0, norm2 = 0;
      for (Index i = 0; i < nf; ++i) {
        trial[std::size_t(free[std::size_t(i)])] -= dx[std::size_t(i)];
        step2 += dx[std::size_t(i)] * dx[std::size_t(i)];
      }
      for (double v : params) norm2 += v * v;
      const double err = problem.evaluate(trial, nullptr);
      if (std::isfinite(err) && err <= result.error) {
        std::copy(trial.begin(), trial.end(), params.begin());
        result.error = err;
        change = norm2 > 0 ? std::sqrt(step2 / norm2) : std::sqrt(step2);
        taken = true;
        lambda_lg10 = std::max(lambda_lg10 - 1, -16);
        break;
      }
      ++lambda_lg10;
    }
    if (!taken) break;
    ++result.iterations;
    if (result.iterations >= max_count || change < eps) break;
    std::fill(ne.jte.begin(), ne.jte.end(), 0.0);
    ne.jtj = DenseMatrix(n, n);
    result.error = problem.evaluate(params, &ne);
  }
  return result;
}

}  // namespace vc::calib::detail
