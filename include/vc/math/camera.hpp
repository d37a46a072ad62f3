#pragma once
// The camera as the course specifies it (N247–266): an eye point E, a centre of interest C
// and a view-up vector V give the camera axes S, U, F:
//   F = (E - C) / |E - C|          (points from the scene back to the eye)
//   S = (V × F) / |V × F|          (to the camera's right)
//   U = F × S                      (the true up; unit because F ⟂ S)
// V need not be orthogonal to F: only its component perpendicular to F matters (the course's
// "decoupling" of V and F). The camera-to-world matrix Tc moves the default camera (at the
// origin, looking down -Z) to E with axes S, U, F as its x, y, z; the viewing transform is its
// inverse Tc⁻¹ = R · T(-E) with rows S, U, F. Since F = E - C, the camera looks along -F, so
// F is aligned with +Z in eye space (the course text's "F aligned with -Z" slips; see
// docs/math.md). look_at equals gluLookAt and glm::lookAtRH.

#include <cmath>
#include <concepts>
#include <limits>

#include "vc/core/error.hpp"
#include "vc/math/mat.hpp"
#include "vc/math/vec.hpp"

namespace vc::math {

// The camera frame: eye position and the orthonormal right-handed axes S, U, F (S × U = F).
template <class T>
struct CameraFrame {
  Vec<3, T> eye;
  Vec<3, T> s;  // right
  Vec<3, T> u;  // up
  Vec<3, T> f;  // backwards: from the centre of interest to the eye
};

// Builds S, U, F from E, C, V as derived above. Throws vc::Error ("look_at", argument "eye" /
// "center" / "up") when an input is not finite, when E == C (|E - C| = 0, no viewing
// direction), or when V is zero or parallel to F (|V × F| ≤ 64 ε |V|, no sideways axis).
template <std::floating_point T>
constexpr CameraFrame<T> camera_frame(const Vec<3, T>& eye, const Vec<3, T>& center,
                                      const Vec<3, T>& up) {
  detail::require(all_finite(eye), "look_at", "eye", "must be finite");
  detail::require(all_finite(center), "look_at", "center", "must be finite");
  detail::require(all_finite(up), "look_at", "up", "must be finite");
  Vec<3, T> back = eye - center;
  T dist = length(back);
  detail::require(dist > T(0), "look_at", "center", "equals the eye: no viewing direction");
  CameraFrame<T> cam;
  cam.eye = eye;
  cam.f = back / dist;
  Vec<3, T> side = cross(up, cam.f);
  T side_len = length(side);
  detail::require(side_len > T(64) * std::numeric_limits<T>::epsilon() * length(up), "look_at",
                  "up", "is zero or parallel to the viewing direction");
  cam.s = side / side_len;
  cam.u = cross(cam.f, cam.s);
  return cam;
}

// The viewing transformation (world-to-camera), Tc⁻¹: translate E to the origin, then rotate
// the S, U, F axes onto X, Y, Z. Rows of the rotation are S, U, F:
//   [ Sx Sy Sz -S·E ]
//   [ Ux Uy Uz -U·E ]
//   [ Fx Fy Fz -F·E ]
//   [ 0  0  0   1   ]
template <std::floating_point T>
constexpr Mat<4, T> world_to_camera(const CameraFrame<T>& cam) {
  return Mat<4, T>::from_rows(Vec<4, T>(cam.s, -dot(cam.s, cam.eye)),
                              Vec<4, T>(cam.u, -dot(cam.u, cam.eye)),
                              Vec<4, T>(cam.f, -dot(cam.f, cam.eye)), Vec<4, T>(0, 0, 0, 1));
}

// Tc, camera-to-world: columns S, U, F, E (moves the default camera to the eye).
template <std::floating_point T>
constexpr Mat<4, T> camera_to_world(const CameraFrame<T>& cam) {
  return Mat<4, T>(Vec<4, T>(cam.s, T(0)), Vec<4, T>(cam.u, T(0)), Vec<4, T>(cam.f, T(0)),
                   Vec<4, T>(cam.eye, T(1)));
}

// gluLookAt(E, C, V): the world-to-camera matrix of camera_frame(E, C, V).
template <std::floating_point T>
constexpr Mat<4, T> look_at(const Vec<3, T>& eye, const Vec<3, T>& center, const Vec<3, T>& up) {
  return world_to_camera(camera_frame(eye, center, up));
}

// Tc for the same E, C, V: the inverse of look_at(E, C, V).
template <std::floating_point T>
constexpr Mat<4, T> camera_to_world(const Vec<3, T>& eye, const Vec<3, T>& center,
                                    const Vec<3, T>& up) {
  return camera_to_world(camera_frame(eye, center, up));
}

}  // namespace vc::math
