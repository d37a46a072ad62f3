// The gallery's rendering section: the Utah teapot through vc::gl in wireframe, flat, Gouraud
// and per-pixel Phong shading, its depth buffer, the five Platonic solids, and a concave
// polygon with a hole tessellated by vc::glu.
#include <fmt/format.h>

#include "demo.hpp"
#include "vc/gl/context.hpp"
#include "vc/io/image_io.hpp"
#include "vc/scene/renderer.hpp"
#include "vc/scene/scene_file.hpp"
#include "vc/shapes/shapes.hpp"
#if __has_include("vc/glu/tessellator.hpp")
#include "vc/glu/tessellator.hpp"
#define VC_DEMO_HAS_TESSELLATOR 1
#endif

namespace vc::cli::demo_render {
namespace {

// The gallery's teapot: copper, lit by a white key light and a dim blue fill light.
scene::Scene teapot_scene(const mesh::PolygonMesh& m, const math::Vec4& diffuse) {
  scene::Scene s;
  s.background = math::Vec3(0.12f, 0.12f, 0.15f);
  scene::Object o;
  o.mesh = m;
  o.material.diffuse = diffuse;
  o.material.specular = math::Vec4(0.8f, 0.8f, 0.8f, 1.f);
  o.material.shininess = 24.f;
  s.objects.push_back(std::move(o));
  scene::Light key, fill;
  key.position = math::Vec4(2.f, 3.f, 4.f, 0.f);
  fill.position = math::Vec4(-3.f, 1.f, -1.f, 0.f);
  fill.diffuse = fill.specular = math::Vec4(0.25f, 0.3f, 0.45f, 1.f);
  s.lights = {key, fill};
  return s;
}

scene::RenderOptions options(gl::ShadeModel shading, Index w = 320, Index h = 240) {
  scene::RenderOptions o;
  o.width = w;
  o.height = h;
  o.shading = shading;
  o.cull = false;  // the teapot is open (its lid rests on the rim): both sides show
  o.samples = 4;
  return o;
}

Image<u8> draw(const scene::Scene& sc, const scene::RenderOptions& o, bool depth = false) {
  scene::Renderer r(sc, o);
  r.draw();
  return depth ? r.depth_picture() : r.colour();
}

// A scene file, as `viscomp render still_life.json -o out.png` reads it (docs/scene.md).
constexpr const char* kStillLife = R"({
  "camera": {"eye": [3.2, 2.4, 5.0], "center": [0, 0.35, 0], "fov": 40},
  "background": [0.1, 0.11, 0.14],
  "render": {"size": [480, 320], "shading": "phong", "samples": 4},
  "lights": [
    {"position": [3, 5, 4, 1], "colour": [1, 0.95, 0.85]},
    {"position": [-4, 2, -1, 0], "colour": [0.2, 0.25, 0.4]}
  ],
  "objects": [
    {"name": "table", "shape": "cube",
     "material": {"diffuse": [0.45, 0.32, 0.2], "specular": [0.1, 0.1, 0.1], "shininess": 8},
     "transform": [{"translate": [0, -0.55, 0]}, {"scale": [3.2, 0.1, 2.2]}]},
    {"name": "teapot", "shape": "teapot",
     "material": {"diffuse": [0.75, 0.45, 0.2], "specular": [0.9, 0.9, 0.9], "shininess": 40},
     "transform": [{"translate": [-0.5, 0.0, 0]}, {"rotate": [-30, 0, 1, 0]}, {"scale": 0.55}]},
    {"name": "ball", "shape": "sphere",
     "material": {"diffuse": [0.2, 0.45, 0.8], "specular": [1, 1, 1], "shininess": 90},
     "transform": [{"translate": [1.1, -0.15, 0.6]}, {"scale": 0.35}]},
    {"name": "gem", "shape": "icosahedron",
     "material": {"diffuse": [0.3, 0.75, 0.4], "specular": [0.6, 0.6, 0.6], "shininess": 30},
     "transform": [{"translate": [0.9, -0.2, -0.7]}, {"rotate": [20, 1, 0, 1]}, {"scale": 0.3}]}
  ]
})";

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

// The `viscomp render` options that draw teapot_scene() as options() renders it.
std::string render_flags(const char* diffuse, const char* shading, const char* size = "320x240",
                         bool cull = false) {
  return fmt::format(
      "--size {} --background 0.12,0.12,0.15 --diffuse {} --specular 0.8,0.8,0.8 --shininess 24 "
      "--light 2,3,4,0 --light -3,1,-1,0 --light-colour 0.25,0.3,0.45 --shading {}{} --samples 4",
      size, diffuse, shading, cull ? "" : " --no-cull");
}

const bool registered = register_demo_section(
    {"Rendering: fixed-function OpenGL (vc::gl)", 60, [](DemoGallery& g) {
       // The CLI's built-in teapot, so that each picture's command draws the same mesh.
       const mesh::PolygonMesh teapot = shapes::solid_by_name("teapot");
       const math::Vec4 copper(0.75f, 0.45f, 0.2f, 1.f);
       const scene::Scene pot = teapot_scene(teapot, copper);
       scene::Scene wire_pot = teapot_scene(teapot, math::Vec4(0.9f, 0.9f, 0.8f, 1.f));
       scene::RenderOptions wire = options(gl::ShadeModel::Smooth);
       wire.wireframe = true;
       wire.lighting = false;
       const std::string copper_rgb = "0.75,0.45,0.2";
       g.add("Teapot, wireframe (glPolygonMode GL_LINE)", "render_teapot_wire.png",
             AnyImage(draw(wire_pot, wire)),
             fmt::format("{} triangles", scene::gl_mesh(teapot, false).triangle_count()),
             "viscomp render teapot -o render_teapot_wire.png " +
                 render_flags("0.9,0.9,0.8", "gouraud") + " --wireframe --no-lighting");
       g.add("Teapot, flat shading (GL_FLAT, face normals)", "render_teapot_flat.png",
             AnyImage(draw(pot, options(gl::ShadeModel::Flat))), "one lit colour per triangle",
             "viscomp render teapot -o render_teapot_flat.png " +
                 render_flags(copper_rgb.c_str(), "flat"));
       g.add("Teapot, Gouraud shading (GL_SMOOTH)", "render_teapot_gouraud.png",
             AnyImage(draw(pot, options(gl::ShadeModel::Smooth))),
             "GL 1.x lighting per vertex, colours interpolated",
             "viscomp render teapot -o render_teapot_gouraud.png " +
                 render_flags(copper_rgb.c_str(), "gouraud"));
       g.add("Teapot, Phong shading (per pixel)", "render_teapot_phong.png",
             AnyImage(draw(pot, options(gl::ShadeModel::Phong))),
             "the same lighting equation per fragment, reflection-vector highlights",
             "viscomp render teapot -o render_teapot_phong.png " +
                 render_flags(copper_rgb.c_str(), "phong"));
       g.add("Teapot, depth buffer", "render_teapot_depth.png",
             AnyImage(draw(pot, options(gl::ShadeModel::Smooth), true)),
             "window z, nearest black, background white",
             "viscomp render teapot -o teapot.png --depth-out render_teapot_depth.png " +
                 render_flags(copper_rgb.c_str(), "gouraud"));
       const char* names[] = {"tetrahedron", "cube", "octahedron", "dodecahedron", "icosahedron"};
       for (const char* n : names) {
         const scene::Scene solid =
             teapot_scene(shapes::solid_by_name(n), math::Vec4(0.35f, 0.6f, 0.9f, 1.f));
         scene::RenderOptions o = options(gl::ShadeModel::Flat, 200, 200);
         o.cull = true;
         g.add(fmt::format("Platonic solid: {}", n), fmt::format("render_{}.png", n),
               AnyImage(draw(solid, o)), "flat shaded, two lights",
               fmt::format("viscomp render {0} -o render_{0}.png {1}", n,
                           render_flags("0.35,0.6,0.9", "flat", "200x200", true)));
       }
       {
         const scene::SceneFile f = scene::parse_scene(kStillLife, "still_life.json", ".");
         io::write_file_atomic(g.out_dir() + "/still_life.json",
                               std::as_bytes(std::span(std::string_view(kStillLife))));
         g.add("A scene file: four objects, two lights (vc::scene)", "render_still_life.png",
               AnyImage(draw(f.scene, f.options)), "still_life.json, written beside the gallery",
               "viscomp render still_life.json -o render_still_life.png");
       }
#ifdef VC_DEMO_HAS_TESSELLATOR
       g.add("Concave polygon with a hole, tessellated (vc::glu)", "render_tessellated.png",
             AnyImage(tessellated_polygon()), "odd winding rule; triangle edges in white");
#endif
     }});

}  // namespace
}  // namespace vc::cli::demo_render
