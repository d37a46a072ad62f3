#pragma once
// vc::math::Mat<N, T>: square N×N matrices (N = 2, 3, 4), column-major as OpenGL.
//
// Storage is N column vectors: cols[c][r] is row r of column c, and data() is N*N contiguous T
// in OpenGL order (glLoadMatrixf / glUniformMatrix4fv with transpose = GL_FALSE take it as is).
// m(r, c) reads like the maths (row, column). Vectors are columns: M * v; "M1, then M2, then
// M3" composes as M3 * M2 * M1.

#include <cmath>
#include <concepts>
#include <limits>
#include <type_traits>
#include <utility>

#include "vc/core/error.hpp"
#include "vc/math/vec.hpp"

namespace vc::math {

template <int N, class T>
struct Mat {
  static_assert(N >= 2 && N <= 4, "Mat<N, T> is defined for N = 2, 3, 4");
  using value_type = T;
  using column_type = Vec<N, T>;
  static constexpr int size = N;

  Vec<N, T> cols[N]{};

  // The zero matrix.
  constexpr Mat() = default;
  // s on the diagonal, 0 elsewhere (Mat(1) is the identity).
  constexpr explicit Mat(T s) {
    for (int i = 0; i < N; ++i) cols[i][i] = s;
  }
  // From N columns.
  template <class... C>
  requires(sizeof...(C) == N &&
           (std::same_as<C, Vec<N, T>> && ...)) constexpr explicit Mat(const C&... c)
      : cols{c...} {}
  // Upper-left corner of a larger matrix, or a smaller one padded with the identity
  // (Mat3(Mat4) drops translation; Mat4(Mat3) embeds a linear map).
  template <int M>
  requires(M != N) constexpr explicit Mat(const Mat<M, T>& m) : Mat(T(1)) {
    constexpr int K = M < N ? M : N;
    for (int c = 0; c < K; ++c)
      for (int r = 0; r < K; ++r) cols[c][r] = m.cols[c][r];
  }
  // Element type conversion (float <-> double).
  template <class U>
  requires(!std::same_as<U, T>) constexpr explicit Mat(const Mat<N, U>& m) {
    for (int c = 0; c < N; ++c) cols[c] = Vec<N, T>(m.cols[c]);
  }

  static constexpr Mat identity() { return Mat(T(1)); }
  // From N rows, written as the matrix reads on paper.
  template <class... R>
  requires(sizeof...(R) == N && (std::same_as<R, Vec<N, T>> && ...)) static constexpr Mat
      from_rows(const R&... r) {
    const Vec<N, T> rows[N] = {r...};
    Mat m;
    for (int c = 0; c < N; ++c)
      for (int i = 0; i < N; ++i) m.cols[c][i] = rows[i][c];
    return m;
  }

  // Element at row r, column c.
  constexpr T& operator()(int r, int c) { return cols[c][r]; }
  constexpr const T& operator()(int r, int c) const { return cols[c][r]; }
  // Column c (as GLM's m[c]).
  constexpr Vec<N, T>& operator[](int c) { return cols[c]; }
  constexpr const Vec<N, T>& operator[](int c) const { return cols[c]; }
  constexpr Vec<N, T> col(int c) const { return cols[c]; }
  constexpr Vec<N, T> row(int r) const {
    Vec<N, T> v;
    for (int c = 0; c < N; ++c) v[c] = cols[c][r];
    return v;
  }

  // N*N contiguous values, column-major.
  T* data() { return &cols[0].x; }
  const T* data() const { return &cols[0].x; }

  constexpr bool operator==(const Mat& o) const {
    for (int c = 0; c < N; ++c)
      if (!(cols[c] == o.cols[c])) return false;
    return true;
  }
};

using Mat2 = Mat<2, float>;
using Mat3 = Mat<3, float>;
using Mat4 = Mat<4, float>;
using Mat2d = Mat<2, double>;
using Mat3d = Mat<3, double>;
using Mat4d = Mat<4, double>;

static_assert(sizeof(Mat4) == 16 * sizeof(float) && std::is_trivially_copyable_v<Mat4>);
static_assert(sizeof(Mat3d) == 9 * sizeof(double) && std::is_trivially_copyable_v<Mat3d>);

template <int N, class T>
constexpr Mat<N, T> operator+(const Mat<N, T>& a, const Mat<N, T>& b) {
  Mat<N, T> m;
  for (int c = 0; c < N; ++c) m.cols[c] = a.cols[c] + b.cols[c];
  return m;
}
template <int N, class T>
constexpr Mat<N, T> operator-(const Mat<N, T>& a, const Mat<N, T>& b) {
  Mat<N, T> m;
  for (int c = 0; c < N; ++c) m.cols[c] = a.cols[c] - b.cols[c];
  return m;
}
template <int N, class T>
constexpr Mat<N, T> operator-(const Mat<N, T>& a) {
  Mat<N, T> m;
  for (int c = 0; c < N; ++c) m.cols[c] = -a.cols[c];
  return m;
}
template <int N, class T>
constexpr Mat<N, T> operator*(const Mat<N, T>& a, std::type_identity_t<T> s) {
  Mat<N, T> m;
  for (int c = 0; c < N; ++c) m.cols[c] = a.cols[c] * s;
  return m;
}
template <int N, class T>
constexpr Mat<N, T> operator*(std::type_identity_t<T> s, const Mat<N, T>& a) {
  return a * s;
}
template <int N, class T>
constexpr Mat<N, T> operator/(const Mat<N, T>& a, std::type_identity_t<T> s) {
  Mat<N, T> m;
  for (int c = 0; c < N; ++c) m.cols[c] = a.cols[c] / s;
  return m;
}

// M v = sum over columns c of v_c * column c, summed in column order (as GLM, so results
// agree bit for bit). Written as a pack expansion so it compiles to straight-line code.
template <int N, class T>
VC_MATH_INLINE Vec<N, T> operator*(const Mat<N, T>& m, const Vec<N, T>& v) {
  if constexpr (N == 2)
    return m.cols[0] * v.x + m.cols[1] * v.y;
  else if constexpr (N == 3)
    return m.cols[0] * v.x + m.cols[1] * v.y + m.cols[2] * v.z;
  else
    return m.cols[0] * v.x + m.cols[1] * v.y + m.cols[2] * v.z + m.cols[3] * v.w;
}

// Row vector times matrix: v^T M (used for normals transformed by an inverse).
template <int N, class T>
constexpr Vec<N, T> operator*(const Vec<N, T>& v, const Mat<N, T>& m) {
  Vec<N, T> r;
  for (int c = 0; c < N; ++c) r[c] = dot(v, m.cols[c]);
  return r;
}

// (A B) column c = A * (column c of B).
template <int N, class T>
VC_MATH_INLINE Mat<N, T> operator*(const Mat<N, T>& a, const Mat<N, T>& b) {
  return [&]<int... C>(std::integer_sequence<int, C...>) {
    return Mat<N, T>((a * b.cols[C])...);
  }
  (std::make_integer_sequence<int, N>{});
}

template <int N, class T>
constexpr Mat<N, T>& operator*=(Mat<N, T>& a, const Mat<N, T>& b) {
  return a = a * b;
}
template <int N, class T>
constexpr Mat<N, T>& operator+=(Mat<N, T>& a, const Mat<N, T>& b) {
  return a = a + b;
}
template <int N, class T>
constexpr Mat<N, T>& operator-=(Mat<N, T>& a, const Mat<N, T>& b) {
  return a = a - b;
}
template <int N, class T>
constexpr Mat<N, T>& operator*=(Mat<N, T>& a, std::type_identity_t<T> s) {
  return a = a * s;
}

template <int N, class T>
constexpr Mat<N, T> transpose(const Mat<N, T>& m) {
  Mat<N, T> t;
  for (int c = 0; c < N; ++c)
    for (int r = 0; r < N; ++r) t.cols[r][c] = m.cols[c][r];
  return t;
}

template <int N, class T>
constexpr T trace(const Mat<N, T>& m) {
  T s = m.cols[0][0];
  for (int i = 1; i < N; ++i) s += m.cols[i][i];
  return s;
}

// The (N-1)×(N-1) matrix left after deleting row `row` and column `col`.
template <int N, class T>
requires(N >= 3) constexpr Mat<N - 1, T> minor_matrix(const Mat<N, T>& m, int row, int col) {
  Mat<N - 1, T> s;
  for (int c = 0, sc = 0; c < N; ++c) {
    if (c == col) continue;
    for (int r = 0, sr = 0; r < N; ++r) {
      if (r == row) continue;
      s.cols[sc][sr++] = m.cols[c][r];
    }
    ++sc;
  }
  return s;
}

// det M by Laplace (cofactor) expansion along the first column; 2×2 is ad - bc.
template <int N, class T>
constexpr T determinant(const Mat<N, T>& m) {
  if constexpr (N == 2) {
    return m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
  } else {
    T d = T(0);
    for (int r = 0; r < N; ++r) {
      T cof = determinant(minor_matrix(m, r, 0));
      d += (r % 2 == 0 ? m(r, 0) : -m(r, 0)) * cof;
    }
    return d;
  }
}

// The cofactor matrix: C(r, c) = (-1)^(r+c) det(minor(r, c)). adj M = C^T.
template <int N, class T>
constexpr Mat<N, T> cofactor_matrix(const Mat<N, T>& m) {
  Mat<N, T> cm;
  if constexpr (N == 2) {
    cm(0, 0) = m(1, 1);
    cm(0, 1) = -m(1, 0);
    cm(1, 0) = -m(0, 1);
    cm(1, 1) = m(0, 0);
  } else {
    for (int c = 0; c < N; ++c)
      for (int r = 0; r < N; ++r) {
        T d = determinant(minor_matrix(m, r, c));
        cm(r, c) = (r + c) % 2 == 0 ? d : -d;
      }
  }
  return cm;
}

// True when M is numerically singular: some entry is not finite, a column is zero, or
// |det M| ≤ 64 ε ∏ |column c|. By Hadamard's inequality |det M| ≤ ∏ |column c|, so the test
// is |det| of M with unit columns ≤ 64 ε: the columns are nearly dependent whatever the
// overall scale. (The columns are normalised before the determinant so that it cannot
// underflow for small entries.) ε is the machine epsilon of T.
template <int N, std::floating_point T>
constexpr bool is_singular(const Mat<N, T>& m) {
  Mat<N, T> unit;
  for (int c = 0; c < N; ++c) {
    if (!all_finite(m.cols[c])) return true;
    T len = length(m.cols[c]);
    if (!(len > T(0)) || !(len - len == T(0))) return true;
    unit.cols[c] = m.cols[c] / len;
  }
  T d = determinant(unit);
  return !((d < T(0) ? -d : d) > T(64) * std::numeric_limits<T>::epsilon());
}

// M^-1 = adj(M) / det(M) (Cramer's rule via cofactors). Throws vc::Error (InvalidArgument,
// "inverse", argument "m") when M is singular as is_singular defines it — e.g. a scale with a
// zero factor — or holds NaN/inf; it never returns a garbage matrix.
template <int N, std::floating_point T>
constexpr Mat<N, T> inverse(const Mat<N, T>& m) {
  if (is_singular(m)) vc::throw_invalid("inverse", "m", "matrix is singular or not finite");
  Mat<N, T> adj = transpose(cofactor_matrix(m));
  return adj / determinant(m);
}

}  // namespace vc::math
