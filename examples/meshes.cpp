// Meshes (vc::mesh, vc::shapes): GLUT's sphere as an indexed mesh, welded where its texture
// seam splits vertices, then its vertex/edge/face lists: V - E + F = 2 for a closed surface
// of genus 0; triangle strips from the stripifier (N triangles from N + 2 vertices per strip),
// each strip drawn in its own colour.
#include <cstdio>

#include "example_support.hpp"
#include "vc/gl/context.hpp"
#include "vc/glu/glu.hpp"
#include "vc/mesh/strips.hpp"
#include "vc/mesh/topology.hpp"
#include "vc/mesh/weld.hpp"
#include "vc/shapes/shapes.hpp"

using namespace vc;

int main(int argc, char** argv) {
  const example::Output out = example::output(argc, argv);
  const mesh::PolygonMesh sphere = shapes::solid_sphere(1.f, 24, 12);
  // GLUT's sphere repeats the seam and pole vertices (so texture coordinates can run 0..1):
  // weld by position to get the surface's own vertices.
  const mesh::WeldResult welded = mesh::weld(sphere);
  const mesh::MeshTopology topo(welded.mesh);
  std::printf(
      "sphere: %td vertices (%td before welding), %td edges, %td faces; V - E + F = %td; "
      "closed: %s\n",
      topo.vertex_count(), sphere.vertex_count(), topo.edge_count(), topo.face_count(),
      topo.euler_characteristic(), topo.is_closed() ? "yes" : "no");

  const mesh::TriangleMesh triangles = mesh::triangulate(welded.mesh);
  const mesh::Stripification s = mesh::stripify(triangles);
  std::printf("%zu strips: %td vertices as strips instead of %td as a triangle list\n",
              s.strips.size(), s.vertices_after, s.vertices_before);

  // Each strip in its own colour, drawn as GL_TRIANGLE_STRIP with flat shading.
  gl::Context gl(400, 400);
  gl.clear_colour(1, 1, 1, 1);
  gl.clear(true, true);
  gl.enable(gl::Cap::DepthTest);
  gl.matrix_mode(gl::MatrixMode::Projection);
  gl.load_matrix(glu::perspective_matrix(40, 1, 1, 10));
  gl.matrix_mode(gl::MatrixMode::Modelview);
  glu::look_at(gl, {2.2f, 1.6f, 2.2f}, {0, 0, 0}, {0, 1, 0});
  gl.shade_model(gl::ShadeModel::Flat);
  for (std::size_t k = 0; k < s.strips.size(); ++k) {
    const float h = float(k * 37 % 100) / 100.f;
    std::vector<gl::Vertex> v;
    for (std::uint32_t i : s.strips[k]) {
      gl::Vertex x;
      x.position = math::Vec4(triangles.positions[i], 1.f);
      x.colour = math::Vec4(0.3f + 0.7f * h, 0.9f - 0.6f * h, 0.5f + 0.4f * (1 - h), 1.f);
      v.push_back(x);
    }
    gl.draw_vertices(gl::Mode::TriangleStrip, v);
  }
  out.save("meshes", AnyImage(gl.read_colour()), "Meshes and triangle strips",
           "GLUT's sphere (24 slices, 12 stacks) welded and cut into " +
               std::to_string(s.strips.size()) + " triangle strips, one colour each");
  return topo.euler_characteristic() == 2 && topo.is_closed() ? 0 : 1;
}
