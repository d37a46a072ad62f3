// GL/glut.h's solids and wires through the current context (vc::app's glut_shapes.hpp).
#include <GL/freeglut.h>

#include "context.hpp"
#include "glut_state.hpp"
#include "vc/app/glut_shapes.hpp"

using vc::app::ShapeStyle;

namespace {

template <class F>
void shape(const char* function, F&& draw) {
  vc::capi::glut().require_init(function);
  vc::capi::gl_call_outside_begin([&](vc::capi::Context& c) { draw(c.gl()); });
}

}  // namespace

extern "C" {

void glutSolidSphere(double r, GLint slices, GLint stacks) {
  shape("glutSolidSphere",
        [&](vc::gl::Context& g) { vc::app::draw_sphere(g, ShapeStyle::Solid, r, slices, stacks); });
}
void glutWireSphere(double r, GLint slices, GLint stacks) {
  shape("glutWireSphere",
        [&](vc::gl::Context& g) { vc::app::draw_sphere(g, ShapeStyle::Wire, r, slices, stacks); });
}
void glutSolidCube(double size) {
  shape("glutSolidCube",
        [&](vc::gl::Context& g) { vc::app::draw_cube(g, ShapeStyle::Solid, size); });
}
void glutWireCube(double size) {
  shape("glutWireCube", [&](vc::gl::Context& g) { vc::app::draw_cube(g, ShapeStyle::Wire, size); });
}
void glutSolidCone(double base, double height, GLint slices, GLint stacks) {
  shape("glutSolidCone", [&](vc::gl::Context& g) {
    vc::app::draw_cone(g, ShapeStyle::Solid, base, height, slices, stacks);
  });
}
void glutWireCone(double base, double height, GLint slices, GLint stacks) {
  shape("glutWireCone", [&](vc::gl::Context& g) {
    vc::app::draw_cone(g, ShapeStyle::Wire, base, height, slices, stacks);
  });
}
void glutSolidCylinder(double radius, double height, GLint slices, GLint stacks) {
  shape("glutSolidCylinder", [&](vc::gl::Context& g) {
    vc::app::draw_cylinder(g, ShapeStyle::Solid, radius, height, slices, stacks);
  });
}
void glutWireCylinder(double radius, double height, GLint slices, GLint stacks) {
  shape("glutWireCylinder", [&](vc::gl::Context& g) {
    vc::app::draw_cylinder(g, ShapeStyle::Wire, radius, height, slices, stacks);
  });
}
void glutSolidTorus(double inner, double outer, GLint sides, GLint rings) {
  shape("glutSolidTorus", [&](vc::gl::Context& g) {
    vc::app::draw_torus(g, ShapeStyle::Solid, inner, outer, sides, rings);
  });
}
void glutWireTorus(double inner, double outer, GLint sides, GLint rings) {
  shape("glutWireTorus", [&](vc::gl::Context& g) {
    vc::app::draw_torus(g, ShapeStyle::Wire, inner, outer, sides, rings);
  });
}
void glutSolidTeapot(double size) {
  shape("glutSolidTeapot",
        [&](vc::gl::Context& g) { vc::app::draw_teapot(g, ShapeStyle::Solid, size); });
}
void glutWireTeapot(double size) {
  shape("glutWireTeapot",
        [&](vc::gl::Context& g) { vc::app::draw_teapot(g, ShapeStyle::Wire, size); });
}
void glutSolidTetrahedron(void) {
  shape("glutSolidTetrahedron",
        [&](vc::gl::Context& g) { vc::app::draw_platonic(g, ShapeStyle::Solid, "tetrahedron"); });
}
void glutWireTetrahedron(void) {
  shape("glutWireTetrahedron",
        [&](vc::gl::Context& g) { vc::app::draw_platonic(g, ShapeStyle::Wire, "tetrahedron"); });
}
void glutSolidOctahedron(void) {
  shape("glutSolidOctahedron",
        [&](vc::gl::Context& g) { vc::app::draw_platonic(g, ShapeStyle::Solid, "octahedron"); });
}
void glutWireOctahedron(void) {
  shape("glutWireOctahedron",
        [&](vc::gl::Context& g) { vc::app::draw_platonic(g, ShapeStyle::Wire, "octahedron"); });
}
void glutSolidDodecahedron(void) {
  shape("glutSolidDodecahedron",
        [&](vc::gl::Context& g) { vc::app::draw_platonic(g, ShapeStyle::Solid, "dodecahedron"); });
}
void glutWireDodecahedron(void) {
  shape("glutWireDodecahedron",
        [&](vc::gl::Context& g) { vc::app::draw_platonic(g, ShapeStyle::Wire, "dodecahedron"); });
}
void glutSolidIcosahedron(void) {
  shape("glutSolidIcosahedron",
        [&](vc::gl::Context& g) { vc::app::draw_platonic(g, ShapeStyle::Solid, "icosahedron"); });
}
void glutWireIcosahedron(void) {
  shape("glutWireIcosahedron",
        [&](vc::gl::Context& g) { vc::app::draw_platonic(g, ShapeStyle::Wire, "icosahedron"); });
}

}  // extern "C"
