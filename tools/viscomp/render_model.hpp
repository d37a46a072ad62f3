#pragma once
// Rendering one mesh through vc::gl with `viscomp render`'s options (shared by cmd_render.cpp
// and demo_render.cpp). Every option has OpenGL's meaning and, where GL has one, its default.

#include <optional>
#include <string>
#include <vector>

#include "vc/core/image.hpp"
#include "vc/gl/context.hpp"
#include "vc/mesh/mesh.hpp"

namespace vc::cli {

struct RenderLight {
  math::Vec4 position;               // GL_POSITION in world space (set after the view)
  math::Vec3 colour{1.f, 1.f, 1.f};  // diffuse and specular; ambient 0
};

struct RenderSettings {
  Index width = 800, height = 600;
  math::Vec3 background{0.f, 0.f, 0.f};
  // Camera (gluLookAt + gluPerspective or glOrtho). Unset parts are chosen to frame the model.
  std::optional<math::Vec3> eye, center, up;
  float fov_deg = 45.f;
  std::optional<float> near, far;
  std::optional<float> ortho_half_height;
  // Lighting: no lights = one white directional light from the viewer (GL's light 0).
  std::vector<RenderLight> lights;
  std::optional<math::Vec4> ambient, diffuse, specular, global_ambient;
  std::optional<float> shininess;
  gl::ShadeModel shading = gl::ShadeModel::Smooth;
  bool lighting = true;
  bool wireframe = false;
  bool cull = true;
  int samples = 1;  // samples per pixel: 1, 4, 9 or 16 (a square grid)
};

// The vertices and triangles of a mesh as vc::gl draws them (fan-triangulated polygons; face
// normals for flat shading, the mesh's own or computed smooth ones otherwise).
struct GlMesh {
  std::vector<gl::Vertex> vertices;
  std::vector<std::uint32_t> indices;  // triangles
  Index triangle_count() const { return Index(indices.size() / 3); }
};
GlMesh gl_mesh(const mesh::PolygonMesh& mesh, bool flat_normals);

// A context sized for the settings (supersampled) with camera, lights and material set.
class ModelRenderer {
 public:
  ModelRenderer(const GlMesh& mesh, const RenderSettings& s);
  // Clears and draws one frame.
  void draw();
  // The frame as RGB, resolved from the supersampled buffer.
  Image<u8> colour() const;
  // The depth buffer as grey: covered pixels from black (nearest) to 230 (farthest), background
  // white.
  Image<u8> depth_picture() const;
  gl::Context& context() { return gl_; }

 private:
  const GlMesh& mesh_;
  RenderSettings s_;
  int factor_;
  gl::Context gl_;
};

}  // namespace vc::cli
