// Oracle tests: the same scenes drawn by Mesa (OSMesa, llvmpipe by default) with fixed-function
// GL and by our pipeline with the equivalent programs, compared image to image.
//
// Tolerance, and why: both sides rasterise with 8 sub-pixel bits and GL's rules, but they round
// differently in places GL leaves open: Mesa interpolates colours in its own fixed/float mix and
// converts to 8 bits with its own rounding, so a channel may differ by one level; a pixel centre
// that lies within about 1/256 pixel of an edge may be decided differently after each side
// snaps vertices; and Mesa's texture filtering uses 8-bit weights. NOTES.md measures Mesa
// against itself (llvmpipe vs softpipe) at 1.4 % of pixels by one level and 2 pixels in 2
// million by more. We accept: at most 2 levels of difference on all but 0.2 % of pixels, and
// the mean absolute difference below 0.5 levels.
//
// One exception, measured: with mipmap-linear filtering llvmpipe (not softpipe) differs from us
// by up to 5 levels on most pixels of a minified quad. Its level-of-detail fraction comes from
// an approximate log2 (gallivm's polynomial), while softpipe, like us, uses log2f: softpipe
// agrees with us within 1 level on those scenes (run with GALLIUM_DRIVER=softpipe). For
// llvmpipe on those scenes we accept every pixel within 6 levels and a mean below 1.5.

#include <gtest/gtest.h>

#include <cstdlib>
#include <random>
#include <string>

#include "osmesa.hpp"
#include "programs.hpp"
#include "vc/pipeline/sampler.hpp"
#include "vc/pipeline/texture.hpp"

namespace vc::pipeline::test {
namespace {

struct Diff {
  double mean = 0;
  int max = 0;
  double frac_over_2 = 0;  // fraction of pixels with some channel differing by more than 2
  double frac_over_0 = 0;
};

Diff compare(const Framebuffer& fb, const std::vector<u8>& mesa) {
  const u8* ours = fb.colour8(0);
  if (const char* dump = std::getenv("VC_ORACLE_DUMP")) {  // debugging aid: side-by-side PPM
    FILE* f = std::fopen(dump, "wb");
    if (f) {
      std::fprintf(f, "P6\n%d %d\n255\n", int(fb.width() * 2), int(fb.height()));
      for (Index y = fb.height() - 1; y >= 0; --y)
        for (int side = 0; side < 2; ++side)
          for (Index x = 0; x < fb.width(); ++x) {
            const u8* p = (side ? mesa.data() : ours) + (y * fb.width() + x) * 4;
            std::fwrite(p, 1, 3, f);
          }
      std::fclose(f);
    }
  }
  Diff d;
  const std::size_t n = std::size_t(fb.width() * fb.height());
  std::size_t over2 = 0, over0 = 0;
  double sum = 0;
  for (std::size_t p = 0; p < n; ++p) {
    int m = 0;
    for (int c = 0; c < 4; ++c) {
      const int e = std::abs(int(ours[p * 4 + c]) - int(mesa[p * 4 + c]));
      sum += e;
      m = std::max(m, e);
    }
    d.max = std::max(d.max, m);
    over2 += m > 2;
    over0 += m > 0;
  }
  d.mean = sum / double(n * 4);
  d.frac_over_2 = double(over2) / double(n);
  d.frac_over_0 = double(over0) / double(n);
  return d;
}

bool mesa_is_llvmpipe() {
  const char* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return r && std::string(r).find("llvmpipe") != std::string::npos;
}

void expect_close(const Diff& d, const char* scene, bool approximate_lod = false) {
  SCOPED_TRACE(scene);
  if (approximate_lod && mesa_is_llvmpipe()) {
    EXPECT_LE(d.max, 6);
    EXPECT_LT(d.mean, 1.5);
  } else {
    EXPECT_LE(d.frac_over_2, 0.002) << "max " << d.max << " differing " << d.frac_over_0;
    EXPECT_LT(d.mean, 0.5);
  }
  std::printf("%s: %.4f%% of pixels differ, %.4f%% by more than 2, max %d, mean %.4f\n", scene,
              100 * d.frac_over_0, 100 * d.frac_over_2, d.max, d.mean);
}

// Random smooth-coloured triangles in a perspective view with depth test.
std::vector<ColourVertex> random_triangles(int count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pos(-1.5f, 1.5f), depth(-6.f, -2.f), col(0.f, 1.f),
      off(-0.6f, 0.6f);
  std::vector<ColourVertex> v;
  for (int i = 0; i < count; ++i) {
    const Vec3 c{pos(rng), pos(rng), depth(rng)};
    for (int k = 0; k < 3; ++k)
      v.push_back({Vec4(c.x + off(rng), c.y + off(rng), c.z + off(rng), 1.f),
                   Vec4(col(rng), col(rng), col(rng), 1.f)});
  }
  return v;
}

TEST(OsMesaOracle, SmoothDepthTestedTriangles) {
  const int W = 320, H = 240;
  OsMesa gl(W, H);
  ASSERT_TRUE(gl.ok());
  const Mat4 proj = frustum(-0.8f, 0.8f, -0.6f, 0.6f, 1.f, 10.f);
  const auto tris = random_triangles(300, 42);

  glViewport(0, 0, W, H);
  glClearColor(0.1f, 0.2f, 0.3f, 1.f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glShadeModel(GL_SMOOTH);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(&proj.cols[0].x);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_TRIANGLES);
  for (const auto& v : tris) {
    glColor4f(v.colour.x, v.colour.y, v.colour.z, v.colour.w);
    glVertex4f(v.position.x, v.position.y, v.position.z, v.position.w);
  }
  glEnd();

  Framebuffer fb(W, H);
  fb.clear_colour({0.1f, 0.2f, 0.3f, 1.f});
  fb.clear_depth(1.f);
  DrawState s = full_viewport(W, H);
  s.depth_test = true;
  s.depth_func = CompareFunc::Less;
  draw_vec<MatrixProgram>(fb, s, tris, {proj});
  expect_close(compare(fb, gl.pixels()), "smooth triangles");
}

struct FlatMatrixProgram : MatrixProgram {
  static constexpr std::uint64_t flat_mask = 0xf;
};

TEST(OsMesaOracle, FlatShadedClippedStrip) {
  // A triangle strip crossing the near plane and the sides: clipping and flat shading with the
  // last-vertex convention.
  const int W = 256, H = 256;
  OsMesa gl(W, H);
  ASSERT_TRUE(gl.ok());
  const Mat4 proj = frustum(-0.5f, 0.5f, -0.5f, 0.5f, 1.f, 20.f);
  std::vector<ColourVertex> strip;
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> col(0.f, 1.f);
  for (int i = 0; i < 16; ++i) {
    const float z = 0.5f - float(i) * 1.2f;  // starts behind the eye (z > 0, w < 0)
    strip.push_back({Vec4(-1.5f + 0.1f * i, -0.7f, z, 1), Vec4(col(rng), col(rng), col(rng), 1)});
    strip.push_back(
        {Vec4(1.2f, 0.9f - 0.05f * i, z - 0.3f, 1), Vec4(col(rng), col(rng), col(rng), 1)});
  }
  glViewport(0, 0, W, H);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_DEPTH_TEST);
  glShadeModel(GL_FLAT);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(&proj.cols[0].x);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_TRIANGLE_STRIP);
  for (const auto& v : strip) {
    glColor4f(v.colour.x, v.colour.y, v.colour.z, v.colour.w);
    glVertex4f(v.position.x, v.position.y, v.position.z, v.position.w);
  }
  glEnd();

  Framebuffer fb(W, H);
  fb.clear_colour({0, 0, 0, 1});
  DrawState s = full_viewport(W, H);
  s.topology = Topology::TriangleStrip;
  draw_vec<FlatMatrixProgram>(fb, s, strip, {proj});
  expect_close(compare(fb, gl.pixels()), "flat clipped strip");
}

TEST(OsMesaOracle, AlphaBlendedQuads) {
  const int W = 200, H = 160;
  OsMesa gl(W, H);
  ASSERT_TRUE(gl.ok());
  const Mat4 proj = ortho(0, float(W), 0, float(H), -1, 1);
  std::vector<ColourVertex> quads;
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> col(0.f, 1.f), px(0.f, float(W)), py(0.f, float(H));
  for (int i = 0; i < 12; ++i) {
    const float x0 = px(rng) * 0.7f + 0.3f, y0 = py(rng) * 0.7f + 0.3f;
    const float x1 = x0 + 30.3f + px(rng) * 0.3f, y1 = y0 + 20.7f + py(rng) * 0.3f;
    const Vec4 c(col(rng), col(rng), col(rng), 0.2f + 0.6f * col(rng));
    quads.insert(quads.end(), {{Vec4(x0, y0, 0, 1), c},
                               {Vec4(x1, y0, 0, 1), c},
                               {Vec4(x1, y1, 0, 1), c},
                               {Vec4(x0, y1, 0, 1), c}});
  }
  glViewport(0, 0, W, H);
  glClearColor(0.5f, 0.5f, 0.5f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(&proj.cols[0].x);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_QUADS);
  for (const auto& v : quads) {
    glColor4f(v.colour.x, v.colour.y, v.colour.z, v.colour.w);
    glVertex4f(v.position.x, v.position.y, v.position.z, v.position.w);
  }
  glEnd();
  glDisable(GL_BLEND);

  Framebuffer fb(W, H);
  fb.clear_colour({0.5f, 0.5f, 0.5f, 1});
  DrawState s = full_viewport(W, H);
  s.topology = Topology::Quads;
  s.blend.enabled = true;
  s.blend.src_rgb = s.blend.src_alpha = BlendFactor::SrcAlpha;
  s.blend.dst_rgb = s.blend.dst_alpha = BlendFactor::OneMinusSrcAlpha;
  draw_vec<MatrixProgram>(fb, s, quads, {proj});
  expect_close(compare(fb, gl.pixels()), "alpha-blended quads");
}

// Texture coordinates through; colour = texture(st) (GL_REPLACE).
struct TexVertex {
  Vec4 position;
  Vec2 st;
};
struct TextureProgram {
  struct Uniforms {
    Mat4 clip_from_object;
    const Texture2D* texture;
    Sampler sampler;
  };
  struct Varyings {
    Vec2 st;
  };
  static constexpr bool may_discard = false;
  static constexpr bool writes_depth = false;
  Vec4 vertex(const TexVertex& v, Varyings& out, const Uniforms& u) const {
    out.st = v.st;
    return u.clip_from_object * v.position;
  }
  bool fragment(const Varyings& in, FragmentContext<Varyings>& ctx, const Uniforms& u,
                Vec4& colour) const {
    colour = sample(*u.texture, u.sampler, in.st, ctx.dx(&Varyings::st), ctx.dy(&Varyings::st));
    return true;
  }
};

void texture_scene(const std::vector<TexVertex>& quad, GLenum gl_min, Filter min, MipmapMode mip,
                   const char* name) {
  const int W = 256, H = 256;
  OsMesa gl(W, H);
  ASSERT_TRUE(gl.ok());
  // A 64×64 checker with coloured squares; the floor plane recedes so every mip level shows.
  const int T = 64;
  Image<u8> img(T, T, 4);
  for (int y = 0; y < T; ++y)
    for (int x = 0; x < T; ++x) {
      const bool c = ((x / 8) + (y / 8)) % 2;
      img.at(x, y, 0) = c ? 240 : u8(x * 4);
      img.at(x, y, 1) = c ? 200 : u8(y * 4);
      img.at(x, y, 2) = c ? 30 : 128;
      img.at(x, y, 3) = 255;
    }
  Texture2D tex = Texture2D::from_image(img.cview());
  tex.generate_mipmaps();
  const Mat4 proj = frustum(-0.5f, 0.5f, -0.5f, 0.5f, 1.f, 50.f);

  GLuint id = 0;
  glGenTextures(1, &id);
  glBindTexture(GL_TEXTURE_2D, id);
  // Upload our mip chain so both sides filter the same texels.
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int l = 0; l < tex.levels(); ++l) {
    std::vector<u8> texels(std::size_t(tex.width(l) * tex.height(l) * 4));
    for (Index y = 0; y < tex.height(l); ++y)
      for (Index x = 0; x < tex.width(l); ++x) {
        const Vec4 c = tex.fetch(l, x, y);
        for (int k = 0; k < 4; ++k)
          texels[std::size_t((y * tex.width(l) + x) * 4 + k)] = unorm8_from_float(c[k]);
      }
    glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA8, GLsizei(tex.width(l)), GLsizei(tex.height(l)), 0,
                 GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(gl_min));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
  glViewport(0, 0, W, H);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(&proj.cols[0].x);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_QUADS);
  for (const auto& v : quad) {
    glTexCoord2f(v.st.x, v.st.y);
    glVertex4f(v.position.x, v.position.y, v.position.z, v.position.w);
  }
  glEnd();
  glDisable(GL_TEXTURE_2D);
  glDeleteTextures(1, &id);

  Framebuffer fb(W, H);
  fb.clear_colour({0, 0, 0, 1});
  DrawState s = full_viewport(W, H);
  s.topology = Topology::Quads;
  TextureProgram::Uniforms u{proj, &tex, {}};
  u.sampler.min_filter = min;
  u.sampler.mipmap = mip;
  u.sampler.mag_filter = Filter::Linear;
  draw(fb, s, TextureProgram{}, std::span<const TexVertex>(quad), u);
  expect_close(compare(fb, gl.pixels()), name, mip == MipmapMode::Linear);
}

// A floor receding from z = -1.2 to -40 with the texture magnified (16 texels across): tests
// perspective-correct texture coordinates and bilinear filtering.
std::vector<TexVertex> magnified_floor() {
  return {{Vec4(-2, -1, -1.2f, 1), Vec2(0, 0)},
          {Vec4(2, -1, -1.2f, 1), Vec2(0.25f, 0)},
          {Vec4(2, -1, -40, 1), Vec2(0.25f, 2.5f)},
          {Vec4(-2, -1, -40, 1), Vec2(0, 2.5f)}};
}

// Screen-parallel quads at five distances, each minified by a different factor. Their texture
// coordinate derivatives are constant, so the level of detail does not depend on which row of
// a 2×2 quad the derivatives come from: OSMesa draws y-flipped internally, so on a receding
// plane Mesa's coarse derivatives come from the other row of each quad than ours, which moves
// the level boundaries by a pixel row (tens of levels in nearest-mipmap modes). Here the two
// must agree.
std::vector<TexVertex> minified_quads() {
  std::vector<TexVertex> v;
  const float zs[5] = {-1.3f, -2.9f, -6.1f, -13.3f, -27.7f};
  for (int i = 0; i < 5; ++i) {
    const float z = zs[i], x0 = -0.5f * -z + float(i) * 0.2f * -z, x1 = x0 + 0.2f * -z;
    const float y0 = -0.45f * -z, y1 = 0.45f * -z;
    const float reps = 8.f;  // texture repeats across each quad
    v.insert(v.end(), {{Vec4(x0, y0, z, 1), Vec2(0, 0)},
                       {Vec4(x1, y0, z, 1), Vec2(reps, 0)},
                       {Vec4(x1, y1, z, 1), Vec2(reps, reps * 4.5f)},
                       {Vec4(x0, y1, z, 1), Vec2(0, reps * 4.5f)}});
  }
  return v;
}

TEST(OsMesaOracle, TexturedFloorBilinear) {
  texture_scene(magnified_floor(), GL_LINEAR, Filter::Linear, MipmapMode::None,
                "textured floor bilinear");
}
TEST(OsMesaOracle, MinifiedNearestMipmapNearest) {
  texture_scene(minified_quads(), GL_NEAREST_MIPMAP_NEAREST, Filter::Nearest, MipmapMode::Nearest,
                "minified nearest-mipmap-nearest");
}
TEST(OsMesaOracle, MinifiedLinearMipmapNearest) {
  texture_scene(minified_quads(), GL_LINEAR_MIPMAP_NEAREST, Filter::Linear, MipmapMode::Nearest,
                "minified linear-mipmap-nearest");
}
TEST(OsMesaOracle, MinifiedNearestMipmapLinear) {
  texture_scene(minified_quads(), GL_NEAREST_MIPMAP_LINEAR, Filter::Nearest, MipmapMode::Linear,
                "minified nearest-mipmap-linear");
}
TEST(OsMesaOracle, MinifiedTrilinear) {
  texture_scene(minified_quads(), GL_LINEAR_MIPMAP_LINEAR, Filter::Linear, MipmapMode::Linear,
                "minified trilinear");
}

}  // namespace
}  // namespace vc::pipeline::test
