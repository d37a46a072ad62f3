#pragma once
// Vector geometry beyond the GLSL basics of vec.hpp: angles, projections onto vectors and
// planes, distances from a point to a line and to a plane.
//
// Planes are given by a point on them and a normal; lines by a point and a direction. Normals
// and directions need not be unit length (they are normalised here) but must not be zero:
// a zero direction or normal throws vc::Error naming the function and the argument.

#include <cmath>
#include <concepts>

#include "vc/core/error.hpp"
#include "vc/math/vec.hpp"

namespace vc::math {

// The angle between a and b in radians, in [0, π]. Computed as atan2(|a × b|, a · b), which
// is accurate near 0 and π where acos(a·b / |a||b|) loses half its digits. A zero vector has
// no direction: the result is 0 then (atan2(0, 0)), documented rather than an error.
template <std::floating_point T>
T angle_between(const Vec<3, T>& a, const Vec<3, T>& b) {
  return std::atan2(length(cross(a, b)), dot(a, b));
}
template <std::floating_point T>
T angle_between(const Vec<2, T>& a, const Vec<2, T>& b) {
  T c = cross(a, b);
  return std::atan2(c < T(0) ? -c : c, dot(a, b));
}

// Signed angle from a to b in the plane, in (-π, π]; positive is counter-clockwise.
template <std::floating_point T>
T signed_angle(const Vec<2, T>& a, const Vec<2, T>& b) {
  return std::atan2(cross(a, b), dot(a, b));
}

// The component of v along `onto`: (v · o / o · o) o. Throws when `onto` is the zero vector.
template <int N, std::floating_point T>
constexpr Vec<N, T> project_onto(const Vec<N, T>& v, const Vec<N, T>& onto) {
  T oo = dot(onto, onto);
  detail::require(oo > T(0), "project_onto", "onto", "zero vector has no direction");
  return onto * (dot(v, onto) / oo);
}

// The component of v in the plane with normal n (through the origin): v - project_onto(v, n).
template <int N, std::floating_point T>
constexpr Vec<N, T> project_onto_plane(const Vec<N, T>& v, const Vec<N, T>& normal) {
  T nn = dot(normal, normal);
  detail::require(nn > T(0), "project_onto_plane", "normal", "zero vector has no direction");
  return v - normal * (dot(v, normal) / nn);
}

// Signed distance from p to the plane through `point` with normal n: (p - point) · n / |n|.
// Positive on the side n points to.
template <std::floating_point T>
constexpr T signed_distance_to_plane(const Vec<3, T>& p, const Vec<3, T>& point,
                                     const Vec<3, T>& normal) {
  T len = length(normal);
  detail::require(len > T(0), "signed_distance_to_plane", "normal", "zero vector has no direction");
  return dot(p - point, normal) / len;
}

template <std::floating_point T>
constexpr T distance_to_plane(const Vec<3, T>& p, const Vec<3, T>& point, const Vec<3, T>& normal) {
  T len = length(normal);
  detail::require(len > T(0), "distance_to_plane", "normal", "zero vector has no direction");
  T d = dot(p - point, normal) / len;
  return d < T(0) ? -d : d;
}

// Distance from p to the infinite line through `point` along `direction`:
// |(p - point) × d| / |d| in 3D (the area of the parallelogram over its base).
template <std::floating_point T>
constexpr T distance_to_line(const Vec<3, T>& p, const Vec<3, T>& point,
                             const Vec<3, T>& direction) {
  T len = length(direction);
  detail::require(len > T(0), "distance_to_line", "direction", "zero vector has no direction");
  return length(cross(p - point, direction)) / len;
}
template <std::floating_point T>
constexpr T distance_to_line(const Vec<2, T>& p, const Vec<2, T>& point,
                             const Vec<2, T>& direction) {
  T len = length(direction);
  detail::require(len > T(0), "distance_to_line", "direction", "zero vector has no direction");
  T c = cross(p - point, direction);
  return (c < T(0) ? -c : c) / len;
}

// The point of the line through `point` along `direction` nearest to p.
template <int N, std::floating_point T>
constexpr Vec<N, T> closest_point_on_line(const Vec<N, T>& p, const Vec<N, T>& point,
                                          const Vec<N, T>& direction) {
  T dd = dot(direction, direction);
  detail::require(dd > T(0), "closest_point_on_line", "direction", "zero vector has no direction");
  return point + direction * (dot(p - point, direction) / dd);
}

// Unit normal of the triangle (a, b, c), counter-clockwise front face: normalize((b-a) × (c-a)).
// A degenerate triangle gives the zero vector (as normalize does).
template <std::floating_point T>
constexpr Vec<3, T> triangle_normal(const Vec<3, T>& a, const Vec<3, T>& b, const Vec<3, T>& c) {
  return normalize(cross(b - a, c - a));
}

}  // namespace vc::math
