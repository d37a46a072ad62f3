// Camera: look_at against GLM's lookAt (= gluLookAt), the course's S, U, F derivation, the
// camera-to-world / world-to-camera pair, and the errors for degenerate input.

#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "math_test_util.hpp"
#include "vc/math/camera.hpp"
#include "vc/math/transform.hpp"

namespace vc::math {
namespace {

using test::from_glm;
using test::rel_error;
using test::Rng;
using test::throws_error;
using test::to_glm;

// The default camera: eye at the origin looking down -Z with +Y up is the identity.
static_assert(look_at(Vec3d(0, 0, 0), Vec3d(0, 0, -1), Vec3d(0, 1, 0)) == Mat4d::identity());

TEST(Camera, LookAtMatchesGlm) {
  // Oracle: glm::lookAt (right-handed, = gluLookAt). Relative error is normwise (Frobenius).
  Rng rng(31);
  int compared = 0;
  for (int i = 0; i < 400; ++i) {
    Vec3 eye = rng.vec3(-10, 10), center = rng.vec3(-10, 10), up = rng.vec3(-1, 1);
    Vec3 f = normalize(eye - center);
    // Keep V well away from F (within ~6° the frame is ill-conditioned in float for both
    // libraries alike, and the comparison would measure rounding, not the algorithm).
    if (distance(eye, center) < 0.5f || length(cross(normalize(up), f)) < 0.1f) continue;
    ++compared;
    Mat4 ours = look_at(eye, center, up);
    Mat4 ref = from_glm(glm::lookAt(to_glm(eye), to_glm(center), to_glm(up)));
    EXPECT_LE(rel_error(ours, ref), 1e-5) << i;
  }
  EXPECT_GT(compared, 300);
}

TEST(Camera, FrameIsTheCourseDerivation) {
  Rng rng(32);
  for (int i = 0; i < 300; ++i) {
    Vec3d e = rng.vec3<double>(-10, 10), c = rng.vec3<double>(-10, 10);
    Vec3d v = rng.vec3<double>(-1, 1);  // arbitrary: not orthogonal to F in general
    if (length(cross(normalize(v), normalize(e - c))) < 1e-2) continue;
    CameraFrame<double> cam = camera_frame(e, c, v);
    // F = (E - C) normalised; S = (V × F) normalised; U = F × S.
    EXPECT_LE(rel_error(cam.f, (e - c) / length(e - c)), 1e-15);
    EXPECT_LE(rel_error(cam.s, normalize(cross(v, cam.f))), 1e-15);
    EXPECT_LE(rel_error(cam.u, cross(cam.f, cam.s)), 1e-15);
    // Orthonormal and right-handed, U in the plane of V and F, on V's side.
    EXPECT_NEAR(length(cam.u), 1.0, 1e-14);
    EXPECT_NEAR(dot(cam.s, cam.u), 0.0, 1e-14);
    EXPECT_NEAR(dot(cam.u, cam.f), 0.0, 1e-14);
    EXPECT_LE(rel_error(cross(cam.s, cam.u), cam.f), 1e-14);
    EXPECT_NEAR(dot(cross(v, cam.f), cam.u), 0.0, 1e-12);
    EXPECT_GT(dot(v, cam.u), 0.0);
  }
}

TEST(Camera, ViewingTransformMapsEyeToOriginAndLooksDownMinusZ) {
  Rng rng(33);
  for (int i = 0; i < 300; ++i) {
    Vec3d e = rng.vec3<double>(-10, 10), c = rng.vec3<double>(-10, 10);
    Vec3d v = rng.unit3<double>();
    if (distance(e, c) < 0.1 || length(cross(v, normalize(e - c))) < 1e-2) continue;
    Mat4d view = look_at(e, c, v);
    Vec3d eye_space_e = transform_point(view, e);
    EXPECT_LE(length(eye_space_e), 1e-13);
    // The centre of interest lands on the -Z axis at its distance: F = E - C maps to +Z.
    Vec3d eye_space_c = transform_point(view, c);
    EXPECT_NEAR(eye_space_c.x, 0.0, 1e-12);
    EXPECT_NEAR(eye_space_c.y, 0.0, 1e-12);
    EXPECT_NEAR(eye_space_c.z, -distance(e, c), 1e-12);
    CameraFrame<double> cam = camera_frame(e, c, v);
    EXPECT_LE(rel_error(transform_vector(view, cam.f), Vec3d(0, 0, 1)), 1e-14);
    EXPECT_LE(rel_error(transform_vector(view, cam.u), Vec3d(0, 1, 0)), 1e-14);
    EXPECT_LE(rel_error(transform_vector(view, cam.s), Vec3d(1, 0, 0)), 1e-14);
    // Tc and Tc⁻¹: camera-to-world is the inverse of world-to-camera.
    Mat4d tc = camera_to_world(e, c, v);
    EXPECT_LE(rel_error(tc * view, Mat4d::identity()), 1e-14);
    EXPECT_LE(rel_error(inverse(view), tc), 1e-13);
    EXPECT_LE(rel_error(inverse_rigid(view), tc), 1e-14);
    // Tc moves the default camera (origin, looking down -Z) to E looking at C.
    EXPECT_LE(rel_error(transform_point(tc, Vec3d(0, 0, 0)), e), 1e-15);
    EXPECT_LE(rel_error(transform_vector(tc, Vec3d(0, 0, -1)), normalize(c - e)), 1e-14);
  }
}

TEST(Camera, NonOrthogonalUpGivesTheSameCameraAsItsOrthogonalPart) {
  // Only V's component perpendicular to F matters: V and V + k F give the same camera.
  Vec3d e(3, 4, 5), c(0, 0, 0), v(0, 1, 0);
  Vec3d f = normalize(e - c);
  Mat4d a = look_at(e, c, v), b = look_at(e, c, v + f * 0.7), d = look_at(e, c, v * 5.0);
  EXPECT_LE(rel_error(a, b), 1e-15);
  EXPECT_LE(rel_error(a, d), 1e-15);
}

TEST(Camera, DegenerateInputThrowsNamingArgument) {
  EXPECT_TRUE(throws_error([] { (void)look_at(Vec3(0, 0, 5), Vec3(0, 0, 0), Vec3(0, 0, 1)); },
                           "look_at", "up"));  // V parallel to F
  EXPECT_TRUE(throws_error([] { (void)look_at(Vec3(0, 0, 5), Vec3(0, 0, 0), Vec3(0, 0, -3)); },
                           "look_at", "up"));  // antiparallel
  EXPECT_TRUE(throws_error([] { (void)look_at(Vec3(1, 2, 3), Vec3(0, 0, 0), Vec3(0, 0, 0)); },
                           "look_at", "up"));  // zero V
  EXPECT_TRUE(throws_error([] { (void)look_at(Vec3(1, 2, 3), Vec3(1, 2, 3), Vec3(0, 1, 0)); },
                           "look_at", "center"));  // E == C
  EXPECT_TRUE(throws_error([] { (void)look_at(Vec3(NAN, 2, 3), Vec3(0, 0, 0), Vec3(0, 1, 0)); },
                           "look_at", "eye"));
  EXPECT_TRUE(
      throws_error([] { (void)look_at(Vec3(1, 2, 3), Vec3(0, INFINITY, 0), Vec3(0, 1, 0)); },
                   "look_at", "center"));
  EXPECT_TRUE(throws_error([] { (void)look_at(Vec3(1, 2, 3), Vec3(0, 0, 0), Vec3(0, NAN, 0)); },
                           "look_at", "up"));
  // Nearly parallel but still resolvable (1e-3 rad away) is accepted.
  EXPECT_NO_THROW((void)look_at(Vec3d(0, 0, 5), Vec3d(0, 0, 0), Vec3d(1e-3, 0, 1)));
}

}  // namespace
}  // namespace vc::math
