// Fragment operations: depth functions and mask, polygon offset, stencil test and operations,
// blend factors and equations (against the formulas, on an RGBA32F target so no rounding
// hides a wrong factor), colour mask, scissor, several viewports in one frame.

#include <gtest/gtest.h>

#include <cmath>

#include "programs.hpp"
#include "vc/pipeline/fragment_ops.hpp"
#include "vc/pipeline/triangle_setup.hpp"

namespace vc::pipeline::test {
namespace {

// A window-space rectangle [x0, x1] × [y0, y1] at window depth z (viewport 0..w × 0..h,
// depth range [0, 1]) as two triangles.
std::vector<ColourVertex> rect(float x0, float y0, float x1, float y1, float z, Vec4 c, float w,
                               float h) {
  const float zn = 2.f * z - 1.f;
  auto V = [&](float x, float y) { return ColourVertex{clip_from_window(x, y, zn, w, h), c}; };
  return {V(x0, y0), V(x1, y0), V(x1, y1), V(x0, y0), V(x1, y1), V(x0, y1)};
}

TEST(FragmentOps, AllEightDepthFunctions) {
  const CompareFunc funcs[8] = {CompareFunc::Never,        CompareFunc::Less,
                                CompareFunc::Equal,        CompareFunc::LessEqual,
                                CompareFunc::Greater,      CompareFunc::NotEqual,
                                CompareFunc::GreaterEqual, CompareFunc::Always};
  const float zs[3] = {0.25f, 0.5f, 0.75f};
  for (CompareFunc f : funcs) {
    for (bool mask : {true, false}) {
      Framebuffer fb(30, 10);
      fb.clear_colour({0, 0, 0, 0});
      fb.clear_depth(0.5f);
      DrawState s = full_viewport(30, 10);
      s.depth_test = true;
      s.depth_func = f;
      s.depth_write = mask;
      for (int i = 0; i < 3; ++i) {
        const auto r = rect(float(i * 10), 0, float(i * 10 + 10), 10, zs[i], Vec4(1), 30, 10);
        draw_vec<ColourProgram>(fb, s, r);
      }
      for (int i = 0; i < 3; ++i) {
        const Index p = 5 * 30 + i * 10 + 5;
        const bool pass = compare(f, zs[i], 0.5f);
        EXPECT_EQ(fb.colour8(0)[p * 4], pass ? 255 : 0) << int(f) << " strip " << i;
        EXPECT_FLOAT_EQ(fb.depth()[p], pass && mask ? zs[i] : 0.5f) << int(f) << " strip " << i;
      }
    }
  }
}

TEST(FragmentOps, DepthTestDisabledNeverWritesDepth) {
  Framebuffer fb(10, 10);
  fb.clear_depth(0.5f);
  DrawState s = full_viewport(10, 10);
  s.depth_test = false;
  draw_vec<ColourProgram>(fb, s, rect(0, 0, 10, 10, 0.9f, Vec4(1), 10, 10));
  EXPECT_EQ(fb.colour8(0)[(5 * 10 + 5) * 4], 255);
  EXPECT_FLOAT_EQ(fb.depth()[5 * 10 + 5], 0.5f);  // GL: no depth writes without the test
}

TEST(FragmentOps, PolygonOffsetRemovesZFighting) {
  // Two coplanar perspective quads triangulated differently: without offset the second (blue)
  // loses or wins pixel by pixel (z-fighting); with glPolygonOffset(-1, -1) it wins everywhere.
  const Mat4 proj = frustum(-0.5f, 0.5f, -0.5f, 0.5f, 1.f, 100.f);
  const Vec4 p[4] = {{-3, -1, -2, 1}, {3, -1, -2, 1}, {3, -1, -60, 1}, {-3, -1, -60, 1}};
  const Vec4 red(1, 0, 0, 1), blue(0, 0, 1, 1);
  const std::vector<ColourVertex> a = {{p[0], red}, {p[1], red}, {p[2], red},
                                       {p[0], red}, {p[2], red}, {p[3], red}};
  const std::vector<ColourVertex> b = {{p[0], blue}, {p[1], blue}, {p[3], blue},
                                       {p[1], blue}, {p[2], blue}, {p[3], blue}};
  auto count_red = [&](bool offset) {
    Framebuffer fb(128, 128);
    fb.clear_colour({0, 0, 0, 0});
    fb.clear_depth(1.f);
    DrawState s = full_viewport(128, 128);
    s.depth_test = true;
    draw_vec<MatrixProgram>(fb, s, a, {proj});
    s.polygon_offset = offset;
    s.offset_factor = -1.f;
    s.offset_units = -1.f;
    draw_vec<MatrixProgram>(fb, s, b, {proj});
    int red_px = 0, drawn = 0;
    for (int i = 0; i < 128 * 128; ++i) {
      red_px += fb.colour8(0)[i * 4] == 255;
      drawn += fb.colour8(0)[i * 4 + 3] == 255;
    }
    EXPECT_GT(drawn, 3000);
    return red_px;
  };
  EXPECT_GT(count_red(false), 100);  // z-fighting: red shows through in many places
  EXPECT_EQ(count_red(true), 0);
}

TEST(FragmentOps, PolygonOffsetFormula) {
  // z = 0.5 + 0.001 x: slope 0.001 per pixel in x, 0 in y; r for z in [0.5, 1): 2^-24.
  const WindowVertex v[3] = {{0, 0, 0.5f, 1}, {100, 0, 0.6f, 1}, {0, 100, 0.5f, 1}};
  EXPECT_NEAR(polygon_offset(v, 2.f, 0.f), 0.002f, 1e-7f);
  EXPECT_FLOAT_EQ(polygon_offset(v, 0.f, 3.f), 3.f * std::ldexp(1.f, -24));
}

TEST(FragmentOps, StencilMasksASecondDraw) {
  Framebuffer fb(20, 10);
  fb.clear_colour({0, 0, 0, 0});
  fb.clear_stencil(0);
  DrawState s = full_viewport(20, 10);
  s.stencil.enabled = true;
  s.stencil.func = CompareFunc::Always;
  s.stencil.ref = 1;
  s.stencil.pass = StencilOp::Replace;
  s.colour_mask = {false, false, false, false};
  draw_vec<ColourProgram>(fb, s, rect(0, 0, 10, 10, 0.5f, Vec4(1), 20, 10));  // left half
  s.colour_mask = {true, true, true, true};
  s.stencil.func = CompareFunc::Equal;
  s.stencil.pass = StencilOp::Increment;
  draw_vec<ColourProgram>(fb, s, rect(0, 0, 20, 10, 0.5f, Vec4(1), 20, 10));
  for (int x = 0; x < 20; ++x) {
    EXPECT_EQ(fb.colour8(0)[(5 * 20 + x) * 4], x < 10 ? 255 : 0) << x;
    EXPECT_EQ(fb.stencil()[5 * 20 + x], x < 10 ? 2 : 0) << x;
  }
}

TEST(FragmentOps, StencilOperations) {
  StencilState s;
  s.ref = 0x5a;
  s.write_mask = 0xff;
  EXPECT_EQ(stencil_update(s, StencilOp::Keep, 7), 7);
  EXPECT_EQ(stencil_update(s, StencilOp::Zero, 7), 0);
  EXPECT_EQ(stencil_update(s, StencilOp::Replace, 7), 0x5a);
  EXPECT_EQ(stencil_update(s, StencilOp::Increment, 255), 255);
  EXPECT_EQ(stencil_update(s, StencilOp::IncrementWrap, 255), 0);
  EXPECT_EQ(stencil_update(s, StencilOp::Decrement, 0), 0);
  EXPECT_EQ(stencil_update(s, StencilOp::DecrementWrap, 0), 255);
  EXPECT_EQ(stencil_update(s, StencilOp::Invert, 0x0f), 0xf0);
  s.write_mask = 0x0f;  // only the low nibble changes
  EXPECT_EQ(stencil_update(s, StencilOp::Invert, 0x35), 0x3a);
  s.func = CompareFunc::Less;
  s.read_mask = 0xf0;  // (0x5a & 0xf0) < (stored & 0xf0)
  EXPECT_TRUE(stencil_test(s, 0x60));
  EXPECT_FALSE(stencil_test(s, 0x5f));
}

TEST(FragmentOps, StencilDepthFailAndFailOps) {
  Framebuffer fb(10, 10);
  fb.clear_depth(0.5f);
  fb.clear_stencil(10);
  DrawState s = full_viewport(10, 10);
  s.depth_test = true;
  s.stencil.enabled = true;
  s.stencil.func = CompareFunc::Always;
  s.stencil.depth_fail = StencilOp::Decrement;
  s.stencil.pass = StencilOp::Increment;
  draw_vec<ColourProgram>(fb, s, rect(0, 0, 5, 10, 0.75f, Vec4(1), 10, 10));   // depth fails
  draw_vec<ColourProgram>(fb, s, rect(5, 0, 10, 10, 0.25f, Vec4(1), 10, 10));  // passes
  EXPECT_EQ(fb.stencil()[55 - 3], 9);
  EXPECT_EQ(fb.stencil()[55 + 2], 11);
  s.stencil.func = CompareFunc::Never;
  s.stencil.fail = StencilOp::Zero;
  draw_vec<ColourProgram>(fb, s, rect(0, 0, 10, 10, 0.1f, Vec4(1), 10, 10));
  EXPECT_EQ(fb.stencil()[55], 0);
}

// The blend factor by its definition (GL 1.4 table 4.2), in double.
double factor_ref(BlendFactor f, int ch, const double s[4], const double d[4], const double k[4]) {
  switch (f) {
    case BlendFactor::Zero:
      return 0;
    case BlendFactor::One:
      return 1;
    case BlendFactor::SrcColour:
      return s[ch];
    case BlendFactor::OneMinusSrcColour:
      return 1 - s[ch];
    case BlendFactor::DstColour:
      return d[ch];
    case BlendFactor::OneMinusDstColour:
      return 1 - d[ch];
    case BlendFactor::SrcAlpha:
      return s[3];
    case BlendFactor::OneMinusSrcAlpha:
      return 1 - s[3];
    case BlendFactor::DstAlpha:
      return d[3];
    case BlendFactor::OneMinusDstAlpha:
      return 1 - d[3];
    case BlendFactor::ConstantColour:
      return k[ch];
    case BlendFactor::OneMinusConstantColour:
      return 1 - k[ch];
    case BlendFactor::ConstantAlpha:
      return k[3];
    case BlendFactor::OneMinusConstantAlpha:
      return 1 - k[3];
    case BlendFactor::SrcAlphaSaturate:
      return ch == 3 ? 1 : std::min(s[3], 1 - d[3]);
  }
  return -1;
}

TEST(FragmentOps, BlendFactorsAndEquationsMatchTheirDefinitions) {
  const double src[4] = {0.8, 0.3, 0.55, 0.6}, dst[4] = {0.2, 0.9, 0.4, 0.3},
               k[4] = {0.1, 0.7, 0.25, 0.45};
  const BlendEquation eqs[5] = {BlendEquation::Add, BlendEquation::Subtract,
                                BlendEquation::ReverseSubtract, BlendEquation::Min,
                                BlendEquation::Max};
  int cases = 0;
  for (int sf = 0; sf <= int(BlendFactor::SrcAlphaSaturate); ++sf)
    for (int df = 0; df <= int(BlendFactor::SrcAlphaSaturate); ++df)
      for (BlendEquation eq : eqs) {
        if ((eq == BlendEquation::Min || eq == BlendEquation::Max) && (sf > 0 || df > 0)) continue;
        FramebufferDesc d{4, 4, {ColourFormat::RGBA32F}, false, false};
        Framebuffer fb(d);
        fb.clear_colour({float(dst[0]), float(dst[1]), float(dst[2]), float(dst[3])});
        DrawState s = full_viewport(4, 4);
        s.blend.enabled = true;
        s.blend.src_rgb = s.blend.src_alpha = BlendFactor(sf);
        s.blend.dst_rgb = s.blend.dst_alpha = BlendFactor(df);
        s.blend.equation_rgb = s.blend.equation_alpha = eq;
        s.blend.constant = Vec4(float(k[0]), float(k[1]), float(k[2]), float(k[3]));
        draw_vec<ColourProgram>(
            fb, s,
            rect(0, 0, 4, 4, 0.5f, Vec4(float(src[0]), float(src[1]), float(src[2]), float(src[3])),
                 4, 4));
        for (int ch = 0; ch < 4; ++ch) {
          const double fs = factor_ref(BlendFactor(sf), ch, src, dst, k);
          const double fd = factor_ref(BlendFactor(df), ch, src, dst, k);
          double want = 0;
          switch (eq) {
            case BlendEquation::Add:
              want = src[ch] * fs + dst[ch] * fd;
              break;
            case BlendEquation::Subtract:
              want = src[ch] * fs - dst[ch] * fd;
              break;
            case BlendEquation::ReverseSubtract:
              want = dst[ch] * fd - src[ch] * fs;
              break;
            case BlendEquation::Min:
              want = std::min(src[ch], dst[ch]);
              break;
            case BlendEquation::Max:
              want = std::max(src[ch], dst[ch]);
              break;
          }
          ASSERT_NEAR(fb.colour32(0)[(1 * 4 + 1) * 4 + ch], want, 1e-6)
              << "src " << sf << " dst " << df << " eq " << int(eq) << " ch " << ch;
        }
        ++cases;
      }
  EXPECT_EQ(cases, 15 * 15 * 3 + 2);
}

TEST(FragmentOps, SeparateAlphaBlendAndRgba8Rounding) {
  // RGBA8: c = round(255 · (0.6 · src + 0.4 · dst)) with src, dst = stored / 255.
  Framebuffer fb(4, 4);
  fb.clear_colour({100 / 255.f, 200 / 255.f, 50 / 255.f, 1.f});
  DrawState s = full_viewport(4, 4);
  s.blend.enabled = true;
  s.blend.src_rgb = BlendFactor::SrcAlpha;
  s.blend.dst_rgb = BlendFactor::OneMinusSrcAlpha;
  s.blend.src_alpha = BlendFactor::Zero;
  s.blend.dst_alpha = BlendFactor::One;
  draw_vec<ColourProgram>(fb, s, rect(0, 0, 4, 4, 0.5f, Vec4(1.f, 0.f, 0.5f, 0.6f), 4, 4));
  const u8* p = fb.colour8(0) + (1 * 4 + 1) * 4;
  EXPECT_EQ(p[0], u8(std::lround(255 * (0.6 + 0.4 * 100 / 255.0))));
  EXPECT_EQ(p[1], u8(std::lround(255 * (0.4 * 200 / 255.0))));
  EXPECT_EQ(p[2], u8(std::lround(255 * (0.6 * 0.5 + 0.4 * 50 / 255.0))));
  EXPECT_EQ(p[3], 255);
}

TEST(FragmentOps, ColourMaskKeepsMaskedChannels) {
  Framebuffer fb(4, 4);
  fb.clear_colour({0.2f, 0.4f, 0.6f, 0.8f});
  DrawState s = full_viewport(4, 4);
  s.colour_mask = {true, false, true, false};
  draw_vec<ColourProgram>(fb, s, rect(0, 0, 4, 4, 0.5f, Vec4(1, 1, 1, 1), 4, 4));
  const u8* p = fb.colour8(0) + 5 * 4;
  EXPECT_EQ(p[0], 255);
  EXPECT_EQ(p[1], unorm8_from_float(0.4f));
  EXPECT_EQ(p[2], 255);
  EXPECT_EQ(p[3], unorm8_from_float(0.8f));
}

TEST(FragmentOps, ScissorLimitsDrawing) {
  Framebuffer fb(100, 80);
  fb.enable_overdraw(true);
  DrawState s = full_viewport(100, 80);
  s.scissor = Rect{13, 7, 50, 41};
  draw_vec<ColourProgram>(fb, s, rect(0, 0, 100, 80, 0.5f, Vec4(1), 100, 80));
  for (int y = 0; y < 80; ++y)
    for (int x = 0; x < 100; ++x) {
      const bool in = x >= 13 && x < 63 && y >= 7 && y < 48;
      ASSERT_EQ(fb.overdraw()[y * 100 + x], in ? 1 : 0) << x << "," << y;
    }
}

TEST(FragmentOps, SeveralViewportsInOneFrame) {
  // Four draws of the same full-viewport quad, each in its own quarter of the framebuffer,
  // each a different colour: every pixel ends up covered once, by its quarter's colour.
  Framebuffer fb(130, 70);
  fb.enable_overdraw(true);
  const std::vector<ColourVertex> q = {{Vec4(-1, -1, 0, 1), Vec4(1)}, {Vec4(1, -1, 0, 1), Vec4(1)},
                                       {Vec4(1, 1, 0, 1), Vec4(1)},   {Vec4(-1, -1, 0, 1), Vec4(1)},
                                       {Vec4(1, 1, 0, 1), Vec4(1)},   {Vec4(-1, 1, 0, 1), Vec4(1)}};
  for (int i = 0; i < 4; ++i) {
    DrawState s;
    s.viewport = {float((i % 2) * 65), float((i / 2) * 35), 65.f, 35.f, 0.f, 1.f};
    std::vector<ColourVertex> c = q;
    for (auto& v : c) v.colour = Vec4(i / 4.f, 0, 0, 1);
    draw_vec<ColourProgram>(fb, s, c);
  }
  for (int y = 0; y < 70; ++y)
    for (int x = 0; x < 130; ++x) {
      ASSERT_EQ(fb.overdraw()[y * 130 + x], 1) << x << "," << y;
      const int quarter = (x >= 65) + 2 * (y >= 35);
      ASSERT_EQ(fb.colour8(0)[(y * 130 + x) * 4], unorm8_from_float(quarter / 4.f));
    }
}

}  // namespace
}  // namespace vc::pipeline::test
