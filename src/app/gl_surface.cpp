// The default Surface: a vc::gl::Context of the window's size with the buffers its display
// mode asks for (depth and stencil on request; the colour buffer is RGBA8).
#include "vc/app/backend.hpp"

namespace vc::app {

namespace {

class GlSurface final : public Surface {
 public:
  explicit GlSurface(const SurfaceConfig& c)
      : depth_((c.display_mode & mode::kDepth) != 0),
        stencil_((c.display_mode & mode::kStencil) != 0),
        gl_(c.width, c.height) {
    gl_.resize(c.width, c.height, depth_, stencil_);
  }
  gl::Context& gl() override { return gl_; }
  void make_current() override {}
  void resize(Index width, Index height) override {
    if (width == w_ && height == h_) return;
    w_ = width;
    h_ = height;
    gl_.resize(width, height, depth_, stencil_);
  }

 private:
  bool depth_, stencil_;
  gl::Context gl_;
  Index w_ = 0, h_ = 0;
};

}  // namespace

std::unique_ptr<Surface> make_gl_surface(const SurfaceConfig& config) {
  return std::make_unique<GlSurface>(config);
}

}  // namespace vc::app
