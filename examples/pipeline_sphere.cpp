// A lit, textured sphere with vc::pipeline: a C++ program type (vertex and fragment shader,
// and the optional whole-quad fragment shader), a mip-mapped texture and a trilinear sampler,
// depth test, back-face culling.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "example_support.hpp"
#include "vc/io/image_io.hpp"
#include "vc/math/mat.hpp"
#include "vc/pipeline/draw.hpp"
#include "vc/pipeline/sampler.hpp"

using namespace vc;
using namespace vc::pipeline;
using math::Mat4;
using math::Vec2;
using math::Vec3;
using math::Vec4;

struct Vertex {
  Vec3 position;  // on the unit sphere, so also the normal
  Vec2 st;
};

struct TexturedLambert {
  struct Uniforms {
    Mat4 clip_from_object;
    Vec3 light;  // unit vector towards the light
    const Texture2D* texture;
    Sampler sampler;
  };
  struct Varyings {
    Vec3 normal;
    Vec2 st;
  };
  static constexpr bool may_discard = false;
  static constexpr bool writes_depth = false;

  Vec4 vertex(const Vertex& v, Varyings& out, const Uniforms& u) const {
    out.normal = v.position;
    out.st = v.st;
    return u.clip_from_object * Vec4(v.position, 1.f);
  }
  static Vec4 shade(const Varyings& in, const Vec4& albedo, const Uniforms& u) {
    const float diffuse = std::max(0.f, dot(normalize(in.normal), u.light));
    return Vec4(albedo.xyz() * (0.2f + 0.8f * diffuse), 1.f);
  }
  bool fragment(const Varyings& in, FragmentContext<Varyings>& ctx, const Uniforms& u,
                Vec4& colour) const {
    const Vec4 albedo =
        sample(*u.texture, u.sampler, in.st, ctx.dx(&Varyings::st), ctx.dy(&Varyings::st));
    colour = shade(in, albedo, u);
    return true;
  }
  // Optional: the same for a whole 2x2 quad, so that its four texels are filtered at once
  // (sample_quad: one level of detail per quad, as texture() in GLSL). Lines, points and the
  // reference rasteriser use fragment(); both must give the same colours.
  unsigned fragment_quad(QuadContext<Varyings>& ctx, const Uniforms& u, Vec4 (&colour)[4]) const {
    const Vec2 st[4] = {ctx.quad[0].st, ctx.quad[1].st, ctx.quad[2].st, ctx.quad[3].st};
    Vec4 albedo[4];
    sample_quad(*u.texture, u.sampler, st, albedo);
    for (int k = 0; k < 4; ++k) colour[k] = shade(ctx.quad[k], albedo[k], u);
    return 0xf;  // every lane kept
  }
};

int main(int argc, char** argv) {
  const example::Output out = example::output(argc, argv);
  // Geometry: a UV sphere.
  std::vector<Vertex> v;
  std::vector<std::uint32_t> idx;
  const int stacks = 32, slices = 64;
  const float pi = std::numbers::pi_v<float>;
  for (int i = 0; i <= stacks; ++i)
    for (int j = 0; j <= slices; ++j) {
      const float th = pi * float(i) / stacks, ph = 2 * pi * float(j) / slices;
      v.push_back({{std::sin(th) * std::cos(ph), std::cos(th), -std::sin(th) * std::sin(ph)},
                   {4.f * float(j) / slices, 2.f * float(i) / stacks}});
    }
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const std::uint32_t a = std::uint32_t(i * (slices + 1) + j), b = a + 1,
                          c = a + std::uint32_t(slices + 1), d = c + 1;
      idx.insert(idx.end(), {a, c, b, b, c, d});
    }
  // A checker texture with a mip chain.
  Image<u8> img(128, 128, 3);
  for (Index y = 0; y < 128; ++y)
    for (Index x = 0; x < 128; ++x) {
      const bool c = ((x / 16) + (y / 16)) % 2;
      img.at(x, y, 0) = c ? 240 : 30;
      img.at(x, y, 1) = c ? 180 : 90;
      img.at(x, y, 2) = c ? 60 : 200;
    }
  Texture2D tex = Texture2D::from_image(img.cview());
  tex.generate_mipmaps();
  // Camera: glFrustum-style projection, sphere 3 units away.
  Mat4 proj;
  const float n = 1.f, f = 10.f, r = 0.45f, t = 0.45f;
  proj(0, 0) = n / r;
  proj(1, 1) = n / t;
  proj(2, 2) = -(f + n) / (f - n);
  proj(2, 3) = -2 * f * n / (f - n);
  proj(3, 2) = -1;
  Mat4 model(1.f);
  model(2, 3) = -3.f;

  Framebuffer fb(512, 512);
  fb.clear_colour({0.1f, 0.1f, 0.15f, 1.f});
  fb.clear_depth(1.f);
  DrawState state;
  state.viewport = {0, 0, 512, 512, 0, 1};
  state.depth_test = true;
  state.cull = CullMode::Back;
  TexturedLambert::Uniforms u{proj * model, normalize(Vec3(0.6f, 0.7f, 0.5f)), &tex, {}};
  u.sampler.min_filter = Filter::Linear;
  u.sampler.mipmap = MipmapMode::Linear;
  draw_indexed(fb, state, TexturedLambert{}, std::span<const Vertex>(v),
               std::span<const std::uint32_t>(idx), u);
  const Image<u8> frame = fb.read_colour_u8();
  out.save("pipeline_sphere", AnyImage(frame.clone()), "The programmable pipeline",
           "a C++ vertex and fragment shader: a Lambert-lit sphere with a mip-mapped checker "
           "texture, trilinear filtering, depth test and back-face culling");
  // The sphere covers the centre of the frame: not the clear colour there.
  return frame.at(256, 256, 3) == 255 && frame.at(256, 256, 0) != 26 ? 0 : 1;
}
