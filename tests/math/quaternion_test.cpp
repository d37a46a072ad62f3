// Quaternions: axis–angle and matrices against rotate() and GLM, the Hamilton product as
// composition of rotations, slerp against glm::slerp and its defining properties.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/gtc/quaternion.hpp>

#include "math_test_util.hpp"
#include "vc/math/quaternion.hpp"
#include "vc/math/transform.hpp"

namespace vc::math::quaternion_test {
namespace {

using test::from_glm;
using test::rel_error;
using test::Rng;
using test::throws_error;
using test::to_glm;

constexpr double kPi = std::numbers::pi;

// i² = j² = k² = ijk = -1 at compile time.
constexpr Quatd kI(0, 1, 0, 0), kJ(0, 0, 1, 0), kK(0, 0, 0, 1);
static_assert(kI * kI == Quatd(-1, 0, 0, 0) && kJ * kJ == Quatd(-1, 0, 0, 0));
static_assert(kI * kJ * kK == Quatd(-1, 0, 0, 0));
static_assert(kI * kJ == kK && kJ * kI == -kK);  // not commutative
static_assert(conjugate(Quatd(1, 2, 3, 4)) == Quatd(1, -2, -3, -4));
static_assert(rotate(Quatd(), Vec3d(1, 2, 3)) == Vec3d(1, 2, 3));

// q and -q are the same rotation: compare up to sign.
double rel_error_up_to_sign(const Quatd& a, const Quatd& b) {
  return std::min(rel_error(a, b), rel_error(-a, b));
}

TEST(Quaternion, AxisAngleMatchesRotateAndGlm) {
  Rng rng(51);
  for (int i = 0; i < 300; ++i) {
    double angle = rng.uniform(-2 * kPi, 2 * kPi);
    Vec3d axis = rng.vec3<double>(-3, 3);
    if (length(axis) < 1e-2) continue;
    Quatd q = Quatd::from_axis_angle(angle, axis);
    EXPECT_NEAR(length(q), 1.0, 1e-15);
    EXPECT_LE(rel_error(to_mat4(q), rotate(angle, axis)), 1e-14);
    Vec3d v = rng.vec3<double>(-5, 5);
    EXPECT_LE(rel_error(rotate(q, v), transform_vector(rotate(angle, axis), v)), 1e-14);
    // GLM in float, 1e-5 normwise.
    Vec3 af(axis);
    Quatf qf = Quatf::from_axis_angle(float(angle), af);
    glm::quat g = glm::angleAxis(float(angle), glm::normalize(to_glm(af)));
    EXPECT_LE(rel_error(qf, from_glm(g)), 1e-5);
    EXPECT_LE(rel_error(to_mat3(qf), from_glm(glm::mat3_cast(g))), 1e-5);
    EXPECT_LE(rel_error(rotate(qf, Vec3(v)), from_glm(g * to_glm(Vec3(v)))), 1e-5);
    // Back to axis–angle: same rotation (angle in [0, 2π), axis possibly flipped with it).
    AxisAngle<double> aa = to_axis_angle(q);
    EXPECT_LE(rel_error(rotate(aa.angle, aa.axis), rotate(angle, axis)), 1e-13);
  }
}

TEST(Quaternion, MatrixRoundTripCoversAllShepperdBranches) {
  Rng rng(52);
  for (int i = 0; i < 400; ++i) {
    Quatd q = rng.unit_quat<double>();
    Quatd back = from_mat3(to_mat3(q));
    EXPECT_LE(rel_error_up_to_sign(back, q), 1e-14);
    EXPECT_GE(back.w, 0.0);
    Quatf qf = Quatf(q);
    glm::quat g = glm::quat_cast(to_glm(to_mat3(qf)));
    EXPECT_LE(rel_error_up_to_sign(Quatd(from_mat3(to_mat3(qf))), Quatd(from_glm(g))), 1e-5);
  }
  // Half turns put the largest term in each branch: trace = -1, one diagonal = +1.
  for (Vec3d axis : {Vec3d(1, 0, 0), Vec3d(0, 1, 0), Vec3d(0, 0, 1), Vec3d(1, 1, 0)}) {
    Quatd q = Quatd::from_axis_angle(kPi, axis);
    EXPECT_LE(rel_error_up_to_sign(from_mat4(rotate(kPi, axis)), q), 1e-15);
  }
}

TEST(Quaternion, ProductComposesRotationsLikeMatrices) {
  Rng rng(53);
  for (int i = 0; i < 300; ++i) {
    Quatd a = rng.unit_quat<double>(), b = rng.unit_quat<double>();
    // a * b: b first, then a, as M_a * M_b.
    EXPECT_LE(rel_error(to_mat3(a * b), to_mat3(a) * to_mat3(b)), 1e-14);
    EXPECT_LE(rel_error(Quatd(a * b), Quatd(from_glm(to_glm(a) * to_glm(b)))), 1e-15);
    EXPECT_LE(rel_error(a * conjugate(a), Quatd()), 1e-15);
    EXPECT_LE(rel_error(inverse(a * 2.0), conjugate(a) * 0.5), 1e-15);
    EXPECT_NEAR(length(a * b), 1.0, 1e-15);
    Vec3d v = rng.vec3<double>();
    EXPECT_NEAR(length(rotate(a, v)), length(v), 1e-14);
  }
}

TEST(Quaternion, SlerpMatchesGlm) {
  // Oracle: glm::slerp (shortest arc, linear fallback for nearly equal inputs), in float,
  // 1e-5 normwise relative.
  Rng rng(54);
  for (int i = 0; i < 400; ++i) {
    Quatf a = rng.unit_quat(), b = rng.unit_quat();
    if (i % 10 == 0) b = normalize(a + Quatf(1e-4f, 0, 0, 0) * 1.0f);  // nearly equal
    float t = float(rng.uniform(-0.2, 1.2));
    EXPECT_LE(rel_error(slerp(a, b, t), from_glm(glm::slerp(to_glm(a), to_glm(b), t))), 1e-5) << i;
  }
}

TEST(Quaternion, SlerpHasConstantAngularSpeedAlongTheShortArc) {
  Rng rng(55);
  for (int i = 0; i < 300; ++i) {
    Quatd a = rng.unit_quat<double>(), b = rng.unit_quat<double>();
    double t = rng.uniform(0, 1);
    Quatd s = slerp(a, b, t);
    EXPECT_NEAR(length(s), 1.0, 1e-14);
    EXPECT_LE(rel_error(slerp(a, b, 0.0), a), 1e-15);
    EXPECT_LE(rel_error_up_to_sign(slerp(a, b, 1.0), b), 1e-14);
    // The angle from a grows linearly with t: angle(a, s) = t · angle(a, b), both on the
    // shorter arc (angles between rotations are 2 acos |a·b|).
    auto angle = [](const Quatd& p, const Quatd& q) {
      return 2 * std::acos(std::min(1.0, std::abs(dot(p, q))));
    };
    EXPECT_NEAR(angle(a, s), t * angle(a, b), 1e-7);
    EXPECT_NEAR(angle(s, b), (1 - t) * angle(a, b), 1e-7);
  }
}

TEST(Quaternion, ZeroQuaternionAndZeroAxisThrow) {
  EXPECT_TRUE(throws_error([] { (void)normalize(Quatf(0, 0, 0, 0)); }, "normalize", "q"));
  EXPECT_TRUE(throws_error([] { (void)inverse(Quatd(0, 0, 0, 0)); }, "inverse", "q"));
  EXPECT_TRUE(throws_error([] { (void)normalize(Quatf(NAN, 0, 0, 1)); }, "normalize", "q"));
  EXPECT_TRUE(throws_error([] { (void)Quatf::from_axis_angle(1.0f, Vec3(0, 0, 0)); },
                           "Quat::from_axis_angle", "axis"));
}

}  // namespace
}  // namespace vc::math::quaternion_test
