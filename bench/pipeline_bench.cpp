// vc::pipeline against Mesa (OSMesa: llvmpipe, and softpipe with --softpipe) on the standard
// scenes of bench/scenes.md, in the same run: ms per frame for each, and the ratio ours/Mesa.
// Ours runs at 1 and 2 threads (vc::set_threads); Mesa runs in a child process per setting
// because llvmpipe reads LP_NUM_THREADS once, when its screen is created: LP_NUM_THREADS=0
// (llvmpipe's single-threaded mode) against our 1 thread, LP_NUM_THREADS=2 against our 2.
// Each scene is drawn by Mesa and then by us at the same thread count, one right after the
// other (MesaServer).
//
//   pipeline_bench [--frames N] [--softpipe] [--scene NAME] [--ours-only]
//   (--scene NAME: the scenes whose name starts with NAME, e.g. "textured" for both textured ones)
//
// Each figure is the median over N frames (default 5) after one warm-up frame. A Mesa frame
// is glClear + draw + glFinish (which includes OSMesa's copy of the colour buffer); ours is
// clear + draw. Run it alone on the machine.

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "mesa_server.hpp"
#include "vc/core/parallel.hpp"
#include "vc/math/mat.hpp"
#include "vc/pipeline/draw.hpp"
#include "vc/pipeline/sampler.hpp"

namespace {

using namespace vc;
using namespace vc::pipeline;
using bench::MesaServer;
using bench::time_frames;
using math::Mat4;
using math::Vec2;
using math::Vec3;
using math::Vec4;

constexpr int W = 1920, H = 1080;

struct MeshVertex {
  Vec3 position;
  Vec3 normal;
  Vec2 st;
  Vec4 colour;
};

struct Scene {
  std::string name;
  std::vector<MeshVertex> vertices;
  std::vector<std::uint32_t> indices;
  Topology topology = Topology::Triangles;
  bool depth = false, blend = false, lit = false, textured = false;
  MipmapMode mip = MipmapMode::None;
  Mat4 clip_from_world = Mat4::identity();
};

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

Scene sphere_scene() {
  Scene s;
  s.name = "triangles";
  const int stacks = 500, slices = 1000;  // 2 · 500 · 1000 = 1,000,000 triangles
  const float pi = std::numbers::pi_v<float>;
  for (int i = 0; i <= stacks; ++i)
    for (int j = 0; j <= slices; ++j) {
      const float th = pi * float(i) / stacks, ph = 2 * pi * float(j) / slices;
      const Vec3 n{std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph)};
      s.vertices.push_back({n, n, {}, Vec4(1)});
    }
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const std::uint32_t a = std::uint32_t(i * (slices + 1) + j), b = a + 1,
                          c = a + std::uint32_t(slices + 1), d = c + 1;
      s.indices.insert(s.indices.end(), {a, c, b, b, c, d});
    }
  s.depth = s.lit = true;
  // Unit sphere at z = -2.6: fills most of the 1080 rows.
  Mat4 t(1.f);
  t(2, 3) = -2.6f;
  s.clip_from_world = frustum(-0.4f * 16 / 9, 0.4f * 16 / 9, -0.4f, 0.4f, 1.f, 10.f) * t;
  return s;
}

Scene small_triangles_scene() {
  Scene s;
  s.name = "small triangles";
  const int nx = 1000, ny = 1000;  // 2,000,000 triangles of ~1 pixel on 1920×1080
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const float x = -1.f + 2.f * float(i) / nx, y = -1.f + 2.f * float(j) / ny;
      s.vertices.push_back(
          {{x, y, 0.f}, {0, 0, 1}, {}, Vec4(float(i % 7) / 7, float(j % 5) / 5, 0.5f, 1)});
    }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::uint32_t a = std::uint32_t(j * (nx + 1) + i), b = a + 1,
                          c = a + std::uint32_t(nx + 1), d = c + 1;
      s.indices.insert(s.indices.end(), {a, b, d, a, d, c});
    }
  s.depth = true;
  return s;
}

// 16 full-screen quads; depth-tested ones are drawn back to front so every fragment passes.
Scene quads_scene(const std::string& name, bool depth, bool blend) {
  Scene s;
  s.name = name;
  for (int q = 0; q < 16; ++q) {
    const float z = 0.9f - 0.1f * float(q);
    const Vec4 c(float(q % 4) / 4, float(q / 4) / 4, 0.5f, blend ? 0.3f : 1.f);
    const std::uint32_t base = std::uint32_t(s.vertices.size());
    s.vertices.push_back({{-1, -1, z}, {0, 0, 1}, {0, 0}, c});
    s.vertices.push_back({{1, -1, z}, {0, 0, 1}, {1, 0}, c});
    s.vertices.push_back({{1, 1, z}, {0, 0, 1}, {1, 1}, c});
    s.vertices.push_back({{-1, 1, z}, {0, 0, 1}, {0, 1}, c});
    s.indices.insert(s.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  s.depth = depth;
  s.blend = blend;
  return s;
}

Scene textured_scene(MipmapMode mip) {
  Scene s;
  s.name = mip == MipmapMode::None ? "textured bilinear" : "textured trilinear";
  // st 0..4 over 1920 pixels: the 1024² texture is minified about 2.1×.
  s.vertices = {{{-1, -1, 0}, {0, 0, 1}, {0, 0}, Vec4(1)},
                {{1, -1, 0}, {0, 0, 1}, {4, 0}, Vec4(1)},
                {{1, 1, 0}, {0, 0, 1}, {4, 4}, Vec4(1)},
                {{-1, 1, 0}, {0, 0, 1}, {0, 4}, Vec4(1)}};
  s.indices = {0, 1, 2, 0, 2, 3};
  s.textured = true;
  s.mip = mip;
  return s;
}

Texture2D make_texture() {
  Texture2D t = Texture2D::from_image(bench::bench_texture_image().cview());
  t.generate_mipmaps();
  return t;
}

// ---- Our programs.
struct Uniforms {
  Mat4 clip_from_world;
  const Texture2D* texture = nullptr;
  Sampler sampler;
};

struct LitProgram {
  using Uniforms = ::Uniforms;
  struct Varyings {
    Vec3 normal;
    Vec3 world;
  };
  static constexpr bool may_discard = false, writes_depth = false;
  Vec4 vertex(const MeshVertex& v, Varyings& o, const Uniforms& u) const {
    o.normal = v.normal;
    o.world = v.position;
    return u.clip_from_world * Vec4(v.position, 1.f);
  }
  bool fragment(const Varyings& in, FragmentContext<Varyings>&, const Uniforms&, Vec4& c) const {
    const Vec3 l = Vec3(0.408248f, 0.816497f, 0.408248f);
    const Vec3 n = normalize(in.normal);
    const Vec3 v = normalize(Vec3(0, 0, 2.6f) - in.world);
    const Vec3 h = normalize(l + v);
    const float d = std::max(dot(n, l), 0.f);
    const float sp = std::pow(std::max(dot(n, h), 0.f), 32.f);
    c = Vec4(Vec3(0.8f, 0.4f, 0.3f) * (0.1f + d) + Vec3(sp), 1.f);
    return true;
  }
};

struct ColourProgram {
  using Uniforms = ::Uniforms;
  struct Varyings {
    Vec4 colour;
  };
  static constexpr bool may_discard = false, writes_depth = false;
  static constexpr int colour_varying = 0;  // fragment() passes the colour through
  Vec4 vertex(const MeshVertex& v, Varyings& o, const Uniforms& u) const {
    o.colour = v.colour;
    return u.clip_from_world * Vec4(v.position, 1.f);
  }
  bool fragment(const Varyings& in, FragmentContext<Varyings>&, const Uniforms&, Vec4& c) const {
    c = in.colour;
    return true;
  }
};

struct TexProgram {
  using Uniforms = ::Uniforms;
  struct Varyings {
    Vec2 st;
  };
  static constexpr bool may_discard = false, writes_depth = false;
  Vec4 vertex(const MeshVertex& v, Varyings& o, const Uniforms& u) const {
    o.st = v.st;
    return u.clip_from_world * Vec4(v.position, 1.f);
  }
  bool fragment(const Varyings& in, FragmentContext<Varyings>& ctx, const Uniforms& u,
                Vec4& c) const {
    c = sample(*u.texture, u.sampler, in.st, ctx.dx(&Varyings::st), ctx.dy(&Varyings::st));
    return true;
  }
  // The same for a block's live quads at once: their texels filtered four quads at a time,
  // the coordinates read in place from the batch.
  void fragment_quads(QuadBatch<Varyings>& b, const Uniforms& u) const {
    sample_quads(*u.texture, u.sampler, b, &Varyings::st, b.colour);
  }
};

double run_ours(const Scene& s, const Texture2D& tex, int threads, int frames) {
  set_threads(threads);
  Framebuffer fb(W, H);
  DrawState st;
  st.viewport = {0, 0, float(W), float(H), 0, 1};
  st.topology = s.topology;
  st.depth_test = s.depth;
  st.blend.enabled = s.blend;
  st.blend.src_rgb = st.blend.src_alpha = BlendFactor::SrcAlpha;
  st.blend.dst_rgb = st.blend.dst_alpha = BlendFactor::OneMinusSrcAlpha;
  Uniforms u{s.clip_from_world, &tex, {}};
  u.sampler.min_filter = Filter::Linear;
  u.sampler.mag_filter = Filter::Linear;
  u.sampler.mipmap = s.mip;
  const std::span<const MeshVertex> v(s.vertices);
  const std::span<const std::uint32_t> idx(s.indices);
  return time_frames(frames, [&] {
    fb.clear_colour({0, 0, 0, 1});
    fb.clear_depth(1.f);
    if (s.lit)
      draw_indexed(fb, st, LitProgram{}, v, idx, u);
    else if (s.textured)
      draw_indexed(fb, st, TexProgram{}, v, idx, u);
    else
      draw_indexed(fb, st, ColourProgram{}, v, idx, u);
  });
}

// ---- Mesa (in a child process).
template <class T>
T proc(const char* name) {
  return reinterpret_cast<T>(OSMesaGetProcAddress(name));
}

GLuint lit_shader_program() {
  auto create_shader = proc<PFNGLCREATESHADERPROC>("glCreateShader");
  auto shader_source = proc<PFNGLSHADERSOURCEPROC>("glShaderSource");
  auto compile = proc<PFNGLCOMPILESHADERPROC>("glCompileShader");
  auto create_program = proc<PFNGLCREATEPROGRAMPROC>("glCreateProgram");
  auto attach = proc<PFNGLATTACHSHADERPROC>("glAttachShader");
  auto link = proc<PFNGLLINKPROGRAMPROC>("glLinkProgram");
  // The same Blinn–Phong as LitProgram, per fragment.
  const char* vs =
      "#version 120\nvarying vec3 n; varying vec3 w;\n"
      "void main() { n = gl_Normal; w = gl_Vertex.xyz; gl_Position = gl_ModelViewProjectionMatrix "
      "* gl_Vertex; }\n";
  const char* fs =
      "#version 120\nvarying vec3 n; varying vec3 w;\n"
      "void main() { vec3 l = vec3(0.408248, 0.816497, 0.408248); vec3 nn = normalize(n);\n"
      " vec3 v = normalize(vec3(0.0, 0.0, 2.6) - w); vec3 h = normalize(l + v);\n"
      " float d = max(dot(nn, l), 0.0); float s = pow(max(dot(nn, h), 0.0), 32.0);\n"
      " gl_FragColor = vec4(vec3(0.8, 0.4, 0.3) * (0.1 + d) + vec3(s), 1.0); }\n";
  const GLuint v = create_shader(GL_VERTEX_SHADER), f = create_shader(GL_FRAGMENT_SHADER);
  shader_source(v, 1, &vs, nullptr);
  shader_source(f, 1, &fs, nullptr);
  compile(v);
  compile(f);
  const GLuint p = create_program();
  attach(p, v);
  attach(p, f);
  link(p);
  return p;
}

double run_mesa(const Scene& s, const Texture2D& tex, int frames) {
  std::vector<u8> buf(std::size_t(W) * H * 4);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx || !OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, W, H)) return -1;
  auto gen_buffers = proc<PFNGLGENBUFFERSPROC>("glGenBuffers");
  auto bind_buffer = proc<PFNGLBINDBUFFERPROC>("glBindBuffer");
  auto buffer_data = proc<PFNGLBUFFERDATAPROC>("glBufferData");
  auto use_program = proc<PFNGLUSEPROGRAMPROC>("glUseProgram");
  GLuint vbo[2];
  gen_buffers(2, vbo);
  bind_buffer(GL_ARRAY_BUFFER, vbo[0]);
  buffer_data(GL_ARRAY_BUFFER, GLsizeiptr(s.vertices.size() * sizeof(MeshVertex)),
              s.vertices.data(), GL_STATIC_DRAW);
  bind_buffer(GL_ELEMENT_ARRAY_BUFFER, vbo[1]);
  buffer_data(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(s.indices.size() * 4), s.indices.data(),
              GL_STATIC_DRAW);
  const auto stride = GLsizei(sizeof(MeshVertex));
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, stride, reinterpret_cast<void*>(offsetof(MeshVertex, position)));
  glEnableClientState(GL_NORMAL_ARRAY);
  glNormalPointer(GL_FLOAT, stride, reinterpret_cast<void*>(offsetof(MeshVertex, normal)));
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glTexCoordPointer(2, GL_FLOAT, stride, reinterpret_cast<void*>(offsetof(MeshVertex, st)));
  glEnableClientState(GL_COLOR_ARRAY);
  glColorPointer(4, GL_FLOAT, stride, reinterpret_cast<void*>(offsetof(MeshVertex, colour)));
  glViewport(0, 0, W, H);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(&s.clip_from_world.cols[0].x);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  if (s.depth) glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  if (s.blend) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  }
  if (s.lit) use_program(lit_shader_program());
  if (s.textured) {
    GLuint id;
    glGenTextures(1, &id);
    glBindTexture(GL_TEXTURE_2D, id);
    vc::bench::gl_tex_image_levels(tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                    s.mip == MipmapMode::None ? GL_LINEAR : GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
  }
  const double ms = time_frames(frames, [&] {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, GLsizei(s.indices.size()), GL_UNSIGNED_INT, nullptr);
    glFinish();
  });
  OSMesaDestroyContext(ctx);
  return ms;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 5;
  bool softpipe = false, ours_only = false;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc)
      frames = std::max(1, std::atoi(argv[++i]));
    else if (a == "--softpipe")
      softpipe = true;
    else if (a == "--scene" && i + 1 < argc)
      only = argv[++i];
    else if (a == "--ours-only")
      ours_only = true;  // for A/B runs of two builds of ours (e.g. under perf stat)
    else {
      std::fprintf(
          stderr, "usage: pipeline_bench [--frames N] [--softpipe] [--scene NAME] [--ours-only]\n");
      return 2;
    }
  }
  const Texture2D tex = make_texture();
  std::vector<std::function<Scene()>> scenes = {sphere_scene,
                                                small_triangles_scene,
                                                [] { return quads_scene("fill", true, false); },
                                                [] { return textured_scene(MipmapMode::None); },
                                                [] { return textured_scene(MipmapMode::Linear); },
                                                [] { return quads_scene("blend", false, true); }};
  std::printf("%-20s %7s %10s %12s %8s%s\n", "scene", "threads", "ours ms", "llvmpipe ms", "ratio",
              softpipe ? "  softpipe ms   ratio" : "");
  // The scenes' names, without building them here (see MesaServer).
  const std::vector<std::string> names = {"triangles",         "small triangles",    "fill",
                                          "textured bilinear", "textured trilinear", "blend"};
  // --scene NAME selects the scenes whose name starts with NAME ("textured": both).
  const auto selected = [&](const std::string& name) { return name.rfind(only, 0) == 0; };
  // The Mesa children, before we draw anything (see MesaServer): llvmpipe at 1 and 2 threads,
  // softpipe at 1.
  std::vector<std::unique_ptr<MesaServer>> mesa;
  if (!ours_only) {
    const auto run = [&](int f) {
      return [&, f](int i) { return run_mesa(scenes[std::size_t(i)](), tex, f); };
    };
    mesa.push_back(std::make_unique<MesaServer>(run(frames), "llvmpipe", "0"));
    mesa.push_back(std::make_unique<MesaServer>(run(frames), "llvmpipe", "2"));
    if (softpipe)
      mesa.push_back(std::make_unique<MesaServer>(run(std::max(1, frames / 2)), "softpipe", "0"));
  }
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    if (!selected(names[i])) continue;
    const Scene s = scenes[i]();
    for (int t : {1, 2}) {
      // Mesa's run of the scene right before ours at the same thread count.
      const double lp = ours_only ? 0.0 : mesa[t == 1 ? 0 : 1]->run(int(i));
      const double sp = softpipe && !ours_only && t == 1 ? mesa[2]->run(int(i)) : 0.0;
      const double ours = run_ours(s, tex, t, frames);
      std::printf("%-20s %7d %10.2f %12.2f %8.2f", s.name.c_str(), t, ours, lp, ours / lp);
      if (softpipe && t == 1) std::printf("  %11.2f %7.2f", sp, ours / sp);
      std::printf("\n");
      std::fflush(stdout);
    }
  }
  return 0;
}
