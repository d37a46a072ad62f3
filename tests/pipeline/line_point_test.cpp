// Lines and points: Bresenham against the floating-point DDA reference, GL's diamond-exit
// rule (half-open ends, strips without double pixels), wide lines, point sizes, polygon mode.

#include <gtest/gtest.h>

#include <random>
#include <set>

#include "programs.hpp"
#include "vc/pipeline/line_raster.hpp"
#include "vc/pipeline/point_raster.hpp"

namespace vc::pipeline::test {
namespace {

using Pixels = std::vector<std::pair<int, int>>;

TEST(Lines, BresenhamAgreesWithTheDdaReference) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> c(-40, 40);
  for (int i = 0; i < 5000; ++i) {
    const int x0 = c(rng), y0 = c(rng), x1 = c(rng), y1 = c(rng);
    Pixels a, b;
    bresenham_line(x0, y0, x1, y1, [&](int x, int y) { a.push_back({x, y}); });
    dda_line(x0, y0, x1, y1, [&](int x, int y) { b.push_back({x, y}); });
    ASSERT_EQ(a, b) << x0 << "," << y0 << " -> " << x1 << "," << y1;
    ASSERT_EQ(int(a.size()), std::max(std::abs(x1 - x0), std::abs(y1 - y0)) + 1);
  }
}

TEST(Lines, BresenhamOctants) {
  Pixels p;
  bresenham_line(0, 0, 5, 2, [&](int x, int y) { p.push_back({x, y}); });
  // y = 0.4 x: 0, 0.4, 0.8, 1.2, 1.6, 2.0 rounded: 0 0 1 1 2 2
  const Pixels want = {{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}, {5, 2}};
  EXPECT_EQ(p, want);
  p.clear();
  bresenham_line(0, 0, -2, -5, [&](int x, int y) { p.push_back({x, y}); });
  EXPECT_EQ(p.size(), 6u);
  EXPECT_EQ(p.back(), std::make_pair(-2, -5));
}

std::vector<ColourVertex> window_points(std::initializer_list<Vec2> pts, float w, float h) {
  std::vector<ColourVertex> v;
  for (Vec2 p : pts) v.push_back({clip_from_window(p.x, p.y, 0, w, h), Vec4(1)});
  return v;
}

TEST(Lines, DiamondExitHalfOpen) {
  Framebuffer fb(20, 10);
  fb.enable_overdraw(true);
  DrawState s = full_viewport(20, 10);
  s.topology = Topology::Lines;
  draw_vec<ColourProgram>(fb, s, window_points({{2.5f, 4.5f}, {12.5f, 4.5f}}, 20, 10));
  // Columns whose centre lies in [2.5, 12.5): 2..11 in row 4 — the last pixel is not drawn.
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 20; ++x)
      EXPECT_EQ(fb.overdraw()[y * 20 + x], (y == 4 && x >= 2 && x <= 11) ? 1 : 0) << x << "," << y;
}

TEST(Lines, StripDrawsSharedVerticesOnce) {
  // A zig-zag of x-major segments (and one of y-major ones): each joint pixel drawn once.
  // (Known deviation, see line_raster.hpp: where an x-major meets a y-major segment the joint
  // pixel can be drawn twice.)
  for (bool x_major : {true, false}) {
    Framebuffer fb(40, 40);
    fb.enable_overdraw(true);
    DrawState s = full_viewport(40, 40);
    s.topology = Topology::LineStrip;
    std::vector<ColourVertex> v;
    const Vec2 pts[5] = {{2.3f, 5.6f}, {12.7f, 9.1f}, {21.2f, 3.3f}, {30.9f, 11.8f}, {38.4f, 7.2f}};
    for (Vec2 p : pts) {
      const Vec2 q = x_major ? p : Vec2(p.y, p.x);
      v.push_back({clip_from_window(q.x, q.y, 0, 40, 40), Vec4(1)});
    }
    draw_vec<ColourProgram>(fb, s, v);
    int drawn = 0;
    for (int i = 0; i < 1600; ++i) {
      EXPECT_LE(fb.overdraw()[i], 1) << i;
      drawn += fb.overdraw()[i];
    }
    // Columns with centres in [2.3, 38.4): 2..37 (36), one pixel each.
    EXPECT_EQ(drawn, 36);
  }
}

TEST(Lines, WideLineDrawsWidthPixelsPerColumn) {
  Framebuffer fb(20, 20);
  fb.enable_overdraw(true);
  DrawState s = full_viewport(20, 20);
  s.topology = Topology::Lines;
  s.line_width = 3;
  draw_vec<ColourProgram>(fb, s, window_points({{2.f, 10.2f}, {18.f, 10.2f}}, 20, 20));
  for (int x = 2; x < 18; ++x) {
    int n = 0;
    for (int y = 0; y < 20; ++y) n += fb.overdraw()[y * 20 + x];
    EXPECT_EQ(n, 3) << x;
    EXPECT_EQ(fb.overdraw()[9 * 20 + x] + fb.overdraw()[10 * 20 + x] + fb.overdraw()[11 * 20 + x],
              3);
  }
}

TEST(Lines, VaryingsInterpolateAlongTheLine) {
  FramebufferDesc d{20, 4, {ColourFormat::RGBA32F}, false, false};
  Framebuffer fb(d);
  DrawState s = full_viewport(20, 4);
  s.topology = Topology::Lines;
  std::vector<ColourVertex> v = {{clip_from_window(0.f, 2.5f, 0, 20, 4), Vec4(0, 0, 0, 1)},
                                 {clip_from_window(20.f, 2.5f, 0, 20, 4), Vec4(1, 0, 0, 1)}};
  draw_vec<ColourProgram>(fb, s, v);
  for (int x = 0; x < 20; ++x)
    EXPECT_NEAR(fb.colour32(0)[(2 * 20 + x) * 4], (x + 0.5f) / 20, 1e-6f);
}

TEST(Points, SizesAndPlacement) {
  EXPECT_EQ(point_square(3.7f, 3.2f, 1).x0, 3);
  const auto r3 = point_square(3.7f, 3.2f, 3);
  EXPECT_EQ(r3.x0, 2);
  EXPECT_EQ(r3.x1, 4);
  const auto r2 = point_square(3.7f, 3.2f, 2);  // centred on the nearest corner (4, 3)
  EXPECT_EQ(r2.x0, 3);
  EXPECT_EQ(r2.x1, 4);
  EXPECT_EQ(r2.y0, 2);
  EXPECT_EQ(r2.y1, 3);

  Framebuffer fb(16, 16);
  fb.enable_overdraw(true);
  DrawState s = full_viewport(16, 16);
  s.topology = Topology::Points;
  s.point_size = 4;
  draw_vec<ColourProgram>(fb, s, window_points({{8.f, 8.f}, {-5.f, 3.f}}, 16, 16));
  int n = 0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      n += fb.overdraw()[y * 16 + x];
      if (fb.overdraw()[y * 16 + x]) {
        EXPECT_TRUE(x >= 6 && x <= 9 && y >= 6 && y <= 9);
      }
    }
  EXPECT_EQ(n, 16);  // the point outside the view volume is dropped
}

TEST(PolygonMode, LineModeDrawsOnlyPolygonEdges) {
  // A quad in line mode: its four edges, not the diagonal.
  Framebuffer fb(32, 32);
  fb.enable_overdraw(true);
  DrawState s = full_viewport(32, 32);
  s.topology = Topology::Quads;
  s.polygon_mode = PolygonMode::Line;
  draw_vec<ColourProgram>(
      fb, s, window_points({{4.5f, 4.5f}, {27.5f, 4.5f}, {27.5f, 27.5f}, {4.5f, 27.5f}}, 32, 32));
  EXPECT_EQ(fb.overdraw()[16 * 32 + 16], 0);  // centre: no diagonal
  EXPECT_EQ(fb.overdraw()[4 * 32 + 16], 1);   // bottom edge
  EXPECT_EQ(fb.overdraw()[16 * 32 + 4], 1);   // left edge
}

}  // namespace
}  // namespace vc::pipeline::test
