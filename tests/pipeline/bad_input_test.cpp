// Bad input gives vc::Error naming the operation and the argument; nothing is drawn.

#include <gtest/gtest.h>

#include <limits>

#include "programs.hpp"

namespace vc::pipeline::test {
namespace {

const std::vector<ColourVertex> kTri = {
    {Vec4(-1, -1, 0, 1), Vec4(1)}, {Vec4(1, -1, 0, 1), Vec4(1)}, {Vec4(0, 1, 0, 1), Vec4(1)}};

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(BadInput, IndexOutOfRange) {
  Framebuffer fb(16, 16);
  fb.enable_overdraw(true);
  const std::vector<std::uint32_t> idx = {0, 1, 3};
  const std::string m = error_of([&] {
    draw_indexed(fb, full_viewport(16, 16), ColourProgram{}, std::span<const ColourVertex>(kTri),
                 std::span<const std::uint32_t>(idx), {});
  });
  EXPECT_NE(m.find("pipeline::draw"), std::string::npos) << m;
  EXPECT_NE(m.find("indices"), std::string::npos) << m;
  const std::vector<std::uint16_t> idx16 = {0, 1, 65535};
  EXPECT_THROW(
      draw_indexed(fb, full_viewport(16, 16), ColourProgram{}, std::span<const ColourVertex>(kTri),
                   std::span<const std::uint16_t>(idx16), {}),
      Error);
  for (int i = 0; i < 256; ++i) EXPECT_EQ(fb.overdraw()[i], 0);
}

TEST(BadInput, ZeroSizeOrNonFiniteViewport) {
  Framebuffer fb(16, 16);
  DrawState s = full_viewport(16, 16);
  s.viewport.width = 0;
  EXPECT_NE(error_of([&] { draw_vec<ColourProgram>(fb, s, kTri); }).find("viewport"),
            std::string::npos);
  s = full_viewport(16, 16);
  s.viewport.height = -3;
  EXPECT_THROW(draw_vec<ColourProgram>(fb, s, kTri), Error);
  s = full_viewport(16, 16);
  s.viewport.x = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(draw_vec<ColourProgram>(fb, s, kTri), Error);
  s = full_viewport(16, 16);
  s.viewport.width = 1e9f;
  EXPECT_THROW(draw_vec<ColourProgram>(fb, s, kTri), Error);
}

TEST(BadInput, OtherState) {
  Framebuffer fb(16, 16);
  DrawState s = full_viewport(16, 16);
  s.line_width = 0;
  EXPECT_THROW(draw_vec<ColourProgram>(fb, s, kTri), Error);
  s = full_viewport(16, 16);
  s.point_size = std::numeric_limits<float>::infinity();
  EXPECT_THROW(draw_vec<ColourProgram>(fb, s, kTri), Error);
  s = full_viewport(16, 16);
  s.clip_planes.assign(9, Vec4(0, 0, 0, 1));
  EXPECT_THROW(draw_vec<ColourProgram>(fb, s, kTri), Error);
  s = full_viewport(16, 16);
  s.scissor = Rect{0, 0, -1, 4};
  EXPECT_THROW(draw_vec<ColourProgram>(fb, s, kTri), Error);
}

struct TooManyVaryings {
  struct Uniforms {};
  struct Varyings {
    float v[65];
  };
  static constexpr bool may_discard = false;
  static constexpr bool writes_depth = false;
  Vec4 vertex(const ColourVertex& in, Varyings&, const Uniforms&) const { return in.position; }
  bool fragment(const Varyings&, FragmentContext<Varyings>&, const Uniforms&, Vec4&) const {
    return true;
  }
};

TEST(BadInput, TooManyVaryings) {
  Framebuffer fb(16, 16);
  const std::string m =
      error_of([&] { draw_vec<TooManyVaryings>(fb, full_viewport(16, 16), kTri); });
  EXPECT_NE(m.find("Varyings"), std::string::npos) << m;
}

TEST(BadInput, FramebufferSizes) {
  EXPECT_THROW(Framebuffer(0, 10), Error);
  EXPECT_THROW(Framebuffer(10, -1), Error);
  EXPECT_THROW(Framebuffer(100000, 10), Error);
  FramebufferDesc d{8, 8, std::vector<ColourFormat>(5, ColourFormat::RGBA8), true, true};
  EXPECT_THROW(Framebuffer{d}, Error);
  FramebufferDesc nodepth{8, 8, {ColourFormat::RGBA8}, false, false};
  Framebuffer fb(nodepth);
  EXPECT_THROW(fb.read_depth(), Error);
  EXPECT_THROW(fb.clear_stencil(1), Error);
  EXPECT_THROW(fb.read_colour_u8(1), Error);
}

TEST(BadInput, HugeCoordinatesAreClippedNotOverflowed) {
  // Vertices far outside the guard band (±1024 w here): clipping brings them in; the fixed-point
  // edge functions never see them.
  Framebuffer fb(64, 64);
  fb.enable_overdraw(true);
  const std::vector<ColourVertex> v = {{Vec4(-1e5f, -1e5f, 0, 1), Vec4(1)},
                                       {Vec4(1e5f, -1e5f, 0, 1), Vec4(1)},
                                       {Vec4(0, 1e5f, 0, 1), Vec4(1)}};
  draw_vec<ColourProgram>(fb, full_viewport(64, 64), v);
  int once = 0;
  for (int i = 0; i < 64 * 64; ++i) once += fb.overdraw()[i] == 1;
  EXPECT_EQ(once, 64 * 64);
  // At 1e30 float clipping cannot place the new vertices (their spacing is 1e23): what is drawn
  // is unspecified, but nothing overflows, crashes or is drawn twice.
  fb.clear_overdraw();
  const std::vector<ColourVertex> w = {{Vec4(-1e30f, -1e30f, 0, 1), Vec4(1)},
                                       {Vec4(1e30f, -1e30f, 0, 1), Vec4(1)},
                                       {Vec4(0, 1e30f, 0, 1), Vec4(1)}};
  draw_vec<ColourProgram>(fb, full_viewport(64, 64), w);
  for (int i = 0; i < 64 * 64; ++i) EXPECT_LE(fb.overdraw()[i], 1);
}

}  // namespace
}  // namespace vc::pipeline::test
