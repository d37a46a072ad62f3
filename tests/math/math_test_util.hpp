#pragma once
// Shared helpers of the math tests: conversions to and from GLM, a normwise relative error,
// seeded random inputs, and a matcher for vc::Error naming the operation and argument.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "vc/core/error.hpp"
#include "vc/math/mat.hpp"
#include "vc/math/print.hpp"
#include "vc/math/quaternion.hpp"
#include "vc/math/vec.hpp"

namespace vc::math::test {

template <int N, class T>
glm::vec<N, T> to_glm(const Vec<N, T>& v) {
  glm::vec<N, T> g;
  for (int i = 0; i < N; ++i) g[i] = v[i];
  return g;
}
template <int N, class T>
Vec<N, T> from_glm(const glm::vec<N, T>& g) {
  Vec<N, T> v;
  for (int i = 0; i < N; ++i) v[i] = g[i];
  return v;
}
template <int N, class T>
glm::mat<N, N, T> to_glm(const Mat<N, T>& m) {
  glm::mat<N, N, T> g;
  for (int c = 0; c < N; ++c)
    for (int r = 0; r < N; ++r) g[c][r] = m(r, c);
  return g;
}
template <int N, class T>
Mat<N, T> from_glm(const glm::mat<N, N, T>& g) {
  Mat<N, T> m;
  for (int c = 0; c < N; ++c)
    for (int r = 0; r < N; ++r) m(r, c) = g[c][r];
  return m;
}
template <class T>
glm::qua<T> to_glm(const Quat<T>& q) {
  return glm::qua<T>(q.w, q.x, q.y, q.z);  // GLM's constructor takes w first
}
template <class T>
Quat<T> from_glm(const glm::qua<T>& g) {
  return Quat<T>(g.w, g.x, g.y, g.z);
}

// Normwise relative error ||a - b|| / ||b|| (Frobenius norm for matrices, Euclidean for
// vectors and quaternions), computed in double. This is the "relative" of "1e-5 relative":
// it is scale-invariant and does not blow up on entries that are (near) zero, where an
// entry-wise relative error is meaningless.
template <int N, class T>
double rel_error(const Mat<N, T>& a, const Mat<N, T>& b) {
  double d = 0, n = 0;
  for (int c = 0; c < N; ++c)
    for (int r = 0; r < N; ++r) {
      double e = double(a(r, c)) - double(b(r, c));
      d += e * e;
      n += double(b(r, c)) * double(b(r, c));
    }
  return n == 0 ? std::sqrt(d) : std::sqrt(d / n);
}
template <int N, class T>
double rel_error(const Vec<N, T>& a, const Vec<N, T>& b) {
  double d = 0, n = 0;
  for (int i = 0; i < N; ++i) {
    double e = double(a[i]) - double(b[i]);
    d += e * e;
    n += double(b[i]) * double(b[i]);
  }
  return n == 0 ? std::sqrt(d) : std::sqrt(d / n);
}
template <class T>
double rel_error(const Quat<T>& a, const Quat<T>& b) {
  return rel_error(Vec<4, T>(a.w, a.x, a.y, a.z), Vec<4, T>(b.w, b.x, b.y, b.z));
}

// Seeded generator: every run draws the same inputs.
class Rng {
 public:
  explicit Rng(unsigned seed) : gen_(seed) {}
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(gen_);
  }
  template <class T = float>
  Vec<3, T> vec3(double lo = -1, double hi = 1) {
    return {T(uniform(lo, hi)), T(uniform(lo, hi)), T(uniform(lo, hi))};
  }
  template <class T = float>
  Vec<2, T> vec2(double lo = -1, double hi = 1) {
    return {T(uniform(lo, hi)), T(uniform(lo, hi))};
  }
  template <class T = float>
  Vec<4, T> vec4(double lo = -1, double hi = 1) {
    return {T(uniform(lo, hi)), T(uniform(lo, hi)), T(uniform(lo, hi)), T(uniform(lo, hi))};
  }
  // A unit vector, uniform on the sphere (normalised Gaussian).
  template <class T = float>
  Vec<3, T> unit3() {
    std::normal_distribution<double> n;
    Vec3d v;
    do v = {n(gen_), n(gen_), n(gen_)};
    while (length(v) < 1e-3);
    return Vec<3, T>(normalize(v));
  }
  template <class T = float>
  Quat<T> unit_quat() {
    std::normal_distribution<double> n;
    Quatd q;
    do q = {n(gen_), n(gen_), n(gen_), n(gen_)};
    while (length(q) < 1e-3);
    return Quat<T>(normalize(q));
  }
  template <int N, class T = float>
  Mat<N, T> mat(double lo = -1, double hi = 1) {
    Mat<N, T> m;
    for (int c = 0; c < N; ++c)
      for (int r = 0; r < N; ++r) m(r, c) = T(uniform(lo, hi));
    return m;
  }

 private:
  std::mt19937 gen_;
};

// Runs f and checks it throws vc::Error with operation `op` (InvalidArgument) whose message
// names argument `arg`. Returns the message, or a failure description.
template <class F>
::testing::AssertionResult throws_error(F&& f, const std::string& op, const std::string& arg) {
  try {
    f();
  } catch (const vc::Error& e) {
    std::string what = e.what();
    if (e.operation() != op)
      return ::testing::AssertionFailure()
             << "operation '" << e.operation() << "' != " << op << " (" << what << ")";
    if (e.code() != ErrorCode::InvalidArgument)
      return ::testing::AssertionFailure() << "not InvalidArgument: " << what;
    if (what.find("argument '" + arg + "'") == std::string::npos)
      return ::testing::AssertionFailure() << "message does not name '" << arg << "': " << what;
    return ::testing::AssertionSuccess() << what;
  } catch (...) {
    return ::testing::AssertionFailure() << "threw something other than vc::Error";
  }
  return ::testing::AssertionFailure() << "did not throw";
}

}  // namespace vc::math::test
