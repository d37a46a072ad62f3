// Fill rule: a mesh without T-junctions covers each pixel exactly once (counted with the
// overdraw counter), also along tile edges; shared edges are never drawn twice or missed.

#include <gtest/gtest.h>

#include <random>

#include "programs.hpp"

namespace vc::pipeline::test {
namespace {

// A grid of (n+1)² jittered vertices over [x0, x1] × [y0, y1] in window space, two triangles
// per cell, diagonals in alternating directions.
std::vector<ColourVertex> jittered_grid(int n, float x0, float y0, float x1, float y1,
                                        std::uint32_t seed, float w_vp, float h_vp,
                                        bool snap_to_centres = false) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> jitter(-0.2f, 0.2f);
  std::vector<Vec2> p((n + 1) * (n + 1));
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      float x = x0 + (x1 - x0) * float(i) / float(n);
      float y = y0 + (y1 - y0) * float(j) / float(n);
      const bool inner = i > 0 && i < n && j > 0 && j < n;
      const float cell = (x1 - x0) / float(n);
      if (inner) {
        x += jitter(rng) * cell;
        y += jitter(rng) * cell;
      }
      if (snap_to_centres) {  // put vertices on pixel centres: many samples exactly on edges
        x = std::floor(x) + 0.5f;
        y = std::floor(y) + 0.5f;
      }
      p[std::size_t(j * (n + 1) + i)] = {x, y};
    }
  std::vector<ColourVertex> tris;
  auto V = [&](int i, int j) {
    const Vec2 q = p[std::size_t(j * (n + 1) + i)];
    return ColourVertex{clip_from_window(q.x, q.y, 0.f, w_vp, h_vp), Vec4(1.f)};
  };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if ((i + j) % 2) {
        tris.insert(tris.end(), {V(i, j), V(i + 1, j), V(i + 1, j + 1)});
        tris.insert(tris.end(), {V(i, j), V(i + 1, j + 1), V(i, j + 1)});
      } else {
        tris.insert(tris.end(), {V(i, j), V(i + 1, j), V(i, j + 1)});
        tris.insert(tris.end(), {V(i + 1, j), V(i + 1, j + 1), V(i, j + 1)});
      }
    }
  return tris;
}

void expect_each_covered_once(const Framebuffer& fb, int x0, int y0, int x1, int y1) {
  const Image<u16> od = fb.read_overdraw();
  int wrong = 0;
  for (Index y = 0; y < fb.height(); ++y)
    for (Index x = 0; x < fb.width(); ++x) {
      const Index wy = fb.height() - 1 - y;  // image row -> window y
      const bool inside = x >= x0 && x <= x1 && wy >= y0 && wy <= y1;
      const int expect = inside ? 1 : 0;
      if (od.at(x, y) != expect && wrong++ < 10)
        ADD_FAILURE() << "pixel (" << x << ", " << wy << ") covered " << od.at(x, y)
                      << " times, expected " << expect;
    }
  EXPECT_EQ(wrong, 0);
}

TEST(FillRule, JitteredMeshCoversEachPixelOnce) {
  // The mesh spans window [0, 200] × [0, 150]: pixels 0..199 × 0..149; tiles of 64 cut it.
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    Framebuffer fb(256, 192);
    fb.enable_overdraw(true);
    const auto tris = jittered_grid(17, 0.f, 0.f, 200.f, 150.f, seed, 256, 192);
    draw_vec<ColourProgram>(fb, full_viewport(256, 192), tris);
    expect_each_covered_once(fb, 0, 0, 199, 149);
  }
}

TEST(FillRule, VerticesOnPixelCentresCoverEachPixelOnce) {
  // Vertices at pixel centres put many samples exactly on shared edges: the top-left rule
  // must give each to exactly one triangle. The boundary passes through centres too: pixels
  // on the left and bottom boundary are in, right and top out.
  Framebuffer fb(256, 192);
  fb.enable_overdraw(true);
  const auto tris = jittered_grid(12, 10.f, 10.f, 190.f, 130.f, 7u, 256, 192, true);
  draw_vec<ColourProgram>(fb, full_viewport(256, 192), tris);
  expect_each_covered_once(fb, 10, 10, 189, 129);
}

TEST(FillRule, FanAroundTileCornerCoversOnce) {
  // Triangles fanned around the tile corner (64, 64) with vertices on pixel centres.
  Framebuffer fb(128, 128);
  fb.enable_overdraw(true);
  std::vector<ColourVertex> tris;
  const Vec2 ring[8] = {{20, 20},   {64, 10},  {110, 20}, {118, 64},
                        {110, 110}, {64, 118}, {20, 110}, {10, 64}};
  auto V = [](Vec2 p) { return ColourVertex{clip_from_window(p.x, p.y, 0, 128, 128), Vec4(1)}; };
  for (int i = 0; i < 8; ++i)
    tris.insert(tris.end(), {V({64.5f, 64.5f}), V(ring[i]), V(ring[(i + 1) % 8])});
  draw_vec<ColourProgram>(fb, full_viewport(128, 128), tris);
  const Image<u16> od = fb.read_overdraw();
  int twice = 0, covered = 0;
  for (Index y = 0; y < 128; ++y)
    for (Index x = 0; x < 128; ++x) {
      twice += od.at(x, y) > 1;
      covered += od.at(x, y) == 1;
    }
  EXPECT_EQ(twice, 0);
  EXPECT_GT(covered, 8000);
  // No hole inside the convex ring: every pixel centre strictly inside is covered.
  EXPECT_EQ(od.at(64, 127 - 64), 1);
  EXPECT_EQ(od.at(63, 127 - 63), 1);
  EXPECT_EQ(od.at(64, 127 - 63), 1);
}

TEST(FillRule, TopLeftRuleOnAxisAlignedSquare) {
  // A square with corners on pixel centres: [2.5, 6.5]²: centres 2.5..5.5 inside (left/bottom
  // edges owned), 6.5 on the right/top edges not.
  Framebuffer fb(10, 10);
  fb.enable_overdraw(true);
  auto V = [](float x, float y) {
    return ColourVertex{clip_from_window(x, y, 0, 10, 10), Vec4(1)};
  };
  std::vector<ColourVertex> q = {V(2.5f, 2.5f), V(6.5f, 2.5f), V(6.5f, 6.5f),
                                 V(2.5f, 2.5f), V(6.5f, 6.5f), V(2.5f, 6.5f)};
  draw_vec<ColourProgram>(fb, full_viewport(10, 10), q);
  expect_each_covered_once(fb, 2, 2, 5, 5);
}

}  // namespace
}  // namespace vc::pipeline::test
