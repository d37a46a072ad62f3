// vc::glu's viewing helpers against Mesa's libGLU: the same calls through gluLookAt,
// gluPerspective, gluOrtho2D and gluPickMatrix on an OSMesa context (read back with
// glGetFloatv), and gluProject / gluUnProject. GLU computes in double and rounds to float when
// it loads the matrix; we compute in float, so entries agree to a few float ulps of the
// largest entry (2e-6 relative), project to 1e-3 pixel.

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <vector>

#include "vc/core/error.hpp"
#include "vc/gl/context.hpp"
#include "vc/glu/glu.hpp"

namespace vc::glu {
namespace {

struct Mesa {
  std::vector<unsigned char> buf = std::vector<unsigned char>(16 * 16 * 4);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  bool ok = ctx && OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 16, 16);
  ~Mesa() {
    if (ctx) OSMesaDestroyContext(ctx);
  }
};

Mat4 gl_matrix(GLenum which) {
  Mat4 m;
  glGetFloatv(which, &m.cols[0].x);
  return m;
}

void expect_near(const Mat4& a, const Mat4& b, const char* what) {
  float s = 1.f;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) s = std::max(s, std::abs(b(r, c)));
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      EXPECT_NEAR(a(r, c), b(r, c), 2e-6f * s) << what << " (" << r << ", " << c << ")";
}

TEST(GluView, MatricesMatchLibGlu) {
  Mesa mesa;
  ASSERT_TRUE(mesa.ok);
  gl::Context ours(16, 16);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(3, 4, 5, 0.5, -0.2, 0.1, 0, 1, 0.2);
  look_at(ours, Vec3(3, 4, 5), Vec3(0.5f, -0.2f, 0.1f), Vec3(0, 1, 0.2f));
  expect_near(ours.matrix(gl::MatrixMode::Modelview), gl_matrix(GL_MODELVIEW_MATRIX), "look_at");

  glMatrixMode(GL_PROJECTION);
  ours.matrix_mode(gl::MatrixMode::Projection);
  glLoadIdentity();
  GLint vp[4] = {2, 3, 300, 200};
  gluPickMatrix(120, 80, 7, 5, vp);
  gluPerspective(47, 1.5, 0.3, 80);
  pick_matrix(ours, 120, 80, 7, 5, Vec4(2, 3, 300, 200));
  perspective(ours, 47.f, 1.5f, 0.3f, 80.f);
  expect_near(ours.matrix(gl::MatrixMode::Projection), gl_matrix(GL_PROJECTION_MATRIX),
              "pick · perspective");

  glLoadIdentity();
  gluOrtho2D(-3, 5, -1, 7);
  ours.load_identity();
  ortho2d(ours, -3, 5, -1, 7);
  expect_near(ours.matrix(gl::MatrixMode::Projection), gl_matrix(GL_PROJECTION_MATRIX), "ortho2d");
}

TEST(GluView, ProjectAndUnprojectMatchLibGlu) {
  const Mat4 model = look_at_matrix(Vec3(1, 2, 6), Vec3(0, 0, 0), Vec3(0, 1, 0));
  const Mat4 proj = perspective_matrix(60.f, 4.f / 3.f, 0.5f, 50.f);
  const Vec4 viewport(10, 20, 640, 480);
  GLdouble m[16], p[16];
  for (int i = 0; i < 16; ++i) {
    m[i] = (&model.cols[0].x)[i];
    p[i] = (&proj.cols[0].x)[i];
  }
  const GLint vp[4] = {10, 20, 640, 480};
  for (const Vec3 obj : {Vec3(0, 0, 0), Vec3(1, -1, 0.5f), Vec3(-2, 0.3f, 1.5f)}) {
    GLdouble wx, wy, wz;
    ASSERT_EQ(gluProject(obj.x, obj.y, obj.z, m, p, vp, &wx, &wy, &wz), GL_TRUE);
    const Vec3 w = project(obj, model, proj, viewport);
    EXPECT_NEAR(w.x, wx, 1e-3);
    EXPECT_NEAR(w.y, wy, 1e-3);
    EXPECT_NEAR(w.z, wz, 1e-6);
    GLdouble ox, oy, oz;
    ASSERT_EQ(gluUnProject(wx, wy, wz, m, p, vp, &ox, &oy, &oz), GL_TRUE);
    const Vec3 o = unproject(w, model, proj, viewport);
    // Unprojecting a depth near 1 amplifies float rounding by the depth slope.
    EXPECT_NEAR(o.x, ox, 1e-3);
    EXPECT_NEAR(o.y, oy, 1e-3);
    EXPECT_NEAR(o.z, oz, 1e-3);
  }
}

TEST(GluView, BadArgumentsThrow) {
  EXPECT_THROW(perspective_matrix(0.f, 1.f, 1.f, 2.f), Error);
  EXPECT_THROW(perspective_matrix(180.f, 1.f, 1.f, 2.f), Error);
  EXPECT_THROW(perspective_matrix(60.f, 1.f, 0.f, 2.f), Error);
  EXPECT_THROW(pick_matrix(1, 1, 0, 1, Vec4(0, 0, 10, 10)), Error);
  EXPECT_THROW(unproject(Vec3(0, 0, 0.5f), Mat4(), Mat4::identity(), Vec4(0, 0, 4, 4)), Error);
}

}  // namespace
}  // namespace vc::glu
