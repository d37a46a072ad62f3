#pragma once
// The two seams of vc::app (freeglut's platform hooks): a Backend is the window system — a
// real one (sdl2/) or none (headless/) — and a Surface is the GL context a window draws with.
// The GLUT semantics (glut.hpp) are written once over both.

#include <memory>
#include <string>
#include <vector>

#include "vc/app/types.hpp"
#include "vc/core/image.hpp"
#include "vc/gl/context.hpp"

namespace vc::app {

// The GL context of one window. vc::app draws fonts, shapes and menus through gl(); the C API
// supplies surfaces whose context is also what the gl* entry points draw into.
class Surface {
 public:
  virtual ~Surface() = default;
  virtual gl::Context& gl() = 0;
  // Makes this the context that GL calls reach (glutSetWindow, callbacks).
  virtual void make_current() = 0;
  // The window's new size: a framebuffer of width x height, all other GL state kept.
  virtual void resize(Index width, Index height) = 0;
};

struct SurfaceConfig {
  Index width = 300, height = 300;
  unsigned display_mode = mode::kDefault;
};

// The default surface: a vc::gl::Context of its own (C++ programs such as the viewer draw
// through Surface::gl()).
std::unique_ptr<Surface> make_gl_surface(const SurfaceConfig& config);

// A top-level window as the window system sees it.
struct PlatformWindow {
  int id = 0;
  std::string title;
  int x = 0, y = 0, width = 0, height = 0;
};

class Backend {
 public:
  virtual ~Backend() = default;
  virtual bool headless() const = 0;
  // The screen (glutGet(GLUT_SCREEN_WIDTH) ...), in pixels and millimetres.
  virtual int screen_width() const = 0;
  virtual int screen_height() const = 0;
  virtual int screen_width_mm() const = 0;
  virtual int screen_height_mm() const = 0;

  // Window lifetime and attributes (top-level windows only; subwindows are composed into
  // their parent's picture by the GLUT layer).
  virtual void open(const PlatformWindow& w) = 0;
  virtual void close(int id) = 0;
  virtual void set_title(int id, const std::string& title) = 0;
  virtual void set_geometry(int id, int x, int y, int width, int height) = 0;
  virtual void set_fullscreen(int id, bool on) = 0;
  virtual void set_visible(int id, bool visible, bool iconify) = 0;
  virtual void set_cursor(int id, int glut_cursor) = 0;
  virtual void warp_pointer(int id, int x, int y) = 0;
  // Shows a frame (RGBA, top row first, the window's size).
  virtual void present(int id, const Image<u8>& rgba) = 0;

  // Input: the events that have arrived, without waiting (poll), or waiting up to timeout_ms
  // for the first (wait; -1 waits without limit).
  virtual std::vector<InputEvent> poll() = 0;
  virtual std::vector<InputEvent> wait(int timeout_ms) = 0;
  // Milliseconds since glutInit on the backend's clock (virtual when headless).
  virtual long long elapsed_ms() const = 0;
};

// The headless backend: no window system, a 1280 x 1024 screen; the GLUT layer keeps the
// virtual clock and delivers the scripted input.
std::unique_ptr<Backend> make_headless_backend();

// A window-system backend for the display named by $DISPLAY (SDL2), or nullptr with the
// reason in `why` when it cannot be opened.
std::unique_ptr<Backend> make_sdl2_backend(std::string& why);

}  // namespace vc::app
