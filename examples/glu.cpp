// GLU (vc::glu): gluPerspective and gluLookAt for the camera, the quadrics (sphere, cylinder,
// cone, disk and partial disk) lit by GL, and the polygon tessellator: a self-intersecting
// star cut into triangles under two winding rules — the odd rule leaves the centre (winding
// number 2) out, the non-zero rule fills it.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "example_support.hpp"
#include "vc/gl/context.hpp"
#include "vc/glu/glu.hpp"
#include "vc/glu/quadric.hpp"
#include "vc/glu/tessellator.hpp"
#include "vc/scene/gl_mesh.hpp"

using namespace vc;
using math::Vec4;

static void draw(gl::Context& gl, const mesh::PolygonMesh& m) {
  const scene::GlMesh g = scene::gl_mesh(m, false);
  gl.draw_vertices(gl::Mode::Triangles, g.vertices, g.indices);
}

static Image<u8> quadrics() {
  gl::Context gl(400, 300);
  gl.clear_colour(0.95f, 0.95f, 0.95f, 1.f);
  gl.clear(true, true);
  gl.enable(gl::Cap::DepthTest);
  gl.enable(gl::Cap::Lighting);
  gl.enable(gl::Cap::Light0);
  gl.matrix_mode(gl::MatrixMode::Projection);
  gl.load_matrix(glu::perspective_matrix(40, 4.f / 3.f, 1, 30));
  gl.matrix_mode(gl::MatrixMode::Modelview);
  glu::look_at(gl, {0, 3.5f, 9}, {0, 0.5f, 0}, {0, 1, 0});
  gl.light_position(0, Vec4(2, 5, 5, 0));
  gl.material_diffuse(gl::Face::FrontAndBack, Vec4(0.3f, 0.55f, 0.85f, 1));
  const glu::Quadric q;
  const float x[] = {-3.f, -1.f, 1.f, 3.f};
  const mesh::PolygonMesh parts[] = {
      glu::sphere(q, 0.8, 24, 12), glu::cylinder(q, 0.6, 0.6, 1.5, 20, 4),
      glu::cylinder(q, 0.8, 0.0, 1.5, 20, 4), glu::partial_disk(q, 0.3, 0.9, 24, 3, 0, 270)};
  for (int i = 0; i < 4; ++i) {
    gl.push_matrix();
    gl.translate(x[i], 0, 0);
    gl.rotate(-70, 1, 0, 0);  // the quadrics stand along +z; turn them upright
    draw(gl, parts[i]);
    gl.pop_matrix();
  }
  return gl.read_colour();
}

static Image<u8> star(glu::WindingRule rule, std::size_t& triangles) {
  std::vector<std::vector<math::Vec3d>> contour(1);
  for (int k = 0; k < 5; ++k) {
    const double a = std::numbers::pi / 2 + 2 * std::numbers::pi * (2 * k % 5) / 5;
    contour[0].push_back({std::cos(a), std::sin(a), 0});
  }
  glu::TessellateOptions o;
  o.rule = rule;
  const glu::Tessellation t = glu::tessellate(contour, o);
  triangles = t.triangles.size() / 3;
  gl::Context gl(240, 240);
  gl.clear_colour(1, 1, 1, 1);
  gl.clear(true, true);
  gl.matrix_mode(gl::MatrixMode::Projection);
  gl.load_matrix(glu::ortho2d_matrix(-1.1f, 1.1f, -1.1f, 1.1f));
  gl.matrix_mode(gl::MatrixMode::Modelview);
  std::vector<gl::Vertex> v(t.vertices.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    v[i].position = Vec4(float(t.vertices[i].x), float(t.vertices[i].y), 0, 1);
    v[i].colour = Vec4(0.85f, 0.4f, 0.2f, 1);
  }
  gl.draw_vertices(gl::Mode::Triangles, v, t.triangles);
  for (auto& x : v) x.colour = Vec4(0, 0, 0, 1);
  gl.polygon_mode(pipeline::PolygonMode::Line);
  gl.draw_vertices(gl::Mode::Triangles, v, t.triangles);
  return gl.read_colour();
}

int main(int argc, char** argv) {
  const example::Output out = example::output(argc, argv);
  std::size_t odd = 0, nonzero = 0;
  const Image<u8> a = quadrics(), b = star(glu::WindingRule::Odd, odd),
                  c = star(glu::WindingRule::NonZero, nonzero);
  std::printf("star: %zu triangles with the odd rule, %zu with the non-zero rule\n", odd, nonzero);
  out.save("glu", AnyImage(example::side_by_side({&a, &b, &c})), "GLU: quadrics and tessellation",
           "gluSphere, gluCylinder, a cone and gluPartialDisk (270 degrees); a pentagram "
           "tessellated with GLU_TESS_WINDING_ODD (centre empty) and NONZERO (filled)");
  return nonzero > odd ? 0 : 1;
}
