#pragma once
// Projections with OpenGL's clip-space conventions (course N279–325): eye space is
// right-handed with the camera looking down -Z; a projection maps the view volume to the clip
// cube -w ≤ x, y, z ≤ w, and after the perspective division NDC z = -1 is the near plane and
// +1 the far plane (the _zero_one variant maps depth to [0, 1] instead, as Vulkan/D3D and
// glClipControl(GL_ZERO_TO_ONE)). The viewport transform then maps NDC to window coordinates,
// with the depth range [n, f] of glDepthRange.
//
// Matrices equal glOrtho, glFrustum, gluPerspective, gluProject, gluUnProject, gluPickMatrix
// (and GLM's *RH_NO functions). Angles are radians. Invalid parameters throw vc::Error naming
// the function and the argument, as GL would raise GL_INVALID_VALUE.

#include <cmath>
#include <concepts>
#include <numbers>

#include "vc/core/error.hpp"
#include "vc/math/mat.hpp"
#include "vc/math/transform.hpp"
#include "vc/math/vec.hpp"

namespace vc::math {

namespace detail {
template <std::floating_point T>
constexpr bool finite(T v) {
  return v - v == T(0);
}
template <std::floating_point T>
constexpr void check_extent(T lo, T hi, const char* op, const char* arg) {
  detail::require(finite(lo) && finite(hi), op, arg, "must be finite");
  detail::require(lo != hi, op, arg, "zero-size view volume (both bounds equal)");
}
}  // namespace detail

// glOrtho(l, r, b, t, n, f): the box [l, r] × [b, t] × [-n, -f] of eye space onto the cube.
//   [ 2/(r-l)  0        0         -(r+l)/(r-l) ]
//   [ 0        2/(t-b)  0         -(t+b)/(t-b) ]
//   [ 0        0        -2/(f-n)  -(f+n)/(f-n) ]
//   [ 0        0        0          1           ]
// n and f are distances along -Z and may be negative (behind the eye); they must differ.
template <std::floating_point T>
constexpr Mat<4, T> ortho(T left, T right, T bottom, T top, T near, T far) {
  detail::check_extent(left, right, "ortho", "left/right");
  detail::check_extent(bottom, top, "ortho", "bottom/top");
  detail::check_extent(near, far, "ortho", "near/far");
  Mat<4, T> m = Mat<4, T>::identity();
  m(0, 0) = T(2) / (right - left);
  m(1, 1) = T(2) / (top - bottom);
  m(2, 2) = -T(2) / (far - near);
  m(0, 3) = -(right + left) / (right - left);
  m(1, 3) = -(top + bottom) / (top - bottom);
  m(2, 3) = -(far + near) / (far - near);
  return m;
}

// ortho with NDC depth in [0, 1] (z = -n → 0, z = -f → 1): third row
// (0, 0, -1/(f-n), -n/(f-n)), as glm::orthoRH_ZO.
template <std::floating_point T>
constexpr Mat<4, T> ortho_zero_one(T left, T right, T bottom, T top, T near, T far) {
  Mat<4, T> m = ortho(left, right, bottom, top, near, far);  // validates the arguments
  m(2, 2) = -T(1) / (far - near);
  m(2, 3) = -near / (far - near);
  return m;
}

// gluOrtho2D: ortho with near = -1, far = 1.
template <std::floating_point T>
constexpr Mat<4, T> ortho_2d(T left, T right, T bottom, T top) {
  return ortho(left, right, bottom, top, T(-1), T(1));
}

// glFrustum(l, r, b, t, n, f): the perspective frustum with apex at the eye, near rectangle
// [l, r] × [b, t] at z = -n and far plane z = -f.
//   [ 2n/(r-l)  0         (r+l)/(r-l)   0            ]
//   [ 0         2n/(t-b)  (t+b)/(t-b)   0            ]
//   [ 0         0         -(f+n)/(f-n)  -2fn/(f-n)   ]
//   [ 0         0         -1            0            ]
// Requires n > 0, f > 0, n ≠ f, l ≠ r, b ≠ t.
template <std::floating_point T>
constexpr Mat<4, T> frustum(T left, T right, T bottom, T top, T near, T far) {
  detail::check_extent(left, right, "frustum", "left/right");
  detail::check_extent(bottom, top, "frustum", "bottom/top");
  detail::require(near > T(0) && detail::finite(near), "frustum", "near", "must be finite and > 0");
  detail::require(far > T(0) && detail::finite(far), "frustum", "far", "must be finite and > 0");
  detail::require(near != far, "frustum", "near/far", "zero-depth view volume (near == far)");
  Mat<4, T> m;
  m(0, 0) = T(2) * near / (right - left);
  m(1, 1) = T(2) * near / (top - bottom);
  m(0, 2) = (right + left) / (right - left);
  m(1, 2) = (top + bottom) / (top - bottom);
  m(2, 2) = -(far + near) / (far - near);
  m(3, 2) = T(-1);
  m(2, 3) = -(T(2) * far * near) / (far - near);
  return m;
}

namespace detail {
template <std::floating_point T>
void check_perspective(const char* op, T fovy, T aspect, T near) {
  detail::require(fovy > T(0) && fovy < std::numbers::pi_v<T>, op, "fovy",
                  "must be in (0, pi) radians");
  detail::require(aspect > T(0) && finite(aspect), op, "aspect", "must be finite and > 0");
  detail::require(near > T(0) && finite(near), op, "near", "must be finite and > 0");
}
}  // namespace detail

// gluPerspective(fovy, aspect, n, f) with fovy in radians (full vertical field of view) and
// aspect = width / height: with c = cot(fovy / 2),
//   [ c/aspect  0  0             0           ]
//   [ 0         c  0             0           ]
//   [ 0         0  -(f+n)/(f-n)  -2fn/(f-n)  ]
//   [ 0         0  -1            0           ]
// Requires 0 < fovy < π, aspect > 0, n > 0, f > 0, n ≠ f.
template <std::floating_point T>
Mat<4, T> perspective(T fovy, T aspect, T near, T far) {
  detail::check_perspective("perspective", fovy, aspect, near);
  detail::require(far > T(0) && detail::finite(far), "perspective", "far",
                  "must be finite and > 0");
  detail::require(near != far, "perspective", "near/far", "zero-depth view volume (near == far)");
  T t = std::tan(fovy / T(2));
  Mat<4, T> m;
  m(0, 0) = T(1) / (aspect * t);
  m(1, 1) = T(1) / t;
  m(2, 2) = -(far + near) / (far - near);
  m(3, 2) = T(-1);
  m(2, 3) = -(T(2) * far * near) / (far - near);
  return m;
}

// perspective with the far plane at infinity: the limit f → ∞, third row (0, 0, -1, -2n).
// Points at any distance beyond n have NDC depth < 1 (used with shadow volumes and sky boxes).
template <std::floating_point T>
Mat<4, T> perspective_infinite(T fovy, T aspect, T near) {
  detail::check_perspective("perspective_infinite", fovy, aspect, near);
  T t = std::tan(fovy / T(2));
  Mat<4, T> m;
  m(0, 0) = T(1) / (aspect * t);
  m(1, 1) = T(1) / t;
  m(2, 2) = T(-1);
  m(3, 2) = T(-1);
  m(2, 3) = -T(2) * near;
  return m;
}

// perspective with NDC depth in [0, 1] (near → 0, far → 1), third row
// (0, 0, f/(n-f), -fn/(f-n)), as glm::perspectiveRH_ZO.
template <std::floating_point T>
Mat<4, T> perspective_zero_one(T fovy, T aspect, T near, T far) {
  detail::check_perspective("perspective_zero_one", fovy, aspect, near);
  detail::require(far > T(0) && detail::finite(far), "perspective_zero_one", "far",
                  "must be finite and > 0");
  detail::require(near != far, "perspective_zero_one", "near/far",
                  "zero-depth view volume (near == far)");
  T t = std::tan(fovy / T(2));
  Mat<4, T> m;
  m(0, 0) = T(1) / (aspect * t);
  m(1, 1) = T(1) / t;
  m(2, 2) = far / (near - far);
  m(3, 2) = T(-1);
  m(2, 3) = -(far * near) / (far - near);
  return m;
}

// The viewport transform (glViewport(x, y, w, h) with glDepthRange(n, f)): NDC to window,
//   x_w = x + (x_ndc + 1) w / 2,  y_w = y + (y_ndc + 1) h / 2,  z_w = n + (z_ndc + 1)(f - n) / 2.
// viewport = (x, y, width, height); width, height > 0; depth range values in [0, 1].
template <std::floating_point T>
constexpr Mat<4, T> viewport_matrix(const Vec<4, T>& viewport, T depth_near = T(0),
                                    T depth_far = T(1)) {
  detail::require(all_finite(viewport) && viewport.z > T(0) && viewport.w > T(0), "viewport_matrix",
                  "viewport", "width and height must be finite and > 0");
  detail::require(depth_near >= T(0) && depth_near <= T(1), "viewport_matrix", "depth_near",
                  "must be in [0, 1]");
  detail::require(depth_far >= T(0) && depth_far <= T(1), "viewport_matrix", "depth_far",
                  "must be in [0, 1]");
  T hw = viewport.z / T(2), hh = viewport.w / T(2), hd = (depth_far - depth_near) / T(2);
  Mat<4, T> m = Mat<4, T>::identity();
  m(0, 0) = hw;
  m(1, 1) = hh;
  m(2, 2) = hd;
  m(0, 3) = viewport.x + hw;
  m(1, 3) = viewport.y + hh;
  m(2, 3) = depth_near + hd;
  return m;
}

// The 2D window-to-viewport map Mview (course N272–274): translate the window corner
// (x0, y0) to the origin, scale the window to the viewport's shape, shift to the viewport:
//   Mview = T(u0, v0) · S((u1 - u0)/(x1 - x0), (v1 - v0)/(y1 - y0)) · T(-x0, -y0).
// The window [x0, x1] × [y0, y1] must have non-zero extent; a viewport with u1 < u0 or
// v1 < v0 flips (e.g. to y-down pixel rows).
template <std::floating_point T>
constexpr Mat<3, T> window_to_viewport(const Vec<2, T>& window_min, const Vec<2, T>& window_max,
                                       const Vec<2, T>& viewport_min,
                                       const Vec<2, T>& viewport_max) {
  detail::require(all_finite(window_min) && all_finite(window_max) &&
                      window_min.x != window_max.x && window_min.y != window_max.y,
                  "window_to_viewport", "window", "must be finite with non-zero width and height");
  detail::require(all_finite(viewport_min) && all_finite(viewport_max), "window_to_viewport",
                  "viewport", "must be finite");
  Vec<2, T> s = (viewport_max - viewport_min) / (window_max - window_min);
  return translate_2d(viewport_min) * scale_2d(s) * translate_2d(-window_min);
}

// gluProject: object coordinates to window coordinates through model, projection and
// viewport (x, y, width, height), depth range [0, 1]. Throws vc::Error when the clip w is 0
// (the point is in the eye plane; gluProject returns GL_FALSE there).
template <std::floating_point T>
constexpr Vec<3, T> project(const Vec<3, T>& object, const Mat<4, T>& model, const Mat<4, T>& proj,
                            const Vec<4, T>& viewport) {
  Vec<4, T> clip = proj * (model * Vec<4, T>(object, T(1)));
  detail::require(clip.w != T(0) && detail::finite(clip.w), "project", "object",
                  "projects to clip w = 0 (on the eye plane)");
  Vec<3, T> ndc = clip.xyz() / clip.w;
  Vec<3, T> unit = ndc * T(0.5) + T(0.5);
  return {unit.x * viewport.z + viewport.x, unit.y * viewport.w + viewport.y, unit.z};
}

// gluUnProject: window coordinates (depth in [0, 1]) back to object coordinates, through
// (proj · model)⁻¹. Throws vc::Error when proj · model is singular, the viewport is empty, or
// the result has w = 0.
template <std::floating_point T>
constexpr Vec<3, T> unproject(const Vec<3, T>& window, const Mat<4, T>& model,
                              const Mat<4, T>& proj, const Vec<4, T>& viewport) {
  detail::require(viewport.z > T(0) && viewport.w > T(0), "unproject", "viewport",
                  "width and height must be > 0");
  Mat<4, T> pm = proj * model;
  if (is_singular(pm)) vc::throw_invalid("unproject", "proj * model", "matrix is singular");
  Mat<4, T> inv = inverse(pm);
  Vec<4, T> ndc((window.x - viewport.x) / viewport.z, (window.y - viewport.y) / viewport.w,
                window.z, T(1));
  ndc = ndc * T(2) - T(1);
  Vec<4, T> obj = inv * ndc;
  detail::require(obj.w != T(0) && detail::finite(obj.w), "unproject", "window",
                  "maps to w = 0 (a point at infinity)");
  return obj.xyz() / obj.w;
}

// gluPickMatrix: a projection prefix that maps the delta-sized region centred at `center`
// (window coordinates) onto the whole viewport, for picking: multiply it on the left of the
// projection. delta components must be > 0 and the viewport non-empty.
template <std::floating_point T>
constexpr Mat<4, T> pick_matrix(const Vec<2, T>& center, const Vec<2, T>& delta,
                                const Vec<4, T>& viewport) {
  detail::require(delta.x > T(0) && delta.y > T(0) && all_finite(delta), "pick_matrix", "delta",
                  "must be finite and > 0");
  detail::require(viewport.z > T(0) && viewport.w > T(0) && all_finite(viewport), "pick_matrix",
                  "viewport", "width and height must be finite and > 0");
  detail::require(all_finite(center), "pick_matrix", "center", "must be finite");
  Vec<3, T> t((viewport.z - T(2) * (center.x - viewport.x)) / delta.x,
              (viewport.w - T(2) * (center.y - viewport.y)) / delta.y, T(0));
  return translate(t) * scale(Vec<3, T>(viewport.z / delta.x, viewport.w / delta.y, T(1)));
}

}  // namespace vc::math
