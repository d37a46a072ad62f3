#pragma once
// operator<< for Vec, Mat and Quat, so test failures and logs show values
// ("(1, 2, 3)"; matrices row by row). Found by ADL, so GoogleTest uses it.

#include <ostream>

#include "vc/math/mat.hpp"
#include "vc/math/quaternion.hpp"
#include "vc/math/vec.hpp"

namespace vc::math {

template <int N, class T>
std::ostream& operator<<(std::ostream& os, const Vec<N, T>& v) {
  os << '(';
  for (int i = 0; i < N; ++i) os << (i ? ", " : "") << v[i];
  return os << ')';
}

template <int N, class T>
std::ostream& operator<<(std::ostream& os, const Mat<N, T>& m) {
  os << '[';
  for (int r = 0; r < N; ++r) os << (r ? "; " : "") << m.row(r);
  return os << ']';
}

template <class T>
std::ostream& operator<<(std::ostream& os, const Quat<T>& q) {
  return os << "quat(w " << q.w << ", x " << q.x << ", y " << q.y << ", z " << q.z << ')';
}

}  // namespace vc::math
