// Gallery section for vc::pipeline: a lit sphere, a textured floor with mipmaps, the depth
// buffer as a picture, the overdraw heat map and a wireframe overlay.
#include <cmath>
#include <numbers>
#include <vector>

#include "demo.hpp"
#include "vc/math/mat.hpp"
#include "vc/pipeline/debug_views.hpp"
#include "vc/pipeline/draw.hpp"
#include "vc/pipeline/sampler.hpp"

namespace vc::cli::demo_pipeline {
namespace {

using math::Mat4;
using math::Vec2;
using math::Vec3;
using math::Vec4;
using namespace vc::pipeline;

struct MeshVertex {
  Vec3 position;
  Vec3 normal;
  Vec2 st;
};

// A UV sphere of radius r: (stacks + 1) × (slices + 1) vertices, indexed triangles.
void uv_sphere(float r, int stacks, int slices, std::vector<MeshVertex>& v,
               std::vector<std::uint32_t>& idx) {
  const float pi = std::numbers::pi_v<float>;
  for (int i = 0; i <= stacks; ++i)
    for (int j = 0; j <= slices; ++j) {
      const float th = pi * float(i) / float(stacks), ph = 2 * pi * float(j) / float(slices);
      const Vec3 n{std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph)};
      v.push_back({n * r, n, {float(j) / float(slices), float(i) / float(stacks)}});
    }
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const std::uint32_t a = std::uint32_t(i * (slices + 1) + j), b = a + 1,
                          c = a + std::uint32_t(slices + 1), d = c + 1;
      idx.insert(idx.end(), {a, c, b, b, c, d});
    }
}

Mat4 frustum(float l, float r, float b, float t, float n, float f) {
  Mat4 m;
  m(0, 0) = 2 * n / (r - l);
  m(0, 2) = (r + l) / (r - l);
  m(1, 1) = 2 * n / (t - b);
  m(1, 2) = (t + b) / (t - b);
  m(2, 2) = -(f + n) / (f - n);
  m(2, 3) = -2 * f * n / (f - n);
  m(3, 2) = -1;
  return m;
}

Mat4 translate(Vec3 t) {
  Mat4 m(1.f);
  m(0, 3) = t.x;
  m(1, 3) = t.y;
  m(2, 3) = t.z;
  return m;
}

// Blinn–Phong with one directional light, optionally textured.
struct LitProgram {
  struct Uniforms {
    Mat4 clip_from_world;
    Vec3 light_dir;  // towards the light, unit
    Vec3 eye;
    Vec3 albedo;
    const Texture2D* texture = nullptr;
    Sampler sampler;
  };
  struct Varyings {
    Vec3 normal;
    Vec3 world;
    Vec2 st;
  };
  static constexpr bool may_discard = false;
  static constexpr bool writes_depth = false;
  Vec4 vertex(const MeshVertex& v, Varyings& out, const Uniforms& u) const {
    out.normal = v.normal;
    out.world = v.position;
    out.st = v.st;
    return u.clip_from_world * Vec4(v.position, 1.f);
  }
  bool fragment(const Varyings& in, FragmentContext<Varyings>& ctx, const Uniforms& u,
                Vec4& colour) const {
    const Vec3 n = normalize(in.normal);
    const Vec3 h = normalize(u.light_dir + normalize(u.eye - in.world));
    const float diffuse = std::max(0.f, dot(n, u.light_dir));
    const float spec = std::pow(std::max(0.f, dot(n, h)), 40.f);
    Vec3 albedo = u.albedo;
    if (u.texture)
      albedo =
          sample(*u.texture, u.sampler, in.st, ctx.dx(&Varyings::st), ctx.dy(&Varyings::st)).xyz();
    const Vec3 c = albedo * (0.15f + 0.85f * diffuse) + Vec3(0.5f * spec);
    colour = Vec4(c, 1.f);
    return true;
  }
};

// One constant colour (for outlines).
struct Flat {
  struct Uniforms {
    Mat4 clip_from_world;
  };
  struct Varyings {};
  static constexpr bool may_discard = false;
  static constexpr bool writes_depth = false;
  Vec4 vertex(const MeshVertex& v, Varyings&, const Uniforms& un) const {
    return un.clip_from_world * Vec4(v.position, 1.f);
  }
  bool fragment(const Varyings&, FragmentContext<Varyings>&, const Uniforms&, Vec4& c) const {
    c = {1.f, 1.f, 0.6f, 1.f};
    return true;
  }
};

Texture2D checker_texture() {
  Image<u8> img(256, 256, 3);
  for (Index y = 0; y < 256; ++y)
    for (Index x = 0; x < 256; ++x) {
      const bool c = ((x / 32) + (y / 32)) % 2;
      img.at(x, y, 0) = c ? 230 : 40;
      img.at(x, y, 1) = c ? 200 : 70;
      img.at(x, y, 2) = c ? 120 : 160;
    }
  Texture2D t = Texture2D::from_image(img.cview());
  t.generate_mipmaps();
  return t;
}

void make(DemoGallery& g) {
  const Index W = 512, H = 384;
  const Mat4 proj = frustum(-0.4f, 0.4f, -0.3f, 0.3f, 1.f, 60.f);
  const Mat4 view = translate({0.f, -0.3f, -5.f});
  const Vec3 eye{0.f, 0.3f, 5.f};
  std::vector<MeshVertex> sphere;
  std::vector<std::uint32_t> sphere_idx;
  uv_sphere(1.f, 48, 96, sphere, sphere_idx);
  const std::vector<MeshVertex> floor = {{{-20, -1, 20}, {0, 1, 0}, {0, 0}},
                                         {{20, -1, 20}, {0, 1, 0}, {20, 0}},
                                         {{20, -1, -40}, {0, 1, 0}, {20, 30}},
                                         {{-20, -1, -40}, {0, 1, 0}, {0, 30}}};
  const Texture2D checker = checker_texture();

  FramebufferDesc desc{W, H};
  Framebuffer fb(desc);
  fb.enable_overdraw(true);
  fb.clear_colour({0.08f, 0.09f, 0.12f, 1.f});
  fb.clear_depth(1.f);
  DrawState s;
  s.viewport = {0, 0, float(W), float(H), 0, 1};
  s.depth_test = true;
  LitProgram::Uniforms u{
      proj * view, normalize(Vec3(0.5f, 0.8f, 0.6f)), eye, {0.8f, 0.3f, 0.2f}, nullptr, {}};
  // Floor first (textured, trilinear), then the sphere.
  LitProgram::Uniforms uf = u;
  uf.texture = &checker;
  uf.sampler.min_filter = Filter::Linear;
  uf.sampler.mipmap = MipmapMode::Linear;
  DrawState sf = s;
  sf.topology = Topology::Quads;
  draw(fb, sf, LitProgram{}, std::span<const MeshVertex>(floor), uf);
  draw_indexed(fb, s, LitProgram{}, std::span<const MeshVertex>(sphere),
               std::span<const std::uint32_t>(sphere_idx), u);
  g.add("Pipeline: a lit sphere on a trilinear-filtered floor", "pipeline_sphere.png",
        fb.read_colour_u8(), "Blinn-Phong fragment program, 9,216 triangles, 512×384");
  g.add("Pipeline: the depth buffer as a picture", "pipeline_depth.png", depth_view(fb),
        "near = white");

  // Overdraw without depth test and without culling: the sphere's front and back both count.
  Framebuffer od(desc);
  od.enable_overdraw(true);
  DrawState so = s;
  so.depth_test = false;
  draw(od, sf, LitProgram{}, std::span<const MeshVertex>(floor), uf);
  draw_indexed(od, so, LitProgram{}, std::span<const MeshVertex>(sphere),
               std::span<const std::uint32_t>(sphere_idx), u);
  g.add("Pipeline: overdraw heat map", "pipeline_overdraw.png", overdraw_heat_map(od),
        "blue = 1 fragment, cyan = 3: floor + sphere front + back");

  // Wireframe overlay on the lit render.
  std::vector<MeshVertex> coarse;
  std::vector<std::uint32_t> coarse_idx;
  uv_sphere(1.001f, 12, 24, coarse, coarse_idx);
  draw_indexed(fb, wireframe_overlay(s), Flat{}, std::span<const MeshVertex>(coarse),
               std::span<const std::uint32_t>(coarse_idx), Flat::Uniforms{proj * view});
  g.add("Pipeline: wireframe overlay", "pipeline_wireframe.png", fb.read_colour_u8(),
        "polygon mode line, depth LEQUAL, a coarser sphere's edges");
}

const bool registered = register_demo_section({"Graphics pipeline", 60, make});

}  // namespace
}  // namespace vc::cli::demo_pipeline
