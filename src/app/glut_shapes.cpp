// GLUT's solids and wires through vc::gl (glut_shapes.hpp).
#include "vc/app/glut_shapes.hpp"

#include <list>
#include <mutex>
#include <string>
#include <tuple>

#include "vc/mesh/mesh.hpp"
#include "vc/shapes/shapes.hpp"

namespace vc::app {

namespace {

struct GlShape {
  std::vector<gl::Vertex> vertices;
  std::vector<std::uint32_t> triangles;  // solid
  std::vector<std::uint32_t> outlines;   // wire: each face's edges as line pairs
  bool texcoords = false;
};

GlShape to_gl(const mesh::PolygonMesh& m) {
  GlShape s;
  s.texcoords = m.has_texcoords();
  s.vertices.resize(m.positions.size());
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    gl::Vertex& v = s.vertices[i];
    v.position = math::Vec4(m.positions[i].x, m.positions[i].y, m.positions[i].z, 1.f);
    if (m.has_normals()) v.normal = m.normals[i];
    if (s.texcoords) v.texcoord = math::Vec4(m.texcoords[i].x, m.texcoords[i].y, 0.f, 1.f);
  }
  for (Index f = 0; f < m.face_count(); ++f) {
    const auto face = m.face(f);
    for (std::size_t k = 1; k + 1 < face.size(); ++k) {
      s.triangles.push_back(face[0]);
      s.triangles.push_back(face[k]);
      s.triangles.push_back(face[k + 1]);
    }
    for (std::size_t k = 0; k < face.size(); ++k) {
      s.outlines.push_back(face[k]);
      s.outlines.push_back(face[(k + 1) % face.size()]);
    }
  }
  return s;
}

// A few recent shapes, keyed by kind and parameters (programs draw the same few every frame).
template <class Make>
const GlShape& cached(const std::string& key, Make make) {
  static std::mutex mutex;
  static std::list<std::pair<std::string, GlShape>> recent;
  std::lock_guard lock(mutex);
  for (auto it = recent.begin(); it != recent.end(); ++it)
    if (it->first == key) {
      recent.splice(recent.begin(), recent, it);
      return recent.front().second;
    }
  recent.emplace_front(key, to_gl(make()));
  if (recent.size() > 32) recent.pop_back();
  return recent.front().second;
}

void draw(gl::Context& gl, const GlShape& s, ShapeStyle style) {
  const unsigned from =
      gl::Context::kNormalArray | (s.texcoords ? gl::Context::kTexCoordArray : 0u);
  if (style == ShapeStyle::Solid)
    gl.draw_array_vertices(gl::Mode::Triangles, s.vertices, s.triangles, true, from);
  else
    gl.draw_array_vertices(gl::Mode::Lines, s.vertices, s.outlines, true, from);
}

std::string key(const char* kind, double a = 0, double b = 0, double c = 0, double d = 0) {
  return std::string(kind) + " " + std::to_string(a) + " " + std::to_string(b) + " " +
         std::to_string(c) + " " + std::to_string(d);
}

}  // namespace

void draw_sphere(gl::Context& gl, ShapeStyle s, double radius, int slices, int stacks) {
  if (radius <= 0 || slices < 3 || stacks < 2) return;  // freeglut draws nothing
  draw(gl,
       cached(key("sphere", radius, slices, stacks),
              [&] { return shapes::solid_sphere(float(radius), slices, stacks); }),
       s);
}

void draw_cube(gl::Context& gl, ShapeStyle s, double size) {
  if (size <= 0) return;
  draw(gl, cached(key("cube", size), [&] { return shapes::solid_cube(float(size)); }), s);
}

void draw_cone(gl::Context& gl, ShapeStyle s, double base, double height, int slices, int stacks) {
  if (base <= 0 || height <= 0 || slices < 3 || stacks < 1) return;
  draw(gl,
       cached(key("cone", base, height, slices, stacks),
              [&] { return shapes::solid_cone(float(base), float(height), slices, stacks); }),
       s);
}

void draw_cylinder(gl::Context& gl, ShapeStyle s, double radius, double height, int slices,
                   int stacks) {
  if (radius <= 0 || height <= 0 || slices < 3 || stacks < 1) return;
  draw(gl,
       cached(key("cylinder", radius, height, slices, stacks),
              [&] { return shapes::solid_cylinder(float(radius), float(height), slices, stacks); }),
       s);
}

void draw_torus(gl::Context& gl, ShapeStyle s, double inner, double outer, int sides, int rings) {
  if (inner <= 0 || outer <= inner || sides < 3 || rings < 3) return;
  draw(gl,
       cached(key("torus", inner, outer, sides, rings),
              [&] { return shapes::solid_torus(float(inner), float(outer), sides, rings); }),
       s);
}

void draw_teapot(gl::Context& gl, ShapeStyle s, double size) {
  if (size <= 0) return;
  // freeglut 3's teapot (fg_teapot.c), not GLUT 3.7's: each patch on a 7 x 7 grid for the
  // solid and 9 x 9 for the wire (its GLUT_SOLID_N_SUBDIV 8 and GLUT_WIRE_N_SUBDIV 10 points
  // a side), and centred in height: Newell's z in [0, 3.15] lowered by 1.575 rather than 1.5.
  const int grid = s == ShapeStyle::Solid ? 7 : 9;
  draw(gl,
       cached(key("teapot", size, grid),
              [&] {
                mesh::PolygonMesh m = shapes::solid_teapot(float(size), grid);
                const float lower = float(0.5 * size * 0.075);
                for (math::Vec3& p : m.positions) p.y -= lower;
                return m;
              }),
       s);
}

void draw_platonic(gl::Context& gl, ShapeStyle s, std::string_view name) {
  const std::string n(name);
  draw(gl,
       cached(key(n.c_str()),
              [&] {
                if (n == "tetrahedron") return shapes::solid_tetrahedron();
                if (n == "octahedron") return shapes::solid_octahedron();
                if (n == "dodecahedron") return shapes::solid_dodecahedron();
                return shapes::solid_icosahedron();
              }),
       s);
}

}  // namespace vc::app
