// The headless backend: no window system. Frames go only to VC_GLUT_CAPTURE (the GLUT layer
// writes them); input comes only from VC_GLUT_EVENTS; the clock is the GLUT layer's virtual
// one. The screen is 1280 x 1024 at 96 dpi, the size of the Xvfb screen the tests use.
#include "vc/app/backend.hpp"

namespace vc::app {

namespace {

class HeadlessBackend final : public Backend {
 public:
  bool headless() const override { return true; }
  int screen_width() const override { return 1280; }
  int screen_height() const override { return 1024; }
  int screen_width_mm() const override { return 339; }
  int screen_height_mm() const override { return 271; }
  void open(const PlatformWindow&) override {}
  void close(int) override {}
  void set_title(int, const std::string&) override {}
  void set_geometry(int, int, int, int, int) override {}
  void set_fullscreen(int, bool) override {}
  void set_visible(int, bool, bool) override {}
  void set_cursor(int, int) override {}
  void warp_pointer(int, int, int) override {}
  void present(int, const Image<u8>&) override {}
  std::vector<InputEvent> poll() override { return {}; }
  std::vector<InputEvent> wait(int) override { return {}; }
  long long elapsed_ms() const override { return 0; }
};

}  // namespace

std::unique_ptr<Backend> make_headless_backend() {
  return std::make_unique<HeadlessBackend>();
}

}  // namespace vc::app
