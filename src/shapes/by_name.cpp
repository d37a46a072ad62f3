// Shapes by GLUT name, for the CLI and scenes.
#include <string>

#include "vc/core/error.hpp"
#include "vc/shapes/shapes.hpp"

namespace vc::shapes {

const std::vector<std::string_view>& shape_names() {
  static const std::vector<std::string_view> names = {
      "teapot",   "sphere",      "cube",       "cone",         "torus",
      "cylinder", "tetrahedron", "octahedron", "dodecahedron", "icosahedron"};
  return names;
}

PolygonMesh solid_by_name(std::string_view name) {
  if (name == "teapot") return solid_teapot(1.0f, 10);
  if (name == "sphere") return solid_sphere(1.0f, 32, 16);
  if (name == "cube") return solid_cube(1.5f);
  if (name == "cone") return solid_cone(1.0f, 2.0f, 32, 8);
  if (name == "torus") return solid_torus(0.3f, 1.0f, 24, 48);
  if (name == "cylinder") return solid_cylinder(1.0f, 2.0f, 32, 8);
  if (name == "tetrahedron") return solid_tetrahedron();
  if (name == "octahedron") return solid_octahedron();
  if (name == "dodecahedron") return solid_dodecahedron();
  if (name == "icosahedron") return solid_icosahedron();
  throw_invalid("solid_by_name", "name", "unknown shape '" + std::string(name) + "'");
}

}  // namespace vc::shapes
