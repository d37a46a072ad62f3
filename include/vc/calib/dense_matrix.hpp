#pragma once
// DenseMatrix: a rows × cols matrix of doubles, row-major, sized at run time. It carries the
// Jacobians of project_points (2N rows, one column per parameter, as cv::projectPoints lays
// them out) and the covariances of a calibration; the fixed-size vc::math types cover 2..4.
//
// Layout: element (r, c) is data()[r * cols() + c].

#include <cstddef>
#include <vector>

#include "vc/core/error.hpp"
#include "vc/core/pixel.hpp"

namespace vc::calib {

class DenseMatrix {
 public:
  DenseMatrix() = default;
  // rows × cols zeros; both >= 0 and their product at most 2^28 elements.
  DenseMatrix(Index rows, Index cols) : rows_(rows), cols_(cols) {
    check_arg(rows >= 0 && cols >= 0 && (rows == 0 || cols <= (Index(1) << 28) / rows),
              "DenseMatrix", "size", "rows and cols must be >= 0, at most 2^28 elements");
    data_.assign(std::size_t(rows * cols), 0.0);
  }
  static DenseMatrix identity(Index n) {
    DenseMatrix m(n, n);
    for (Index i = 0; i < n; ++i) m(i, i) = 1;
    return m;
  }

  Index rows() const { return rows_; }
  Index cols() const { return cols_; }
  bool empty() const { return rows_ == 0 || cols_ == 0; }
  double& operator()(Index r, Index c) { return data_[std::size_t(r * cols_ + c)]; }
  double operator()(Index r, Index c) const { return data_[std::size_t(r * cols_ + c)]; }
  double* data() { return data_.data(); }
  const double* data() const { return data_.data(); }
  double* row(Index r) { return data_.data() + r * cols_; }
  const double* row(Index r) const { return data_.data() + r * cols_; }

 private:
  Index rows_ = 0, cols_ = 0;
  std::vector<double> data_;
};

}  // namespace vc::calib
