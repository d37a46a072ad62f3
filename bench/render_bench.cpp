// `viscomp render`-style frames through vc::gl and through Mesa's fixed-function OpenGL
// (OSMesa, llvmpipe) in the same run, at 1920×1080, at 1 and 2 threads: what a user of the
// fixed-function layer meets.
//
//   teapot      the Utah teapot, framed as `viscomp render teapot` frames it: one directional
//               light, Gouraud shading, depth test, back-face culling
//   sphere_1M   a 1M-triangle UV sphere, the same state
//   obj_490k    a bumpy torus of 490 000 triangles written as an OBJ file without normals and
//               read back as `viscomp render model.obj` reads it (smooth normals computed)
//   fill_lit    16 overlapping full-screen quads (GL_QUADS, drawn back to front, so every
//               fragment passes the depth test), lit per vertex with colour material
//   textured    4 overlapping full-screen quads, lit, a 1024² mipmapped texture
//               (GL_LINEAR_MIPMAP_LINEAR, GL_MODULATE, st 0..4: minified about 2.1×)
//
// llvmpipe runs in child processes (bench/mesa_server.hpp): LP_NUM_THREADS=0 (the calling
// thread alone) against our 1 thread, =2 against our 2; each scene is drawn by Mesa and then by
// us at the same setting, one right after the other. Each side draws one warm-up frame and
// then `frames` timed ones; a frame is clear + draw + finish (Mesa's glFinish includes OSMesa's
// colour copy; ours includes nothing more, the frame is in our framebuffer). Medians per frame.
//
//   render_bench [--frames N] [--scene NAME] [--ours-only]
//   (--scene NAME: the scenes whose name starts with NAME)

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "mesa_server.hpp"
#include "vc/core/parallel.hpp"
#include "vc/gl/context.hpp"
#include "vc/glu/glu.hpp"
#include "vc/io/mesh_io.hpp"
#include "vc/mesh/bounds.hpp"
#include "vc/pipeline/texture.hpp"
#include "vc/shapes/shapes.hpp"

namespace {

using vc::math::Mat4;
using vc::math::Vec2;
using vc::math::Vec3;
using vc::math::Vec4;

constexpr int kW = 1920, kH = 1080;

struct Scene {
  std::string name;
  vc::gl::Mode mode = vc::gl::Mode::Triangles;
  std::vector<Vec3> positions, normals;
  std::vector<Vec4> colours;           // empty: the current colour
  std::vector<Vec2> texcoords;         // empty: untextured
  std::vector<std::uint32_t> indices;  // empty: drawn as arrays
  std::vector<vc::gl::Vertex> vertices;
  bool framed = true;  // the `viscomp render` camera; else identity matrices (NDC)
  bool cull = true;
  Vec3 centre;
  float radius = 1.f;

  std::size_t triangles() const {
    const std::size_t n = indices.empty() ? positions.size() : indices.size();
    return mode == vc::gl::Mode::Quads ? n / 4 * 2 : n / 3;
  }
};

// The gl::Vertex array that ours draws, from the arrays Mesa draws.
void finish(Scene& s) {
  for (std::size_t i = 0; i < s.positions.size(); ++i) {
    vc::gl::Vertex v;
    v.position = Vec4(s.positions[i], 1.f);
    v.normal = s.normals[i];
    if (!s.colours.empty()) v.colour = s.colours[i];
    if (!s.texcoords.empty()) v.texcoord = Vec4(s.texcoords[i], 0.f, 1.f);
    s.vertices.push_back(v);
  }
  const vc::mesh::Aabb box = vc::mesh::bounds(s.positions);
  s.centre = box.centre();
  s.radius = box.radius();
}

Scene mesh_scene(const std::string& name, const vc::mesh::PolygonMesh& m) {
  Scene s;
  s.name = name;
  s.positions = m.positions;
  s.normals = m.normals;
  for (vc::Index f = 0; f < m.face_count(); ++f) {
    const auto face = m.face(f);
    for (std::size_t k = 1; k + 1 < face.size(); ++k)
      s.indices.insert(s.indices.end(), {face[0], face[k], face[k + 1]});
  }
  finish(s);
  return s;
}

// A torus with bumps, written to an OBJ file (positions and faces only) and read back as the
// CLI reads a model.
Scene obj_scene() {
  vc::mesh::PolygonMesh m;
  const int rings = 700, sides = 350;  // 245 000 quads
  const float pi = std::numbers::pi_v<float>;
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < sides; ++j) {
      const float u = 2 * pi * float(i) / rings, v = 2 * pi * float(j) / sides;
      const float r = 0.35f + 0.03f * std::sin(13 * u) * std::sin(7 * v);
      m.positions.push_back(Vec3((1.f + r * std::cos(v)) * std::cos(u), r * std::sin(v),
                                 (1.f + r * std::cos(v)) * std::sin(u)));
    }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < sides; ++j) {
      const auto at = [&](int a, int b) { return std::uint32_t((a % rings) * sides + b % sides); };
      const std::uint32_t f[4] = {at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)};
      m.add_face(f);
    }
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("render_bench_" + std::to_string(getpid()) + ".obj"))
                               .string();
  vc::io::MeshFile out;
  out.mesh = std::move(m);
  vc::io::write_obj(path, out);
  const vc::io::MeshFile in = vc::io::read_mesh(path);
  std::filesystem::remove(path);
  return mesh_scene("obj_490k", in.mesh);
}

// n full-screen quads in NDC at z = 0.9 … (back to front), normals tilted at the corners so
// that the lighting varies over each quad.
Scene quads_scene(const std::string& name, int n, bool textured) {
  Scene s;
  s.name = name;
  s.mode = vc::gl::Mode::Quads;
  s.framed = false;
  s.cull = false;
  const float xy[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (int q = 0; q < n; ++q) {
    const float z = 0.9f - 0.1f * float(q);
    const Vec4 c(0.25f + float(q % 4) / 4, 0.25f + float(q / 4) / 4, 0.6f, 1.f);
    for (const auto& p : xy) {
      s.positions.push_back(Vec3(p[0], p[1], z));
      s.normals.push_back(vc::math::normalize(Vec3(0.3f * p[0], 0.2f * p[1], 1.f)));
      s.colours.push_back(c);
      if (textured) s.texcoords.push_back(Vec2(2.f + 2.f * p[0], 2.f + 2.f * p[1]));
    }
  }
  finish(s);
  return s;
}

// The camera of `viscomp render` with no camera options: fovy 45, the bounding sphere framed.
void camera(const Scene& s, Mat4& proj, Mat4& view) {
  proj = view = Mat4::identity();
  if (!s.framed) return;
  const float fit = s.radius / std::sin(0.5f * 45.f * 3.14159265f / 180.f) * 1.05f;
  const Vec3 eye = s.centre + vc::math::normalize(Vec3(0.35f, 0.45f, 1.f)) * fit;
  proj = vc::glu::perspective_matrix(
      45.f, float(kW) / kH, std::max(fit - 1.5f * s.radius, fit * 0.01f), fit + 1.5f * s.radius);
  view = vc::glu::look_at_matrix(eye, s.centre, Vec3(0.f, 1.f, 0.f));
}

struct Texture {
  std::shared_ptr<vc::pipeline::Texture2D> ours;
  vc::pipeline::Sampler sampler;
};

Texture make_texture() {
  Texture t;
  t.ours = std::make_shared<vc::pipeline::Texture2D>(
      vc::pipeline::Texture2D::from_image(vc::bench::bench_texture_image().cview()));
  t.ours->generate_mipmaps();
  t.sampler.min_filter = t.sampler.mag_filter = vc::pipeline::Filter::Linear;
  t.sampler.mipmap = vc::pipeline::MipmapMode::Linear;
  return t;
}

double ours_ms(const Scene& s, const Texture& tex, int threads, int frames) {
  vc::set_threads(threads);
  vc::gl::Context gl(kW, kH);
  Mat4 proj, view;
  camera(s, proj, view);
  gl.matrix_mode(vc::gl::MatrixMode::Projection);
  gl.load_matrix(proj);
  gl.matrix_mode(vc::gl::MatrixMode::Modelview);
  gl.load_matrix(view);
  gl.enable(vc::gl::Cap::DepthTest);
  if (s.cull) gl.enable(vc::gl::Cap::CullFace);
  gl.enable(vc::gl::Cap::Lighting);
  gl.enable(vc::gl::Cap::Light0);
  if (!s.colours.empty()) gl.enable(vc::gl::Cap::ColourMaterial);
  if (!s.texcoords.empty()) {
    gl.bind_texture(tex.ours, tex.sampler);
    gl.tex_env(vc::gl::TexEnv::Modulate);
    gl.enable(vc::gl::Cap::Texture2D);
  }
  return vc::bench::time_frames(frames, [&] {
    gl.clear(true, true);
    if (s.indices.empty())
      gl.draw_vertices(s.mode, s.vertices);
    else
      gl.draw_vertices(s.mode, s.vertices, s.indices);
  });
}

// Runs in a child process (MesaServer) with LP_NUM_THREADS set before Mesa starts.
double mesa_ms(const Scene& s, const Texture& tex, int frames) {
  std::vector<unsigned char> buf(std::size_t(kW) * kH * 4);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx || !OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH)) return -1;
  Mat4 proj, view;
  camera(s, proj, view);
  glViewport(0, 0, kW, kH);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(&proj.cols[0].x);
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixf(&view.cols[0].x);
  glEnable(GL_DEPTH_TEST);
  if (s.cull) glEnable(GL_CULL_FACE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, s.positions.data());
  glNormalPointer(GL_FLOAT, 0, s.normals.data());
  if (!s.colours.empty()) {
    glEnable(GL_COLOR_MATERIAL);
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, s.colours.data());
  }
  if (!s.texcoords.empty()) {
    const vc::pipeline::Texture2D& t = *tex.ours;
    GLuint id;
    glGenTextures(1, &id);
    glBindTexture(GL_TEXTURE_2D, id);
    vc::bench::gl_tex_image_levels(t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, s.texcoords.data());
  }
  const GLenum mode = s.mode == vc::gl::Mode::Quads ? GL_QUADS : GL_TRIANGLES;
  const double ms = vc::bench::time_frames(frames, [&] {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (s.indices.empty())
      glDrawArrays(mode, 0, GLsizei(s.positions.size()));
    else
      glDrawElements(mode, GLsizei(s.indices.size()), GL_UNSIGNED_INT, s.indices.data());
    glFinish();
  });
  OSMesaDestroyContext(ctx);
  return ms;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 10;
  bool ours_only = false;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames" && i + 1 < argc) {
      frames = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--scene" && i + 1 < argc) {
      only = argv[++i];
    } else if (a == "--ours-only") {
      ours_only = true;
    } else {
      std::fprintf(stderr, "usage: render_bench [--frames N] [--scene NAME] [--ours-only]\n");
      return 2;
    }
  }
  // Every scene is built before the Mesa children are forked (they draw the same arrays).
  std::vector<Scene> scenes;
  const auto want = [&](const char* name) { return std::string(name).rfind(only, 0) == 0; };
  if (want("teapot")) scenes.push_back(mesh_scene("teapot", vc::shapes::solid_by_name("teapot")));
  if (want("sphere_1M"))
    scenes.push_back(mesh_scene("sphere_1M", vc::shapes::solid_sphere(1.f, 1000, 500)));
  if (want("obj_490k")) scenes.push_back(obj_scene());
  if (want("fill_lit")) scenes.push_back(quads_scene("fill_lit", 16, false));
  if (want("textured")) scenes.push_back(quads_scene("textured", 4, true));
  const Texture tex = make_texture();
  std::vector<std::unique_ptr<vc::bench::MesaServer>> mesa;
  if (!ours_only)
    for (const char* lp : {"0", "2"})
      mesa.push_back(std::make_unique<vc::bench::MesaServer>(
          [&](int i) { return mesa_ms(scenes[std::size_t(i)], tex, frames); }, "llvmpipe", lp));
  std::printf("%-10s %9s %8s %12s %12s %8s\n", "scene", "triangles", "threads", "vc_gl_ms",
              "llvmpipe_ms", "ratio");
  for (std::size_t i = 0; i < scenes.size(); ++i)
    for (int t : {1, 2}) {
      const double theirs = ours_only ? 0.0 : mesa[t == 1 ? 0 : 1]->run(int(i));
      const double ours = ours_ms(scenes[i], tex, t, frames);
      std::printf("%-10s %9zu %8d %12.2f %12.2f %8.3f\n", scenes[i].name.c_str(),
                  scenes[i].triangles(), t, ours, theirs, theirs > 0 ? ours / theirs : 0.0);
      std::fflush(stdout);
    }
  return 0;
}
