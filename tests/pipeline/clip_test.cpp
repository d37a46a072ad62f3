// Clipping: triangles crossing each plane, w < 0 at a vertex, entirely outside, degenerate and
// zero-area triangles, NaN/inf positions, user clip planes. Coverage is checked against a ray
// cast through each pixel centre (the definition of what a clipped triangle covers); pixel
// centres whose answer changes within ±0.01 pixel are ambiguous at this precision and skipped.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "programs.hpp"
#include "vc/pipeline/clip.hpp"

namespace vc::pipeline::test {
namespace {

constexpr int W = 96, H = 80;

// Does the eye ray through window point (x, y) hit the eye-space triangle within [near, far]?
// The projection is frustum(l, r, b, t, n, f) with the viewport covering the framebuffer.
struct Camera {
  float l = -0.6f, r = 0.6f, b = -0.5f, t = 0.5f, n = 1.f, f = 10.f;
  Mat4 proj() const { return frustum(l, r, b, t, n, f); }
};

bool ray_hits(const Camera& c, const Vec3 tri[3], double x, double y) {
  // Direction through the point on the near plane.
  const double px = c.l + (c.r - c.l) * x / W, py = c.b + (c.t - c.b) * y / H;
  const double d[3] = {px, py, -c.n};
  // Möller–Trumbore in double.
  double e1[3], e2[3], p[3], q[3], s[3];
  for (int i = 0; i < 3; ++i) {
    e1[i] = double(tri[1][i]) - tri[0][i];
    e2[i] = double(tri[2][i]) - tri[0][i];
    s[i] = -double(tri[0][i]);
  }
  auto crossd = [](const double a[3], const double b[3], double o[3]) {
    o[0] = a[1] * b[2] - a[2] * b[1];
    o[1] = a[2] * b[0] - a[0] * b[2];
    o[2] = a[0] * b[1] - a[1] * b[0];
  };
  auto dotd = [](const double a[3], const double b[3]) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  };
  crossd(d, e2, p);
  const double det = dotd(e1, p);
  if (std::fabs(det) < 1e-12) return false;
  const double u = dotd(s, p) / det;
  crossd(s, e1, q);
  const double v = dotd(d, q) / det;
  const double t = dotd(e2, q) / det;  // the hit is t·d: eye z = -t n
  if (u < 0 || v < 0 || u + v > 1) return false;
  const double z_eye = -t * c.n;
  return z_eye <= -c.n && z_eye >= -c.f;
}

// Draws the eye-space triangle with the camera and compares coverage with the ray cast.
void expect_coverage_matches_rays(const Camera& cam, const Vec3 tri[3], int min_covered) {
  Framebuffer fb(W, H);
  fb.enable_overdraw(true);
  std::vector<ColourVertex> v;
  for (int i = 0; i < 3; ++i) v.push_back({Vec4(tri[i], 1.f), Vec4(1.f)});
  draw_vec<MatrixProgram>(fb, full_viewport(W, H), v, {cam.proj()});
  const u16* od = fb.overdraw();
  int covered = 0, wrong = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const bool hit = ray_hits(cam, tri, x + 0.5, y + 0.5);
      bool ambiguous = false;
      for (double dx : {-0.01, 0.01})
        for (double dy : {-0.01, 0.01})
          ambiguous |= ray_hits(cam, tri, x + 0.5 + dx, y + 0.5 + dy) != hit;
      const int got = od[y * W + x];
      covered += got > 0;
      if (got > 1) ++wrong;
      if (!ambiguous && (got == 1) != hit && wrong++ < 5)
        ADD_FAILURE() << "pixel " << x << "," << y << " drawn " << got << " ray " << hit;
    }
  EXPECT_EQ(wrong, 0);
  EXPECT_GE(covered, min_covered);
}

TEST(Clip, TriangleCrossingEachSidePlane) {
  const Camera cam;
  // At z = -3 the frustum spans x in [-1.8, 1.8], y in [-1.5, 1.5].
  const Vec3 tris[4][3] = {
      {{-3.0f, -0.5f, -3.f}, {0.5f, -0.6f, -3.f}, {0.0f, 0.9f, -3.f}},   // left
      {{3.2f, -0.5f, -3.f}, {0.5f, -0.6f, -3.f}, {0.8f, 1.0f, -3.f}},    // right
      {{-0.5f, -2.8f, -3.f}, {0.9f, 0.2f, -3.f}, {-0.9f, 0.6f, -3.f}},   // bottom
      {{-0.5f, 2.6f, -3.f}, {0.9f, -0.2f, -3.f}, {-0.9f, -0.6f, -3.f}},  // top
  };
  for (const auto& t : tris) expect_coverage_matches_rays(cam, t, 200);
}

TEST(Clip, TriangleCrossingNearAndFar) {
  const Camera cam;
  const Vec3 near_cross[3] = {{-0.3f, -0.3f, -0.5f}, {0.6f, -0.2f, -4.f}, {0.f, 0.5f, -2.f}};
  expect_coverage_matches_rays(cam, near_cross, 100);
  const Vec3 far_cross[3] = {{-2.f, -2.f, -6.f}, {3.f, -1.f, -14.f}, {0.f, 2.5f, -9.f}};
  expect_coverage_matches_rays(cam, far_cross, 100);
}

TEST(Clip, VertexBehindTheEye) {
  // One vertex at positive eye z: w < 0 in clip space. Without near clipping it would project
  // to the wrong side of the screen.
  const Camera cam;
  const Vec3 tri[3] = {{-1.5f, -1.2f, -3.f}, {1.7f, -1.0f, -2.f}, {0.1f, 0.3f, 2.f}};
  expect_coverage_matches_rays(cam, tri, 100);
}

TEST(Clip, EntirelyOutsideDrawsNothing) {
  const Camera cam;
  const Vec3 outside[4][3] = {
      {{5.f, 0.f, -3.f}, {6.f, 1.f, -3.f}, {5.f, 2.f, -3.f}},     // right of the frustum
      {{0.f, 0.f, 2.f}, {1.f, 0.f, 3.f}, {0.f, 1.f, 2.f}},        // behind the eye
      {{0.f, 0.f, -20.f}, {1.f, 0.f, -20.f}, {0.f, 1.f, -25.f}},  // beyond far
      {{-9.f, 9.f, -3.f}, {-8.f, 9.f, -3.f}, {-9.f, 10.f, -3.f}},
  };
  for (const auto& t : outside) {
    Framebuffer fb(W, H);
    fb.enable_overdraw(true);
    std::vector<ColourVertex> v;
    for (int i = 0; i < 3; ++i) v.push_back({Vec4(t[i], 1.f), Vec4(1.f)});
    draw_vec<MatrixProgram>(fb, full_viewport(W, H), v, {cam.proj()});
    int covered = 0;
    for (int i = 0; i < W * H; ++i) covered += fb.overdraw()[i];
    EXPECT_EQ(covered, 0);
  }
}

TEST(Clip, DegenerateAndNonFiniteTrianglesAreDropped) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<ColourVertex> v = {
      // collinear
      {Vec4(-0.5f, -0.5f, 0, 1), Vec4(1)},
      {Vec4(0, 0, 0, 1), Vec4(1)},
      {Vec4(0.5f, 0.5f, 0, 1), Vec4(1)},
      // repeated vertex
      {Vec4(0.1f, 0.1f, 0, 1), Vec4(1)},
      {Vec4(0.1f, 0.1f, 0, 1), Vec4(1)},
      {Vec4(0.4f, 0.6f, 0, 1), Vec4(1)},
      // NaN, inf, -inf, w = 0
      {Vec4(nan, 0, 0, 1), Vec4(1)},
      {Vec4(0.5f, 0, 0, 1), Vec4(1)},
      {Vec4(0, 0.5f, 0, 1), Vec4(1)},
      {Vec4(inf, 0, 0, 1), Vec4(1)},
      {Vec4(0.5f, 0, 0, 1), Vec4(1)},
      {Vec4(0, 0.5f, 0, 1), Vec4(1)},
      {Vec4(0, -inf, 0, 1), Vec4(1)},
      {Vec4(0.5f, 0, 0, 1), Vec4(1)},
      {Vec4(0, 0.5f, 0, 1), Vec4(1)},
      {Vec4(0, 0, 0, 0), Vec4(1)},
      {Vec4(0.5f, 0, 0, 0), Vec4(1)},
      {Vec4(0, 0.5f, 0, 0), Vec4(1)},
      {Vec4(0, 0, 0, 1), Vec4(1)},
      {Vec4(0.5f, 0, 0, 1), Vec4(1)},
      {Vec4(0, 0.5f, nan, 1), Vec4(1)},
  };
  Framebuffer fb(W, H);
  fb.enable_overdraw(true);
  EXPECT_NO_THROW(draw_vec<ColourProgram>(fb, full_viewport(W, H), v));
  int covered = 0;
  for (int i = 0; i < W * H; ++i) covered += fb.overdraw()[i];
  EXPECT_EQ(covered, 0);
  // A good triangle after the bad ones is still drawn.
  v.push_back({Vec4(-0.5f, -0.5f, 0, 1), Vec4(1)});
  v.push_back({Vec4(0.5f, -0.5f, 0, 1), Vec4(1)});
  v.push_back({Vec4(0, 0.5f, 0, 1), Vec4(1)});
  draw_vec<ColourProgram>(fb, full_viewport(W, H), v);
  for (int i = 0; i < W * H; ++i) covered += fb.overdraw()[i];
  EXPECT_GE(covered, 900);  // the triangle covers 960 pixel centres
}

TEST(Clip, UserClipPlaneKeepsOneSide) {
  // Keep x_clip <= 0.25 w: with w = 1 and a full-screen quad, window x <= (0.25 + 1) / 2 · W.
  Framebuffer fb(W, H);
  fb.enable_overdraw(true);
  DrawState s = full_viewport(W, H);
  s.clip_planes.push_back(Vec4(-1.f, 0.f, 0.f, 0.25f));
  std::vector<ColourVertex> q = {{Vec4(-1, -1, 0, 1), Vec4(1)}, {Vec4(1, -1, 0, 1), Vec4(1)},
                                 {Vec4(1, 1, 0, 1), Vec4(1)},   {Vec4(-1, -1, 0, 1), Vec4(1)},
                                 {Vec4(1, 1, 0, 1), Vec4(1)},   {Vec4(-1, 1, 0, 1), Vec4(1)}};
  draw_vec<ColourProgram>(fb, s, q);
  const float edge = (0.25f + 1.f) * 0.5f * W;  // 60
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      ASSERT_EQ(fb.overdraw()[y * W + x], x + 0.5f < edge ? 1 : 0) << x << "," << y;
}

TEST(Clip, SutherlandHodgmanInterpolatesVaryings) {
  // One triangle clipped by x <= w: the new vertices carry the varying of the point on the edge.
  DrawState s = full_viewport(10, 10);
  const ClipPlanes planes = [&] {
    ClipPlanes p;
    p.eq[p.count++] = Vec4(-1, 0, 0, 1);  // x <= w
    return p;
  }();
  // x, y, z, w, varying = x (so the varying at a clipped vertex must equal its x)
  const float in[3 * 5] = {-1, 0, 0, 1, -1, 3, 0, 0, 1, 3, 0, 2, 0, 1, 0};
  float out[kMaxClipVertices * 5], scratch[kMaxClipVertices * 5];
  const int n = clip_polygon(planes, 1u, in, 3, 5, out, scratch);
  ASSERT_EQ(n, 4);
  for (int i = 0; i < n; ++i) {
    EXPECT_LE(out[i * 5 + 0], out[i * 5 + 3] + 1e-6f);
    EXPECT_FLOAT_EQ(out[i * 5 + 4], out[i * 5 + 0]);
  }
}

}  // namespace
}  // namespace vc::pipeline::test
