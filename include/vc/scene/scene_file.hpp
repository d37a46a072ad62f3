#pragma once
// Scene files: JSON describing a Scene and the RenderOptions to draw it with. The format is
// in docs/scene.md; in short:
//
//   { "camera": {"eye": [x,y,z], "center": [x,y,z], "up": [x,y,z], "fov": 45,
//                "near": 0.1, "far": 100, "ortho": 2},
//     "background": [r,g,b], "global_ambient": [r,g,b],
//     "render": {"size": [w,h], "shading": "flat|gouraud|phong|blinn", "samples": 4,
//                "lighting": true, "wireframe": false, "cull": true},
//     "lights": [{"position": [x,y,z,w], "ambient": [r,g,b], "diffuse": [r,g,b],
//                 "specular": [r,g,b], "spot_direction": [x,y,z], "spot_cutoff": 30,
//                 "spot_exponent": 10, "attenuation": [c,l,q]}],
//     "objects": [{"name": "pot", "shape": "teapot" | "mesh": "file.obj",
//                  "material": {"ambient": …, "diffuse": …, "specular": …, "emission": …,
//                               "shininess": 40},
//                  "transform": [{"translate": [x,y,z]}, {"rotate": [deg, x,y,z]},
//                                {"scale": s | [x,y,z]}, {"matrix": [16 numbers, column-major]}]}]
//                                }
//
// Every key is optional except "objects"; unknown keys are errors (they are typos). Colours
// are 3 or 4 numbers in [0, 1]. Transform steps multiply in order, as glTranslate/glRotate/
// glScale calls do. Mesh paths are relative to the scene file's folder; an OBJ's MTL
// materials are used for its faces unless the object gives a "material".

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "vc/scene/renderer.hpp"
#include "vc/scene/scene.hpp"

namespace vc::scene {

struct SceneFile {
  Scene scene;
  RenderOptions options;
  // The mesh readers' warnings (io::MeshFile::warnings) for the files the scene names.
  std::vector<std::string> warnings;
};

// Parses scene JSON. `name` names it in messages; `base_dir` resolves relative mesh paths.
// Errors are vc::Error (BadFormat) naming the file and the JSON path, e.g.
// "objects[1].material.diffuse: expected 3 or 4 numbers".
SceneFile parse_scene(std::string_view json, const std::string& name,
                      const std::filesystem::path& base_dir);
// Reads and parses a scene file (at most 16 MiB of JSON).
SceneFile read_scene(const std::string& path);

}  // namespace vc::scene
