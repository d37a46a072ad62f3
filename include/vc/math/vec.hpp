#pragma once
// vc::math::Vec<N, T>: small fixed-size vectors in GLSL vocabulary (N = 2, 3, 4).
//
// Conventions (docs/math.md): vectors are column vectors, the world is right-handed, angles are
// radians. A Vec<N, T> is exactly N contiguous T (no padding), trivially copyable, so an array of
// Vec3 can be handed to code that wants packed floats. Everything that does not need a square
// root or a transcendental function is constexpr; sqrt-based functions are constexpr too (a
// Newton iteration at compile time, std::sqrt at run time).

#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <utility>

#include "vc/core/error.hpp"

// Small hot functions (component-wise operators, dot, M * v) are forced inline: GCC's -O2
// heuristics otherwise leave Mat4 * Mat4 as four out-of-line calls, 2-3× slower than GLM.
#if defined(__GNUC__) || defined(__clang__)
#define VC_MATH_INLINE [[gnu::always_inline]] constexpr
#else
#define VC_MATH_INLINE constexpr
#endif

namespace vc::math {

template <int N, class T>
struct Vec;

namespace detail {

// check_arg usable in constant expressions: throws vc::Error (InvalidArgument) naming the
// operation and argument when ok is false; a constant evaluation that fails is a compile error.
constexpr void require(bool ok, const char* op, const char* arg, const char* reason) {
  if (!ok) vc::throw_invalid(op, arg, reason);
}

// sqrt usable in constant expressions: Newton's iteration x' = (x + v/x) / 2 from
// max(v, 1) ≥ √v, which decreases monotonically until it stops moving (exact squares come out
// exact; others may differ from the correctly rounded value by an ulp). At run time std::sqrt
// (correctly rounded, IEEE 754) is used instead.
template <std::floating_point T>
constexpr T sqrt(T v) {
  if (!std::is_constant_evaluated()) return std::sqrt(v);
  if (!(v >= T(0))) return std::numeric_limits<T>::quiet_NaN();
  if (v == T(0) || v == std::numeric_limits<T>::infinity()) return v;
  T x = v > T(1) ? v : T(1);
  for (int i = 0; i < 2000; ++i) {
    T next = T(0.5) * (x + v / x);
    if (next >= x) break;  // Newton from above decreases monotonically until converged
    x = next;
  }
  return x;
}

}  // namespace detail

template <class T>
struct Vec<2, T> {
  using value_type = T;
  static constexpr int size = 2;
  T x{}, y{};

  constexpr Vec() = default;
  constexpr Vec(T x_, T y_) : x(x_), y(y_) {}
  constexpr explicit Vec(T s) : x(s), y(s) {}
  template <class U>
  constexpr explicit Vec(const Vec<2, U>& v) : x(static_cast<T>(v.x)), y(static_cast<T>(v.y)) {}

  constexpr T& operator[](int i) { return i == 0 ? x : y; }
  constexpr const T& operator[](int i) const { return i == 0 ? x : y; }
  constexpr bool operator==(const Vec&) const = default;
};

template <class T>
struct Vec<3, T> {
  using value_type = T;
  static constexpr int size = 3;
  T x{}, y{}, z{};

  constexpr Vec() = default;
  constexpr Vec(T x_, T y_, T z_) : x(x_), y(y_), z(z_) {}
  constexpr explicit Vec(T s) : x(s), y(s), z(s) {}
  constexpr Vec(const Vec<2, T>& v, T z_) : x(v.x), y(v.y), z(z_) {}
  template <class U>
  constexpr explicit Vec(const Vec<3, U>& v)
      : x(static_cast<T>(v.x)), y(static_cast<T>(v.y)), z(static_cast<T>(v.z)) {}

  constexpr Vec<2, T> xy() const { return {x, y}; }
  constexpr T& operator[](int i) { return i == 0 ? x : i == 1 ? y : z; }
  constexpr const T& operator[](int i) const { return i == 0 ? x : i == 1 ? y : z; }
  constexpr bool operator==(const Vec&) const = default;
};

template <class T>
struct Vec<4, T> {
  using value_type = T;
  static constexpr int size = 4;
  T x{}, y{}, z{}, w{};

  constexpr Vec() = default;
  constexpr Vec(T x_, T y_, T z_, T w_) : x(x_), y(y_), z(z_), w(w_) {}
  constexpr explicit Vec(T s) : x(s), y(s), z(s), w(s) {}
  constexpr Vec(const Vec<3, T>& v, T w_) : x(v.x), y(v.y), z(v.z), w(w_) {}
  constexpr Vec(const Vec<2, T>& v, T z_, T w_) : x(v.x), y(v.y), z(z_), w(w_) {}
  template <class U>
  constexpr explicit Vec(const Vec<4, U>& v)
      : x(static_cast<T>(v.x)),
        y(static_cast<T>(v.y)),
        z(static_cast<T>(v.z)),
        w(static_cast<T>(v.w)) {}

  constexpr Vec<2, T> xy() const { return {x, y}; }
  constexpr Vec<3, T> xyz() const { return {x, y, z}; }
  constexpr T& operator[](int i) { return i == 0 ? x : i == 1 ? y : i == 2 ? z : w; }
  constexpr const T& operator[](int i) const { return i == 0 ? x : i == 1 ? y : i == 2 ? z : w; }
  constexpr bool operator==(const Vec&) const = default;
};

using Vec2 = Vec<2, float>;
using Vec3 = Vec<3, float>;
using Vec4 = Vec<4, float>;
using Vec2d = Vec<2, double>;
using Vec3d = Vec<3, double>;
using Vec4d = Vec<4, double>;
using Vec2i = Vec<2, int>;
using Vec3i = Vec<3, int>;
using Vec4i = Vec<4, int>;

static_assert(sizeof(Vec3) == 3 * sizeof(float) && std::is_trivially_copyable_v<Vec3>);
static_assert(sizeof(Vec4d) == 4 * sizeof(double) && std::is_trivially_copyable_v<Vec4d>);

namespace detail {
// Component-wise maps, written out per N (no loop, no index arithmetic) so that they stay
// small enough for the inliner and compile to straight-line SIMD-friendly code.
template <int N, class T, class F>
VC_MATH_INLINE Vec<N, T> map(const Vec<N, T>& a, F f) {
  if constexpr (N == 2)
    return {T(f(a.x)), T(f(a.y))};
  else if constexpr (N == 3)
    return {T(f(a.x)), T(f(a.y)), T(f(a.z))};
  else
    return {T(f(a.x)), T(f(a.y)), T(f(a.z)), T(f(a.w))};
}
template <int N, class T, class F>
VC_MATH_INLINE Vec<N, T> zip(const Vec<N, T>& a, const Vec<N, T>& b, F f) {
  if constexpr (N == 2)
    return {T(f(a.x, b.x)), T(f(a.y, b.y))};
  else if constexpr (N == 3)
    return {T(f(a.x, b.x)), T(f(a.y, b.y)), T(f(a.z, b.z))};
  else
    return {T(f(a.x, b.x)), T(f(a.y, b.y)), T(f(a.z, b.z)), T(f(a.w, b.w))};
}
}  // namespace detail

// ---- Component-wise arithmetic (as GLSL: vector op vector, vector op scalar, scalar op vector).

template <int N, class T>
VC_MATH_INLINE Vec<N, T> operator+(const Vec<N, T>& a, const Vec<N, T>& b) {
  return detail::zip(a, b, [](T p, T q) { return p + q; });
}
template <int N, class T>
VC_MATH_INLINE Vec<N, T> operator-(const Vec<N, T>& a, const Vec<N, T>& b) {
  return detail::zip(a, b, [](T p, T q) { return p - q; });
}
template <int N, class T>
VC_MATH_INLINE Vec<N, T> operator*(const Vec<N, T>& a, const Vec<N, T>& b) {
  return detail::zip(a, b, [](T p, T q) { return p * q; });
}
template <int N, class T>
VC_MATH_INLINE Vec<N, T> operator/(const Vec<N, T>& a, const Vec<N, T>& b) {
  return detail::zip(a, b, [](T p, T q) { return p / q; });
}
template <int N, class T>
VC_MATH_INLINE Vec<N, T> operator*(const Vec<N, T>& a, std::type_identity_t<T> s) {
  return detail::map(a, [s](T p) { return p * s; });
}
template <int N, class T>
VC_MATH_INLINE Vec<N, T> operator*(std::type_identity_t<T> s, const Vec<N, T>& a) {
  return detail::map(a, [s](T p) { return s * p; });
}
template <int N, class T>
VC_MATH_INLINE Vec<N, T> operator/(const Vec<N, T>& a, std::type_identity_t<T> s) {
  return detail::map(a, [s](T p) { return p / s; });
}
template <int N, class T>
VC_MATH_INLINE Vec<N, T> operator+(const Vec<N, T>& a, std::type_identity_t<T> s) {
  return detail::map(a, [s](T p) { return p + s; });
}
template <int N, class T>
VC_MATH_INLINE Vec<N, T> operator-(const Vec<N, T>& a, std::type_identity_t<T> s) {
  return detail::map(a, [s](T p) { return p - s; });
}
template <int N, class T>
VC_MATH_INLINE Vec<N, T> operator-(const Vec<N, T>& a) {
  return detail::map(a, [](T p) { return T(-p); });
}

template <int N, class T>
VC_MATH_INLINE Vec<N, T>& operator+=(Vec<N, T>& a, const Vec<N, T>& b) {
  return a = a + b;
}
template <int N, class T>
VC_MATH_INLINE Vec<N, T>& operator-=(Vec<N, T>& a, const Vec<N, T>& b) {
  return a = a - b;
}
template <int N, class T>
VC_MATH_INLINE Vec<N, T>& operator*=(Vec<N, T>& a, const Vec<N, T>& b) {
  return a = a * b;
}
template <int N, class T>
VC_MATH_INLINE Vec<N, T>& operator/=(Vec<N, T>& a, const Vec<N, T>& b) {
  return a = a / b;
}
template <int N, class T>
VC_MATH_INLINE Vec<N, T>& operator*=(Vec<N, T>& a, std::type_identity_t<T> s) {
  return a = a * s;
}
template <int N, class T>
VC_MATH_INLINE Vec<N, T>& operator/=(Vec<N, T>& a, std::type_identity_t<T> s) {
  return a = a / s;
}

// ---- Geometry.

// a · b = sum of a_i b_i, summed in index order (so results are reproducible).
template <int N, class T>
VC_MATH_INLINE T dot(const Vec<N, T>& a, const Vec<N, T>& b) {
  if constexpr (N == 2)
    return a.x * b.x + a.y * b.y;
  else if constexpr (N == 3)
    return a.x * b.x + a.y * b.y + a.z * b.z;
  else
    return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
}

// a × b, right-handed: cross(x, y) = z.
template <class T>
VC_MATH_INLINE Vec<3, T> cross(const Vec<3, T>& a, const Vec<3, T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// The 2D "cross product" a.x b.y - a.y b.x: the z of the 3D cross product, twice the signed
// area of the triangle (0, a, b); positive when b is counter-clockwise from a.
template <class T>
constexpr T cross(const Vec<2, T>& a, const Vec<2, T>& b) {
  return a.x * b.y - a.y * b.x;
}

template <int N, class T>
constexpr T length_squared(const Vec<N, T>& v) {
  return dot(v, v);
}

// |v| = sqrt(v · v) (the magnitude).
template <int N, std::floating_point T>
constexpr T length(const Vec<N, T>& v) {
  return detail::sqrt(dot(v, v));
}

template <int N, std::floating_point T>
constexpr T distance(const Vec<N, T>& a, const Vec<N, T>& b) {
  return length(b - a);
}

// v / |v|. The zero vector has no direction: normalize returns the zero vector for it (a
// documented result, not an error, because shaders normalise in inner loops). NaN stays NaN.
template <int N, std::floating_point T>
constexpr Vec<N, T> normalize(const Vec<N, T>& v) {
  T len = length(v);
  if (len == T(0)) return Vec<N, T>{};
  return v / len;
}

// Linear interpolation a (1 - t) + b t, exact at t = 0 and t = 1 (GLSL mix).
template <int N, std::floating_point T>
constexpr Vec<N, T> mix(const Vec<N, T>& a, const Vec<N, T>& b, std::type_identity_t<T> t) {
  return a * (T(1) - t) + b * t;
}
template <std::floating_point T>
constexpr T mix(T a, T b, std::type_identity_t<T> t) {
  return a * (T(1) - t) + b * t;
}

template <int N, class T>
constexpr Vec<N, T> min(const Vec<N, T>& a, const Vec<N, T>& b) {
  return detail::zip(a, b, [](T p, T q) { return q < p ? q : p; });
}
template <int N, class T>
constexpr Vec<N, T> max(const Vec<N, T>& a, const Vec<N, T>& b) {
  return detail::zip(a, b, [](T p, T q) { return p < q ? q : p; });
}
// min(max(v, lo), hi) per component (GLSL clamp).
template <int N, class T>
constexpr Vec<N, T> clamp(const Vec<N, T>& v, const Vec<N, T>& lo, const Vec<N, T>& hi) {
  return min(max(v, lo), hi);
}
template <int N, class T>
constexpr Vec<N, T> clamp(const Vec<N, T>& v, std::type_identity_t<T> lo,
                          std::type_identity_t<T> hi) {
  return clamp(v, Vec<N, T>(lo), Vec<N, T>(hi));
}
template <int N, class T>
constexpr Vec<N, T> abs(const Vec<N, T>& v) {
  return detail::map(v, [](T p) { return p < T(0) ? T(-p) : p; });
}
template <int N, std::floating_point T>
constexpr Vec<N, T> floor(const Vec<N, T>& v) {
  return detail::map(v, [](T p) { return std::floor(p); });
}
template <int N, std::floating_point T>
constexpr Vec<N, T> ceil(const Vec<N, T>& v) {
  return detail::map(v, [](T p) { return std::ceil(p); });
}
// v - floor(v) per component (GLSL fract).
template <int N, std::floating_point T>
constexpr Vec<N, T> fract(const Vec<N, T>& v) {
  return v - floor(v);
}
template <int N, class T>
constexpr T min_component(const Vec<N, T>& v) {
  T m = v[0];
  for (int i = 1; i < N; ++i) m = v[i] < m ? v[i] : m;
  return m;
}
template <int N, class T>
constexpr T max_component(const Vec<N, T>& v) {
  T m = v[0];
  for (int i = 1; i < N; ++i) m = m < v[i] ? v[i] : m;
  return m;
}

// Reflection of the incident direction i about the plane with unit normal n:
// r = i - 2 (n · i) n (GLSL reflect). n must be unit length.
template <int N, std::floating_point T>
constexpr Vec<N, T> reflect(const Vec<N, T>& i, const Vec<N, T>& n) {
  return i - n * (T(2) * dot(n, i));
}

// Refraction of the unit incident direction i at a surface with unit normal n (pointing against
// i) for the ratio of indices eta = n1 / n2, by Snell's law (GLSL refract):
// k = 1 - eta^2 (1 - (n · i)^2); total internal reflection (k < 0) gives the zero vector,
// otherwise r = eta i - (eta (n · i) + sqrt k) n.
template <int N, std::floating_point T>
constexpr Vec<N, T> refract(const Vec<N, T>& i, const Vec<N, T>& n, std::type_identity_t<T> eta) {
  T ni = dot(n, i);
  T k = T(1) - eta * eta * (T(1) - ni * ni);
  if (k < T(0)) return Vec<N, T>{};
  return i * eta - n * (eta * ni + detail::sqrt(k));
}

template <int N, class T>
constexpr bool all_finite(const Vec<N, T>& v) {
  if constexpr (std::is_floating_point_v<T>) {
    for (int i = 0; i < N; ++i)
      if (!(v[i] - v[i] == T(0))) return false;  // NaN and ±inf give NaN here
  }
  return true;
}

}  // namespace vc::math
