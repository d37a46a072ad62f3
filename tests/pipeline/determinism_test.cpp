// Thread-count determinism: the same frame at 1, 2 and 7 threads gives identical bytes (colour,
// depth, stencil), with blending (order-dependent) and many triangles crossing tile edges.

#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "programs.hpp"
#include "vc/core/parallel.hpp"

namespace vc::pipeline::test {
namespace {

struct Frame3 {
  std::vector<u8> colour;
  std::vector<float> depth;
  std::vector<u8> stencil;
};

Frame3 render(int threads, int triangles = 3000) {
  set_threads(threads);
  const int W = 333, H = 250;
  Framebuffer fb(W, H);
  fb.clear_colour({0.1f, 0.1f, 0.1f, 1.f});
  std::mt19937 rng(77);
  std::uniform_real_distribution<float> p(-1.2f, 1.2f), z(-0.9f, 0.9f), c(0.f, 1.f);
  std::vector<ColourVertex> v;
  for (int i = 0; i < triangles; ++i) {
    const float cx = p(rng), cy = p(rng), cz = z(rng);
    const float s = 0.02f + 0.3f * c(rng) * c(rng);
    for (int k = 0; k < 3; ++k)
      v.push_back({Vec4(cx + s * (c(rng) - 0.5f), cy + s * (c(rng) - 0.5f), cz + 0.1f * c(rng), 1),
                   Vec4(c(rng), c(rng), c(rng), 0.5f)});
  }
  DrawState s = full_viewport(W, H);
  s.depth_test = true;
  s.depth_func = CompareFunc::LessEqual;
  s.blend.enabled = true;
  s.blend.src_rgb = BlendFactor::SrcAlpha;
  s.blend.dst_rgb = BlendFactor::OneMinusSrcAlpha;
  s.stencil.enabled = true;
  s.stencil.pass = StencilOp::IncrementWrap;
  draw_vec<ColourProgram>(fb, s, v);
  s.topology = Topology::Lines;
  draw_vec<ColourProgram>(fb, s, v);
  // Indexed, every third vertex unreferenced: the vertex stage shades only the others.
  std::vector<std::uint32_t> idx;
  for (std::uint32_t i = 0; i + 4 < v.size(); i += 3) idx.insert(idx.end(), {i, i + 1, i + 4});
  s.topology = Topology::Triangles;
  s.blend.enabled = false;
  draw_indexed(fb, s, ColourProgram{}, std::span<const ColourVertex>(v),
               std::span<const std::uint32_t>(idx), ColourProgram::Uniforms{});
  Frame3 f;
  f.colour.assign(fb.colour8(0), fb.colour8(0) + W * H * 4);
  f.depth.assign(fb.depth(), fb.depth() + W * H);
  f.stencil.assign(fb.stencil(), fb.stencil() + W * H);
  set_threads(0);
  return f;
}

// A draw reuses the memory of earlier draws on its thread (detail::DrawScratch): what a
// larger, different draw left behind must change no byte of the next.
TEST(Determinism, MemoryKeptFromEarlierDrawsChangesNothing) {
  release_draw_memory();
  const Frame3 fresh = render(1, 400);
  render(1, 3000);
  const Frame3 reused = render(1, 400);
  EXPECT_TRUE(fresh.colour == reused.colour);
  EXPECT_EQ(std::memcmp(fresh.depth.data(), reused.depth.data(), fresh.depth.size() * 4), 0);
  EXPECT_TRUE(fresh.stencil == reused.stencil);
}

TEST(Determinism, IdenticalBytesAt1_2_7Threads) {
  const Frame3 a = render(1), b = render(2), c = render(7);
  EXPECT_TRUE(a.colour == b.colour && a.colour == c.colour);
  EXPECT_EQ(std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * 4), 0);
  EXPECT_EQ(std::memcmp(a.depth.data(), c.depth.data(), a.depth.size() * 4), 0);
  EXPECT_TRUE(a.stencil == b.stencil && a.stencil == c.stencil);
  // The frame is not trivial: many pixels were blended more than once.
  int multi = 0;
  for (u8 s : a.stencil) multi += s > 1;
  EXPECT_GT(multi, 1000);
}

}  // namespace
}  // namespace vc::pipeline::test
