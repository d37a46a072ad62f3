// Arcball (Shoemake 1992): the screen-to-sphere map and the drag quaternion against their
// definitions.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "math_test_util.hpp"
#include "vc/math/arcball.hpp"
#include "vc/math/geometry.hpp"

namespace vc::math {
namespace {

using test::rel_error;
using test::Rng;
using test::throws_error;

TEST(Arcball, ScreenToSphere) {
  Arcball ball(200, 100);  // radius 50 around (100, 50)
  EXPECT_EQ(ball.to_sphere(100, 50), Vec3(0, 0, 1));
  EXPECT_EQ(ball.to_sphere(150, 50), Vec3(1, 0, 0));
  EXPECT_EQ(ball.to_sphere(100, 0), Vec3(0, 1, 0));   // window y is down, sphere y is up
  EXPECT_EQ(ball.to_sphere(190, 50), Vec3(1, 0, 0));  // outside the circle: onto the rim
  Vec3 p = ball.to_sphere(120, 40);
  EXPECT_NEAR(length(p), 1.0f, 1e-6f);
  EXPECT_NEAR(p.x, 0.4f, 1e-6f);
  EXPECT_NEAR(p.y, 0.2f, 1e-6f);
}

TEST(Arcball, DragRotatesByTwiceTheArcAboutItsNormal) {
  Rng rng(61);
  for (int i = 0; i < 300; ++i) {
    Vec3 p0 = rng.unit3(), p1 = rng.unit3();
    Quatf q = Arcball::drag_rotation(p0, p1);
    EXPECT_NEAR(length(q), 1.0f, 1e-6f);
    AxisAngle<float> aa = to_axis_angle(q);
    EXPECT_NEAR(aa.angle, 2 * angle_between(p0, p1), 1e-4f);
    EXPECT_LE(rel_error(aa.axis, normalize(cross(p0, p1))), 1e-4);
    // p0 goes twice as far along the great circle: to its mirror image about p1,
    // 2 (p0 · p1) p1 - p0. (Unit vectors, so the absolute error is the relative one.)
    EXPECT_LE(length(rotate(q, p0) - (p1 * (2 * dot(p0, p1)) - p0)), 1e-5f);
  }
}

TEST(Arcball, HorizontalDragTurnsAboutTheYAxisAndAccumulates) {
  Arcball ball(100, 100);
  ball.begin(50, 50);
  ball.drag(50 + 50 * std::sin(0.25f), 50);  // a quarter-radian arc to the right
  EXPECT_TRUE(ball.dragging());
  AxisAngle<float> aa = to_axis_angle(ball.rotation());
  EXPECT_NEAR(aa.angle, 0.5f, 1e-5f);
  EXPECT_LE(rel_error(aa.axis, Vec3(0, 1, 0)), 1e-6);
  ball.end();
  EXPECT_FALSE(ball.dragging());
  // A second identical drag adds another half radian about y.
  ball.begin(50, 50);
  ball.drag(50 + 50 * std::sin(0.25f), 50);
  ball.end();
  aa = to_axis_angle(ball.rotation());
  EXPECT_NEAR(aa.angle, 1.0f, 1e-5f);
  // Dragging back along the same path undoes it exactly in exact arithmetic.
  ball.begin(50 + 50 * std::sin(0.25f), 50);
  ball.drag(50, 50);
  ball.end();
  aa = to_axis_angle(ball.rotation());
  EXPECT_NEAR(aa.angle, 0.5f, 1e-5f);
  ball.reset();
  EXPECT_EQ(ball.rotation(), Quatf());
  EXPECT_EQ(ball.matrix(), Mat4::identity());
}

TEST(Arcball, BadSizeOrPositionThrows) {
  EXPECT_TRUE(throws_error([] { Arcball b(0, 10); }, "Arcball", "width"));
  EXPECT_TRUE(throws_error([] { Arcball b(10, -1); }, "Arcball", "height"));
  Arcball b(10, 10);
  EXPECT_TRUE(throws_error([&] { b.begin(NAN, 1); }, "Arcball", "position"));
}

}  // namespace
}  // namespace vc::math
