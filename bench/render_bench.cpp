// `viscomp render`-equivalent frames through vc::gl and through Mesa's fixed-function OpenGL
// (OSMesa, llvmpipe) in the same run: the Utah teapot and a 1M-triangle sphere at 1920×1080,
// one directional light, Gouraud shading, depth test, back-face culling, at 1 and 2 threads.
//
// llvmpipe reads LP_NUM_THREADS once per process, so each Mesa setting runs in a forked child
// (LP_NUM_THREADS=0: the calling thread only, compared with our 1 thread; =2: two raster
// threads, compared with our 2). Each side draws one warm-up frame and then `frames` timed
// ones; a frame is clear + draw + finish (Mesa's glFinish includes OSMesa's colour copy; ours
// includes nothing more, the frame is in our framebuffer). Medians are printed per frame.
//
//   render_bench [frames=10] [--ours | --mesa]   (one side alone, for profiling it)

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "vc/core/parallel.hpp"
#include "vc/gl/context.hpp"
#include "vc/glu/glu.hpp"
#include "vc/mesh/bounds.hpp"
#include "vc/shapes/shapes.hpp"

namespace {

using vc::math::Vec3;
using vc::math::Vec4;
using Clock = std::chrono::steady_clock;

constexpr int kW = 1920, kH = 1080;

struct Scene {
  std::string name;
  std::vector<float> positions, normals;  // 3 per vertex
  std::vector<std::uint32_t> indices;     // triangles
  std::vector<vc::gl::Vertex> vertices;
  Vec3 centre;
  float radius = 1.f;
};

Scene make_scene(const std::string& name, const vc::mesh::PolygonMesh& m) {
  Scene s;
  s.name = name;
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const Vec3 p = m.positions[i], n = m.normals[i];
    s.positions.insert(s.positions.end(), {p.x, p.y, p.z});
    s.normals.insert(s.normals.end(), {n.x, n.y, n.z});
    vc::gl::Vertex v;
    v.position = Vec4(p, 1.f);
    v.normal = n;
    s.vertices.push_back(v);
  }
  for (vc::Index f = 0; f < m.face_count(); ++f) {
    const auto face = m.face(f);
    for (std::size_t k = 1; k + 1 < face.size(); ++k)
      s.indices.insert(s.indices.end(), {face[0], face[k], face[k + 1]});
  }
  const vc::mesh::Aabb box = vc::mesh::bounds(m.positions);
  s.centre = box.centre();
  s.radius = box.radius();
  return s;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// The camera of `viscomp render` with no camera options: fovy 45, the bounding sphere framed.
void camera(const Scene& s, vc::math::Mat4& proj, vc::math::Mat4& view) {
  const float fit = s.radius / std::sin(0.5f * 45.f * 3.14159265f / 180.f) * 1.05f;
  const Vec3 eye = s.centre + vc::math::normalize(Vec3(0.35f, 0.45f, 1.f)) * fit;
  proj = vc::glu::perspective_matrix(
      45.f, float(kW) / kH, std::max(fit - 1.5f * s.radius, fit * 0.01f), fit + 1.5f * s.radius);
  view = vc::glu::look_at_matrix(eye, s.centre, Vec3(0.f, 1.f, 0.f));
}

double ours_ms(const Scene& s, int threads, int frames) {
  vc::set_threads(threads);
  vc::gl::Context gl(kW, kH);
  vc::math::Mat4 proj, view;
  camera(s, proj, view);
  gl.matrix_mode(vc::gl::MatrixMode::Projection);
  gl.load_matrix(proj);
  gl.matrix_mode(vc::gl::MatrixMode::Modelview);
  gl.load_matrix(view);
  gl.enable(vc::gl::Cap::DepthTest);
  gl.enable(vc::gl::Cap::CullFace);
  gl.enable(vc::gl::Cap::Lighting);
  gl.enable(vc::gl::Cap::Light0);
  std::vector<double> ms;
  for (int i = 0; i <= frames; ++i) {
    const auto t0 = Clock::now();
    gl.clear(true, true);
    gl.draw_vertices(vc::gl::Mode::Triangles, s.vertices, s.indices);
    const double t = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    if (i > 0) ms.push_back(t);
  }
  return median(ms);
}

// Runs in a child process with LP_NUM_THREADS set before Mesa starts.
double mesa_ms(const Scene& s, int frames) {
  std::vector<unsigned char> buf(std::size_t(kW) * kH * 4);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx || !OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH)) return -1;
  vc::math::Mat4 proj, view;
  camera(s, proj, view);
  glViewport(0, 0, kW, kH);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(&proj.cols[0].x);
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixf(&view.cols[0].x);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, s.positions.data());
  glNormalPointer(GL_FLOAT, 0, s.normals.data());
  std::vector<double> ms;
  for (int i = 0; i <= frames; ++i) {
    const auto t0 = Clock::now();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, GLsizei(s.indices.size()), GL_UNSIGNED_INT, s.indices.data());
    glFinish();
    const double t = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    if (i > 0) ms.push_back(t);
  }
  OSMesaDestroyContext(ctx);
  return median(ms);
}

double mesa_in_child(const Scene& s, int lp_threads, int frames) {
  int fd[2];
  if (pipe(fd) != 0) return -1;
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    setenv("LP_NUM_THREADS", std::to_string(lp_threads).c_str(), 1);
    const double ms = mesa_ms(s, frames);
    if (write(fd[1], &ms, sizeof ms) != ssize_t(sizeof ms)) _exit(1);
    _exit(0);
  }
  close(fd[1]);
  double ms = -1;
  if (read(fd[0], &ms, sizeof ms) != ssize_t(sizeof ms)) ms = -1;
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return ms;
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(1, std::atoi(argv[1])) : 10;
  const bool ours_only = argc > 2 && std::string(argv[2]) == "--ours";
  const bool mesa_only = argc > 2 && std::string(argv[2]) == "--mesa";
  std::vector<Scene> scenes;
  scenes.push_back(make_scene("teapot", vc::shapes::solid_by_name("teapot")));
  scenes.push_back(make_scene("sphere_1M", vc::shapes::solid_sphere(1.f, 1000, 500)));
  std::printf("%-10s %9s %8s %12s %12s %8s\n", "scene", "triangles", "threads", "vc_gl_ms",
              "llvmpipe_ms", "ratio");
  // Every Mesa run first, each in a child forked before this process has drawn anything: a
  // child forked later inherits our heap copy-on-write, and its allocations landing on our
  // freed pages made llvmpipe up to 4× slower (page copies, not Mesa's own work).
  constexpr std::pair<int, int> kSettings[] = {{1, 0}, {2, 2}};  // ours threads, LP_NUM_THREADS
  std::vector<double> mesa;
  for (const Scene& s : scenes)
    for (const auto& [ours_threads, lp] : kSettings)
      mesa.push_back(ours_only ? 0.0 : mesa_in_child(s, lp, frames));
  std::size_t k = 0;
  for (const Scene& s : scenes) {
    for (const auto& [ours_threads, lp] : kSettings) {
      const double theirs = mesa[k++];
      const double ours = mesa_only ? 0.0 : ours_ms(s, ours_threads, frames);
      std::printf("%-10s %9zu %8d %12.2f %12.2f %8.3f\n", s.name.c_str(), s.indices.size() / 3,
                  ours_threads, ours, theirs, theirs > 0 ? ours / theirs : 0.0);
      std::fflush(stdout);
    }
  }
  return 0;
}
