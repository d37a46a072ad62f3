// viscomp render MODEL|SHAPE|SCENE.json -o OUT.png: a mesh, a built-in shape or a scene file
// through vc::scene and vc::gl (fixed-function OpenGL 1.x on the software pipeline), with
// gluLookAt/gluPerspective cameras, GL lights and materials.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "command.hpp"
#include "progress.hpp"
#include "vc/core/error.hpp"
#include "vc/io/mesh_io.hpp"
#include "vc/scene/mesh_object.hpp"
#include "vc/scene/renderer.hpp"
#include "vc/scene/scene_file.hpp"
#include "vc/shapes/shapes.hpp"

namespace vc::cli::cmd_render {
namespace {

struct RenderArgs {
  std::string model, out, size = "800x600", background, eye, center, up, depth_out;
  std::string ambient, diffuse, specular, global_ambient, shading = "gouraud";
  std::vector<std::string> lights, light_colours;
  std::optional<float> fov, near, far, ortho, shininess;
  bool no_lighting = false, wireframe = false, no_cull = false;
  int samples = 1;
  CommonOptions common;
};

// "a,b,c" -> n floats, else UsageError naming the option.
std::vector<float> floats(const std::string& text, std::size_t n, const char* option) {
  std::vector<float> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      v.push_back(std::stof(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw UsageError(fmt::format("{}: '{}' is not a number", option, item));
    }
    if (!std::isfinite(v.back())) throw UsageError(fmt::format("{}: must be finite", option));
  }
  if (v.size() != n)
    throw UsageError(
        fmt::format("{}: expected {} comma-separated numbers, got '{}'", option, n, text));
  return v;
}
std::optional<math::Vec3> vec3(const std::string& t, const char* option) {
  if (t.empty()) return std::nullopt;
  const auto v = floats(t, 3, option);
  return math::Vec3(v[0], v[1], v[2]);
}
std::optional<math::Vec4> colour4(const std::string& t, const char* option) {
  const auto v = vec3(t, option);
  if (!v) return std::nullopt;
  return math::Vec4(*v, 1.f);
}

bool is_scene_file(const std::string& name) {
  std::string ext = std::filesystem::path(name).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".json";
}

// A built-in shape, or a mesh file with its MTL materials and textures; the readers'
// warnings go to stderr.
scene::Object load_model(const std::string& name) {
  for (std::string_view s : shapes::shape_names())
    if (name == s) {
      scene::Object o;
      o.mesh = shapes::solid_by_name(name);
      return o;
    }
  std::string ext = std::filesystem::path(name).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".obj" && ext != ".ply" && ext != ".stl" && ext != ".off" &&
      !std::filesystem::exists(name))
    throw UsageError(fmt::format("'{}' is neither a built-in shape ({}), a mesh file nor a scene",
                                 name, fmt::join(shapes::shape_names(), ", ")));
  io::MeshFile f = io::read_mesh(name);
  std::vector<std::string> warnings = f.warnings;
  scene::TextureCache textures;
  scene::Object o = scene::mesh_object(std::move(f), warnings, textures);
  for (const std::string& w : warnings) std::cerr << "warning: " << w << "\n";
  return o;
}

scene::RenderOptions size_option(const std::string& size, scene::RenderOptions o) {
  long w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(size.c_str(), "%ld%c%ld%c", &w, &x, &h, &extra) != 3 || x != 'x' || w < 1 ||
      h < 1 || w > 16384 || h > 16384)
    throw UsageError("--size: expected WxH with 1 <= W, H <= 16384, got '" + size + "'");
  o.width = w;
  o.height = h;
  return o;
}

// The command line's options over a scene (from a file, or one object): each option given
// replaces what the scene says; the others leave it as it is.
void apply_options(const RenderArgs& o, const CLI::App& app, scene::Scene& s,
                   scene::RenderOptions& r) {
  auto given = [&](const char* name) { return app.count(name) > 0; };
  if (given("--size")) r = size_option(o.size, r);
  if (auto b = vec3(o.background, "--background")) s.background = *b;
  scene::Camera& c = s.camera;
  if (auto v = vec3(o.eye, "--eye")) c.eye = v;
  if (auto v = vec3(o.center, "--center")) c.center = v;
  if (auto v = vec3(o.up, "--up")) c.up = v;
  if (o.fov) {
    if (!(*o.fov > 0.f && *o.fov < 180.f)) throw UsageError("--fov: must be in (0, 180)");
    c.fov_deg = *o.fov;
  }
  if (o.near) c.near = o.near;
  if (o.far) c.far = o.far;
  if (o.ortho) {
    if (!(*o.ortho > 0.f)) throw UsageError("--ortho: must be > 0");
    c.ortho_half_height = o.ortho;
  }
  if (o.lights.size() > 8) throw UsageError("--light: at most 8 lights");
  if (!o.lights.empty()) {
    s.lights.clear();
    for (const std::string& l : o.lights) {
      const auto v = floats(l, 4, "--light");
      scene::Light light;
      light.position = math::Vec4(v[0], v[1], v[2], v[3]);
      s.lights.push_back(light);
    }
  }
  if (o.shininess && !(*o.shininess >= 0.f && *o.shininess <= 128.f))
    throw UsageError("--shininess: must be in [0, 128] (GL's range)");
  // Material options apply to every object (and replace the materials of an OBJ's MTL).
  for (scene::Object& obj : s.objects) {
    const bool any = !o.ambient.empty() || !o.diffuse.empty() || !o.specular.empty() || o.shininess;
    if (any) obj.ranges.clear();
    if (auto v = colour4(o.ambient, "--ambient")) obj.material.ambient = *v;
    if (auto v = colour4(o.diffuse, "--diffuse")) obj.material.diffuse = *v;
    if (auto v = colour4(o.specular, "--specular")) obj.material.specular = *v;
    if (o.shininess) obj.material.shininess = *o.shininess;
  }
  if (auto v = colour4(o.global_ambient, "--global-ambient")) s.global_ambient = *v;
  if (given("--shading"))
    r.shading = o.shading == "flat"    ? gl::ShadeModel::Flat
                : o.shading == "phong" ? gl::ShadeModel::Phong
                : o.shading == "blinn" ? gl::ShadeModel::BlinnPhong
                                       : gl::ShadeModel::Smooth;
  if (o.no_lighting) r.lighting = false;
  if (o.wireframe) r.wireframe = true;
  if (o.no_cull) r.cull = false;
  if (given("--samples")) r.samples = o.samples;
}

const bool registered = register_command(
    {"render", Chapter::Rendering,
     "Render a mesh file (OBJ, PLY, STL), a built-in shape or a scene file (JSON, see "
     "docs/scene.md) with fixed-function OpenGL 1.x lighting",
     "viscomp render teapot -o teapot.png --shading phong --specular 1,1,1 --shininess 40",
     [](CLI::App& app) -> Runner {
       auto o = std::make_shared<RenderArgs>();
       app.add_option("MODEL", o->model,
                      "Mesh file (.obj .ply .stl .off), scene file (.json) or shape: teapot sphere "
                      "torus cube cone cylinder tetrahedron octahedron dodecahedron icosahedron")
           ->required();
       app.add_option("-o,--output", o->out, "Output image (PNG unless the extension says)")
           ->required();
       app.add_option("--size", o->size, "WxH in pixels (default 800x600)");
       app.add_option("--background", o->background, "r,g,b in 0..1 (default 0,0,0)");
       app.add_option("--eye", o->eye, "gluLookAt eye x,y,z (default: framed automatically)");
       app.add_option("--center", o->center, "gluLookAt centre x,y,z (default: the model's)");
       app.add_option("--up", o->up, "gluLookAt up x,y,z (default 0,1,0)");
       app.add_option("--fov", o->fov, "gluPerspective fovy in degrees (default 45)");
       app.add_option("--near", o->near, "near plane distance (default: from the model)");
       app.add_option("--far", o->far, "far plane distance (default: from the model)");
       app.add_option("--ortho", o->ortho, "orthographic with this half-height instead");
       CLI::Option* light_opt =
           app.add_option("--light", o->lights,
                          "light x,y,z,w in world space (w = 0: directional); repeatable, up to 8");
       CLI::Option* colour_opt =
           app.add_option("--light-colour,--light-color", o->light_colours,
                          "r,g,b: diffuse and specular of the --light before it (default white)");
       app.add_option("--ambient", o->ambient, "material ambient r,g,b (GL: 0.2,0.2,0.2)");
       app.add_option("--diffuse", o->diffuse, "material diffuse r,g,b (GL: 0.8,0.8,0.8)");
       app.add_option("--specular", o->specular, "material specular r,g,b (GL: 0,0,0)");
       app.add_option("--shininess", o->shininess, "material shininess 0..128 (GL: 0)");
       app.add_option("--global-ambient", o->global_ambient,
                      "light model ambient r,g,b (GL: 0.2,0.2,0.2)");
       app.add_option("--shading", o->shading,
                      "flat | gouraud (GL_SMOOTH, default) | phong | blinn (per pixel)")
           ->check(CLI::IsMember({"flat", "gouraud", "phong", "blinn"}));
       app.add_flag("--no-lighting", o->no_lighting, "no lighting: the --diffuse colour");
       app.add_flag("--wireframe", o->wireframe, "glPolygonMode(GL_LINE)");
       app.add_flag("--no-cull", o->no_cull, "do not cull back faces");
       app.add_option("--samples", o->samples, "supersampling: 1, 4, 9 or 16 samples per pixel")
           ->check(CLI::IsMember({1, 4, 9, 16}));
       app.add_option("--depth-out", o->depth_out, "also write the depth buffer as a picture");
       add_common_options(app, o->common);
       CLI::App* parsed = &app;
       return [o, parsed, light_opt, colour_opt] {
         apply_common_options(o->common);
         Progress progress("render", !o->common.quiet);
         progress.stage("reading " + o->model);
         scene::Scene sc;
         scene::RenderOptions ro;
         if (is_scene_file(o->model)) {
           scene::SceneFile f = scene::read_scene(o->model);
           for (const std::string& w : f.warnings) std::cerr << "warning: " << w << "\n";
           sc = std::move(f.scene);
           ro = f.options;
         } else {
           ro = size_option(o->size, ro);
           scene::Object obj = load_model(o->model);
           obj.name = o->model;
           sc.objects.push_back(std::move(obj));
         }
         apply_options(*o, *parsed, sc, ro);
         // Pair each --light-colour with the --light given before it.
         int light = -1;
         std::size_t colour = 0;
         for (const CLI::Option* opt : parsed->parse_order()) {
           if (opt == light_opt) {
             ++light;
           } else if (opt == colour_opt) {
             if (light < 0) throw UsageError("--light-colour must follow a --light");
             const math::Vec4 c(*vec3(o->light_colours.at(colour++), "--light-colour"), 1.f);
             sc.lights[std::size_t(light)].diffuse = sc.lights[std::size_t(light)].specular = c;
           }
         }
         scene::Renderer r(sc, ro);
         progress.stage(fmt::format("drawing {} triangles at {}x{}, {} sample{}",
                                    r.triangle_count(), ro.width, ro.height, ro.samples,
                                    ro.samples == 1 ? "" : "s"));
         run_timed(
             "render", o->common, [&] { r.draw(); },
             fmt::format("triangles={}", r.triangle_count()));
         progress.stage("writing " + o->out);
         write_output(o->out, AnyImage(r.colour()));
         if (!o->depth_out.empty()) write_output(o->depth_out, AnyImage(r.depth_picture()));
       };
     }});

}  // namespace
}  // namespace vc::cli::cmd_render
