#pragma once
// The dense linear algebra the calibration needs, on DenseMatrix: the singular value
// decomposition (one-sided Jacobi, Hestenes 1958), Cholesky solves of the normal equations,
// and the pseudo-inverse of a symmetric matrix for covariances. Sizes here are small (at
// most a few hundred unknowns), so plain loops are enough.

#include <span>
#include <vector>

#include "vc/calib/dense_matrix.hpp"

namespace vc::calib::detail {

// a = U diag(s) Vᵀ with a m × n (any m, n >= 1): U m × n with orthonormal columns where s > 0,
// s descending (n values, >= 0), V n × n orthogonal. For m < n the missing rows count as
// zeros (U is then n × n padded; its extra rows are dropped: U is m × n).
struct Svd {
  DenseMatrix u, v;
  std::vector<double> s;
};
Svd svd(const DenseMatrix& a);

// The unit vector x minimising |a x| (the right singular vector of the smallest singular
// value): the homogeneous least-squares solution of a x = 0.
std::vector<double> null_vector(const DenseMatrix& a);

// Solves a x = b for symmetric positive definite a (n × n) by Cholesky; a and b are
// overwritten (b becomes x). Returns false when a is not positive definite.
bool cholesky_solve(DenseMatrix& a, std::span<double> b);

// The Moore–Penrose inverse of a symmetric matrix (through its SVD; singular values below
// rel_eps × the largest count as zero), as cv::invert(DECOMP_SVD).
DenseMatrix pseudo_inverse(const DenseMatrix& a, double rel_eps = 1e-15);

// Least squares: x minimising |a x - b| (a m × n, m >= n) through the SVD.
std::vector<double> least_squares(const DenseMatrix& a, std::span<const double> b);

// c = aᵀ a and aᵀ b.
DenseMatrix gram(const DenseMatrix& a);

}  // namespace vc::calib::detail
