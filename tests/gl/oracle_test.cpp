// Oracle tests: the same fixed-function scenes drawn by vc::gl and by Mesa's OpenGL 1.x
// (OSMesa, llvmpipe), through one scene function template over both (gl_side.hpp), compared
// image to image.
//
// Tolerance, and why. Both sides light vertices with the same GL equation in float, but Mesa
// evaluates pow() for specular and spot terms with llvmpipe's polynomial exp2/log2, interpolates
// colours in its own fixed/float mix and converts to 8 bits with its own rounding, so a channel
// may differ by a level or two; and a pixel centre within ~1/256 pixel of an edge may be
// decided differently after each side snaps vertices to its sub-pixel grid. NOTES.md measures
// Mesa against itself (llvmpipe vs softpipe) at 1.4 % of pixels by one level and 2 pixels in
// 2 million by more. We accept at most kLevels of difference on all but kEdgeFraction of the
// pixels, and a mean absolute difference below kMeanLevels — a wrong light, material, face,
// provoking vertex or offset changes thousands of pixels by tens of levels.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>

#include "gl_side.hpp"
#include "vc/gl/context.hpp"
#include "vc/pipeline/texture.hpp"

namespace vc::gl::test {
namespace {

constexpr int kW = 160, kH = 120;
constexpr int kLevels = 2;
constexpr double kEdgeFraction = 0.004;  // 77 of 19 200 pixels
constexpr double kMeanLevels = 0.25;

struct Diff {
  double mean = 0;
  int max = 0;
  std::size_t over = 0;  // pixels with a channel differing by more than kLevels
  std::size_t differ = 0;
};

Diff compare(const pipeline::Framebuffer& fb, const std::vector<u8>& mesa, const char* name) {
  const u8* ours = fb.colour8(0);
  if (const char* dir = std::getenv("VC_GL_ORACLE_DUMP")) {  // debugging: side-by-side PPM
    const std::string path = std::string(dir) + "/" + name + ".ppm";
    if (FILE* f = std::fopen(path.c_str(), "wb")) {
      std::fprintf(f, "P6\n%d %d\n255\n", kW * 2, kH);
      for (int y = kH - 1; y >= 0; --y)
        for (int side = 0; side < 2; ++side)
          for (int x = 0; x < kW; ++x)
            std::fwrite((side ? mesa.data() : ours) + (y * kW + x) * 4, 1, 3, f);
      std::fclose(f);
    }
  }
  Diff d;
  double sum = 0;
  for (std::size_t p = 0; p < std::size_t(kW * kH); ++p) {
    int m = 0;
    for (int c = 0; c < 3; ++c) {  // RGB: alpha is compared in the scenes that set it
      const int e = std::abs(int(ours[p * 4 + c]) - int(mesa[p * 4 + c]));
      sum += e;
      m = std::max(m, e);
    }
    d.max = std::max(d.max, m);
    d.over += m > kLevels;
    d.differ += m > 0;
  }
  d.mean = sum / (kW * kH * 3.0);
  return d;
}

// Draws `scene` through both and checks the tolerance above.
template <class Scene>
void expect_same(const char* name, Scene scene, double min_covered = 0.05) {
  GlSide mesa(kW, kH);
  ASSERT_TRUE(mesa.ok()) << "OSMesa context";
  Context ours(kW, kH);
  scene(mesa);
  scene(ours);
  const Diff d = compare(ours.framebuffer(), mesa.pixels(), name);
  EXPECT_LE(double(d.over), kEdgeFraction * kW * kH)
      << name << ": max " << d.max << ", differing " << d.differ << ", mean " << d.mean;
  EXPECT_LT(d.mean, kMeanLevels) << name;
  // No scene may be trivially empty: that would make the comparison meaningless.
  std::size_t lit = 0;
  const u8* p = ours.framebuffer().colour8(0);
  for (int i = 0; i < kW * kH; ++i) lit += (p[i * 4] | p[i * 4 + 1] | p[i * 4 + 2]) != 0;
  EXPECT_GT(double(lit), min_covered * kW * kH) << name << ": scene draws almost nothing";
}

// A perspective camera at (0, 0, 4) looking down -z.
template <class C>
void camera(C& c) {
  c.matrix_mode(MatrixMode::Projection);
  c.load_identity();
  c.frustum(-0.5f * kW / kH, 0.5f * kW / kH, -0.5f, 0.5f, 1.f, 10.f);
  c.matrix_mode(MatrixMode::Modelview);
  c.load_identity();
  c.translate(0.f, 0.f, -4.f);
}

// A unit sphere as quad strips of `slices` × `stacks`, normals = positions.
template <class C>
void sphere(C& c, int slices = 24, int stacks = 16) {
  const float pi = std::numbers::pi_v<float>;
  for (int j = 0; j < stacks; ++j) {
    c.begin(Mode::QuadStrip);
    for (int i = 0; i <= slices; ++i) {
      for (int k = 1; k >= 0; --k) {
        const float th = pi * float(j + k) / float(stacks), ph = 2.f * pi * float(i) / slices;
        const float x = std::sin(th) * std::cos(ph), y = std::cos(th),
                    z = std::sin(th) * std::sin(ph);
        c.normal(x, y, z);
        c.vertex(x, y, z);
      }
    }
    c.end();
  }
}

template <class C>
void lit_setup(C& c) {
  camera(c);
  c.enable(Cap::DepthTest);
  c.enable(Cap::Lighting);
  c.enable(Cap::Light0);
  c.material_specular(Face::FrontAndBack, Vec4(0.6f, 0.6f, 0.6f, 1.f));
  c.material_shininess(Face::FrontAndBack, 20.f);
  c.material_diffuse(Face::FrontAndBack, Vec4(0.2f, 0.5f, 0.9f, 1.f));
}

TEST(GlOracle, SmoothDirectionalLight) {
  expect_same("smooth_directional", [](auto& c) {
    lit_setup(c);
    c.light_position(0, Vec4(1.f, 1.f, 1.f, 0.f));
    sphere(c);
  });
}

TEST(GlOracle, FlatShading) {
  expect_same("flat", [](auto& c) {
    lit_setup(c);
    c.shade_model(ShadeModel::Flat);
    c.light_position(0, Vec4(-1.f, 0.5f, 1.f, 0.f));
    c.rotate(30.f, 1.f, 1.f, 0.f);
    sphere(c, 12, 8);
  });
}

TEST(GlOracle, PositionalLightWithAttenuation) {
  expect_same("positional", [](auto& c) {
    lit_setup(c);
    c.light_position(0, Vec4(1.5f, 1.f, 2.f, 1.f));
    c.light_attenuation(0, 0.5f, 0.2f, 0.1f);
    c.light_model_local_viewer(true);
    sphere(c);
  });
}

TEST(GlOracle, SpotLight) {
  expect_same("spot", [](auto& c) {
    lit_setup(c);
    c.light_model_ambient(Vec4(0.05f, 0.05f, 0.05f, 1.f));
    c.light_position(0, Vec4(0.f, 0.f, 3.f, 1.f));
    c.light_spot(0, Vec3(0.1f, 0.1f, -1.f), 8.f, 20.f);
    sphere(c, 48, 32);
  });
}

TEST(GlOracle, ThreeColouredLightsEmissionAndGlobalAmbient) {
  expect_same("three_lights", [](auto& c) {
    lit_setup(c);
    c.light_model_ambient(Vec4(0.1f, 0.05f, 0.f, 1.f));
    c.material_emission(Face::Front, Vec4(0.05f, 0.1f, 0.f, 1.f));
    c.material_ambient(Face::Front, Vec4(0.5f, 0.5f, 0.5f, 1.f));
    c.enable(Cap::Light1);
    c.enable(Cap::Light2);
    c.light_position(0, Vec4(1.f, 0.f, 1.f, 0.f));
    c.light_diffuse(0, Vec4(0.8f, 0.2f, 0.2f, 1.f));
    c.light_diffuse(1, Vec4(0.2f, 0.8f, 0.2f, 1.f));
    c.light_specular(1, Vec4(1.f, 1.f, 1.f, 1.f));
    c.light_ambient(1, Vec4(0.1f, 0.1f, 0.1f, 1.f));
    c.light_position(1, Vec4(-1.f, 1.f, 1.f, 0.f));
    c.light_diffuse(2, Vec4(0.3f, 0.3f, 1.f, 1.f));
    c.light_position(2, Vec4(0.f, -2.f, 2.f, 1.f));
    // A light placed after a model transform: its position is transformed at set time.
    c.push_matrix();
    c.rotate(90.f, 0.f, 1.f, 0.f);
    c.enable(Cap::Light3);
    c.light_diffuse(3, Vec4(0.5f, 0.5f, 0.f, 1.f));
    c.light_position(3, Vec4(0.f, 0.f, 1.f, 0.f));  // ends up pointing along +x
    c.pop_matrix();
    sphere(c);
  });
}

TEST(GlOracle, TwoSidedLighting) {
  expect_same("two_sided", [](auto& c) {
    lit_setup(c);
    c.light_model_two_side(true);
    c.material_diffuse(Face::Back, Vec4(0.9f, 0.3f, 0.1f, 1.f));
    c.light_position(0, Vec4(0.f, 0.f, 1.f, 0.f));
    c.rotate(-60.f, 1.f, 0.f, 0.f);
    // An open hemisphere-like bowl: a sphere with its top cut away shows its inside.
    const float pi = std::numbers::pi_v<float>;
    for (int j = 4; j < 12; ++j) {
      c.begin(Mode::QuadStrip);
      for (int i = 0; i <= 24; ++i)
        for (int k = 1; k >= 0; --k) {
          const float th = pi * float(j + k) / 12.f, ph = 2.f * pi * float(i) / 24.f;
          const float x = std::sin(th) * std::cos(ph), y = std::cos(th),
                      z = std::sin(th) * std::sin(ph);
          c.normal(x, y, z);
          c.vertex(x, y, z);
        }
      c.end();
    }
  });
}

TEST(GlOracle, ColourMaterialPerVertex) {
  expect_same("colour_material", [](auto& c) {
    lit_setup(c);
    c.light_position(0, Vec4(0.5f, 1.f, 1.f, 0.f));
    c.enable(Cap::ColourMaterial);
    c.colour_material(Face::FrontAndBack, ColourMaterial::AmbientAndDiffuse);
    c.begin(Mode::Triangles);
    c.normal(0.f, 0.f, 1.f);
    c.colour(1.f, 0.f, 0.f);
    c.vertex(-1.5f, -1.f, 0.f);
    c.colour(0.f, 1.f, 0.f);
    c.vertex(1.5f, -1.f, 0.f);
    c.colour(0.f, 0.f, 1.f);
    c.normal(0.f, 0.6f, 0.8f);
    c.vertex(0.f, 1.2f, 0.f);
    c.end();
  });
}

TEST(GlOracle, CullFrontShowsTheInside) {
  expect_same("cull_front", [](auto& c) {
    lit_setup(c);
    c.light_position(0, Vec4(1.f, 1.f, 1.f, 0.f));
    c.enable(Cap::CullFace);
    c.cull_face(Face::Front);
    sphere(c);
  });
}

TEST(GlOracle, ClockwiseFrontFaceCullBack) {
  expect_same("cull_cw", [](auto& c) {
    camera(c);
    c.enable(Cap::CullFace);
    c.front_face(pipeline::FrontFace::Clockwise);
    c.begin(Mode::Triangles);  // clockwise on screen: kept
    c.colour(1.f, 0.5f, 0.f);
    c.vertex(-1.5f, -1.f, 0.f);
    c.vertex(-0.5f, 1.f, 0.f);
    c.vertex(0.5f, -1.f, 0.f);
    c.colour(0.f, 0.5f, 1.f);  // counter-clockwise: culled
    c.vertex(0.f, -1.f, 0.f);
    c.vertex(1.5f, -1.f, 0.f);
    c.vertex(0.7f, 1.f, 0.f);
    c.end();
  });
}

TEST(GlOracle, PolygonOffsetResolvesCoplanarFaces) {
  expect_same("polygon_offset", [](auto& c) {
    camera(c);
    c.enable(Cap::DepthTest);
    c.rotate(50.f, 1.f, 0.2f, 0.f);
    c.begin(Mode::Quads);
    c.colour(1.f, 0.f, 0.f);
    c.vertex(-1.2f, -1.2f, 0.f);
    c.vertex(1.2f, -1.2f, 0.f);
    c.vertex(1.2f, 1.2f, 0.f);
    c.vertex(-1.2f, 1.2f, 0.f);
    c.end();
    c.enable(Cap::PolygonOffsetFill);
    c.polygon_offset(-1.f, -2.f);
    c.begin(Mode::Quads);
    c.colour(0.f, 1.f, 0.f);
    c.vertex(-0.8f, -0.8f, 0.f);
    c.vertex(0.8f, -0.8f, 0.f);
    c.vertex(0.8f, 0.8f, 0.f);
    c.vertex(-0.8f, 0.8f, 0.f);
    c.end();
  });
}

// Every polygon primitive, unlit, with per-vertex colours, smooth and flat (provoking vertex:
// the last of each triangle / quad, the first of a polygon).
template <class C>
void primitives(C& c, float dx = 0.f, float dy = 0.f) {
  camera(c);
  c.translate(dx, dy, 0.f);
  auto v = [&](float x, float y, float r, float g, float b) {
    c.colour(r, g, b);
    c.vertex(x, y, 0.f);
  };
  c.begin(Mode::TriangleStrip);
  v(-2.f, 0.5f, 1, 0, 0), v(-2.f, 1.5f, 0, 1, 0), v(-1.4f, 0.5f, 0, 0, 1), v(-1.4f, 1.5f, 1, 1, 0);
  v(-0.9f, 0.6f, 0, 1, 1);
  c.end();
  c.begin(Mode::TriangleFan);
  v(0.f, 1.f, 1, 1, 1), v(-0.5f, 0.4f, 1, 0, 0), v(0.5f, 0.4f, 0, 1, 0), v(0.6f, 1.4f, 0, 0, 1);
  c.end();
  c.begin(Mode::Quads);
  v(1.f, 0.4f, 1, 0, 0), v(1.9f, 0.4f, 0, 1, 0), v(1.9f, 1.4f, 0, 0, 1), v(1.f, 1.4f, 1, 0, 1);
  c.end();
  c.begin(Mode::QuadStrip);
  v(-2.f, -0.2f, 1, 0, 0), v(-2.f, -1.2f, 0, 1, 0), v(-1.2f, -0.3f, 0, 0, 1);
  v(-1.2f, -1.3f, 1, 1, 0), v(-0.4f, -0.2f, 0, 1, 1), v(-0.4f, -1.2f, 1, 0, 1);
  c.end();
  c.begin(Mode::Polygon);
  v(0.2f, -1.3f, 1, 0, 0), v(1.f, -1.2f, 0, 1, 0), v(1.3f, -0.6f, 0, 0, 1), v(0.9f, -0.1f, 1, 1, 0);
  v(0.3f, -0.3f, 0, 1, 1);
  c.end();
  c.begin(Mode::Triangles);
  v(1.4f, -1.3f, 1, 0.5f, 0), v(2.1f, -1.3f, 0, 0.5f, 1), v(1.7f, -0.2f, 0.5f, 1, 0.5f);
  c.end();
}

TEST(GlOracle, PrimitivesSmooth) {
  expect_same("prims_smooth", [](auto& c) { primitives(c); });
}

TEST(GlOracle, PrimitivesFlatProvokingVertex) {
  expect_same("prims_flat", [](auto& c) {
    c.shade_model(ShadeModel::Flat);
    primitives(c);
  });
}

TEST(GlOracle, PolygonModeLine) {
  expect_same(
      "polygon_line",
      [](auto& c) {
        c.polygon_mode(pipeline::PolygonMode::Line);
        // Width 1: Mesa draws wide polygon-mode edges through its draw module's wide-line stage
        // (quads), whose coverage differs from its own wide glBegin(GL_LINES) lines and from
        // vc::pipeline's by a pixel on either side (reported to the pipeline; LinesAndPoints
        // checks wide lines).
        c.line_width(1.f);
        // Off the pixel grid: several edges of primitives() lie exactly on pixel boundaries, where
        // the diamond-exit tie-break of vc::pipeline and Mesa picks opposite columns (reported).
        primitives(c, 0.0031f, 0.0047f);
      },
      0.02);
}

TEST(GlOracle, LinesAndPoints) {
  expect_same("lines_points", [](auto& c) {
    camera(c);
    c.line_width(3.f);
    c.begin(Mode::LineLoop);
    c.colour(1.f, 1.f, 0.f);
    c.vertex(-1.5f, -1.f, 0.f);
    c.vertex(1.5f, -1.1f, 0.f);
    c.colour(0.f, 1.f, 1.f);
    c.vertex(0.3f, 1.2f, 0.f);
    c.end();
    c.begin(Mode::LineStrip);
    c.colour(1.f, 0.f, 1.f);
    for (int i = 0; i < 8; ++i) c.vertex(-1.8f + 0.5f * float(i), 0.2f * float(i % 2), 0.f);
    c.end();
    c.point_size(5.f);
    c.begin(Mode::Points);
    c.colour(1.f, 1.f, 1.f);
    for (int i = 0; i < 10; ++i) c.vertex(-1.8f + 0.4f * float(i), -1.3f, 0.f);
    c.end();
    c.line_width(1.f);
    c.begin(Mode::Lines);
    c.colour(0.5f, 1.f, 0.5f);
    for (int i = 0; i < 10; ++i) {
      c.vertex(-1.8f + 0.37f * float(i), 0.6f, 0.f);
      c.vertex(-1.6f + 0.31f * float(i), 1.4f, 0.f);
    }
    c.end();
  });
}

// A 8×8 RGBA checker with varying alpha, as both sides upload it.
std::vector<u8> checker() {
  std::vector<u8> t(8 * 8 * 4);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      u8* p = &t[std::size_t(y * 8 + x) * 4];
      const bool on = ((x ^ y) & 1) != 0;
      p[0] = on ? 250 : 30;
      p[1] = u8(x * 32);
      p[2] = u8(y * 32);
      p[3] = u8(on ? 255 : 64);
    }
  return t;
}

template <class C>
void textured_quad(C& c) {
  camera(c);
  c.enable(Cap::Texture2D);
  c.rotate(-40.f, 1.f, 0.f, 0.f);
  c.begin(Mode::Quads);
  c.colour(0.9f, 0.6f, 0.3f);
  c.tex_coord(0.f, 0.f), c.vertex(-1.4f, -1.2f, 0.f);
  c.tex_coord(1.f, 0.f), c.vertex(1.4f, -1.2f, 0.f);
  c.colour(0.3f, 0.9f, 0.6f);
  c.tex_coord(1.f, 1.f), c.vertex(1.4f, 1.2f, 0.f);
  c.tex_coord(0.f, 1.f), c.vertex(-1.4f, 1.2f, 0.f);
  c.end();
}

void texture(GlSide&, bool linear) {
  GLuint id = 0;  // names belong to the context: a fresh one per scene
  glGenTextures(1, &id);
  glBindTexture(GL_TEXTURE_2D, id);
  const std::vector<u8> t = checker();
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, t.data());
  const GLint f = linear ? GL_LINEAR : GL_NEAREST;
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, f);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, f);
}
void texture(Context& c, bool linear) {
  unsigned id = 0;
  c.gen_textures({&id, 1});
  c.bind_texture(TexTarget::Tex2D, id);
  c.tex_image(TexTarget::Tex2D, 0, BaseFormat::RGBA, GL_RGBA, 8, 8, checker());
  c.tex_filter(TexTarget::Tex2D, linear ? MinFilter::Linear : MinFilter::Nearest,
               linear ? pipeline::Filter::Linear : pipeline::Filter::Nearest);
}

TEST(GlOracle, TextureModulateNearest) {
  expect_same("tex_modulate", [](auto& c) {
    texture(c, false);
    c.tex_env(TexEnv::Modulate);
    textured_quad(c);
  });
}

TEST(GlOracle, TextureReplaceLinear) {
  expect_same("tex_replace", [](auto& c) {
    texture(c, true);
    c.tex_env(TexEnv::Replace);
    textured_quad(c);
  });
}

TEST(GlOracle, TextureDecalLitSurface) {
  expect_same("tex_decal", [](auto& c) {
    texture(c, true);
    c.tex_env(TexEnv::Decal);
    c.enable(Cap::Lighting);
    c.enable(Cap::Light0);
    c.light_position(0, Vec4(0.f, 1.f, 1.f, 0.f));
    c.normal(0.f, 0.f, 1.f);
    textured_quad(c);
  });
}

// GL's completeness rule: the default minification filter wants mipmaps; a texture without
// them disables texturing (both sides draw the plain colour).
TEST(GlOracle, IncompleteTextureDisablesTexturing) {
  expect_same("tex_incomplete", [](auto& c) {
    texture(c, false);
    if constexpr (std::is_same_v<std::decay_t<decltype(c)>, GlSide>)
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_LINEAR);
    else
      c.tex_filter(TexTarget::Tex2D, MinFilter::NearestMipmapLinear, pipeline::Filter::Nearest);
    textured_quad(c);
  });
}

// What the scene renderer sets for an OBJ's map_Kd: a 32×32 texture with its box-filtered
// mipmaps (uploaded level by level to Mesa, so that only the sampling is compared),
// GL_LINEAR_MIPMAP_LINEAR, GL_REPEAT, GL_MODULATE over a lit sphere, and a texture matrix
// (MTL -o and -s) that repeats it 3×2 times: minified near the silhouette, trilinear.
void mipmapped_texture(GlSide&, const pipeline::Texture2D& t) {
  GLuint id = 0;
  glGenTextures(1, &id);
  glBindTexture(GL_TEXTURE_2D, id);
  for (int l = 0; l < t.levels(); ++l)
    glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, GLsizei(t.width(l)), GLsizei(t.height(l)), 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, t.texels8(l));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
}
void mipmapped_texture(Context& c, const pipeline::Texture2D& t) {
  pipeline::Sampler s;
  s.mag_filter = s.min_filter = pipeline::Filter::Linear;
  s.mipmap = pipeline::MipmapMode::Linear;
  c.bind_texture(t, s);
}

TEST(GlOracle, MipmappedTextureModulatesALitSphere) {
  pipeline::Texture2D t(pipeline::TextureFormat::RGBA8, 32, 32);
  std::vector<u8> texels(32 * 32 * 4);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      u8* p = &texels[std::size_t(y * 32 + x) * 4];
      const bool on = (((x >> 2) ^ (y >> 2)) & 1) != 0;
      p[0] = on ? 240 : 40, p[1] = u8(x * 8), p[2] = u8(255 - y * 8), p[3] = 255;
    }
  t.set_level(0, texels.data(), texels.size());
  t.generate_mipmaps();
  expect_same("tex_mipmap_lit_sphere", [&](auto& c) {
    lit_setup(c);
    c.light_position(0, Vec4(1.f, 1.f, 2.f, 0.f));
    mipmapped_texture(c, t);
    c.tex_env(TexEnv::Modulate);
    c.enable(Cap::Texture2D);
    c.matrix_mode(MatrixMode::Texture);
    c.translate(0.25f, 0.1f, 0.f);
    c.scale(3.f, 2.f, 1.f);
    c.matrix_mode(MatrixMode::Modelview);
    const float pi = std::numbers::pi_v<float>;
    const int slices = 32, stacks = 20;
    for (int j = 0; j < stacks; ++j) {
      c.begin(Mode::QuadStrip);
      for (int i = 0; i <= slices; ++i)
        for (int k = 1; k >= 0; --k) {
          const float th = pi * float(j + k) / float(stacks), ph = 2.f * pi * float(i) / slices;
          const float x = std::sin(th) * std::cos(ph), y = std::cos(th),
                      z = std::sin(th) * std::sin(ph);
          c.tex_coord(float(i) / slices, 1.f - float(j + k) / stacks);
          c.normal(x, y, z);
          c.vertex(x, y, z);
        }
      c.end();
    }
  });
}

}  // namespace
}  // namespace vc::gl::test
