#pragma once
// Rendering a scene through vc::gl (fixed-function OpenGL 1.x on the software pipeline): the
// one call behind `viscomp render`. The frame is drawn at `samples` times the pixels (a
// square grid per pixel) and resolved by averaging, which is how supersampling antialiases.

#include <vector>

#include "vc/core/image.hpp"
#include "vc/gl/context.hpp"
#include "vc/scene/gl_mesh.hpp"
#include "vc/scene/scene.hpp"

namespace vc::scene {

struct RenderOptions {
  Index width = 800, height = 600;                  // 1..16384
  gl::ShadeModel shading = gl::ShadeModel::Smooth;  // glShadeModel, plus per-pixel Phong/Blinn
  bool lighting = true;    // off: every surface in its material's diffuse colour (glColor)
  bool wireframe = false;  // glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
  bool cull = true;        // glEnable(GL_CULL_FACE) with GL's default: back faces, CCW front
  int samples = 1;         // samples per pixel: 1, 4, 9 or 16
};

// The camera the renderer uses once the scene's unset parts are filled in (see Camera).
struct ResolvedCamera {
  math::Vec3 eye, center, up;
  float near = 0.1f, far = 100.f;
};
ResolvedCamera resolve_camera(const Scene& scene, float aspect);

class Renderer {
 public:
  // Validates the scene and options (vc::Error naming "render" and the argument) and converts
  // the meshes once; draw() may then be called many times (benchmarks). The renderer keeps a
  // reference to the scene (for the model matrices): the scene must outlive it.
  Renderer(const Scene& scene, const RenderOptions& options);
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Clears and draws one frame.
  void draw();
  // The last frame as RGB at the requested size (resolved from the supersampled buffer).
  Image<u8> colour() const;
  // The depth buffer as grey: covered pixels from black (nearest) to 230 (farthest),
  // background white.
  Image<u8> depth_picture() const;
  Index triangle_count() const;
  gl::Context& context() { return gl_; }

 private:
  struct Part {
    std::size_t mesh = 0;
    std::size_t first_index = 0, index_count = 0;
    Material material;
  };
  void set_up_frame();
  void bind_texture(const Material& m);  // GL_TEXTURE_2D state for a part: on with m.texture

  const Scene& scene_;
  RenderOptions options_;
  int factor_;
  gl::Context gl_;
  std::vector<GlMesh> meshes_;  // one per object
  std::vector<Part> parts_;
  ResolvedCamera camera_;
};

// Renders one frame of the scene.
Image<u8> render(const Scene& scene, const RenderOptions& options);

}  // namespace vc::scene
