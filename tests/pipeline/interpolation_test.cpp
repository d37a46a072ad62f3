// Interpolation: a varying that is a plane in world space is reproduced (to float rounding) at
// every pixel centre of a perspective view; flat varyings take the provoking vertex's value;
// window depth is affine in screen space.

#include <gtest/gtest.h>

#include <cmath>

#include "programs.hpp"
#include "vc/pipeline/viewport.hpp"

namespace vc::pipeline::test {
namespace {

constexpr int W = 128, H = 96;

// Outputs a world-space linear function of the position as the colour: f = dot(k, p) + 0.5.
struct PlaneVaryingProgram {
  struct Uniforms {
    Mat4 clip_from_world;
    Vec3 k;
  };
  struct Varyings {
    float f;
    float g;  // a second varying: the eye-space depth -z
  };
  static constexpr bool may_discard = false;
  static constexpr bool writes_depth = false;
  Vec4 vertex(const Vec3& p, Varyings& out, const Uniforms& u) const {
    out.f = dot(u.k, p) + 0.5f;
    out.g = -p.z;
    return u.clip_from_world * Vec4(p, 1.f);
  }
  bool fragment(const Varyings& in, FragmentContext<Varyings>&, const Uniforms&,
                Vec4& colour) const {
    colour = {in.f, in.g, 0.f, 1.f};
    return true;
  }
};

TEST(Interpolation, PerspectiveCorrectMatchesAnalyticRayCast) {
  // A large triangle tilted strongly in depth, eye at the origin, frustum as glFrustum.
  const float l = -0.6f, r = 0.6f, b = -0.45f, t = 0.45f, n = 1.f;
  const Mat4 proj = frustum(l, r, b, t, n, 50.f);
  const Vec3 tri[3] = {{-3.f, -2.f, -2.f}, {4.f, -1.5f, -30.f}, {-1.f, 3.f, -8.f}};
  const Vec3 k{0.05f, -0.03f, 0.02f};
  FramebufferDesc d{W, H, {ColourFormat::RGBA32F}, true, false};
  Framebuffer fb(d);
  fb.clear_colour({-1, -1, -1, 0});
  std::vector<Vec3> v(tri, tri + 3);
  draw(fb, full_viewport(W, H), PlaneVaryingProgram{}, std::span<const Vec3>(v), {proj, k});
  // Analytic: the plane through the triangle, hit by the ray through each pixel centre.
  const Vec3 e1 = tri[1] - tri[0], e2 = tri[2] - tri[0];
  const Vec3 nrm = cross(e1, e2);
  int checked = 0;
  double worst = 0, worst_g = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const float* c = fb.colour32(0) + (y * W + x) * 4;
      if (c[3] == 0.f) continue;  // not covered
      const double px = l + (r - l) * (x + 0.5) / W, py = b + (t - b) * (y + 0.5) / H;
      const double dir[3] = {px, py, -n};
      const double s =
          (double(nrm.x) * tri[0].x + double(nrm.y) * tri[0].y + double(nrm.z) * tri[0].z) /
          (nrm.x * dir[0] + nrm.y * dir[1] + nrm.z * dir[2]);
      const double hit[3] = {s * dir[0], s * dir[1], s * dir[2]};
      const double f = k.x * hit[0] + k.y * hit[1] + k.z * hit[2] + 0.5;
      worst = std::max(worst, std::fabs(c[0] - f) / std::max(1.0, std::fabs(f)));
      worst_g = std::max(worst_g, std::fabs(c[1] - (-hit[2])) / std::fabs(hit[2]));
      ++checked;
    }
  EXPECT_GT(checked, 3000);
  // Window positions are snapped to 1/256 pixel (8 sub-pixel bits) while the varyings stay
  // those of the exact vertices, so what is reproduced is the plane of a triangle whose image
  // moved by up to 1/512 pixel: about 1/512 of the varying's change per pixel, which is 2.5e-5
  // relative for g here (the depth changes by up to 1.3 % per pixel near the far vertex).
  // The exact-formula test below holds the arithmetic itself to float precision.
  EXPECT_LT(worst, 5e-5);
  EXPECT_LT(worst_g, 5e-5);
}

struct WindowX {
  struct Uniforms {};
  struct Varyings {
    float x;
  };
  static constexpr bool may_discard = false;
  static constexpr bool writes_depth = false;
  Vec4 vertex(const Vec2& p, Varyings& out, const Uniforms&) const {
    out.x = p.x;
    return clip_from_window(p.x, p.y, 0.f, float(W), float(H));
  }
  bool fragment(const Varyings& in, FragmentContext<Varyings>& ctx, const Uniforms&,
                Vec4& colour) const {
    colour = {in.x - ctx.frag_coord.x, ctx.dx(&Varyings::x), ctx.dy(&Varyings::x), 1.f};
    return true;
  }
};

TEST(Interpolation, PerspectiveFormulaOnSnappedVertices) {
  // GL's definition (OpenGL 4.5 eq. 14.9): v = Σ λ_i v_i / w_i / Σ λ_i / w_i with λ the
  // window-space barycentrics, here evaluated in double on the snapped window vertices.
  const Mat4 proj = frustum(-0.6f, 0.6f, -0.45f, 0.45f, 1.f, 50.f);
  const Vec3 tri[3] = {{-3.f, -2.f, -2.f}, {4.f, -1.5f, -30.f}, {-1.f, 3.f, -8.f}};
  const Vec3 k{0.05f, -0.03f, 0.02f};
  FramebufferDesc d{W, H, {ColourFormat::RGBA32F}, false, false};
  Framebuffer fb(d);
  fb.clear_colour({0, 0, 0, 0});
  std::vector<Vec3> v(tri, tri + 3);
  const DrawState s = full_viewport(W, H);
  draw(fb, s, PlaneVaryingProgram{}, std::span<const Vec3>(v), {proj, k});
  double X[3], Y[3], iw[3], f[3];
  for (int i = 0; i < 3; ++i) {
    const Vec4 c = proj * Vec4(tri[i], 1.f);
    const float cc[4] = {c.x, c.y, c.z, c.w};
    const WindowVertex wv = to_window(cc, s.viewport);
    X[i] = std::nearbyint(double(wv.x) * 256) / 256;
    Y[i] = std::nearbyint(double(wv.y) * 256) / 256;
    iw[i] = wv.iw;
    f[i] = dot(k, tri[i]) + 0.5f;
  }
  const double area = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
  double worst = 0;
  int checked = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const float* c = fb.colour32(0) + (y * W + x) * 4;
      if (c[3] == 0.f) continue;
      const double px = x + 0.5, py = y + 0.5;
      double lam[3];
      for (int i = 0; i < 3; ++i) {
        const int a = (i + 1) % 3, b2 = (i + 2) % 3;
        lam[i] = ((X[b2] - X[a]) * (py - Y[a]) - (Y[b2] - Y[a]) * (px - X[a])) / area;
      }
      const double num = lam[0] * f[0] * iw[0] + lam[1] * f[1] * iw[1] + lam[2] * f[2] * iw[2];
      const double den = lam[0] * iw[0] + lam[1] * iw[1] + lam[2] * iw[2];
      worst = std::max(worst, std::fabs(c[0] - num / den) / std::fabs(num / den));
      ++checked;
    }
  EXPECT_GT(checked, 3000);
  EXPECT_LT(worst, 2e-6);  // float barycentrics and about ten float operations: ~16 ulp
}

TEST(Interpolation, ScreenAffineVaryingIsExactWithoutPerspective) {
  // w = 1 everywhere: a varying equal to the window x coordinate reproduces x + 0.5.
  FramebufferDesc d{W, H, {ColourFormat::RGBA32F}, false, false};
  Framebuffer fb(d);
  fb.clear_colour({9, 9, 9, 0});
  // On the 1/256-pixel grid, so snapping does not move them (see the perspective test).
  std::vector<Vec2> v = {{3.25f, 2.125f}, {120.75f, 10.25f}, {60.125f, 90.875f}};
  draw(fb, full_viewport(W, H), WindowX{}, std::span<const Vec2>(v), {});
  int covered = 0;
  for (int i = 0; i < W * H; ++i) {
    const float* c = fb.colour32(0) + i * 4;
    if (c[3] == 0.f) continue;
    ++covered;
    ASSERT_NEAR(c[0], 0.f, 1e-4f);  // x up to 128: float spacing 7.6e-6, a few roundings
    ASSERT_NEAR(c[1], 1.f, 1e-3f);  // dFdx of x is 1 pixel
    ASSERT_NEAR(c[2], 0.f, 1e-3f);
  }
  EXPECT_GT(covered, 4000);
}

TEST(Interpolation, FlatVaryingTakesTheProvokingVertex) {
  Framebuffer fb(32, 32);
  std::vector<ColourVertex> v = {{clip_from_window(2, 2, 0, 32, 32), Vec4(1, 0, 0, 1)},
                                 {clip_from_window(30, 2, 0, 32, 32), Vec4(0, 1, 0, 1)},
                                 {clip_from_window(16, 30, 0, 32, 32), Vec4(0, 0, 1, 1)}};
  draw_vec<FlatColourProgram>(fb, full_viewport(32, 32), v);
  const Image<u8> img = fb.read_colour_u8();
  for (Index y = 0; y < 32; ++y)
    for (Index x = 0; x < 32; ++x) {
      if (img.at(x, y, 3) == 0) continue;
      EXPECT_EQ(img.at(x, y, 0), 0);
      EXPECT_EQ(img.at(x, y, 1), 0);
      EXPECT_EQ(img.at(x, y, 2), 255);  // the last vertex provokes
    }
}

TEST(Interpolation, DepthIsAffineInWindowSpace) {
  // Window depth of a perspective triangle: z = a x + b y + c at pixel centres.
  const Mat4 proj = frustum(-0.5f, 0.5f, -0.5f, 0.5f, 1.f, 20.f);
  Framebuffer fb(64, 64);
  fb.clear_depth(1.f);
  DrawState s = full_viewport(64, 64);
  s.depth_test = true;
  s.depth_func = CompareFunc::Always;
  std::vector<ColourVertex> v = {{Vec4(-2, -2, -3, 1), Vec4(1)},
                                 {Vec4(2, -1.5f, -9, 1), Vec4(1)},
                                 {Vec4(0, 2, -5, 1), Vec4(1)}};
  draw_vec<MatrixProgram>(fb, s, v, {proj});
  const float* z = fb.depth();
  // Second differences of an affine function vanish.
  int checked = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 1; x + 1 < 64; ++x) {
      const float a = z[y * 64 + x - 1], m = z[y * 64 + x], c = z[y * 64 + x + 1];
      if (a == 1.f || m == 1.f || c == 1.f) continue;
      EXPECT_NEAR(a - 2 * m + c, 0.f, 1e-6f);
      ++checked;
    }
  EXPECT_GT(checked, 500);
}

}  // namespace
}  // namespace vc::pipeline::test
