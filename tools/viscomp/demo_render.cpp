// The gallery's rendering section: the Utah teapot through vc::gl in wireframe, flat, Gouraud
// and per-pixel Phong shading, its depth buffer, the five Platonic solids, and a concave
// polygon with a hole tessellated by vc::glu.
#include <fmt/format.h>

#include "demo.hpp"
#include "render_model.hpp"
#include "vc/gl/context.hpp"
#include "vc/shapes/shapes.hpp"
#if __has_include("vc/glu/tessellator.hpp")
#include "vc/glu/tessellator.hpp"
#define VC_DEMO_HAS_TESSELLATOR 1
#endif

namespace vc::cli {
namespace {

RenderSettings teapot_settings(gl::ShadeModel shading) {
  RenderSettings s;
  s.width = 320;
  s.height = 240;
  s.background = math::Vec3(0.12f, 0.12f, 0.15f);
  s.shading = shading;
  s.cull = false;  // the teapot is open (its lid rests on the rim): both sides show
  s.diffuse = math::Vec4(0.75f, 0.45f, 0.2f, 1.f);
  s.specular = math::Vec4(0.8f, 0.8f, 0.8f, 1.f);
  s.shininess = 24.f;
  s.samples = 4;
  s.lights = {{math::Vec4(2.f, 3.f, 4.f, 0.f), math::Vec3(1.f)},
              {math::Vec4(-3.f, 1.f, -1.f, 0.f), math::Vec3(0.25f, 0.3f, 0.45f)}};
  return s;
}

Image<u8> render(const mesh::PolygonMesh& m, const RenderSettings& s, bool depth = false) {
  const GlMesh g = gl_mesh(m, s.shading == gl::ShadeModel::Flat);
  ModelRenderer r(g, s);
  r.draw();
  return depth ? r.depth_picture() : r.colour();
}

#ifdef VC_DEMO_HAS_TESSELLATOR
// A concave outline (a "C" shape) with a square hole, tessellated with the odd winding rule and
// drawn with vc::gl: triangles filled, their edges in white over them.
Image<u8> tessellated_polygon() {
  using math::Vec3d;
  const std::vector<std::vector<Vec3d>> contours = {
      {{-1.0, -1.0, 0},
       {1.0, -1.0, 0},
       {1.0, -0.5, 0},
       {-0.3, -0.5, 0},
       {-0.3, 0.5, 0},
       {1.0, 0.5, 0},
       {1.0, 1.0, 0},
       {-1.0, 1.0, 0}},
      {{-0.8, -0.2, 0}, {-0.5, -0.2, 0}, {-0.5, 0.2, 0}, {-0.8, 0.2, 0}}};
  const glu::Tessellation t = glu::tessellate(contours);
  gl::Context gl(320, 240);
  gl.clear_colour(0.12f, 0.12f, 0.15f, 1.f);
  gl.clear(true, true);
  gl.matrix_mode(gl::MatrixMode::Projection);
  gl.ortho(-1.6f, 1.6f, -1.2f, 1.2f, -1.f, 1.f);
  gl.matrix_mode(gl::MatrixMode::Modelview);
  std::vector<gl::Vertex> v(t.vertices.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    v[i].position = math::Vec4(float(t.vertices[i].x), float(t.vertices[i].y), 0.f, 1.f);
  gl.colour(0.2f, 0.55f, 0.85f);
  gl.shade_model(gl::ShadeModel::Flat);
  for (auto& x : v) x.colour = math::Vec4(0.2f, 0.55f, 0.85f, 1.f);
  gl.draw_vertices(gl::Mode::Triangles, v, t.triangles);
  for (auto& x : v) x.colour = math::Vec4(1.f, 1.f, 1.f, 1.f);
  gl.polygon_mode(pipeline::PolygonMode::Line);
  gl.draw_vertices(gl::Mode::Triangles, v, t.triangles);
  return gl.read_colour();
}
#endif

const bool registered = register_demo_section(
    {"Rendering: fixed-function OpenGL (vc::gl)", 60, [](DemoGallery& g) {
       const mesh::PolygonMesh teapot = shapes::solid_teapot(1.f, 10);
       const GlMesh tm = gl_mesh(teapot, false);
       RenderSettings wire = teapot_settings(gl::ShadeModel::Smooth);
       wire.wireframe = true;
       wire.lighting = false;
       wire.diffuse = math::Vec4(0.9f, 0.9f, 0.8f, 1.f);
       g.add("Teapot, wireframe (glPolygonMode GL_LINE)", "render_teapot_wire.png",
             AnyImage(render(teapot, wire)), fmt::format("{} triangles", tm.triangle_count()));
       g.add("Teapot, flat shading (GL_FLAT, face normals)", "render_teapot_flat.png",
             AnyImage(render(teapot, teapot_settings(gl::ShadeModel::Flat))),
             "one lit colour per triangle");
       g.add("Teapot, Gouraud shading (GL_SMOOTH)", "render_teapot_gouraud.png",
             AnyImage(render(teapot, teapot_settings(gl::ShadeModel::Smooth))),
             "GL 1.x lighting per vertex, colours interpolated");
       g.add("Teapot, Phong shading (per pixel)", "render_teapot_phong.png",
             AnyImage(render(teapot, teapot_settings(gl::ShadeModel::Phong))),
             "the same lighting equation per fragment, reflection-vector highlights");
       g.add("Teapot, depth buffer", "render_teapot_depth.png",
             AnyImage(render(teapot, teapot_settings(gl::ShadeModel::Smooth), true)),
             "window z, nearest black, background white");
       const char* names[] = {"tetrahedron", "cube", "octahedron", "dodecahedron", "icosahedron"};
       for (const char* n : names) {
         RenderSettings s = teapot_settings(gl::ShadeModel::Flat);
         s.width = 200;
         s.height = 200;
         s.cull = true;
         s.diffuse = math::Vec4(0.35f, 0.6f, 0.9f, 1.f);
         g.add(fmt::format("Platonic solid: {}", n), fmt::format("render_{}.png", n),
               AnyImage(render(shapes::solid_by_name(n), s)), "flat shaded, two lights");
       }
#ifdef VC_DEMO_HAS_TESSELLATOR
       g.add("Concave polygon with a hole, tessellated (vc::glu)", "render_tessellated.png",
             AnyImage(tessellated_polygon()), "odd winding rule; triangle edges in white");
#endif
     }});

}  // namespace
}  // namespace vc::cli
