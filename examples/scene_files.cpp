// Scene files (vc::scene): a camera, lights and objects in JSON (docs/scene.md), read and
// rendered with one call — what `viscomp render scene.json -o out.png` does.
#include <cstdio>

#include "example_support.hpp"
#include "vc/scene/renderer.hpp"
#include "vc/scene/scene_file.hpp"

using namespace vc;

constexpr const char* kScene = R"({
  "camera": {"eye": [0, 2.2, 6], "center": [0, 0.3, 0], "fov": 40},
  "background": [0.08, 0.09, 0.12],
  "render": {"size": [480, 320], "shading": "phong", "samples": 4},
  "lights": [
    {"position": [4, 6, 5, 1], "colour": [1, 0.9, 0.8]},
    {"position": [-5, 2, 1, 0], "colour": [0.25, 0.3, 0.5]}
  ],
  "objects": [
    {"name": "floor", "shape": "cube",
     "material": {"diffuse": [0.5, 0.5, 0.5]},
     "transform": [{"translate": [0, -0.8, 0]}, {"scale": [5, 0.1, 3]}]},
    {"name": "torus", "shape": "torus",
     "material": {"diffuse": [0.8, 0.3, 0.3], "specular": [1, 1, 1], "shininess": 60},
     "transform": [{"translate": [-1.4, 0.1, 0]}, {"rotate": [60, 1, 0, 0]}, {"scale": 0.6}]},
    {"name": "cone", "shape": "cone",
     "material": {"diffuse": [0.3, 0.7, 0.4]},
     "transform": [{"translate": [0.2, -0.7, 0]}, {"rotate": [-90, 1, 0, 0]}, {"scale": 0.6}]},
    {"name": "dodecahedron", "shape": "dodecahedron",
     "material": {"diffuse": [0.3, 0.5, 0.9], "specular": [0.5, 0.5, 0.5], "shininess": 20},
     "transform": [{"translate": [1.6, 0, 0.2]}, {"scale": 0.45}]}
  ]
})";

int main(int argc, char** argv) {
  const example::Output out = example::output(argc, argv);
  // parse_scene reads from text; read_scene(path) reads a file.
  const scene::SceneFile file = scene::parse_scene(kScene, "example.json", ".");
  const Image<u8> picture = scene::render(file.scene, file.options);
  std::printf("%zu objects, %zu lights, %tdx%td\n", file.scene.objects.size(),
              file.scene.lights.size(), picture.width(), picture.height());
  out.save("scene_files", AnyImage(picture.clone()), "Scene files",
           "a JSON scene: camera, two lights, four objects with materials and transforms, "
           "Phong shading, 4 samples per pixel");
  return file.scene.objects.size() == 4 ? 0 : 1;
}
