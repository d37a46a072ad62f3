// viscomp.scene: rendering a scene (the JSON scene format of `viscomp render`) with the
// software OpenGL pipeline into NumPy arrays (vc::scene's scene_file and renderer).
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>

#include "arrays.hpp"
#include "vc/scene/renderer.hpp"
#include "vc/scene/scene_file.hpp"

namespace vc::python {

namespace {

namespace fs = std::filesystem;

// A scene from a dict (the JSON object), JSON text, or the path of a .json file.
scene::SceneFile scene_of(py::handle s, const std::string& base_dir) {
  if (py::isinstance<py::dict>(s) || py::isinstance<py::list>(s)) {
    const std::string text = py::str(py::module_::import("json").attr("dumps")(s));
    return nogil([&] {
      return scene::parse_scene(text, "<dict>",
                                base_dir.empty() ? fs::current_path() : fs::path(base_dir));
    });
  }
  const std::string text = py::str(py::module_::import("os").attr("fspath")(s));
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '{')
    return nogil([&] {
      return scene::parse_scene(text, "<json>",
                                base_dir.empty() ? fs::current_path() : fs::path(base_dir));
    });
  return nogil([&] { return scene::read_scene(text); });
}

}  // namespace

void bind_scene(py::module_& m) {
  m.def(
      "render",
      [](py::object scene_obj, std::optional<Index> width, std::optional<Index> height,
         std::optional<int> samples, std::optional<bool> lighting, std::optional<bool> wireframe,
         bool depth, const std::string& base_dir) {
        scene::SceneFile sf = scene_of(scene_obj, base_dir);
        scene::RenderOptions o = sf.options;
        if (width) o.width = *width;
        if (height) o.height = *height;
        if (samples) o.samples = *samples;
        if (lighting) o.lighting = *lighting;
        if (wireframe) o.wireframe = *wireframe;
        auto [colour, z] = nogil([&] {
          scene::Renderer r(sf.scene, o);
          r.draw();
          Image<f32> zs;
          if (depth) {
            // The depth of each pixel's first sample (samples = f² per pixel).
            const Image<f32> full = r.context().read_depth();
            const Index f = Index(std::lround(std::sqrt(double(o.samples))));
            zs = Image<f32>(o.width, o.height, 1);
            for (Index y = 0; y < o.height; ++y)
              for (Index x = 0; x < o.width; ++x) zs.at(x, y) = full.at(x * f, y * f);
          }
          return std::pair{r.colour(), std::move(zs)};
        });
        py::object rgb = to_numpy(std::move(colour));
        if (!depth) return rgb;
        return py::object(py::make_tuple(rgb, to_numpy(std::move(z))));
      },
      "scene"_a, py::kw_only(), "width"_a = py::none(), "height"_a = py::none(),
      "samples"_a = py::none(), "lighting"_a = py::none(), "wireframe"_a = py::none(),
      "depth"_a = false, "base_dir"_a = "",
      R"(Renders a scene — a dict in the JSON scene format of `viscomp render`, JSON text, or the path of a .json file — with viscomp's software OpenGL pipeline.

Returns the colour image (H×W×3 uint8 RGB), or (colour, depth) with depth=True: the window
z in [0, 1] of every pixel as H×W float32 (1 where nothing was drawn). width, height,
samples (1, 4, 9, 16), lighting and wireframe override the scene's own render options;
base_dir resolves relative mesh and texture paths of a dict (default: the working directory).

>>> img = viscomp.scene.render({"objects": [{"shape": "teapot"}]}, width=320, height=240))");
}

}  // namespace vc::python
