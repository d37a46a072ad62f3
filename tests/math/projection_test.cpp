// Projections: ortho, frustum, perspective (and the infinite and [0, 1]-depth variants),
// project/unproject and pick_matrix against GLM; the viewport and window-to-viewport maps
// against their definitions; degenerate parameters against the errors they must raise.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "math_test_util.hpp"
#include "vc/math/camera.hpp"
#include "vc/math/projection.hpp"
#include "vc/math/transform.hpp"

namespace vc::math::projection_test {
namespace {

using test::from_glm;
using test::rel_error;
using test::Rng;
using test::throws_error;
using test::to_glm;

constexpr float kPi = std::numbers::pi_v<float>;

static_assert(ortho(-1.0, 1.0, -1.0, 1.0, 1.0, -1.0) == Mat4d::identity());
static_assert(viewport_matrix(Vec4d(0, 0, 2, 2)) * Vec4d(-1, -1, -1, 1) == Vec4d(0, 0, 0, 1));
static_assert(transform_point(window_to_viewport(Vec2d(0, 0), Vec2d(10, 10), Vec2d(100, 200),
                                                 Vec2d(300, 300)),
                              Vec2d(10, 10)) == Vec2d(300, 300));

// project and unproject are constexpr: the identity pipeline maps the origin to the
// viewport centre at mid depth, and back.
static_assert(project(Vec3d(0, 0, 0), Mat4d::identity(), Mat4d::identity(), Vec4d(0, 0, 2, 2)) ==
              Vec3d(1, 1, 0.5));
static_assert(unproject(Vec3d(1, 1, 0.5), Mat4d::identity(), Mat4d::identity(),
                        Vec4d(0, 0, 2, 2)) == Vec3d(0, 0, 0));
static_assert(pick_matrix(Vec2d(1, 1), Vec2d(2, 2), Vec4d(0, 0, 2, 2)) == Mat4d::identity());

TEST(Projection, OrthoAndFrustumMatchGlm) {
  // Oracle: glm::ortho / glm::frustum (RH, NO: = glOrtho / glFrustum). Normwise relative error.
  Rng rng(41);
  for (int i = 0; i < 300; ++i) {
    float l = float(rng.uniform(-10, -0.1)), r = float(rng.uniform(0.1, 10));
    float b = float(rng.uniform(-10, -0.1)), t = float(rng.uniform(0.1, 10));
    float n = float(rng.uniform(0.01, 5)), f = n + float(rng.uniform(0.5, 100));
    EXPECT_LE(rel_error(ortho(l, r, b, t, n, f), from_glm(glm::ortho(l, r, b, t, n, f))), 1e-5);
    EXPECT_LE(rel_error(ortho(l, r, b, t, -f, f), from_glm(glm::ortho(l, r, b, t, -f, f))), 1e-5);
    EXPECT_LE(rel_error(frustum(l, r, b, t, n, f), from_glm(glm::frustum(l, r, b, t, n, f))), 1e-5);
    EXPECT_LE(rel_error(ortho_2d(l, r, b, t), from_glm(glm::ortho(l, r, b, t))), 1e-5);
    EXPECT_LE(
        rel_error(ortho_zero_one(l, r, b, t, n, f), from_glm(glm::orthoRH_ZO(l, r, b, t, n, f))),
        1e-5);
  }
}

TEST(Projection, PerspectiveMatchesGlm) {
  Rng rng(42);
  for (int i = 0; i < 300; ++i) {
    float fovy = float(rng.uniform(0.05, 3.0)), aspect = float(rng.uniform(0.2, 5));
    float n = float(rng.uniform(0.01, 5)), f = n + float(rng.uniform(0.5, 1000));
    EXPECT_LE(
        rel_error(perspective(fovy, aspect, n, f), from_glm(glm::perspective(fovy, aspect, n, f))),
        1e-5);
    EXPECT_LE(rel_error(perspective_infinite(fovy, aspect, n),
                        from_glm(glm::infinitePerspective(fovy, aspect, n))),
              1e-5);
    EXPECT_LE(rel_error(perspective_zero_one(fovy, aspect, n, f),
                        from_glm(glm::perspectiveRH_ZO(fovy, aspect, n, f))),
              1e-5);
  }
}

TEST(Projection, PerspectiveMapsNearAndFarPlanesToTheClipCube) {
  Rng rng(43);
  for (int i = 0; i < 200; ++i) {
    double fovy = rng.uniform(0.1, 3), aspect = rng.uniform(0.5, 2);
    double n = rng.uniform(0.1, 2), f = n + rng.uniform(1, 100);
    Mat4d p = perspective(fovy, aspect, n, f);
    double top = n * std::tan(fovy / 2), right = top * aspect;
    // The near rectangle's corner goes to (1, 1, -1); a far corner to (1, 1, 1).
    Vec3d near_corner = transform_point(p, Vec3d(right, top, -n));
    EXPECT_LE(rel_error(near_corner, Vec3d(1, 1, -1)), 1e-13);
    Vec3d far_corner = transform_point(p, Vec3d(right * f / n, -top * f / n, -f));
    EXPECT_LE(rel_error(far_corner, Vec3d(1, -1, 1)), 1e-12);
    // It is frustum() of that rectangle.
    EXPECT_LE(rel_error(p, frustum(-right, right, -top, top, n, f)), 1e-14);
    // [0, 1] depth: near → 0, far → 1, same x and y.
    Mat4d z = perspective_zero_one(fovy, aspect, n, f);
    EXPECT_NEAR(transform_point(z, Vec3d(0, 0, -n)).z, 0.0, 1e-14);
    EXPECT_NEAR(transform_point(z, Vec3d(0, 0, -f)).z, 1.0, 1e-13);
    // Infinite far plane: the limit of the finite one, and far points stay in front of 1.
    Mat4d inf = perspective_infinite(fovy, aspect, n);
    EXPECT_LE(rel_error(inf, perspective(fovy, aspect, n, 1e12)), 1e-10);
    EXPECT_LT(transform_point(inf, Vec3d(0, 0, -1e6)).z, 1.0);
    EXPECT_NEAR(transform_point(inf, Vec3d(0, 0, -n)).z, -1.0, 1e-14);
  }
}

TEST(Projection, ViewportTransformWithDepthRange) {
  Mat4d v = viewport_matrix(Vec4d(10, 20, 640, 480), 0.25, 0.75);
  EXPECT_EQ(transform_point(v, Vec3d(-1, -1, -1)), Vec3d(10, 20, 0.25));
  EXPECT_EQ(transform_point(v, Vec3d(1, 1, 1)), Vec3d(650, 500, 0.75));
  EXPECT_EQ(transform_point(v, Vec3d(0, 0, 0)), Vec3d(330, 260, 0.5));
  // Reversed depth range is allowed (glDepthRange(1, 0)).
  EXPECT_EQ(transform_point(viewport_matrix(Vec4d(0, 0, 2, 2), 1.0, 0.0), Vec3d(0, 0, -1)).z, 1.0);
  EXPECT_TRUE(throws_error([] { (void)viewport_matrix(Vec4(0, 0, 0, 10)); }, "viewport_matrix",
                           "viewport"));
  EXPECT_TRUE(throws_error([] { (void)viewport_matrix(Vec4(0, 0, 10, 10), -0.5f, 1.0f); },
                           "viewport_matrix", "depth_near"));
}

TEST(Projection, WindowToViewportIsTranslateScaleShift) {
  // Window [-2, 6] × [1, 5] onto viewport [100, 500] × [50, 250].
  Vec2d w0(-2, 1), w1(6, 5), v0(100, 50), v1(500, 250);
  Mat3d m = window_to_viewport(w0, w1, v0, v1);
  EXPECT_EQ(transform_point(m, w0), v0);
  EXPECT_EQ(transform_point(m, w1), v1);
  EXPECT_EQ(transform_point(m, Vec2d(2, 3)), Vec2d(300, 150));  // centre to centre
  // The three steps of the course, composed "first, then, then" right to left.
  Mat3d steps = translate_2d(v0) * scale_2d(Vec2d(400.0 / 8, 200.0 / 4)) * translate_2d(-w0);
  EXPECT_EQ(m, steps);
  // A y-down viewport flips: the window's top edge goes to row 0.
  Mat3d flip = window_to_viewport(w0, w1, Vec2d(0, 480), Vec2d(640, 0));
  EXPECT_EQ(transform_point(flip, Vec2d(-2, 5)), Vec2d(0, 0));
  EXPECT_TRUE(throws_error([&] { (void)window_to_viewport(w0, Vec2d(-2, 5), v0, v1); },
                           "window_to_viewport", "window"));
}

TEST(Projection, ProjectAndUnprojectMatchGlm) {
  Rng rng(44);
  Vec4 vp(12, 34, 640, 480);
  glm::vec4 gvp = to_glm(vp);
  for (int i = 0; i < 300; ++i) {
    Mat4 model = translate(rng.vec3(-1, 1)) * rotate(float(rng.uniform(-3, 3)), rng.unit3());
    Mat4 view = look_at(Vec3(0, 0, 10) + rng.vec3(-1, 1), rng.vec3(-1, 1), Vec3(0, 1, 0));
    Mat4 mv = view * model;
    Mat4 proj = perspective(float(rng.uniform(0.5, 1.5)), 4.0f / 3, 1.0f, 50.0f);
    Vec3 obj = rng.vec3(-2, 2);
    Vec3 win = project(obj, mv, proj, vp);
    glm::vec3 gwin = glm::project(to_glm(obj), to_glm(mv), to_glm(proj), gvp);
    EXPECT_LE(rel_error(win, from_glm(gwin)), 1e-5);
    Vec3 back = unproject(win, mv, proj, vp);
    glm::vec3 gback = glm::unProject(gwin, to_glm(mv), to_glm(proj), gvp);
    EXPECT_LE(rel_error(back, from_glm(gback)), 1e-5);
    // Round trip in double: unproject(project(p)) = p.
    Vec3d objd(obj);
    Vec3d rt = unproject(project(objd, Mat4d(mv), Mat4d(proj), Vec4d(vp)), Mat4d(mv), Mat4d(proj),
                         Vec4d(vp));
    EXPECT_LE(rel_error(rt, objd), 1e-10);
  }
}

TEST(Projection, PickMatrixMatchesGlmAndSelectsTheRegion) {
  Rng rng(45);
  Vec4 vp(0, 0, 800, 600);
  for (int i = 0; i < 200; ++i) {
    Vec2 c = rng.vec2(0, 600), d = rng.vec2(1, 20);
    EXPECT_LE(rel_error(pick_matrix(c, d, vp),
                        from_glm(glm::pickMatrix(to_glm(c), to_glm(d), to_glm(vp)))),
              1e-5);
  }
  // The picked region's corners become the NDC square's corners.
  Mat4d pick = pick_matrix(Vec2d(100, 200), Vec2d(10, 20), Vec4d(0, 0, 800, 600));
  Mat4d to_ndc = inverse(viewport_matrix(Vec4d(0, 0, 800, 600)));
  Vec3d lo = transform_point(pick * to_ndc, Vec3d(95, 190, 0.5));
  Vec3d hi = transform_point(pick * to_ndc, Vec3d(105, 210, 0.5));
  EXPECT_LE(length(lo.xy() - Vec2d(-1, -1)), 1e-13);
  EXPECT_LE(length(hi.xy() - Vec2d(1, 1)), 1e-13);
  EXPECT_TRUE(
      throws_error([&] { (void)pick_matrix(Vec2(1, 1), Vec2(0, 5), vp); }, "pick_matrix", "delta"));
}

TEST(Projection, DegenerateParametersThrowNamingFunctionAndArgument) {
  // Zero-size view volumes.
  EXPECT_TRUE(throws_error([] { (void)frustum(1.0f, 1.0f, -1.0f, 1.0f, 1.0f, 10.0f); }, "frustum",
                           "left/right"));
  EXPECT_TRUE(throws_error([] { (void)frustum(-1.0f, 1.0f, 2.0f, 2.0f, 1.0f, 10.0f); }, "frustum",
                           "bottom/top"));
  EXPECT_TRUE(throws_error([] { (void)frustum(-1.0f, 1.0f, -1.0f, 1.0f, 5.0f, 5.0f); }, "frustum",
                           "near/far"));
  EXPECT_TRUE(
      throws_error([] { (void)frustum(-1.0f, 1.0f, -1.0f, 1.0f, 0.0f, 5.0f); }, "frustum", "near"));
  EXPECT_TRUE(
      throws_error([] { (void)frustum(-1.0f, 1.0f, -1.0f, 1.0f, 1.0f, -5.0f); }, "frustum", "far"));
  EXPECT_TRUE(
      throws_error([] { (void)ortho(0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 1.0f); }, "ortho", "left/right"));
  EXPECT_TRUE(
      throws_error([] { (void)ortho(0.0f, 1.0f, 0.0f, 1.0f, 2.0f, 2.0f); }, "ortho", "near/far"));
  // near ≤ 0 for a perspective.
  EXPECT_TRUE(
      throws_error([] { (void)perspective(1.0f, 1.0f, 0.0f, 10.0f); }, "perspective", "near"));
  EXPECT_TRUE(
      throws_error([] { (void)perspective(1.0f, 1.0f, -1.0f, 10.0f); }, "perspective", "near"));
  EXPECT_TRUE(throws_error([] { (void)perspective_infinite(1.0, 1.0, 0.0); },
                           "perspective_infinite", "near"));
  EXPECT_TRUE(throws_error([] { (void)perspective_zero_one(1.0, 1.0, -2.0, 10.0); },
                           "perspective_zero_one", "near"));
  EXPECT_TRUE(
      throws_error([] { (void)perspective(1.0f, 1.0f, 1.0f, 1.0f); }, "perspective", "near/far"));
  EXPECT_TRUE(
      throws_error([] { (void)perspective(0.0f, 1.0f, 1.0f, 10.0f); }, "perspective", "fovy"));
  EXPECT_TRUE(throws_error([] { (void)perspective(kPi, 1.0f, 1.0f, 10.0f); }, "perspective",
                           "fovy"));  // 180° has no finite cotangent
  EXPECT_TRUE(
      throws_error([] { (void)perspective(1.0f, 0.0f, 1.0f, 10.0f); }, "perspective", "aspect"));
  // NaN anywhere.
  float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(
      throws_error([&] { (void)perspective(nan, 1.0f, 1.0f, 10.0f); }, "perspective", "fovy"));
  EXPECT_TRUE(
      throws_error([&] { (void)perspective(1.0f, nan, 1.0f, 10.0f); }, "perspective", "aspect"));
  EXPECT_TRUE(
      throws_error([&] { (void)perspective(1.0f, 1.0f, nan, 10.0f); }, "perspective", "near"));
  EXPECT_TRUE(
      throws_error([&] { (void)perspective(1.0f, 1.0f, 1.0f, nan); }, "perspective", "far"));
  EXPECT_TRUE(
      throws_error([&] { (void)ortho(nan, 1.0f, 0.0f, 1.0f, 0.0f, 1.0f); }, "ortho", "left/right"));
  EXPECT_TRUE(
      throws_error([&] { (void)frustum(-1.0f, 1.0f, -1.0f, 1.0f, 1.0f, nan); }, "frustum", "far"));
  // project of a point on the eye plane (clip w = 0); unproject through a singular matrix.
  Mat4 proj = perspective(1.0f, 1.0f, 1.0f, 10.0f);
  EXPECT_TRUE(throws_error(
      [&] { (void)project(Vec3(1, 1, 0), Mat4::identity(), proj, Vec4(0, 0, 10, 10)); }, "project",
      "object"));
  EXPECT_TRUE(throws_error(
      [&] { (void)unproject(Vec3(1, 1, 0.5f), scale(Vec3(1, 0, 1)), proj, Vec4(0, 0, 10, 10)); },
      "unproject", "proj * model"));
}

}  // namespace
}  // namespace vc::math::projection_test
