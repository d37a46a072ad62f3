// Transforms: against their definitions (fixed points, formulas of the course), properties on
// seeded random inputs, and GLM's rotate/translate/scale/inverseTranspose.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "math_test_util.hpp"
#include "vc/math/geometry.hpp"
#include "vc/math/transform.hpp"

namespace vc::math::transform_test {
namespace {

using test::from_glm;
using test::rel_error;
using test::Rng;
using test::throws_error;
using test::to_glm;

constexpr double kPi = std::numbers::pi;

static_assert(translate(Vec3(1, 2, 3)) * Vec4(1, 1, 1, 1) == Vec4(2, 3, 4, 1));
static_assert(translate(Vec3(1, 2, 3)) * Vec4(1, 1, 1, 0) == Vec4(1, 1, 1, 0));
static_assert(scale(Vec3(2, 3, 4)) * Vec4(1, 1, 1, 1) == Vec4(2, 3, 4, 1));
static_assert(transform_point(scale_about(Vec3d(2, 2, 2), Vec3d(1, 1, 1)), Vec3d(1, 1, 1)) ==
              Vec3d(1, 1, 1));
static_assert(shear(1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f) * Vec4(0, 1, 0, 1) == Vec4(1, 1, 0, 1));
static_assert(transform_point(translate_2d(Vec2d(3, 4)), Vec2d(1, 1)) == Vec2d(4, 5));
static_assert(inverse_rigid(translate(Vec3d(1, 2, 3))) == translate(Vec3d(-1, -2, -3)));

TEST(Transform, TranslateScaleMatchGlm) {
  Rng rng(21);
  for (int i = 0; i < 200; ++i) {
    Vec3 t = rng.vec3(-10, 10), s = rng.vec3(-3, 3);
    EXPECT_EQ(translate(t), from_glm(glm::translate(glm::mat4(1), to_glm(t))));
    EXPECT_EQ(scale(s), from_glm(glm::scale(glm::mat4(1), to_glm(s))));
  }
}

TEST(Transform, RotateMatchesGlm) {
  // Oracle: glm::rotate(I, angle, axis) is glRotate's matrix. Relative error is normwise
  // (Frobenius, see math_test_util.hpp).
  Rng rng(22);
  for (int i = 0; i < 300; ++i) {
    float angle = float(rng.uniform(-2 * kPi, 2 * kPi));
    Vec3 axis = rng.vec3(-5, 5);
    if (length(axis) < 1e-2f) continue;
    EXPECT_LE(
        rel_error(rotate(angle, axis), from_glm(glm::rotate(glm::mat4(1), angle, to_glm(axis)))),
        1e-5);
    EXPECT_LE(
        rel_error(rotate_x(angle), from_glm(glm::rotate(glm::mat4(1), angle, glm::vec3(1, 0, 0)))),
        1e-6);
    EXPECT_LE(
        rel_error(rotate_y(angle), from_glm(glm::rotate(glm::mat4(1), angle, glm::vec3(0, 1, 0)))),
        1e-6);
    EXPECT_LE(
        rel_error(rotate_z(angle), from_glm(glm::rotate(glm::mat4(1), angle, glm::vec3(0, 0, 1)))),
        1e-6);
  }
}

TEST(Transform, AxisRotationsAreTheCourseFormulas) {
  // Course N88: about z, x' = x cos θ - y sin θ, y' = x sin θ + y cos θ, z' = z; the x and y
  // rotations are the same formula with the axes cycled (x→y→z→x).
  Rng rng(23);
  for (int i = 0; i < 300; ++i) {
    double th = rng.uniform(-kPi, kPi), c = std::cos(th), s = std::sin(th);
    Vec3d p = rng.vec3<double>(-5, 5);
    Vec3d rz = transform_point(rotate_z(th), p);
    EXPECT_NEAR(rz.x, p.x * c - p.y * s, 1e-14);
    EXPECT_NEAR(rz.y, p.x * s + p.y * c, 1e-14);
    EXPECT_EQ(rz.z, p.z);
    Vec3d rx = transform_point(rotate_x(th), p);
    EXPECT_NEAR(rx.y, p.y * c - p.z * s, 1e-14);
    EXPECT_NEAR(rx.z, p.y * s + p.z * c, 1e-14);
    EXPECT_EQ(rx.x, p.x);
    Vec3d ry = transform_point(rotate_y(th), p);
    EXPECT_NEAR(ry.z, p.z * c - p.x * s, 1e-14);
    EXPECT_NEAR(ry.x, p.z * s + p.x * c, 1e-14);
    EXPECT_EQ(ry.y, p.y);
  }
  // A quarter turn about z takes x to y (counter-clockwise, right-handed).
  Vec3d q = transform_point(rotate_z(kPi / 2), Vec3d(1, 0, 0));
  EXPECT_NEAR(q.x, 0, 1e-16);
  EXPECT_NEAR(q.y, 1, 1e-16);
}

TEST(Transform, TwoDimensionalRotationFormulas) {
  Rng rng(24);
  for (int i = 0; i < 300; ++i) {
    double th = rng.uniform(-kPi, kPi), c = std::cos(th), s = std::sin(th);
    Vec2d p = rng.vec2<double>(-100, 100);
    Vec2d r = transform_point(rotate_2d(th), p);
    EXPECT_NEAR(r.x, p.x * c - p.y * s, 1e-12);
    EXPECT_NEAR(r.y, p.x * s + p.y * c, 1e-12);
    // About a point: the point is fixed, and distances to it are kept.
    Vec2d centre = rng.vec2<double>(-100, 100);
    Mat3d m = rotate_about_2d(th, centre);
    Vec2d fixed = transform_point(m, centre);
    EXPECT_NEAR(fixed.x, centre.x, 1e-12);
    EXPECT_NEAR(fixed.y, centre.y, 1e-12);
    EXPECT_NEAR(distance(transform_point(m, p), centre), distance(p, centre), 1e-12);
    // Scale about a point keeps it, and scales offsets from it.
    Vec2d sc = rng.vec2<double>(-3, 3);
    Vec2d q = transform_point(scale_about_2d(sc, centre), p);
    EXPECT_NEAR(q.x - centre.x, sc.x * (p.x - centre.x), 1e-11);
    EXPECT_NEAR(q.y - centre.y, sc.y * (p.y - centre.y), 1e-11);
  }
  Vec2d sh = transform_point(shear_2d(2.0, 3.0), Vec2d(1, 1));
  EXPECT_EQ(sh, Vec2d(3, 4));  // x' = x + 2y, y' = y + 3x
}

TEST(Transform, RotationsPreserveLengthAndHandedness) {
  Rng rng(25);
  for (int i = 0; i < 300; ++i) {
    double angle = rng.uniform(-2 * kPi, 2 * kPi);
    Vec3d axis = rng.unit3<double>();
    Mat4d r = rotate(angle, axis);
    Vec3d v = rng.vec3<double>(-10, 10);
    EXPECT_NEAR(length(transform_vector(r, v)), length(v), 1e-13);
    EXPECT_NEAR(determinant(r), 1.0, 1e-14);  // +1: a rotation, never a reflection
    // Handedness: R (a × b) = (R a) × (R b) (a reflection would flip the sign).
    Vec3d a = rng.vec3<double>(), b = rng.vec3<double>();
    EXPECT_LE(length(transform_vector(r, cross(a, b)) -
                     cross(transform_vector(r, a), transform_vector(r, b))),
              1e-14);
    EXPECT_LE(rel_error(transpose(r) * r, Mat4d::identity()), 1e-15);
    // The axis is fixed.
    EXPECT_LE(rel_error(transform_vector(r, axis), axis), 1e-15);
    // Float too, at float precision.
    Mat4 rf = rotate(float(angle), Vec3(axis));
    EXPECT_NEAR(determinant(rf), 1.0f, 1e-6f);
  }
}

TEST(Transform, CompositionOrderMatters) {
  // "Translate, then rotate" is R * T; "rotate, then translate" is T * R. They differ: the
  // first swings the translated point around the origin.
  Mat4d t = translate(Vec3d(1, 0, 0));
  Mat4d r = rotate_z(kPi / 2);
  Vec3d a = transform_point(r * t, Vec3d(0, 0, 0));
  Vec3d b = transform_point(t * r, Vec3d(0, 0, 0));
  EXPECT_NEAR(a.x, 0, 1e-15);
  EXPECT_NEAR(a.y, 1, 1e-15);
  EXPECT_NEAR(b.x, 1, 1e-15);
  EXPECT_NEAR(b.y, 0, 1e-15);
  EXPECT_GT(rel_error(t * r, r * t), 0.1);
  // And the course's rule: M1, then M2, then M3 is M3 * M2 * M1.
  Mat4d s = scale(Vec3d(2, 2, 2));
  Vec3d p(1, 2, 3);
  Vec3d step = transform_point(s, transform_point(r, transform_point(t, p)));
  EXPECT_LE(rel_error(transform_point(s * r * t, p), step), 1e-15);
}

TEST(Transform, RotateAboutLineFixesTheLine) {
  Rng rng(26);
  for (int i = 0; i < 200; ++i) {
    Vec3d point = rng.vec3<double>(-5, 5), axis = rng.unit3<double>();
    double angle = rng.uniform(0.1, 3);
    Mat4d m = rotate_about(angle, point, axis);
    Vec3d on_line = point + axis * rng.uniform(-3, 3);
    EXPECT_LE(rel_error(transform_point(m, on_line), on_line), 1e-14);
    // Other points keep their distance to the line and turn by `angle` around it.
    Vec3d p = rng.vec3<double>(-5, 5);
    Vec3d q = transform_point(m, p);
    EXPECT_NEAR(distance_to_line(q, point, axis), distance_to_line(p, point, axis), 1e-12);
    Vec3d pp = p - closest_point_on_line(p, point, axis);
    Vec3d qq = q - closest_point_on_line(q, point, axis);
    if (length(pp) > 1e-3) {
      EXPECT_NEAR(angle_between(pp, qq), angle, 1e-10);
      EXPECT_GT(dot(cross(pp, qq), axis), 0.0);  // counter-clockwise about the axis
    }
  }
}

TEST(Transform, ReflectInPlane) {
  Rng rng(27);
  for (int i = 0; i < 200; ++i) {
    Vec3d point = rng.vec3<double>(-5, 5), n = rng.vec3<double>(-2, 2);
    if (length(n) < 1e-2) continue;
    Mat4d m = reflect_in_plane(point, n);
    EXPECT_NEAR(determinant(m), -1.0, 1e-13);
    EXPECT_LE(rel_error(m * m, Mat4d::identity()), 1e-14);  // an involution
    Vec3d p = rng.vec3<double>(-5, 5);
    Vec3d q = transform_point(m, p);
    // Mirror image: the same distance on the other side.
    EXPECT_NEAR(signed_distance_to_plane(q, point, n), -signed_distance_to_plane(p, point, n),
                1e-12);
    EXPECT_NEAR(distance_to_line(q, p, n), 0.0, 1e-12);  // moved along the normal only
  }
  EXPECT_TRUE(
      throws_error([] { (void)reflect_in_plane(Vec3(), Vec3()); }, "reflect_in_plane", "normal"));
}

TEST(Transform, FastInversesEqualGeneralInverse) {
  Rng rng(28);
  for (int i = 0; i < 300; ++i) {
    Mat4d rigid =
        translate(rng.vec3<double>(-10, 10)) * rotate(rng.uniform(-kPi, kPi), rng.unit3<double>());
    EXPECT_LE(rel_error(inverse_rigid(rigid), inverse(rigid)), 1e-14);
    EXPECT_LE(rel_error(inverse_rigid(rigid) * rigid, Mat4d::identity()), 1e-14);
    Mat4d affine = rigid * scale(rng.vec3<double>(0.2, 3)) *
                   shear(rng.uniform(-1, 1), 0.0, 0.0, rng.uniform(-1, 1), 0.0, 0.0);
    EXPECT_LE(rel_error(inverse_affine(affine), inverse(affine)), 1e-13);
    Mat4 af(affine);
    EXPECT_LE(rel_error(inverse_affine(af), from_glm(glm::inverse(to_glm(af)))), 1e-5);
  }
  Mat4 flat = scale(Vec3(1, 0, 1));
  EXPECT_TRUE(throws_error([&] { (void)inverse_affine(flat); }, "inverse_affine", "m"));
  Mat4 proj = Mat4::identity();
  proj(3, 2) = -1;  // a projective bottom row is not affine
  EXPECT_TRUE(throws_error([&] { (void)inverse_affine(proj); }, "inverse_affine", "m"));
  EXPECT_TRUE(throws_error([&] { (void)inverse_rigid(proj); }, "inverse_rigid", "m"));
}

TEST(Transform, NormalMatrixKeepsNormalsPerpendicular) {
  Rng rng(29);
  for (int i = 0; i < 200; ++i) {
    Mat4 mv = translate(rng.vec3(-5, 5)) * rotate(float(rng.uniform(-3, 3)), rng.unit3()) *
              scale(rng.vec3(0.3, 3));
    Mat3 nm = normal_matrix(mv);
    EXPECT_LE(rel_error(nm, from_glm(glm::inverseTranspose(glm::mat3(to_glm(mv))))), 1e-5);
    // A tangent t and normal n with t·n = 0 stay perpendicular: (M t)·(N n) = 0.
    Vec3 n = rng.unit3();
    Vec3 t = normalize(cross(n, rng.unit3()));
    Vec3 mt = transform_vector(mv, t);
    Vec3 nn = nm * n;
    EXPECT_NEAR(dot(mt, nn) / (length(mt) * length(nn)), 0.0f, 1e-5f);
  }
  EXPECT_TRUE(throws_error([] { (void)normal_matrix(scale(Vec3(1, 1, 0))); }, "normal_matrix",
                           "modelview"));
}

TEST(Transform, DecomposeAffineRecoversParts) {
  Rng rng(30);
  for (int i = 0; i < 300; ++i) {
    AffineParts<double> p;
    p.translation = rng.vec3<double>(-10, 10);
    p.rotation = Mat3d(rotate(rng.uniform(-kPi, kPi), rng.unit3<double>()));
    p.scale = rng.vec3<double>(0.2, 4);
    if (i % 2) p.scale.x = -p.scale.x;  // a reflection goes into the x scale
    p.shear = i % 3 ? Vec3d() : rng.vec3<double>(-1, 1);
    Mat4d m = compose_affine(p);
    AffineParts<double> d = decompose_affine(m);
    EXPECT_LE(rel_error(d.translation, p.translation), 1e-14);
    EXPECT_LE(rel_error(d.rotation, p.rotation), 1e-13);
    EXPECT_LE(rel_error(d.scale, p.scale), 1e-13);
    EXPECT_NEAR(length(d.shear - p.shear), 0.0, 1e-12);
    EXPECT_NEAR(determinant(d.rotation), 1.0, 1e-13);
    EXPECT_LE(rel_error(compose_affine(d), m), 1e-14);
  }
  EXPECT_TRUE(
      throws_error([] { (void)decompose_affine(scale(Vec3d(2, 0, 1))); }, "decompose_affine", "m"));
}

TEST(Transform, ZeroOrNanAxisThrows) {
  EXPECT_TRUE(throws_error([] { (void)rotate(1.0f, Vec3(0, 0, 0)); }, "rotate", "axis"));
  EXPECT_TRUE(throws_error([] { (void)rotate(1.0f, Vec3(NAN, 0, 1)); }, "rotate", "axis"));
}

}  // namespace
}  // namespace vc::math::transform_test
