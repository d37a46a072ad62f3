// Vec and Mat basics: layout, constexpr arithmetic, operators, against definitions and GLM.

#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "vc/core/error.hpp"
#include "vc/math/mat.hpp"
#include "vc/math/vec.hpp"

namespace vc::math {
namespace {

// Compile-time proofs that the arithmetic is constexpr.
static_assert(Vec3(1, 2, 3) + Vec3(4, 5, 6) == Vec3(5, 7, 9));
static_assert(dot(Vec3(1, 2, 3), Vec3(4, 5, 6)) == 32.0f);
static_assert(cross(Vec3(1, 0, 0), Vec3(0, 1, 0)) == Vec3(0, 0, 1));
static_assert(length(Vec3d(3, 4, 12)) == 13.0);
static_assert(normalize(Vec2d(0, 0)) == Vec2d(0, 0));
static_assert(Vec4(Vec3(1, 2, 3), 4).xyz() == Vec3(1, 2, 3));
static_assert(Vec2i(1, 2) * 3 == Vec2i(3, 6));
static_assert(Mat4::identity() * Vec4(1, 2, 3, 1) == Vec4(1, 2, 3, 1));
static_assert(determinant(Mat3d::from_rows(Vec3d(2, 0, 0), Vec3d(0, 3, 0), Vec3d(0, 0, 4))) ==
              24.0);
static_assert(inverse(Mat2d::from_rows(Vec2d(2, 0), Vec2d(0, 4))) ==
              Mat2d::from_rows(Vec2d(0.5, 0), Vec2d(0, 0.25)));

TEST(Mat, ColumnMajorLayoutMatchesOpenGLOrder) {
  Mat4 m =
      Mat4::from_rows(Vec4(0, 4, 8, 12), Vec4(1, 5, 9, 13), Vec4(2, 6, 10, 14), Vec4(3, 7, 11, 15));
  for (int i = 0; i < 16; ++i) EXPECT_EQ(m.data()[i], float(i));
  EXPECT_EQ(m(1, 2), 9.0f);
  EXPECT_EQ(m[2], Vec4(8, 9, 10, 11));
}

TEST(Mat, InverseOfZeroScaleThrows) {
  Mat3 s(1.0f);
  s(2, 2) = 0;
  EXPECT_THROW(inverse(s), vc::Error);
}

}  // namespace
}  // namespace vc::math
