// The gallery's mesh section: orthographic wireframes of GLUT's solids and the Utah teapot
// (drawn with vc::raster's anti-aliased lines, before the renderer shades them), and a
// GLU-tessellated concave polygon with a hole.
#include <fmt/format.h>

#include <cmath>

#include "demo.hpp"
#include "vc/core/convert.hpp"
#include "vc/glu/tessellator.hpp"
#include "vc/mesh/bounds.hpp"
#include "vc/raster/draw.hpp"
#include "vc/shapes/shapes.hpp"

namespace vc::cli::demo_mesh {
namespace {

using math::Vec3;

// Turned by yaw about y then pitch about x, projected along z, fitted to the image.
Image<u8> wireframe(const mesh::LineMesh& lines, Index size) {
  Image<u8> img(size, size, 3);
  fill(img.view(), 255.0);
  const float yaw = 0.6f, pitch = 0.45f;
  std::vector<Vec3> p;
  for (const Vec3& v : lines.positions) {
    const Vec3 a(std::cos(yaw) * v.x + std::sin(yaw) * v.z, v.y,
                 -std::sin(yaw) * v.x + std::cos(yaw) * v.z);
    p.push_back({a.x, std::cos(pitch) * a.y - std::sin(pitch) * a.z,
                 std::sin(pitch) * a.y + std::cos(pitch) * a.z});
  }
  const mesh::Aabb box = mesh::bounds(p);
  const float extent = std::max(box.size().x, box.size().y);
  const float scale = 0.9f * float(size) / (extent > 0 ? extent : 1.0f);
  auto screen = [&](const Vec3& v) {
    return raster::PointF{double(size) / 2 + double((v.x - box.centre().x) * scale),
                          double(size) / 2 - double((v.y - box.centre().y) * scale)};
  };
  for (std::size_t i = 0; i + 1 < lines.indices.size(); i += 2) {
    const Vec3 a = p[lines.indices[i]], b = p[lines.indices[i + 1]];
    // Nearer lines darker: a cue of depth without a depth buffer.
    const double depth =
        0.5 + 0.5 * double((a.z + b.z) * 0.5f - box.centre().z) / double(extent > 0 ? extent : 1);
    const double ink = 40 + 150 * std::clamp(depth, 0.0, 1.0);
    raster::draw_line_aa(img.view(), screen(a), screen(b), {ink * 0.4, ink * 0.6, ink, 0});
  }
  return img;
}

Image<u8> tessellated_polygon(Index size) {
  // A concave outline (an "E"-like comb) with a quadrilateral hole, odd winding rule.
  const std::vector<std::vector<math::Vec3d>> contours = {
      {{0, 0, 0},
       {9, 0, 0},
       {9, 2, 0},
       {4, 2, 0},
       {4, 4, 0},
       {8, 4, 0},
       {8, 6, 0},
       {4, 6, 0},
       {4, 8, 0},
       {9, 8, 0},
       {9, 10, 0},
       {0, 10, 0}},
      {{1, 3, 0}, {2.5, 3, 0}, {2.5, 7, 0}, {1, 6, 0}}};
  const glu::Tessellation t = glu::tessellate(contours, {.rule = glu::WindingRule::Odd});
  Image<u8> img(size, size, 3);
  fill(img.view(), 255.0);
  const double s = double(size) / 11.0;
  auto pt = [&](const math::Vec3d& v) {
    return raster::PointF{(v.x + 1) * s, double(size) - (v.y + 0.5) * s};
  };
  for (std::size_t i = 0; i < t.triangles.size(); i += 3) {
    raster::Contour tri;
    for (int k = 0; k < 3; ++k) tri.push_back(pt(t.vertices[t.triangles[i + std::size_t(k)]]));
    const std::vector<raster::Contour> one = {tri};
    const double shade = 150 + double((i / 3 * 37) % 80);
    raster::fill_polygon(img.view(), std::span<const raster::Contour>(one),
                         raster::FillRule::NonZero, {shade * 0.5, shade * 0.8, shade, 0});
  }
  for (std::size_t i = 0; i < t.triangles.size(); i += 3)
    for (int k = 0; k < 3; ++k)
      raster::draw_line_aa(img.view(), pt(t.vertices[t.triangles[i + std::size_t(k)]]),
                           pt(t.vertices[t.triangles[i + std::size_t((k + 1) % 3)]]),
                           {40, 40, 40, 0});
  return img;
}

const bool registered = register_demo_section(
    {"Meshes: GLUT solids, the teapot, tessellation", 60, [](DemoGallery& g) {
       const Index size = 360;
       g.add("Utah teapot (Newell's 32 Bézier patches, grid 8), wireframe", "mesh_teapot_wire.png",
             wireframe(shapes::wire_teapot(1.0f, 8), size));
       const struct {
         const char* name;
         mesh::LineMesh lines;
       } solids[] = {{"tetrahedron", shapes::wire_tetrahedron()},
                     {"cube", shapes::wire_cube(1.0f)},
                     {"octahedron", shapes::wire_octahedron()},
                     {"dodecahedron", shapes::wire_dodecahedron()},
                     {"icosahedron", shapes::wire_icosahedron()},
                     {"sphere", shapes::wire_sphere(1.0f, 16, 10)},
                     {"torus", shapes::wire_torus(0.3f, 1.0f, 12, 24)},
                     {"cone", shapes::wire_cone(1.0f, 2.0f, 16, 4)}};
       for (const auto& s : solids)
         g.add(fmt::format("{} (GLUT wire, {} edges)", s.name, s.lines.segment_count()),
               fmt::format("mesh_{}_wire.png", s.name), wireframe(s.lines, size / 2));
       g.add("Concave polygon with a hole, tessellated (odd winding rule)", "mesh_tessellation.png",
             tessellated_polygon(size));
     }});

}  // namespace
}  // namespace vc::cli::demo_mesh
