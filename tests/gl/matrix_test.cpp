// Matrix modes and stacks against Mesa: the same sequence of calls through vc::gl::Context and
// through OpenGL (OSMesa), read back with glGetFloatv; stack depths against glGetIntegerv.
// Both compose in float; Mesa multiplies with its own loop order and builds glRotate with its
// own trigonometry, so entries agree to a few float ulps of the largest entry, not bit for bit
// (tolerance 2e-6 relative to the matrix's largest entry).

#include <gtest/gtest.h>

#include <cmath>

#include "gl_side.hpp"
#include "vc/core/error.hpp"
#include "vc/gl/context.hpp"

namespace vc::gl::test {
namespace {

Mat4 gl_matrix(GLenum which) {
  Mat4 m;
  glGetFloatv(which, &m.cols[0].x);
  return m;
}

void expect_near(const Mat4& ours, const Mat4& gl, const char* what) {
  float scale = 0.f;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) scale = std::max(scale, std::abs(gl(r, c)));
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      EXPECT_NEAR(ours(r, c), gl(r, c), 2e-6f * std::max(scale, 1.f))
          << what << " (" << r << ", " << c << ")";
}

TEST(GlMatrix, StackDepthsMatchMesa) {
  GlSide mesa(4, 4);
  ASSERT_TRUE(mesa.ok());
  GLint mv = 0, pr = 0, tx = 0;
  glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &mv);
  glGetIntegerv(GL_MAX_PROJECTION_STACK_DEPTH, &pr);
  glGetIntegerv(GL_MAX_TEXTURE_STACK_DEPTH, &tx);
  EXPECT_EQ(mv, kMaxModelviewStackDepth);
  EXPECT_EQ(pr, kMaxProjectionStackDepth);
  EXPECT_EQ(tx, kMaxTextureStackDepth);
}

template <class C>
void sequence(C& c) {
  c.matrix_mode(MatrixMode::Projection);
  c.load_identity();
  c.frustum(-1.f, 1.5f, -0.75f, 0.8f, 1.f, 50.f);
  c.push_matrix();
  c.ortho(-2.f, 3.f, -1.f, 4.f, -5.f, 7.f);
  c.pop_matrix();
  c.matrix_mode(MatrixMode::Modelview);
  c.load_identity();
  c.translate(1.f, -2.f, -10.f);
  c.rotate(33.f, 0.3f, 1.f, -0.2f);
  c.push_matrix();
  c.scale(2.f, 0.5f, 3.f);
  c.rotate(-120.f, 1.f, 0.f, 0.f);
  c.push_matrix();
  c.translate(5.f, 5.f, 5.f);
  c.pop_matrix();
  c.mult_matrix(Mat4::from_rows(math::Vec4(1.f, 0.2f, 0.f, 0.5f), math::Vec4(0.f, 1.f, 0.3f, 0.f),
                                math::Vec4(0.1f, 0.f, 1.f, 2.f), math::Vec4(0.f, 0.f, 0.f, 1.f)));
  c.matrix_mode(MatrixMode::Texture);
  c.load_identity();
  c.rotate(90.f, 0.f, 0.f, 1.f);
  c.translate(0.5f, 0.25f, 0.f);
  c.matrix_mode(MatrixMode::Modelview);
}

TEST(GlMatrix, SequenceMatchesGlGet) {
  GlSide mesa(4, 4);
  ASSERT_TRUE(mesa.ok());
  Context ours(4, 4);
  sequence(mesa);
  sequence(ours);
  expect_near(ours.matrix(MatrixMode::Modelview), gl_matrix(GL_MODELVIEW_MATRIX), "modelview");
  expect_near(ours.matrix(MatrixMode::Projection), gl_matrix(GL_PROJECTION_MATRIX), "projection");
  expect_near(ours.matrix(MatrixMode::Texture), gl_matrix(GL_TEXTURE_MATRIX), "texture");
  GLint depth = 0;
  glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
  EXPECT_EQ(ours.stack_depth(MatrixMode::Modelview), depth);
  ours.pop_matrix();
  glPopMatrix();
  expect_near(ours.matrix(MatrixMode::Modelview), gl_matrix(GL_MODELVIEW_MATRIX), "after pop");
}

TEST(GlMatrix, OverflowAndUnderflowThrowAndKeepTheStack) {
  GlSide mesa(4, 4);
  ASSERT_TRUE(mesa.ok());
  Context ours(4, 4);
  // Fill the projection stack to Mesa's limit; the next push is GL_STACK_OVERFLOW there.
  ours.matrix_mode(MatrixMode::Projection);
  glMatrixMode(GL_PROJECTION);
  for (int i = 1; i < kMaxProjectionStackDepth; ++i) {
    ours.push_matrix();
    glPushMatrix();
  }
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glPushMatrix();
  EXPECT_EQ(glGetError(), GLenum(GL_STACK_OVERFLOW));
  try {
    ours.push_matrix();
    FAIL() << "push beyond the limit did not throw";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::LimitExceeded);
    EXPECT_NE(std::string(e.what()).find("projection"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ours.stack_depth(MatrixMode::Projection), kMaxProjectionStackDepth);
  // Underflow: the texture stack at depth 1.
  ours.matrix_mode(MatrixMode::Texture);
  glMatrixMode(GL_TEXTURE);
  glPopMatrix();
  EXPECT_EQ(glGetError(), GLenum(GL_STACK_UNDERFLOW));
  EXPECT_THROW(ours.pop_matrix(), Error);
  EXPECT_EQ(ours.stack_depth(MatrixMode::Texture), 1);
  // The texture stack's own limit.
  for (int i = 1; i < kMaxTextureStackDepth; ++i) ours.push_matrix();
  EXPECT_THROW(ours.push_matrix(), Error);
}

TEST(GlMatrix, BeginEndMisuseThrows) {
  Context c(4, 4);
  EXPECT_THROW(c.end(), Error);
  EXPECT_THROW(c.vertex(0.f, 0.f), Error);
  c.begin(Mode::Triangles);
  EXPECT_THROW(c.begin(Mode::Lines), Error);
  EXPECT_THROW(c.push_matrix(), Error);
  c.vertex(0.f, 0.f);
  c.end();  // an incomplete triangle draws nothing
  EXPECT_THROW(c.light_position(8, math::Vec4(0.f)), Error);
  EXPECT_THROW(c.light_spot(0, Vec3(0.f, 0.f, -1.f), 2.f, 95.f), Error);
  EXPECT_THROW(c.material_shininess(Face::Front, 200.f), Error);
  EXPECT_THROW(c.viewport(0, 0, 0, 10), Error);
}

TEST(GlMatrix, LightPositionUsesTheModelviewAtSetTime) {
  GlSide mesa(4, 4);
  ASSERT_TRUE(mesa.ok());
  Context ours(4, 4);
  auto seq = [](auto& c) {
    c.matrix_mode(MatrixMode::Modelview);
    c.load_identity();
    c.translate(1.f, 2.f, 3.f);
    c.rotate(45.f, 0.f, 1.f, 0.f);
    c.light_position(2, math::Vec4(1.f, 0.f, 0.f, 1.f));
    c.light_spot(2, Vec3(0.f, 0.f, -1.f), 3.f, 30.f);
    c.load_identity();  // later changes do not move the light
  };
  seq(mesa);
  seq(ours);
  math::Vec4 p;
  glGetLightfv(GL_LIGHT2, GL_POSITION, &p.x);
  Vec3 d;
  glGetLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, &d.x);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(ours.light(2).position_eye[i], p[i], 1e-6f) << i;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(ours.light(2).spot_direction_eye[i], d[i], 1e-6f) << i;
}

}  // namespace
}  // namespace vc::gl::test
