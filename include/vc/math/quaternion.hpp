#pragma once
// Quaternions q = w + x i + y j + z k (Hamilton, 1843) for rotations: a unit quaternion
// (cos θ/2, sin θ/2 â) rotates by θ about the unit axis â, right-handed, like rotate(θ, â) in
// transform.hpp. Interpolation is Shoemake's slerp (SIGGRAPH 1985).
//
// Field order is w, x, y, z both in the struct and in the constructor (GLM's quat constructor
// order; its storage order differs, so tests compare fields by name).

#include <cmath>
#include <concepts>
#include <limits>

#include "vc/core/error.hpp"
#include "vc/math/mat.hpp"
#include "vc/math/vec.hpp"

namespace vc::math {

template <std::floating_point T>
struct Quat {
  using value_type = T;
  T w{1}, x{}, y{}, z{};  // default: the identity rotation

  constexpr Quat() = default;
  constexpr Quat(T w_, T x_, T y_, T z_) : w(w_), x(x_), y(y_), z(z_) {}
  constexpr Quat(T w_, const Vec<3, T>& v) : w(w_), x(v.x), y(v.y), z(v.z) {}
  template <std::floating_point U>
  constexpr explicit Quat(const Quat<U>& q)
      : w(static_cast<T>(q.w)),
        x(static_cast<T>(q.x)),
        y(static_cast<T>(q.y)),
        z(static_cast<T>(q.z)) {}

  static constexpr Quat identity() { return {}; }

  // Rotation by `angle` radians about `axis` (any non-zero length; normalised here):
  // (cos(angle/2), sin(angle/2) axis/|axis|). Throws vc::Error for a zero or non-finite axis.
  static Quat from_axis_angle(T angle, const Vec<3, T>& axis) {
    T len = length(axis);
    detail::require(len > T(0) && all_finite(axis), "Quat::from_axis_angle", "axis",
                    "must be a finite non-zero vector");
    T h = angle / T(2);
    return Quat(std::cos(h), axis * (std::sin(h) / len));
  }

  constexpr Vec<3, T> vec() const { return {x, y, z}; }
  constexpr bool operator==(const Quat&) const = default;
};

using Quatf = Quat<float>;
using Quatd = Quat<double>;

template <class T>
constexpr Quat<T> operator+(const Quat<T>& a, const Quat<T>& b) {
  return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
constexpr Quat<T> operator-(const Quat<T>& a, const Quat<T>& b) {
  return {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
constexpr Quat<T> operator-(const Quat<T>& a) {
  return {-a.w, -a.x, -a.y, -a.z};
}
template <class T>
constexpr Quat<T> operator*(const Quat<T>& a, std::type_identity_t<T> s) {
  return {a.w * s, a.x * s, a.y * s, a.z * s};
}
template <class T>
constexpr Quat<T> operator*(std::type_identity_t<T> s, const Quat<T>& a) {
  return a * s;
}
template <class T>
constexpr Quat<T> operator/(const Quat<T>& a, std::type_identity_t<T> s) {
  return {a.w / s, a.x / s, a.y / s, a.z / s};
}

// Hamilton product: (w1 w2 - v1·v2, w1 v2 + w2 v1 + v1 × v2). As rotations, a * b applies b
// first, then a (like matrices: M_a * M_b).
template <class T>
constexpr Quat<T> operator*(const Quat<T>& a, const Quat<T>& b) {
  return {
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

template <class T>
constexpr T dot(const Quat<T>& a, const Quat<T>& b) {
  return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
constexpr T length(const Quat<T>& q) {
  return detail::sqrt(dot(q, q));
}
// q* = (w, -v): the inverse rotation of a unit quaternion.
template <class T>
constexpr Quat<T> conjugate(const Quat<T>& q) {
  return {q.w, -q.x, -q.y, -q.z};
}
// q / |q|. The zero quaternion is no rotation: throws vc::Error ("normalize", "q").
template <class T>
constexpr Quat<T> normalize(const Quat<T>& q) {
  T len = length(q);
  detail::require(len > T(0) && len - len == T(0), "normalize", "q",
                  "zero or non-finite quaternion");
  return q / len;
}
// q⁻¹ = q* / |q|²; throws vc::Error ("inverse", "q") for the zero quaternion.
template <class T>
constexpr Quat<T> inverse(const Quat<T>& q) {
  T n = dot(q, q);
  detail::require(n > T(0) && n - n == T(0), "inverse", "q", "zero or non-finite quaternion");
  return conjugate(q) / n;
}

// Rotates v by the unit quaternion q: the vector part of q (0, v) q*, evaluated as
// t = 2 (q.v × v), v' = v + w t + q.v × t (two cross products instead of two products).
template <class T>
constexpr Vec<3, T> rotate(const Quat<T>& q, const Vec<3, T>& v) {
  Vec<3, T> qv = q.vec();
  Vec<3, T> t = cross(qv, v) * T(2);
  return v + t * q.w + cross(qv, t);
}

// The rotation matrix of the unit quaternion q (each column is q applied to a basis vector).
template <class T>
constexpr Mat<3, T> to_mat3(const Quat<T>& q) {
  T xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  T xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  T wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  return Mat<3, T>::from_rows(
      Vec<3, T>(T(1) - T(2) * (yy + zz), T(2) * (xy - wz), T(2) * (xz + wy)),
      Vec<3, T>(T(2) * (xy + wz), T(1) - T(2) * (xx + zz), T(2) * (yz - wx)),
      Vec<3, T>(T(2) * (xz - wy), T(2) * (yz + wx), T(1) - T(2) * (xx + yy)));
}
template <class T>
constexpr Mat<4, T> to_mat4(const Quat<T>& q) {
  return Mat<4, T>(to_mat3(q));
}

// The unit quaternion of a rotation matrix (det +1, orthonormal), by Shepperd's method
// (J. Guidance and Control 1978): take the square root of the largest of 1 + trace and
// 1 + 2 m_ii - trace, so the divisor is never small. Returns the quaternion with w ≥ 0.
template <std::floating_point T>
Quat<T> from_mat3(const Mat<3, T>& m) {
  T tr = m(0, 0) + m(1, 1) + m(2, 2);
  Quat<T> q;
  if (tr >= m(0, 0) && tr >= m(1, 1) && tr >= m(2, 2)) {
    T s = std::sqrt(T(1) + tr) * T(2);  // 4w
    q = {s / T(4), (m(2, 1) - m(1, 2)) / s, (m(0, 2) - m(2, 0)) / s, (m(1, 0) - m(0, 1)) / s};
  } else if (m(0, 0) >= m(1, 1) && m(0, 0) >= m(2, 2)) {
    T s = std::sqrt(T(1) + m(0, 0) - m(1, 1) - m(2, 2)) * T(2);  // 4x
    q = {(m(2, 1) - m(1, 2)) / s, s / T(4), (m(0, 1) + m(1, 0)) / s, (m(0, 2) + m(2, 0)) / s};
  } else if (m(1, 1) >= m(2, 2)) {
    T s = std::sqrt(T(1) + m(1, 1) - m(0, 0) - m(2, 2)) * T(2);  // 4y
    q = {(m(0, 2) - m(2, 0)) / s, (m(0, 1) + m(1, 0)) / s, s / T(4), (m(1, 2) + m(2, 1)) / s};
  } else {
    T s = std::sqrt(T(1) + m(2, 2) - m(0, 0) - m(1, 1)) * T(2);  // 4z
    q = {(m(1, 0) - m(0, 1)) / s, (m(0, 2) + m(2, 0)) / s, (m(1, 2) + m(2, 1)) / s, s / T(4)};
  }
  if (q.w < T(0)) q = -q;
  return normalize(q);
}
template <std::floating_point T>
Quat<T> from_mat4(const Mat<4, T>& m) {
  return from_mat3(Mat<3, T>(m));
}

template <class T>
struct AxisAngle {
  T angle;         // radians, in [0, π] for a unit quaternion with w ≥ 0 (else up to 2π)
  Vec<3, T> axis;  // unit length; (1, 0, 0) for the identity, whose axis is arbitrary
};

// The angle and unit axis of the unit quaternion q: angle = 2 atan2(|v|, w), axis = v / |v|.
template <std::floating_point T>
AxisAngle<T> to_axis_angle(const Quat<T>& q) {
  T s = length(q.vec());
  if (s == T(0)) return {T(0), Vec<3, T>(1, 0, 0)};
  return {T(2) * std::atan2(s, q.w), q.vec() / s};
}

// Spherical linear interpolation (Shoemake 1985) between unit quaternions a (t = 0) and
// b (t = 1) at constant angular speed, along the shorter arc (b is negated when a · b < 0:
// q and -q are the same rotation):
//   slerp = (sin((1 - t) Ω) a + sin(t Ω) b) / sin Ω,   cos Ω = a · b.
// When cos Ω > 1 - ε the arc is too short for sin Ω to be divided by, and the component-wise
// linear mix is returned (as GLM does; the error is below ε).
template <std::floating_point T>
Quat<T> slerp(const Quat<T>& a, const Quat<T>& b, T t) {
  Quat<T> z = b;
  T c = dot(a, b);
  if (c < T(0)) {
    z = -b;
    c = -c;
  }
  if (c > T(1) - std::numeric_limits<T>::epsilon()) {
    return {mix(a.w, z.w, t), mix(a.x, z.x, t), mix(a.y, z.y, t), mix(a.z, z.z, t)};
  }
  T omega = std::acos(c);
  return (std::sin((T(1) - t) * omega) * a + std::sin(t * omega) * z) / std::sin(omega);
}

}  // namespace vc::math
