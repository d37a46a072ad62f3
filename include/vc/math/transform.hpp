#pragma once
// Geometric transformations as matrices in homogeneous coordinates (course N77–110, GL's
// glTranslate/glScale/glRotate). 3D transforms are Mat4, 2D transforms (image warps) are Mat3
// and carry the suffix _2d. Angles are radians, positive is counter-clockwise looking down the
// axis towards the origin (right-hand rule). Each function returns the matrix; compose with
// M3 * M2 * M1 for "M1, then M2, then M3".
//
// The element type follows the arguments: translate(Vec3d) is a Mat4d, rotate_x(0.5f) a Mat4.

#include <cmath>
#include <concepts>
#include <limits>

#include "vc/core/error.hpp"
#include "vc/math/mat.hpp"
#include "vc/math/vec.hpp"

namespace vc::math {

// ---------------------------------------------------------------------------------------------
// 3D (Mat4)

// Shift by t: (x, y, z) -> (x + tx, y + ty, z + tz).
template <class T>
constexpr Mat<4, T> translate(const Vec<3, T>& t) {
  Mat<4, T> m = Mat<4, T>::identity();
  m.cols[3] = Vec<4, T>(t, T(1));
  return m;
}

// Scale about the origin: (x, y, z) -> (sx x, sy y, sz z).
template <class T>
constexpr Mat<4, T> scale(const Vec<3, T>& s) {
  Mat<4, T> m;
  m(0, 0) = s.x;
  m(1, 1) = s.y;
  m(2, 2) = s.z;
  m(3, 3) = T(1);
  return m;
}

// Scale about the point p: translate p to the origin, scale, translate back.
template <class T>
constexpr Mat<4, T> scale_about(const Vec<3, T>& s, const Vec<3, T>& p) {
  return translate(p) * scale(s) * translate(-p);
}

// Rotation about the x axis: y' = y cos θ - z sin θ, z' = y sin θ + z cos θ.
template <std::floating_point T>
Mat<4, T> rotate_x(T angle) {
  T c = std::cos(angle), s = std::sin(angle);
  return Mat<4, T>::from_rows(Vec<4, T>(1, 0, 0, 0), Vec<4, T>(0, c, -s, 0), Vec<4, T>(0, s, c, 0),
                              Vec<4, T>(0, 0, 0, 1));
}

// Rotation about the y axis: z' = z cos θ - x sin θ, x' = z sin θ + x cos θ.
template <std::floating_point T>
Mat<4, T> rotate_y(T angle) {
  T c = std::cos(angle), s = std::sin(angle);
  return Mat<4, T>::from_rows(Vec<4, T>(c, 0, s, 0), Vec<4, T>(0, 1, 0, 0), Vec<4, T>(-s, 0, c, 0),
                              Vec<4, T>(0, 0, 0, 1));
}

// Rotation about the z axis: x' = x cos θ - y sin θ, y' = x sin θ + y cos θ (course N88).
template <std::floating_point T>
Mat<4, T> rotate_z(T angle) {
  T c = std::cos(angle), s = std::sin(angle);
  return Mat<4, T>::from_rows(Vec<4, T>(c, -s, 0, 0), Vec<4, T>(s, c, 0, 0), Vec<4, T>(0, 0, 1, 0),
                              Vec<4, T>(0, 0, 0, 1));
}

// The 3×3 rotation by `angle` about the unit axis a (Rodrigues' formula, as glRotate):
// R = cos θ I + (1 - cos θ) a aᵀ + sin θ [a]×.
template <std::floating_point T>
Mat<3, T> rotation3(T angle, const Vec<3, T>& axis) {
  T len = length(axis);
  detail::require(len > T(0) && all_finite(axis), "rotate", "axis",
                  "must be a finite non-zero vector");
  Vec<3, T> a = axis / len;
  T c = std::cos(angle), s = std::sin(angle), k = T(1) - c;
  return Mat<3, T>::from_rows(
      Vec<3, T>(c + k * a.x * a.x, k * a.x * a.y - s * a.z, k * a.x * a.z + s * a.y),
      Vec<3, T>(k * a.y * a.x + s * a.z, c + k * a.y * a.y, k * a.y * a.z - s * a.x),
      Vec<3, T>(k * a.z * a.x - s * a.y, k * a.z * a.y + s * a.x, c + k * a.z * a.z));
}

// Rotation by `angle` about an arbitrary axis through the origin (need not be unit length;
// a zero or non-finite axis throws vc::Error "rotate", "axis").
template <std::floating_point T>
Mat<4, T> rotate(T angle, const Vec<3, T>& axis) {
  return Mat<4, T>(rotation3(angle, axis));
}

// Rotation by `angle` about the line through `point` along `axis`: translate the point to the
// origin, rotate about the axis, translate back (course N85, N90).
template <std::floating_point T>
Mat<4, T> rotate_about(T angle, const Vec<3, T>& point, const Vec<3, T>& axis) {
  return translate(point) * rotate(angle, axis) * translate(-point);
}

// Shear: each coordinate gains multiples of the other two,
//   x' = x + xy y + xz z,  y' = y + yx x + yz z,  z' = z + zx x + zy y.
template <class T>
constexpr Mat<4, T> shear(T xy, T xz, T yx, T yz, T zx, T zy) {
  return Mat<4, T>::from_rows(Vec<4, T>(1, xy, xz, 0), Vec<4, T>(yx, 1, yz, 0),
                              Vec<4, T>(zx, zy, 1, 0), Vec<4, T>(0, 0, 0, 1));
}

// Reflection in the plane through `point` with normal n (Householder): with n unit,
// p' = p - 2 ((p - point) · n) n, i.e. linear part I - 2 n nᵀ and translation 2 (point · n) n.
// The determinant is -1. A zero normal throws vc::Error ("reflect_in_plane", "normal").
template <std::floating_point T>
constexpr Mat<4, T> reflect_in_plane(const Vec<3, T>& point, const Vec<3, T>& normal) {
  T len = length(normal);
  detail::require(len > T(0) && all_finite(normal), "reflect_in_plane", "normal",
                  "must be a finite non-zero vector");
  Vec<3, T> n = normal / len;
  Mat<4, T> m = Mat<4, T>::identity();
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m(r, c) -= T(2) * n[r] * n[c];
  m.cols[3] = Vec<4, T>(n * (T(2) * dot(point, n)), T(1));
  return m;
}

// ---------------------------------------------------------------------------------------------
// Inverses and derived matrices

namespace detail {
template <std::floating_point T>
constexpr void check_affine(const Mat<4, T>& m, const char* op) {
  detail::require(m(3, 0) == T(0) && m(3, 1) == T(0) && m(3, 2) == T(0) && m(3, 3) == T(1), op, "m",
                  "bottom row must be (0, 0, 0, 1) for an affine matrix");
}
}  // namespace detail

// Inverse of a rigid motion [R t; 0 1] (R orthonormal, det +1): [Rᵀ -Rᵀt; 0 1]. No division,
// exact up to rounding of the products. The caller promises R is a rotation (it is not
// checked beyond the bottom row, which must be (0, 0, 0, 1) or vc::Error is thrown).
template <std::floating_point T>
constexpr Mat<4, T> inverse_rigid(const Mat<4, T>& m) {
  detail::check_affine(m, "inverse_rigid");
  Mat<3, T> rt = transpose(Mat<3, T>(m));
  Mat<4, T> inv(rt);
  inv.cols[3] = Vec<4, T>(-(rt * m.cols[3].xyz()), T(1));
  return inv;
}

// Inverse of an affine matrix [A t; 0 1]: [A⁻¹ -A⁻¹t; 0 1], a 3×3 inverse instead of 4×4.
// Throws vc::Error when the bottom row is not (0, 0, 0, 1) or A is singular.
template <std::floating_point T>
constexpr Mat<4, T> inverse_affine(const Mat<4, T>& m) {
  detail::check_affine(m, "inverse_affine");
  Mat<3, T> a(m);
  if (is_singular(a)) vc::throw_invalid("inverse_affine", "m", "linear part is singular");
  Mat<3, T> ai = inverse(a);
  Mat<4, T> inv(ai);
  inv.cols[3] = Vec<4, T>(-(ai * m.cols[3].xyz()), T(1));
  return inv;
}

// The normal matrix (M₃)⁻ᵀ of the upper-left 3×3 of the modelview: normals transformed by it
// stay perpendicular to transformed surfaces (gl_NormalMatrix). Throws when M₃ is singular.
template <std::floating_point T>
constexpr Mat<3, T> normal_matrix(const Mat<4, T>& modelview) {
  Mat<3, T> a(modelview);
  if (is_singular(a)) vc::throw_invalid("normal_matrix", "modelview", "linear part is singular");
  return transpose(inverse(a));
}

// An affine matrix split as M = T · R · S · H: first shear H (unit upper triangular, x' gains
// xy·y + xz·z, y' gains yz·z), then scale S, then rotation R (det +1), then translation T.
template <class T>
struct AffineParts {
  Vec<3, T> translation;
  Mat<3, T> rotation;
  Vec<3, T> scale;
  Vec<3, T> shear;  // (xy, xz, yz); zero for a matrix built from translate/rotate/scale
};

// Decomposes an affine matrix by Gram–Schmidt on the columns of its linear part A = Q U (QR):
// scale = diag(U), shear = off-diagonal of U divided by its row's scale, rotation = Q. A
// reflection (det A < 0) is carried by a negative x scale so that R stays a rotation. Throws
// vc::Error when the bottom row is not (0, 0, 0, 1) or A is singular (a zero scale).
template <std::floating_point T>
AffineParts<T> decompose_affine(const Mat<4, T>& m) {
  detail::check_affine(m, "decompose_affine");
  Mat<3, T> a(m);
  if (is_singular(a)) vc::throw_invalid("decompose_affine", "m", "linear part is singular");
  Vec<3, T> c0 = a.cols[0], c1 = a.cols[1], c2 = a.cols[2];
  // Q U = A with Q orthonormal, U upper triangular with a positive diagonal.
  T u00 = length(c0);
  Vec<3, T> q0 = c0 / u00;
  T u01 = dot(q0, c1);
  Vec<3, T> v1 = c1 - q0 * u01;
  T u11 = length(v1);
  Vec<3, T> q1 = v1 / u11;
  T u02 = dot(q0, c2), u12 = dot(q1, c2);
  Vec<3, T> v2 = c2 - q0 * u02 - q1 * u12;
  T u22 = length(v2);
  Vec<3, T> q2 = v2 / u22;
  if (determinant(a) < T(0)) {  // Q is a reflection: move the sign into the x scale
    q0 = -q0;
    u00 = -u00;
    u01 = -u01;
    u02 = -u02;
  }
  AffineParts<T> p;
  p.translation = m.cols[3].xyz();
  p.rotation = Mat<3, T>(q0, q1, q2);
  p.scale = {u00, u11, u22};
  p.shear = {u01 / u00, u02 / u00, u12 / u11};
  return p;
}

// Rebuilds T · R · S · H from its parts (the inverse of decompose_affine).
template <class T>
constexpr Mat<4, T> compose_affine(const AffineParts<T>& p) {
  Mat<4, T> h = shear<T>(p.shear.x, p.shear.y, T(0), p.shear.z, T(0), T(0));
  return translate(p.translation) * Mat<4, T>(p.rotation) * scale(p.scale) * h;
}

// ---------------------------------------------------------------------------------------------
// 2D (Mat3, homogeneous (x, y, 1)), for image warps and window-to-viewport maps

template <class T>
constexpr Mat<3, T> translate_2d(const Vec<2, T>& t) {
  Mat<3, T> m = Mat<3, T>::identity();
  m.cols[2] = Vec<3, T>(t, T(1));
  return m;
}

template <class T>
constexpr Mat<3, T> scale_2d(const Vec<2, T>& s) {
  Mat<3, T> m;
  m(0, 0) = s.x;
  m(1, 1) = s.y;
  m(2, 2) = T(1);
  return m;
}

// Scale about the point p: translate p to the origin, scale, translate back.
template <class T>
constexpr Mat<3, T> scale_about_2d(const Vec<2, T>& s, const Vec<2, T>& p) {
  return translate_2d(p) * scale_2d(s) * translate_2d(-p);
}

// Counter-clockwise rotation about the origin (course N84):
// x' = x cos θ - y sin θ, y' = x sin θ + y cos θ. In image coordinates (y down) it turns
// clockwise on screen.
template <std::floating_point T>
Mat<3, T> rotate_2d(T angle) {
  T c = std::cos(angle), s = std::sin(angle);
  return Mat<3, T>::from_rows(Vec<3, T>(c, -s, 0), Vec<3, T>(s, c, 0), Vec<3, T>(0, 0, 1));
}

// Rotation about the point p: translate to the origin, rotate, translate back (course N85).
template <std::floating_point T>
Mat<3, T> rotate_about_2d(T angle, const Vec<2, T>& p) {
  return translate_2d(p) * rotate_2d(angle) * translate_2d(-p);
}

// Shear: x' = x + shx y, y' = y + shy x.
template <class T>
constexpr Mat<3, T> shear_2d(T shx, T shy) {
  return Mat<3, T>::from_rows(Vec<3, T>(1, shx, 0), Vec<3, T>(shy, 1, 0), Vec<3, T>(0, 0, 1));
}

// Applies a homogeneous 2D transform to a point: (x', y', w') = M (x, y, 1), returns
// (x'/w', y'/w'). For an affine M, w' = 1.
template <std::floating_point T>
constexpr Vec<2, T> transform_point(const Mat<3, T>& m, const Vec<2, T>& p) {
  Vec<3, T> h = m * Vec<3, T>(p, T(1));
  return h.xy() / h.z;
}

// Applies a homogeneous 3D transform to a point: M (x, y, z, 1) divided by w.
template <std::floating_point T>
constexpr Vec<3, T> transform_point(const Mat<4, T>& m, const Vec<3, T>& p) {
  Vec<4, T> h = m * Vec<4, T>(p, T(1));
  return h.xyz() / h.w;
}

// Applies the linear part of M to a direction (w = 0: translation does not move directions).
template <class T>
constexpr Vec<3, T> transform_vector(const Mat<4, T>& m, const Vec<3, T>& v) {
  return (m * Vec<4, T>(v, T(0))).xyz();
}

}  // namespace vc::math
