// The GLUT instance of the C API and the surface it gives each window: a C API context (the
// one OSMesa programs get) made current when the window is.
#include "glut_state.hpp"

#include "context.hpp"

namespace vc::capi {

namespace {

class CapiSurface final : public app::Surface {
 public:
  explicit CapiSurface(const app::SurfaceConfig& c)
      : depth_((c.display_mode & app::mode::kDepth) != 0),
        stencil_((c.display_mode & app::mode::kStencil) != 0) {
    context_.bind_framebuffer(GLsizei(c.width), GLsizei(c.height), depth_, stencil_);
  }
  ~CapiSurface() override {
    if (current() == &context_) set_current(nullptr);
  }
  gl::Context& gl() override { return context_.gl(); }
  void make_current() override { set_current(&context_); }
  void resize(Index width, Index height) override {
    context_.bind_framebuffer(GLsizei(width), GLsizei(height), depth_, stencil_);
  }

 private:
  bool depth_, stencil_;
  Context context_;
};

}  // namespace

app::Glut& glut() {
  static app::Glut* instance = [] {
    // Never destroyed: callbacks may run from atexit handlers of the program.
    auto* g = new app::Glut;
    g->set_surface_factory(
        [](const app::SurfaceConfig& c) { return std::make_unique<CapiSurface>(c); });
    return g;
  }();
  return *instance;
}

}  // namespace vc::capi
