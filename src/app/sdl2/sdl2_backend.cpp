// The window-system backend: SDL2 windows (X11 under $DISPLAY), each frame copied into the
// window's surface on present, SDL's events turned into GLUT's (keys as an X server with a US
// layout reports them to freeglut: the shifted character, Ctrl+letter as 1..26, Delete as
// 127, Escape 27, Return 13, Backspace 8, Tab 9).
#include <SDL.h>

#include <chrono>
#include <map>

#include "vc/app/backend.hpp"

namespace vc::app {

namespace {

int modifiers(Uint16 mod) {
  int m = 0;
  if (mod & KMOD_SHIFT) m |= kActiveShift;
  if (mod & KMOD_CTRL) m |= kActiveCtrl;
  if (mod & KMOD_ALT) m |= kActiveAlt;
  return m;
}

// The character freeglut reports for a key, or -1 for a special key (special_of) or none.
int character(SDL_Keycode sym, Uint16 mod) {
  switch (sym) {
    case SDLK_ESCAPE:
      return 27;
    case SDLK_RETURN:
    case SDLK_KP_ENTER:
      return 13;
    case SDLK_BACKSPACE:
      return 8;
    case SDLK_TAB:
      return 9;
    case SDLK_DELETE:
      return 127;
    default:
      break;
  }
  if (sym < 32 || sym > 126) return -1;
  int c = int(sym);
  const bool shift = (mod & KMOD_SHIFT) != 0, caps = (mod & KMOD_CAPS) != 0;
  if (c >= 'a' && c <= 'z') {
    if (mod & KMOD_CTRL) return c - 'a' + 1;
    if (shift != caps) c = c - 'a' + 'A';
    return c;
  }
  if (shift) {
    static const char plain[] = "`1234567890-=[]\\;',./";
    static const char shifted[] = "~!@#$%^&*()_+{}|:\"<>?";
    for (int i = 0; plain[i]; ++i)
      if (c == plain[i]) return shifted[i];
  }
  return c;
}

int special(SDL_Keycode sym) {
  if (sym >= SDLK_F1 && sym <= SDLK_F12) return int(sym - SDLK_F1) + 1;
  switch (sym) {
    case SDLK_LEFT:
      return key::kLeft;
    case SDLK_RIGHT:
      return key::kRight;
    case SDLK_UP:
      return key::kUp;
    case SDLK_DOWN:
      return key::kDown;
    case SDLK_PAGEUP:
      return key::kPageUp;
    case SDLK_PAGEDOWN:
      return key::kPageDown;
    case SDLK_HOME:
      return key::kHome;
    case SDLK_END:
      return key::kEnd;
    case SDLK_INSERT:
      return key::kInsert;
    case SDLK_NUMLOCKCLEAR:
      return key::kNumLock;
    case SDLK_LSHIFT:
      return key::kShiftL;
    case SDLK_RSHIFT:
      return key::kShiftR;
    case SDLK_LCTRL:
      return key::kCtrlL;
    case SDLK_RCTRL:
      return key::kCtrlR;
    case SDLK_LALT:
      return key::kAltL;
    case SDLK_RALT:
      return key::kAltR;
    default:
      return -1;
  }
}

SDL_SystemCursor sdl_cursor(int glut) {
  switch (glut) {
    case 2:  // INFO
      return SDL_SYSTEM_CURSOR_HAND;
    case 3:  // DESTROY
      return SDL_SYSTEM_CURSOR_NO;
    case 7:  // WAIT
      return SDL_SYSTEM_CURSOR_WAIT;
    case 8:  // TEXT
      return SDL_SYSTEM_CURSOR_IBEAM;
    case 9:
    case 102:  // CROSSHAIR, FULL_CROSSHAIR
      return SDL_SYSTEM_CURSOR_CROSSHAIR;
    case 10:  // UP_DOWN
    case 12:
    case 13:
      return SDL_SYSTEM_CURSOR_SIZENS;
    case 11:  // LEFT_RIGHT
    case 14:
    case 15:
      return SDL_SYSTEM_CURSOR_SIZEWE;
    case 16:
    case 18:
      return SDL_SYSTEM_CURSOR_SIZENWSE;
    case 17:
    case 19:
      return SDL_SYSTEM_CURSOR_SIZENESW;
    default:
      return SDL_SYSTEM_CURSOR_ARROW;
  }
}

class Sdl2Backend final : public Backend {
 public:
  Sdl2Backend() : start_(std::chrono::steady_clock::now()) {}
  ~Sdl2Backend() override {
    for (auto& [id, w] : windows_) SDL_DestroyWindow(w);
    for (auto& [c, cur] : cursors_) SDL_FreeCursor(cur);
    SDL_QuitSubSystem(SDL_INIT_VIDEO);
  }
  bool headless() const override { return false; }
  int screen_width() const override { return mode().w; }
  int screen_height() const override { return mode().h; }
  int screen_width_mm() const override { return int(mode().w * 25.4 / dpi() + 0.5); }
  int screen_height_mm() const override { return int(mode().h * 25.4 / dpi() + 0.5); }

  void open(const PlatformWindow& p) override {
    SDL_Window* w = SDL_CreateWindow(p.title.c_str(), p.x, p.y, p.width, p.height,
                                     SDL_WINDOW_SHOWN | SDL_WINDOW_RESIZABLE);
    if (!w) return;
    windows_[p.id] = w;
    ids_[SDL_GetWindowID(w)] = p.id;
  }
  void close(int id) override {
    if (SDL_Window* w = find(id)) {
      ids_.erase(SDL_GetWindowID(w));
      SDL_DestroyWindow(w);
      windows_.erase(id);
    }
  }
  void set_title(int id, const std::string& t) override {
    if (SDL_Window* w = find(id)) SDL_SetWindowTitle(w, t.c_str());
  }
  void set_geometry(int id, int x, int y, int width, int height) override {
    if (SDL_Window* w = find(id)) {
      SDL_SetWindowPosition(w, x, y);
      SDL_SetWindowSize(w, width, height);
    }
  }
  void set_fullscreen(int id, bool on) override {
    if (SDL_Window* w = find(id))
      SDL_SetWindowFullscreen(w, on ? SDL_WINDOW_FULLSCREEN_DESKTOP : 0);
  }
  void set_visible(int id, bool visible, bool iconify) override {
    SDL_Window* w = find(id);
    if (!w) return;
    if (visible)
      SDL_ShowWindow(w);
    else if (iconify)
      SDL_MinimizeWindow(w);
    else
      SDL_HideWindow(w);
  }
  void set_cursor(int id, int glut) override {
    (void)id;
    if (glut == kCursorNone) {
      SDL_ShowCursor(SDL_DISABLE);
      return;
    }
    SDL_ShowCursor(SDL_ENABLE);
    const SDL_SystemCursor c = sdl_cursor(glut);
    auto it = cursors_.find(c);
    if (it == cursors_.end()) it = cursors_.emplace(c, SDL_CreateSystemCursor(c)).first;
    if (it->second) SDL_SetCursor(it->second);
  }
  void warp_pointer(int id, int x, int y) override {
    if (SDL_Window* w = find(id)) SDL_WarpMouseInWindow(w, x, y);
  }
  void present(int id, const Image<u8>& rgba) override {
    SDL_Window* w = find(id);
    if (!w) return;
    SDL_Surface* target = SDL_GetWindowSurface(w);
    if (!target) return;
    SDL_Surface* src = SDL_CreateRGBSurfaceWithFormatFrom(
        const_cast<u8*>(rgba.data()), int(rgba.width()), int(rgba.height()), 32,
        int(rgba.stride_bytes()), SDL_PIXELFORMAT_RGBA32);
    if (!src) return;
    SDL_SetSurfaceBlendMode(src, SDL_BLENDMODE_NONE);
    SDL_BlitSurface(src, nullptr, target, nullptr);
    SDL_FreeSurface(src);
    SDL_UpdateWindowSurface(w);
  }

  std::vector<InputEvent> poll() override {
    std::vector<InputEvent> out;
    SDL_Event e;
    while (SDL_PollEvent(&e)) translate(e, out);
    return out;
  }
  std::vector<InputEvent> wait(int timeout_ms) override {
    std::vector<InputEvent> out;
    SDL_Event e;
    if (timeout_ms < 0 ? SDL_WaitEvent(&e) : SDL_WaitEventTimeout(&e, timeout_ms)) {
      translate(e, out);
      while (SDL_PollEvent(&e)) translate(e, out);
    }
    return out;
  }
  long long elapsed_ms() const override {
    return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() -
                                                                 start_)
        .count();
  }

 private:
  SDL_DisplayMode mode() const {
    SDL_DisplayMode m{};
    if (SDL_GetDesktopDisplayMode(0, &m) != 0) m.w = m.h = 0;
    return m;
  }
  double dpi() const {
    float d = 96.f;
    if (SDL_GetDisplayDPI(0, &d, nullptr, nullptr) != 0 || d <= 0.f) d = 96.f;
    return d;
  }
  SDL_Window* find(int id) const {
    const auto it = windows_.find(id);
    return it == windows_.end() ? nullptr : it->second;
  }
  int glut_id(Uint32 sdl_id) const {
    const auto it = ids_.find(sdl_id);
    return it == ids_.end() ? 0 : it->second;
  }
  void translate(const SDL_Event& e, std::vector<InputEvent>& out) {
    using K = InputEvent::Kind;
    InputEvent in;
    switch (e.type) {
      case SDL_KEYDOWN:
      case SDL_KEYUP: {
        in.window = glut_id(e.key.windowID);
        SDL_GetMouseState(&in.x, &in.y);
        in.modifiers = modifiers(e.key.keysym.mod);
        in.repeat = e.key.repeat != 0;
        const bool down = e.type == SDL_KEYDOWN;
        const int c = character(e.key.keysym.sym, e.key.keysym.mod);
        if (c >= 0) {
          in.kind = down ? K::Key : K::KeyUp;
          in.key = c;
        } else if (const int s = special(e.key.keysym.sym); s >= 0) {
          in.kind = down ? K::Special : K::SpecialUp;
          in.key = s;
        } else {
          return;
        }
        break;
      }
      case SDL_MOUSEBUTTONDOWN:
      case SDL_MOUSEBUTTONUP:
        in.window = glut_id(e.button.windowID);
        in.kind = K::Button;
        in.button = e.button.button == SDL_BUTTON_LEFT     ? kLeftButton
                    : e.button.button == SDL_BUTTON_MIDDLE ? kMiddleButton
                    : e.button.button == SDL_BUTTON_RIGHT  ? kRightButton
                                                           : int(e.button.button) + 1;
        in.state = e.type == SDL_MOUSEBUTTONDOWN ? kDown : kUp;
        in.x = e.button.x;
        in.y = e.button.y;
        in.modifiers = modifiers(Uint16(SDL_GetModState()));
        break;
      case SDL_MOUSEMOTION:
        in.window = glut_id(e.motion.windowID);
        in.kind = K::Motion;
        in.x = e.motion.x;
        in.y = e.motion.y;
        break;
      case SDL_MOUSEWHEEL:
        if (e.wheel.y == 0) return;
        in.window = glut_id(e.wheel.windowID);
        in.kind = K::Wheel;
        in.state = e.wheel.y > 0 ? 1 : -1;
        SDL_GetMouseState(&in.x, &in.y);
        in.modifiers = modifiers(Uint16(SDL_GetModState()));
        break;
      case SDL_WINDOWEVENT:
        in.window = glut_id(e.window.windowID);
        switch (e.window.event) {
          case SDL_WINDOWEVENT_SIZE_CHANGED:
            in.kind = K::Resize;
            in.width = e.window.data1;
            in.height = e.window.data2;
            break;
          case SDL_WINDOWEVENT_MOVED:
            in.kind = K::Move;
            in.x = e.window.data1;
            in.y = e.window.data2;
            break;
          case SDL_WINDOWEVENT_CLOSE:
            in.kind = K::Close;
            break;
          case SDL_WINDOWEVENT_ENTER:
            in.kind = K::Entry;
            in.state = kEntered;
            break;
          case SDL_WINDOWEVENT_LEAVE:
            in.kind = K::Entry;
            in.state = kLeft;
            break;
          case SDL_WINDOWEVENT_EXPOSED:
            in.kind = K::Expose;
            break;
          case SDL_WINDOWEVENT_SHOWN:
          case SDL_WINDOWEVENT_RESTORED:
            in.kind = K::Shown;
            break;
          case SDL_WINDOWEVENT_HIDDEN:
          case SDL_WINDOWEVENT_MINIMIZED:
            in.kind = K::Hidden;
            break;
          default:
            return;
        }
        break;
      default:
        return;
    }
    if (in.window) out.push_back(in);
  }

  std::chrono::steady_clock::time_point start_;
  std::map<int, SDL_Window*> windows_;
  std::map<Uint32, int> ids_;
  std::map<SDL_SystemCursor, SDL_Cursor*> cursors_;
};

}  // namespace

std::unique_ptr<Backend> make_sdl2_backend(std::string& why) {
  // SIGINT and SIGTERM end a GLUT program (SDL would turn them into an SDL_QUIT event GLUT has
  // no callback for), and frames reach the window as pixels (X11 shared memory), not through
  // an OpenGL texture SDL would otherwise draw with. The environment may still say otherwise.
  SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");
  SDL_SetHint(SDL_HINT_FRAMEBUFFER_ACCELERATION, "0");
  if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0) {
    why = SDL_GetError();
    return nullptr;
  }
  return std::make_unique<Sdl2Backend>();
}

}  // namespace vc::app
