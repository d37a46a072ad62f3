// vc::gl's built-in programs on the pipeline's fast paths against its scalar reference loops
// (pipeline::detail::set_use_reference_rasteriser): for every program the context selects
// (flat, smooth, Phong, Blinn–Phong; one- and two-sided lighting; no texture and the three
// texture environments), the same frame byte for byte on every Highway target and at two
// threads. The frame has large triangles facing both ways (the SIMD blocks, and their
// colour-varying write with front and back colours), small ones, depth tests and a blend.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "../support/hwy_targets.hpp"
#include "vc/core/parallel.hpp"
#include "vc/gl/context.hpp"
#include "vc/pipeline/draw.hpp"

namespace vc::gl::fast_path_test {
namespace {

constexpr int kW = 150, kH = 110;  // not multiples of the tile or block size

struct Key {
  ShadeModel shade;
  bool two_sided;
  int tex;  // 0: none, else TexEnv(tex - 1)
};

std::shared_ptr<pipeline::Texture2D> texture() {
  std::vector<u8> t(32 * 32 * 4);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      u8* p = &t[std::size_t(y * 32 + x) * 4];
      p[0] = u8(x * 8), p[1] = u8(((x / 4 + y / 4) % 2) * 255), p[2] = u8(y * 8);
      p[3] = u8(64 + y * 5);
    }
  auto tex = std::make_shared<pipeline::Texture2D>(pipeline::TextureFormat::RGBA8, 32, 32);
  tex->set_level(0, t.data(), t.size());
  tex->generate_mipmaps();
  return tex;
}

// A lit, perspective frame: a sphere of quad strips (front faces, small and medium triangles),
// a large quad turned away from the viewer (a back face, two-sided lighting lights it with the
// back material) and a blended quad over both.
std::vector<u8> frame(const Key& k, bool reference, int threads) {
  pipeline::detail::set_use_reference_rasteriser(reference);
  set_threads(threads);
  Context c(kW, kH);
  c.matrix_mode(MatrixMode::Projection);
  c.frustum(-0.6f, 0.6f, -0.45f, 0.45f, 1.f, 10.f);
  c.matrix_mode(MatrixMode::Modelview);
  c.translate(0.f, 0.f, -3.f);
  c.enable(Cap::DepthTest);
  c.enable(Cap::Lighting);
  c.enable(Cap::Light0);
  c.enable(Cap::Light1);
  c.light_position(1, Vec4(-2.f, 1.f, 1.f, 1.f));
  c.light_diffuse(1, Vec4(0.9f, 0.5f, 0.2f, 1.f));
  c.light_specular(1, Vec4(1.f, 1.f, 1.f, 1.f));
  c.material_specular(Face::Front, Vec4(0.7f, 0.7f, 0.7f, 1.f));
  c.material_shininess(Face::Front, 20.f);
  c.material_diffuse(Face::Back, Vec4(0.2f, 0.8f, 0.3f, 0.7f));
  c.light_model_two_side(k.two_sided);
  c.enable(Cap::ColourMaterial);
  c.colour_material(Face::Front, ColourMaterial::AmbientAndDiffuse);
  c.shade_model(k.shade);
  if (k.tex) {
    pipeline::Sampler s;
    s.min_filter = s.mag_filter = pipeline::Filter::Linear;
    s.mipmap = pipeline::MipmapMode::Linear;
    c.bind_texture(texture(), s);
    c.tex_env(TexEnv(k.tex - 1));
    c.enable(Cap::Texture2D);
  }
  const float pi = std::numbers::pi_v<float>;
  const int stacks = 6, slices = 9;
  for (int i = 0; i < stacks; ++i) {
    c.begin(Mode::QuadStrip);
    for (int j = 0; j <= slices; ++j)
      for (int d = 1; d >= 0; --d) {
        const float th = pi * float(i + d) / stacks, ph = 2 * pi * float(j) / slices;
        const float x = std::sin(th) * std::cos(ph), y = std::cos(th),
                    z = std::sin(th) * std::sin(ph);
        c.colour(0.5f + 0.5f * x, 0.5f + 0.5f * y, 0.6f, 1.f);
        c.tex_coord(float(j) / slices * 2.f, float(i + d) / stacks * 2.f);
        c.normal(x, y, z);
        c.vertex(0.8f * x - 0.3f, 0.8f * y, 0.8f * z);
      }
    c.end();
  }
  // The back face: wound clockwise as seen, tilted so that depth and lighting vary.
  c.colour(0.9f, 0.3f, 0.3f, 1.f);
  c.begin(Mode::Quads);
  c.normal(0.2f, 0.1f, 1.f);
  c.tex_coord(0.f, 0.f), c.vertex(-1.8f, -1.3f, -0.6f);
  c.tex_coord(0.f, 1.f), c.vertex(-1.8f, 1.3f, -1.2f);
  c.tex_coord(1.f, 1.f), c.vertex(1.8f, 1.3f, -1.4f);
  c.tex_coord(1.f, 0.f), c.vertex(1.8f, -1.3f, -0.8f);
  c.end();
  c.enable(Cap::Blend);
  c.blend_func(pipeline::BlendFactor::SrcAlpha, pipeline::BlendFactor::OneMinusSrcAlpha);
  c.colour(0.2f, 0.4f, 1.f, 0.4f);
  c.begin(Mode::Triangles);
  c.normal(0.f, 0.f, 1.f);
  c.tex_coord(0.f, 0.f), c.vertex(-1.5f, -1.1f, 0.9f);
  c.tex_coord(1.f, 0.f), c.vertex(1.3f, -0.9f, 0.5f);
  c.tex_coord(0.f, 1.f), c.vertex(0.1f, 1.2f, 0.7f);
  c.end();
  const pipeline::Framebuffer& fb = c.framebuffer();
  std::vector<u8> out(fb.colour8(0), fb.colour8(0) + kW * kH * 4);
  const std::size_t colour_bytes = out.size();
  out.resize(colour_bytes + std::size_t(kW * kH) * sizeof(float));
  std::memcpy(out.data() + colour_bytes, fb.depth(), std::size_t(kW * kH) * sizeof(float));
  pipeline::detail::set_use_reference_rasteriser(false);
  set_threads(0);
  return out;
}

TEST(GlFastPath, EveryProgramSameBytesAsReference) {
  for (ShadeModel shade :
       {ShadeModel::Flat, ShadeModel::Smooth, ShadeModel::Phong, ShadeModel::BlinnPhong})
    for (bool two_sided : {false, true})
      for (int tex = 0; tex < 4; ++tex) {
        const Key k{shade, two_sided, tex};
        SCOPED_TRACE("shade " + std::to_string(int(shade)) + ", two-sided " +
                     std::to_string(two_sided) + ", texture " + std::to_string(tex));
        const std::vector<u8> ref = frame(k, true, 1);
        vc::test::for_each_target([&] { EXPECT_TRUE(ref == frame(k, false, 1)); });
        EXPECT_TRUE(ref == frame(k, false, 2));
      }
}

}  // namespace
}  // namespace vc::gl::fast_path_test
