// Vector geometry: angles, projections onto a vector and a plane, distances to lines and
// planes, against their definitions and GLM's angle().

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/vector_angle.hpp>

#include "math_test_util.hpp"
#include "vc/math/geometry.hpp"

namespace vc::math {
namespace {

using test::rel_error;
using test::Rng;
using test::throws_error;
using test::to_glm;

constexpr double kPi = std::numbers::pi;

static_assert(project_onto(Vec3d(3, 4, 5), Vec3d(0, 0, 2)) == Vec3d(0, 0, 5));
static_assert(project_onto_plane(Vec3d(3, 4, 5), Vec3d(0, 0, 2)) == Vec3d(3, 4, 0));
static_assert(distance_to_plane(Vec3d(1, 2, 7), Vec3d(0, 0, 3), Vec3d(0, 0, -9)) == 4.0);
static_assert(distance_to_line(Vec3d(3, 4, 9), Vec3d(0, 0, 1), Vec3d(0, 0, 5)) == 5.0);

TEST(Geometry, AngleBetweenMatchesGlmAndIsAccurateAtTheEnds) {
  Rng rng(71);
  for (int i = 0; i < 300; ++i) {
    Vec3 a = rng.unit3(), b = rng.unit3();
    EXPECT_NEAR(angle_between(a, b), glm::angle(to_glm(a), to_glm(b)), 1e-5f);
    Vec3d ad = rng.vec3<double>(-5, 5), bd = rng.vec3<double>(-5, 5);
    double expect = std::acos(dot(ad, bd) / (length(ad) * length(bd)));
    EXPECT_NEAR(angle_between(ad, bd), expect, 1e-12);
    EXPECT_NEAR(angle_between(ad, bd * 3.0), angle_between(ad, bd), 1e-14);  // scale-free
  }
  // 1e-8 rad apart: acos(dot) in double cannot see it (cos 1e-8 rounds to 1), atan2 can.
  Vec3d a(1, 0, 0), b(std::cos(1e-8), std::sin(1e-8), 0);
  EXPECT_NEAR(angle_between(a, b), 1e-8, 1e-20);
  EXPECT_NEAR(angle_between(a, -a), kPi, 1e-15);
  EXPECT_EQ(angle_between(Vec3d(), a), 0.0);  // documented: no direction, angle 0
  EXPECT_NEAR(signed_angle(Vec2d(1, 0), Vec2d(0, 1)), kPi / 2, 1e-15);
  EXPECT_NEAR(signed_angle(Vec2d(1, 0), Vec2d(0, -1)), -kPi / 2, 1e-15);
  EXPECT_NEAR(angle_between(Vec2d(1, 0), Vec2d(0, -1)), kPi / 2, 1e-15);
}

TEST(Geometry, ProjectionsSplitAVectorIntoOrthogonalParts) {
  Rng rng(72);
  for (int i = 0; i < 300; ++i) {
    Vec3d v = rng.vec3<double>(-5, 5), n = rng.vec3<double>(-5, 5);
    if (length(n) < 1e-2) continue;
    Vec3d along = project_onto(v, n), across = project_onto_plane(v, n);
    EXPECT_LE(rel_error(along + across, v), 1e-14);
    EXPECT_NEAR(dot(across, n), 0.0, 1e-13 * length(v) * length(n));
    EXPECT_NEAR(length(cross(along, n)), 0.0, 1e-13 * length(v) * length(n));
    // |along| = |v| |cos angle|.
    EXPECT_NEAR(length(along), length(v) * std::abs(std::cos(angle_between(v, n))), 1e-12);
  }
  EXPECT_TRUE(
      throws_error([] { (void)project_onto(Vec3(1, 2, 3), Vec3()); }, "project_onto", "onto"));
  EXPECT_TRUE(throws_error([] { (void)project_onto_plane(Vec3(1, 2, 3), Vec3()); },
                           "project_onto_plane", "normal"));
}

TEST(Geometry, DistancesToLinesAndPlanes) {
  Rng rng(73);
  for (int i = 0; i < 300; ++i) {
    Vec3d p = rng.vec3<double>(-5, 5), q = rng.vec3<double>(-5, 5);
    Vec3d d = rng.vec3<double>(-2, 2);
    if (length(d) < 1e-2) continue;
    // The distance to a line is the distance to its closest point, whose offset is ⟂ d.
    Vec3d c = closest_point_on_line(p, q, d);
    EXPECT_NEAR(distance_to_line(p, q, d), distance(p, c), 1e-12);
    EXPECT_NEAR(dot(p - c, d), 0.0, 1e-12);
    // Moving along the line, or scaling its direction, changes nothing.
    EXPECT_NEAR(distance_to_line(p, q + d * 3.0, d * -0.5), distance_to_line(p, q, d), 1e-12);
    // Planes: p minus its signed distance along the unit normal lies on the plane.
    double sd = signed_distance_to_plane(p, q, d);
    Vec3d foot = p - normalize(d) * sd;
    EXPECT_NEAR(signed_distance_to_plane(foot, q, d), 0.0, 1e-12);
    EXPECT_NEAR(distance_to_plane(p, q, d), std::abs(sd), 1e-15);
    EXPECT_NEAR(signed_distance_to_plane(p, q, -d), -sd, 1e-15);
    // 2D line distance = 3D distance of the embedded points.
    Vec2d p2 = p.xy(), q2 = q.xy(), d2 = d.xy();
    if (length(d2) > 1e-2) {
      EXPECT_NEAR(distance_to_line(p2, q2, d2),
                  distance_to_line(Vec3d(p2, 0), Vec3d(q2, 0), Vec3d(d2, 0)), 1e-12);
    }
  }
  EXPECT_TRUE(throws_error([] { (void)distance_to_line(Vec3(), Vec3(), Vec3()); },
                           "distance_to_line", "direction"));
  EXPECT_TRUE(throws_error([] { (void)distance_to_plane(Vec3(), Vec3(), Vec3()); },
                           "distance_to_plane", "normal"));
}

TEST(Geometry, TriangleNormalIsCounterClockwise) {
  EXPECT_EQ(triangle_normal(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)), Vec3(0, 0, 1));
  EXPECT_EQ(triangle_normal(Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(1, 0, 0)), Vec3(0, 0, -1));
  EXPECT_EQ(triangle_normal(Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(2, 2, 2)), Vec3());  // degenerate
}

}  // namespace
}  // namespace vc::math
