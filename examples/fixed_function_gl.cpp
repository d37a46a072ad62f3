// Fixed-function OpenGL (vc::gl): the GL 1.x state machine — projection and modelview
// matrices with push/pop for a hierarchy, two lights, materials, smooth shading and the depth
// test — drawing the Utah teapot on a table of cubes. The same calls, in C, work against
// <GL/gl.h>.
#include <cstdio>

#include "example_support.hpp"
#include "vc/gl/context.hpp"
#include "vc/glu/glu.hpp"
#include "vc/scene/gl_mesh.hpp"
#include "vc/shapes/shapes.hpp"

using namespace vc;
using math::Vec4;

// Draws a mesh with its normals through glInterleavedArrays-style vertices.
static void draw(gl::Context& gl, const mesh::PolygonMesh& m) {
  const scene::GlMesh g = scene::gl_mesh(m, false);
  gl.draw_vertices(gl::Mode::Triangles, g.vertices, g.indices);
}

int main(int argc, char** argv) {
  const example::Output out = example::output(argc, argv);
  gl::Context gl(480, 360);
  gl.clear_colour(0.12f, 0.12f, 0.16f, 1.f);
  gl.clear(true, true);
  gl.enable(gl::Cap::DepthTest);
  gl.enable(gl::Cap::Lighting);
  gl.enable(gl::Cap::Light0);
  gl.enable(gl::Cap::Light1);
  gl.enable(gl::Cap::Normalize);

  gl.matrix_mode(gl::MatrixMode::Projection);
  gl.load_matrix(glu::perspective_matrix(35, 480.f / 360.f, 1, 20));
  gl.matrix_mode(gl::MatrixMode::Modelview);
  glu::look_at(gl, {3.5f, 2.6f, 4.5f}, {0, 0.2f, 0}, {0, 1, 0});
  // Light positions are taken through the modelview matrix at the time of the call: after the
  // view, they are fixed in the world.
  gl.light_position(0, Vec4(3, 4, 3, 0));
  gl.light_diffuse(0, Vec4(1, 0.95f, 0.85f, 1));
  gl.light_specular(0, Vec4(1, 1, 1, 1));
  gl.light_position(1, Vec4(-4, 1, -2, 0));
  gl.light_diffuse(1, Vec4(0.2f, 0.25f, 0.45f, 1));

  // The table top and four legs: one cube, scaled and moved by a matrix pushed per part.
  gl.material_diffuse(gl::Face::FrontAndBack, Vec4(0.5f, 0.35f, 0.2f, 1));
  const mesh::PolygonMesh cube = shapes::solid_cube(1);
  gl.push_matrix();
  gl.translate(0, -0.6f, 0);
  gl.scale(3, 0.1f, 2);
  draw(gl, cube);
  gl.pop_matrix();
  for (float x : {-1.3f, 1.3f})
    for (float z : {-0.8f, 0.8f}) {
      gl.push_matrix();
      gl.translate(x, -1.2f, z);
      gl.scale(0.12f, 1.1f, 0.12f);
      draw(gl, cube);
      gl.pop_matrix();
    }
  // The teapot, shiny copper.
  gl.material_diffuse(gl::Face::FrontAndBack, Vec4(0.75f, 0.45f, 0.2f, 1));
  gl.material_specular(gl::Face::FrontAndBack, Vec4(0.9f, 0.9f, 0.9f, 1));
  gl.material_shininess(gl::Face::FrontAndBack, 40);
  gl.shade_model(gl::ShadeModel::Smooth);
  gl.push_matrix();
  gl.translate(0, -0.05f, 0);
  gl.rotate(-30, 0, 1, 0);
  draw(gl, shapes::solid_teapot(0.9f));
  gl.pop_matrix();

  const Image<u8> frame = gl.read_colour();
  // The teapot is at the centre of the picture: lit, so not the background colour.
  const bool lit = frame.at(240, 170, 0) > 60;
  out.save("fixed_function_gl", AnyImage(frame.clone()), "Fixed-function OpenGL (vc::gl)",
           "GL 1.x lighting with two lights, materials, smooth shading, depth test, matrix "
           "push/pop for the table's parts");
  return lit ? 0 : 1;
}
