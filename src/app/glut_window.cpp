// Windows and subwindows (fg_window.c's part of GLUT): creation and destruction, the current
// window, geometry, visibility, full screen, cursors, and redisplay requests.
#include <algorithm>

#include "vc/app/glut.hpp"

namespace vc::app {

namespace {
constexpr int kMaxSide = 16384;
}

Window* Glut::window(int id) {
  const auto it = windows_.find(id);
  return it == windows_.end() || it->second.destroyed ? nullptr : &it->second;
}
const Window* Glut::window(int id) const {
  const auto it = windows_.find(id);
  return it == windows_.end() || it->second.destroyed ? nullptr : &it->second;
}

std::vector<int> Glut::window_ids() const {
  std::vector<int> ids;
  for (const auto& [id, w] : windows_)
    if (!w.destroyed) ids.push_back(id);
  return ids;
}

Window& Glut::current(const char* function) {
  require_init(function);
  Window* w = window(current_window_);
  if (!w)
    fatal(std::string(" ERROR:  Function <") + function +
          "> called with no current window defined.");
  return *w;
}

Window& Glut::top_level(Window& w) {
  Window* t = &w;
  while (t->parent != 0) t = window(t->parent);
  return *t;
}

void Glut::make_current(Window& w) {
  current_window_ = w.id;
  w.surface->make_current();
}

void Glut::call(Window& w, const std::function<void()>& f) {
  if (!f) return;
  make_current(w);
  ++dispatch_depth_;
  f();
  --dispatch_depth_;
}

int Glut::create_window(const std::string& title) {
  require_init("glutCreateWindow");
  const int id = next_window_++;
  Window& w = windows_[id];
  w.id = id;
  w.title = w.icon_title = title;
  w.width = init_w_;
  w.height = init_h_;
  w.x = init_x_ >= 0 ? init_x_ : 0;
  w.y = init_y_ >= 0 ? init_y_ : 0;
  w.display_mode = init_mode_;
  w.visible = !init_iconic_;
  w.surface = surface_factory_({w.width, w.height, w.display_mode});
  backend_->open({id, title, w.x, w.y, w.width, w.height});
  if (!w.visible) backend_->set_visible(id, false, true);
  make_current(w);
  return id;
}

int Glut::create_subwindow(int parent_id, int x, int y, int width, int height) {
  require_init("glutCreateSubWindow");
  Window* parent = window(parent_id);
  if (!parent) fatal("glutCreateSubWindow: window " + std::to_string(parent_id) + " not found");
  const int id = next_window_++;
  Window& w = windows_[id];
  parent = window(parent_id);
  w.id = id;
  w.parent = parent_id;
  // GLUT: negative positions count from the parent's right/bottom edge.
  w.x = x < 0 ? parent->width + x : x;
  w.y = y < 0 ? parent->height + y : y;
  w.width = std::clamp(width, 1, kMaxSide);
  w.height = std::clamp(height, 1, kMaxSide);
  w.display_mode = init_mode_;
  w.surface = surface_factory_({w.width, w.height, w.display_mode});
  parent->children.push_back(id);
  make_current(w);
  return id;
}

void Glut::destroy_window(int id) {
  require_init("glutDestroyWindow");
  if (!window(id)) return;
  if (dispatch_depth_ > 0) {
    // Inside a callback: done when it returns (freeglut's destroy list).
    if (std::find(to_destroy_.begin(), to_destroy_.end(), id) == to_destroy_.end())
      to_destroy_.push_back(id);
    return;
  }
  really_destroy(id);
}

void Glut::really_destroy(int id) {
  Window* w = window(id);
  if (!w) return;
  for (int child : std::vector<int>(w->children)) really_destroy(child);
  w = window(id);
  // The close callback runs with the window current (freeglut's destroy callback).
  if (w->cb.close) call(*w, w->cb.close);
  w = window(id);
  if (open_menu_ && open_menu_->window == id) open_menu_.reset();
  if (w->parent == 0) backend_->close(id);
  if (Window* p = window(w->parent)) {
    auto& c = p->children;
    c.erase(std::remove(c.begin(), c.end(), id), c.end());
    p->needs_redisplay = true;
  }
  w->destroyed = true;
  w->surface.reset();
  w->cb = {};
  if (current_window_ == id) current_window_ = 0;
  if (target_window_ == id) target_window_ = 0;
  if (game_mode_window_ == id) game_mode_window_ = 0;
}

void Glut::flush_destroyed() {
  while (!to_destroy_.empty()) {
    const int id = to_destroy_.front();
    to_destroy_.erase(to_destroy_.begin());
    really_destroy(id);
  }
}

bool Glut::any_top_level() const {
  for (const auto& [id, w] : windows_)
    if (!w.destroyed && w.parent == 0) return true;
  return false;
}

void Glut::set_window(int id) {
  require_init("glutSetWindow");
  Window* w = window(id);
  if (!w) {
    warning("glutSetWindow(): window ID " + std::to_string(id) + " not found!");
    return;
  }
  make_current(*w);
}

void Glut::set_window_title(const std::string& title) {
  Window& w = current("glutSetWindowTitle");
  w.title = title;
  if (w.parent == 0) backend_->set_title(w.id, title);
}

void Glut::set_icon_title(const std::string& title) {
  current("glutSetIconTitle").icon_title = title;
}

void Glut::resize_window(Window& w, int width, int height) {
  width = std::clamp(width, 1, kMaxSide);
  height = std::clamp(height, 1, kMaxSide);
  if (width == w.width && height == w.height && !w.needs_init) return;
  w.width = width;
  w.height = height;
  w.needs_reshape = true;
  w.needs_redisplay = true;
}

void Glut::reshape_window(int width, int height) {
  Window& w = current("glutReshapeWindow");
  if (w.fullscreen) w.fullscreen = false;
  resize_window(w, width, height);
  if (w.parent == 0) backend_->set_geometry(w.id, w.x, w.y, w.width, w.height);
  if (Window* p = window(w.parent)) p->needs_redisplay = true;
}

void Glut::position_window(int x, int y) {
  Window& w = current("glutPositionWindow");
  w.fullscreen = false;
  w.x = x;
  w.y = y;
  if (w.parent == 0)
    backend_->set_geometry(w.id, x, y, w.width, w.height);
  else if (Window* p = window(w.parent))
    p->needs_redisplay = true;
  if (w.cb.position) {
    // freeglut: glutPositionFunc reports the new position.
    call(w, [&] { w.cb.position(x, y); });
  }
}

void Glut::show_window() {
  Window& w = current("glutShowWindow");
  if (w.visible) return;
  w.visible = true;
  w.needs_visibility = true;
  w.needs_redisplay = true;
  if (w.parent == 0) backend_->set_visible(w.id, true, false);
}

void Glut::hide_window() {
  Window& w = current("glutHideWindow");
  if (!w.visible) return;
  w.visible = false;
  w.needs_visibility = true;
  if (w.parent == 0) backend_->set_visible(w.id, false, false);
}

void Glut::iconify_window() {
  Window& w = current("glutIconifyWindow");
  if (w.parent != 0 || !w.visible) return;
  w.visible = false;
  w.needs_visibility = true;
  backend_->set_visible(w.id, false, true);
}

void Glut::full_screen() {
  Window& w = current("glutFullScreen");
  if (w.parent != 0) {
    warning("glutFullScreen(): not allowed on subwindows");
    return;
  }
  if (w.fullscreen) return;
  w.saved_x = w.x;
  w.saved_y = w.y;
  w.saved_width = w.width;
  w.saved_height = w.height;
  w.fullscreen = true;
  w.x = w.y = 0;
  resize_window(w, backend_->screen_width(), backend_->screen_height());
  backend_->set_fullscreen(w.id, true);
}

void Glut::leave_full_screen() {
  Window& w = current("glutLeaveFullScreen");
  if (!w.fullscreen) return;
  w.fullscreen = false;
  w.x = w.saved_x;
  w.y = w.saved_y;
  resize_window(w, w.saved_width, w.saved_height);
  backend_->set_fullscreen(w.id, false);
  backend_->set_geometry(w.id, w.x, w.y, w.width, w.height);
}

void Glut::full_screen_toggle() {
  Window& w = current("glutFullScreenToggle");
  if (w.fullscreen)
    leave_full_screen();
  else
    full_screen();
}

void Glut::set_cursor(int cursor) {
  Window& w = current("glutSetCursor");
  w.cursor = cursor;
  backend_->set_cursor(top_level(w).id, cursor);
}

void Glut::warp_pointer(int x, int y) {
  Window& w = current("glutWarpPointer");
  w.pointer_x = x;
  w.pointer_y = y;
  backend_->warp_pointer(w.id, x, y);
}

void Glut::post_redisplay() {
  // freeglut: no current window is the fatal error.
  require_init("glutPostRedisplay");
  Window* w = window(current_window_);
  if (!w) fatal(" ERROR:  Function <glutPostRedisplay> called with no current window defined.");
  w->needs_redisplay = true;
}

void Glut::post_window_redisplay(int id) {
  require_init("glutPostWindowRedisplay");
  Window* w = window(id);
  if (!w) fatal("Window " + std::to_string(id) + " not found in glutPostWindowRedisplay");
  w->needs_redisplay = true;
}

void Glut::swap_buffers() {
  Window& w = current("glutSwapBuffers");
  // Single-buffered windows present when their display callback returns.
  if (!(w.display_mode & mode::kDouble)) return;
  present(w);
}

void Glut::display_func(std::function<void()> f) {
  Window& w = current("glutDisplayFunc");
  if (!f)
    fatal(
        "Fatal error in program.  NULL display callback not permitted in GLUT 3.0+ or freeglut "
        "2.0.1+");
  w.cb.display = std::move(f);
}

void Glut::timer_func(unsigned ms, std::function<void(int)> f, int value) {
  require_init("glutTimerFunc");
  if (!f) return;
  timers_.push_back({elapsed_ms() + ms, timer_order_++, std::move(f), value});
}

// --- game mode: one full-screen window ---

void Glut::game_mode_string(const std::string& s) {
  int w = 0, h = 0, bpp = 0, hz = 0;
  if (std::sscanf(s.c_str(), "%dx%d:%d@%d", &w, &h, &bpp, &hz) == 4 ||
      std::sscanf(s.c_str(), "%dx%d:%d", &w, &h, &bpp) == 3 ||
      std::sscanf(s.c_str(), "%dx%d@%d", &w, &h, &hz) == 3 ||
      std::sscanf(s.c_str(), "%dx%d", &w, &h) == 2) {
    game_w_ = w;
    game_h_ = h;
    if (bpp > 0) game_bpp_ = bpp;
    if (hz > 0) game_hz_ = hz;
  } else if (std::sscanf(s.c_str(), ":%d@%d", &bpp, &hz) == 2 ||
             std::sscanf(s.c_str(), ":%d", &bpp) == 1) {
    if (bpp > 0) game_bpp_ = bpp;
    if (hz > 0) game_hz_ = hz;
  } else {
    warning("unable to parse game mode string `" + s + "'");
  }
}

int Glut::enter_game_mode() {
  require_init("glutEnterGameMode");
  if (game_mode_window_) destroy_window(game_mode_window_);
  const int sw = backend_->screen_width(), sh = backend_->screen_height();
  const int w = game_w_ > 0 ? std::min(game_w_, sw) : sw,
            h = game_h_ > 0 ? std::min(game_h_, sh) : sh;
  const int save_w = init_w_, save_h = init_h_, save_x = init_x_, save_y = init_y_;
  init_w_ = w;
  init_h_ = h;
  init_x_ = init_y_ = 0;
  game_mode_window_ = create_window("freeglut game mode");
  init_w_ = save_w;
  init_h_ = save_h;
  init_x_ = save_x;
  init_y_ = save_y;
  Window& win = *window(game_mode_window_);
  win.fullscreen = true;
  backend_->set_fullscreen(win.id, true);
  return game_mode_window_;
}

void Glut::leave_game_mode() {
  require_init("glutLeaveGameMode");
  if (game_mode_window_) destroy_window(game_mode_window_);
  game_mode_window_ = 0;
}

int Glut::game_mode_get(int what) {
  switch (what) {
    case 0:  // GLUT_GAME_MODE_ACTIVE
      return game_mode_window_ != 0;
    case 1:  // GLUT_GAME_MODE_POSSIBLE
      return 1;
    case 2:  // GLUT_GAME_MODE_WIDTH
      return game_w_ > 0 ? game_w_ : backend_ ? backend_->screen_width() : 0;
    case 3:  // GLUT_GAME_MODE_HEIGHT
      return game_h_ > 0 ? game_h_ : backend_ ? backend_->screen_height() : 0;
    case 4:  // GLUT_GAME_MODE_PIXEL_DEPTH
      return game_bpp_;
    case 5:  // GLUT_GAME_MODE_REFRESH_RATE
      return game_hz_;
    case 6:  // GLUT_GAME_MODE_DISPLAY_CHANGED
      return game_mode_window_ != 0;
    default:
      return -1;
  }
}

}  // namespace vc::app
