#pragma once
// GLUT's solids and wireframes drawn through a GL context (freeglut's fg_geometry.c and
// fg_teapot.c) from vc::shapes' meshes, which follow freeglut's parameterisation: solids as
// triangles with their normals (and the teapot's texture coordinates), wires as each face's
// outline with the same normals, so lit wireframes shade as freeglut's do. The colour is the
// current one. Meshes are cached by their parameters, so a shape drawn every frame is built
// once.

#include <string_view>

#include "vc/gl/context.hpp"

namespace vc::app {

enum class ShapeStyle { Solid, Wire };

void draw_sphere(gl::Context& gl, ShapeStyle s, double radius, int slices, int stacks);
void draw_cube(gl::Context& gl, ShapeStyle s, double size);
void draw_cone(gl::Context& gl, ShapeStyle s, double base, double height, int slices, int stacks);
void draw_cylinder(gl::Context& gl, ShapeStyle s, double radius, double height, int slices,
                   int stacks);
void draw_torus(gl::Context& gl, ShapeStyle s, double inner, double outer, int sides, int rings);
void draw_teapot(gl::Context& gl, ShapeStyle s, double size);
// "tetrahedron", "octahedron", "dodecahedron", "icosahedron".
void draw_platonic(gl::Context& gl, ShapeStyle s, std::string_view name);

}  // namespace vc::app
