#pragma once
// The Levenberg–Marquardt solver behind solve_pnp, find_homography and the calibrations
// (Levenberg 1944, Marquardt 1963), in the form of OpenCV's CvLevMarq: the step solves
//   (JᵀJ + λ diag(JᵀJ)) dx = Jᵀe,   params -= dx
// over the free parameters (mask), λ = 10^l with l from -3; a step that lowers the error is
// taken and l decreases by one (to -16 at least), one that does not is retried with l + 1
// (up to 16, then the solver stops at the best point). It stops after max_count taken steps
// or when |dx| / |params| falls below epsilon.

#include <functional>
#include <span>
#include <vector>

#include "vc/calib/dense_matrix.hpp"
#include "vc/calib/term_criteria.hpp"

namespace vc::calib::detail {

struct NormalEquations {
  DenseMatrix jtj;          // n × n, symmetric (both triangles filled)
  std::vector<double> jte;  // n
};

class LmProblem {
 public:
  virtual ~LmProblem() = default;
  // The sum of squared residuals at params; with ne (pre-sized n × n and n, zeroed), also JᵀJ
  // and Jᵀe over every parameter (masked ones may be left zero).
  virtual double evaluate(std::span<const double> params, NormalEquations* ne) = 0;
};

// A problem given as residuals and their Jacobian (m × n, row-major), for small problems.
class DenseLmProblem : public LmProblem {
 public:
  using Fn = std::function<void(std::span<const double> params, std::vector<double>& residuals,
                                DenseMatrix* jacobian)>;
  explicit DenseLmProblem(Fn fn) : fn_(std::move(fn)) {}
  double evaluate(std::span<const double> params, NormalEquations* ne) override;

 private:
  Fn fn_;
  std::vector<double> r_;
  DenseMatrix j_;
};

struct LmResult {
  double error = 0;    // sum of squares at the result
  int iterations = 0;  // taken steps
};

// Minimises over params[i] with mask[i] != 0 (empty mask: all free).
LmResult levenberg_marquardt(LmProblem& problem, std::span<double> params,
                             std::span<const unsigned char> mask, const TermCriteria& criteria);

}  // namespace vc::calib::detail
