// Vec and Mat: layout, constexpr arithmetic, GLSL functions against their definitions and
// GLM, determinant and inverse against GLM and the property inverse(M) * M = I.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "math_test_util.hpp"
#include "vc/core/error.hpp"
#include "vc/math/mat.hpp"
#include "vc/math/vec.hpp"

namespace vc::math {
namespace {

using test::from_glm;
using test::rel_error;
using test::Rng;
using test::throws_error;
using test::to_glm;

// Compile-time proofs that the arithmetic is constexpr.
static_assert(Vec3(1, 2, 3) + Vec3(4, 5, 6) == Vec3(5, 7, 9));
static_assert(Vec3(1, 2, 3) * 2.0f - Vec3(1, 1, 1) / 1.0f == Vec3(1, 3, 5));
static_assert(-Vec2(1, -2) == Vec2(-1, 2));
static_assert(dot(Vec3(1, 2, 3), Vec3(4, 5, 6)) == 32.0f);
static_assert(cross(Vec3(1, 0, 0), Vec3(0, 1, 0)) == Vec3(0, 0, 1));
static_assert(length(Vec3d(3, 4, 12)) == 13.0);
static_assert(length(Vec2(3, 4)) == 5.0f);
static_assert(normalize(Vec2d(0, 0)) == Vec2d(0, 0));
static_assert(normalize(Vec3d(0, 0, 5)) == Vec3d(0, 0, 1));
static_assert(reflect(Vec2(1, -1), Vec2(0, 1)) == Vec2(1, 1));
static_assert(clamp(Vec3(-2, 0.5f, 3), 0.0f, 1.0f) == Vec3(0, 0.5f, 1));
static_assert(mix(Vec2(0, 10), Vec2(10, 20), 0.5f) == Vec2(5, 15));
static_assert(Vec4(Vec3(1, 2, 3), 4).xyz() == Vec3(1, 2, 3));
static_assert(Vec2i(1, 2) * 3 == Vec2i(3, 6));
static_assert(Mat4::identity() * Vec4(1, 2, 3, 1) == Vec4(1, 2, 3, 1));
static_assert(determinant(Mat3d::from_rows(Vec3d(2, 0, 0), Vec3d(0, 3, 0), Vec3d(0, 0, 4))) ==
              24.0);
static_assert(inverse(Mat2d::from_rows(Vec2d(2, 0), Vec2d(0, 4))) ==
              Mat2d::from_rows(Vec2d(0.5, 0), Vec2d(0, 0.25)));
static_assert(transpose(Mat2::from_rows(Vec2(1, 2), Vec2(3, 4))) ==
              Mat2::from_rows(Vec2(1, 3), Vec2(2, 4)));
static_assert(sizeof(Vec2i) == 2 * sizeof(int) && sizeof(Mat2) == 4 * sizeof(float));

TEST(Vec, FieldsAndIndexAgree) {
  Vec4 v(1, 2, 3, 4);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(v[i], float(i + 1));
  v[2] = 9;
  EXPECT_EQ(v.z, 9.0f);
  EXPECT_EQ(&v.y, &v.x + 1);  // packed: an array of Vec4 is an array of floats
  EXPECT_EQ(Vec3(Vec3d(1.5, 2.5, 3.5)), Vec3(1.5f, 2.5f, 3.5f));
}

TEST(Vec, NormalizeZeroVectorIsZeroByDocumentedChoice) {
  EXPECT_EQ(normalize(Vec3(0, 0, 0)), Vec3(0, 0, 0));
  Vec3 n = normalize(Vec3(3, 0, 4));
  EXPECT_FLOAT_EQ(n.x, 0.6f);
  EXPECT_FLOAT_EQ(n.z, 0.8f);
  EXPECT_TRUE(std::isnan(normalize(Vec3(NAN, 1, 1)).x));  // NaN propagates, never hidden
}

TEST(Vec, CrossIsOrthogonalToBothOperandsAndRightHanded) {
  Rng rng(11);
  for (int i = 0; i < 300; ++i) {
    Vec3d a = rng.vec3<double>(), b = rng.vec3<double>();
    Vec3d c = cross(a, b);
    // |a·(a×b)| is exactly 0 in real arithmetic; rounding leaves O(ε |a|² |b|).
    double scale = length(a) * length(a) * length(b);
    EXPECT_LE(std::abs(dot(c, a)), 1e-14 * scale);
    EXPECT_LE(std::abs(dot(c, b)), 1e-14 * scale);
    // |a × b|² = |a|²|b|² - (a·b)² (Lagrange's identity)
    double lhs = length_squared(c);
    double rhs = length_squared(a) * length_squared(b) - dot(a, b) * dot(a, b);
    EXPECT_NEAR(lhs, rhs, 1e-13 * length_squared(a) * length_squared(b));
    // (a, b, a×b) is right-handed: det[a b c] = |c|² ≥ 0.
    EXPECT_GE(determinant(Mat3d(a, b, c)), -1e-14 * scale * scale);
  }
  EXPECT_EQ(cross(Vec3(0, 1, 0), Vec3(0, 0, 1)), Vec3(1, 0, 0));
  EXPECT_EQ(cross(Vec3(0, 0, 1), Vec3(1, 0, 0)), Vec3(0, 1, 0));
}

TEST(Vec, MatchesGlmGeometricFunctions) {
  Rng rng(12);
  for (int i = 0; i < 300; ++i) {
    Vec3 a = rng.vec3(-10, 10), b = rng.vec3(-10, 10);
    Vec3 n = rng.unit3();
    Vec3 d = rng.unit3();
    float eta = float(rng.uniform(0.5, 2.0));
    EXPECT_EQ(cross(a, b), from_glm(glm::cross(to_glm(a), to_glm(b))));
    EXPECT_FLOAT_EQ(length(a), glm::length(to_glm(a)));
    EXPECT_FLOAT_EQ(distance(a, b), glm::distance(to_glm(a), to_glm(b)));
    EXPECT_LE(rel_error(normalize(a), from_glm(glm::normalize(to_glm(a)))), 1e-6);
    EXPECT_LE(rel_error(reflect(d, n), from_glm(glm::reflect(to_glm(d), to_glm(n)))), 1e-6);
    Vec3 r = refract(d, n, eta);
    Vec3 g = from_glm(glm::refract(to_glm(d), to_glm(n), eta));
    if (g == Vec3(0, 0, 0)) {
      EXPECT_EQ(r, g);  // total internal reflection in both
    } else {
      EXPECT_LE(rel_error(r, g), 1e-5);
    }
    EXPECT_EQ(min(a, b), from_glm(glm::min(to_glm(a), to_glm(b))));
    EXPECT_EQ(max(a, b), from_glm(glm::max(to_glm(a), to_glm(b))));
    EXPECT_EQ(abs(a), from_glm(glm::abs(to_glm(a))));
    EXPECT_EQ(floor(a), from_glm(glm::floor(to_glm(a))));
  }
}

TEST(Vec, RefractObeysSnellsLaw) {
  // Air to glass (eta = 1/1.5) at 40°: sin θt = sin θi / 1.5, and the ray stays in the plane.
  double ti = 40.0 * std::numbers::pi / 180.0;
  Vec3d i(std::sin(ti), -std::cos(ti), 0);
  Vec3d t = refract(i, Vec3d(0, 1, 0), 1.0 / 1.5);
  EXPECT_NEAR(length(t), 1.0, 1e-15);
  EXPECT_NEAR(t.x, std::sin(ti) / 1.5, 1e-15);
  EXPECT_LT(t.y, 0.0);
  EXPECT_EQ(t.z, 0.0);
  // Glass to air beyond the critical angle asin(1/1.5) ≈ 41.8°: total internal reflection.
  double tc = 45.0 * std::numbers::pi / 180.0;
  EXPECT_EQ(refract(Vec3d(std::sin(tc), -std::cos(tc), 0), Vec3d(0, 1, 0), 1.5), Vec3d());
}

TEST(Mat, ColumnMajorLayoutMatchesOpenGLOrder) {
  Mat4 m =
      Mat4::from_rows(Vec4(0, 4, 8, 12), Vec4(1, 5, 9, 13), Vec4(2, 6, 10, 14), Vec4(3, 7, 11, 15));
  for (int i = 0; i < 16; ++i) EXPECT_EQ(m.data()[i], float(i));
  EXPECT_EQ(m(1, 2), 9.0f);
  EXPECT_EQ(m[2], Vec4(8, 9, 10, 11));
  EXPECT_EQ(m.row(1), Vec4(1, 5, 9, 13));
  // The same 16 floats mean the same matrix to GLM (glm::make_mat4 reads column-major).
  glm::mat4 g = glm::make_mat4(m.data());
  EXPECT_EQ(from_glm(g), m);
}

TEST(Mat, PrintsRowByRow) {
  std::ostringstream os;
  os << Mat2::from_rows(Vec2(1, 2), Vec2(3, 4)) << ' ' << Vec3i(1, -2, 3);
  EXPECT_EQ(os.str(), "[(1, 2); (3, 4)] (1, -2, 3)");
}

TEST(Mat, UpperLeftAndEmbedding) {
  Mat4 m = Mat4::from_rows(Vec4(1, 2, 3, 4), Vec4(5, 6, 7, 8), Vec4(9, 10, 11, 12),
                           Vec4(13, 14, 15, 16));
  Mat3 a(m);
  EXPECT_EQ(a.row(0), Vec3(1, 2, 3));
  EXPECT_EQ(a.row(2), Vec3(9, 10, 11));
  Mat4 b(a);
  EXPECT_EQ(b.row(0), Vec4(1, 2, 3, 0));
  EXPECT_EQ(b.row(3), Vec4(0, 0, 0, 1));
}

TEST(Mat, ProductsMatchGlm) {
  Rng rng(13);
  for (int i = 0; i < 300; ++i) {
    Mat4 a = rng.mat<4>(), b = rng.mat<4>();
    Vec4 v = rng.vec4();
    // GLM's mat4 * mat4 sums column 0 first, as we do, and FMA contraction is off
    // (-ffp-contract=off is global): the products agree bit for bit.
    EXPECT_EQ(a * b, from_glm(to_glm(a) * to_glm(b)));
    // GLM's mat4 * vec4 sums pairwise, (c0 v0 + c1 v1) + (c2 v2 + c3 v3), we sum in column
    // order: the results differ by rounding only (a few ulps of the largest term).
    EXPECT_LE(rel_error(a * v, from_glm(to_glm(a) * to_glm(v))), 1e-6);
    EXPECT_LE(rel_error(v * a, from_glm(to_glm(v) * to_glm(a))), 1e-6);
    EXPECT_EQ(transpose(a), from_glm(glm::transpose(to_glm(a))));
    // Associativity with a vector: (A B) v = A (B v) up to rounding.
    EXPECT_LE(rel_error((a * b) * v, a * (b * v)), 1e-5);
  }
}

TEST(Mat, DeterminantMatchesGlmAndDefinition) {
  Rng rng(14);
  for (int i = 0; i < 300; ++i) {
    Mat4d a = rng.mat<4, double>();
    Mat3d b = rng.mat<3, double>();
    Mat2d c = rng.mat<2, double>();
    EXPECT_NEAR(determinant(a), glm::determinant(to_glm(a)), 1e-13);
    EXPECT_NEAR(determinant(b), glm::determinant(to_glm(b)), 1e-14);
    EXPECT_NEAR(determinant(c), glm::determinant(to_glm(c)), 1e-15);
    // det(AB) = det A det B; det Aᵀ = det A.
    Mat4d a2 = rng.mat<4, double>();
    EXPECT_NEAR(determinant(a * a2), determinant(a) * determinant(a2), 1e-12);
    EXPECT_NEAR(determinant(transpose(a)), determinant(a), 1e-14);
  }
  // The 3×3 rule of Sarrus on a fixed example: 1(5·9-6·8) - 2(4·9-6·7) + 3(4·8-5·7) = 0.
  EXPECT_EQ(determinant(Mat3d::from_rows(Vec3d(1, 2, 3), Vec3d(4, 5, 6), Vec3d(7, 8, 9))), 0.0);
}

// A random matrix with condition number at most 4·4 = 16: rotation-like orthogonal factor
// times a diagonal in [0.25, 4] (so inverse errors measure the algorithm, not conditioning:
// any inverse has relative error up to cond(M) ε).
template <class T>
Mat<4, T> well_conditioned(Rng& rng) {
  Mat<4, T> q = Mat<4, T>::identity();
  for (int k = 0; k < 3; ++k) {  // product of Householder reflections is orthogonal
    Vec<4, T> v = rng.vec4<T>();
    T vv = dot(v, v);
    Mat<4, T> h = Mat<4, T>::identity();
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) h(r, c) -= T(2) * v[r] * v[c] / vv;
    q = q * h;
  }
  Mat<4, T> d;
  for (int i = 0; i < 4; ++i) d(i, i) = T(std::exp2(rng.uniform(-2, 2)));
  return q * d;
}

TEST(Mat, InverseTimesMatrixIsIdentity) {
  Rng rng(15);
  for (int i = 0; i < 300; ++i) {
    Mat4 m = well_conditioned<float>(rng);
    // ||M⁻¹M - I||_F ≤ cond · ε · small constant: 16 · 1.2e-7 · 4 ≈ 8e-6.
    EXPECT_LE(rel_error(inverse(m) * m, Mat4::identity()), 1e-5);
    EXPECT_LE(rel_error(m * inverse(m), Mat4::identity()), 1e-5);
    Mat4d md = rng.mat<4, double>(-10, 10);
    if (std::abs(determinant(md)) > 1e-3) {
      EXPECT_LE(rel_error(inverse(md) * md, Mat4d::identity()), 1e-10);
    }
    Mat3d m3 = rng.mat<3, double>();
    if (std::abs(determinant(m3)) > 1e-3) {
      EXPECT_LE(rel_error(inverse(m3) * m3, Mat3d::identity()), 1e-10);
    }
  }
}

TEST(Mat, InverseMatchesGlm) {
  Rng rng(16);
  for (int i = 0; i < 300; ++i) {
    Mat4 m = well_conditioned<float>(rng);
    EXPECT_LE(rel_error(inverse(m), from_glm(glm::inverse(to_glm(m)))), 1e-5);
    Mat3 m3(m);
    if (std::abs(determinant(m3)) > 0.05f) {
      EXPECT_LE(rel_error(inverse(m3), from_glm(glm::inverse(to_glm(m3)))), 1e-5);
    }
  }
}

TEST(Mat, SingularInverseThrowsNamingFunctionAndArgument) {
  Mat4 s = Mat4::identity();
  s(1, 1) = 0;  // scale with a zero y factor: flattens onto y = 0, no inverse
  EXPECT_TRUE(throws_error([&] { (void)inverse(s); }, "inverse", "m"));
  Mat3d dep = Mat3d::from_rows(Vec3d(1, 2, 3), Vec3d(4, 5, 6), Vec3d(7, 8, 9));  // rank 2
  EXPECT_TRUE(throws_error([&] { (void)inverse(dep); }, "inverse", "m"));
  Mat2 nan_m = Mat2::identity();
  nan_m(0, 1) = NAN;
  EXPECT_TRUE(throws_error([&] { (void)inverse(nan_m); }, "inverse", "m"));
  Mat2 inf_m = Mat2::identity();
  inf_m(0, 0) = std::numeric_limits<float>::infinity();
  EXPECT_TRUE(throws_error([&] { (void)inverse(inf_m); }, "inverse", "m"));
  // Tiny but regular: singularity is judged relative to scale, so 1e-20 I is invertible.
  EXPECT_LE(rel_error(inverse(Mat3d(1e-20)), Mat3d(1e20)), 1e-15);
}

}  // namespace
}  // namespace vc::math
