#pragma once
// vc::app::Glut: the semantics of GLUT 3.7 and the freeglut extensions, written once over the
// two backends (backend.hpp): windows and subwindows, callbacks, redisplay coalescing, timers on
// a clock, pop-up menus with GLUT's current-menu rules, glutGet/glutDeviceGet, the main loop.
// The C API (GL/glut.h, src/capi/glut_*.cpp) is a thin layer over one instance of it.
//
// Names follow GLUT without the glut prefix (glutPostRedisplay -> post_redisplay); ids are
// GLUT's ints (windows and menus from 1, 0 = none). Misuse behaves as freeglut: fatal errors
// (a call before init, no current window, a bad window id where freeglut stops) print
// "freeglut (PROGRAM): MESSAGE" and exit(1) through the error handler; warnings print and go on.
//
// Headless (no display, or VC_GLUT_HEADLESS=1) the main loop is deterministic (docs/glut.md):
// a virtual clock that advances VC_GLUT_FRAME_MS (16) per presented frame, scripted input from
// VC_GLUT_EVENTS, and VC_GLUT_CAPTURE / VC_GLUT_FRAMES as the environment says.

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vc/app/backend.hpp"
#include "vc/app/events_file.hpp"
#include "vc/app/types.hpp"

namespace vc::app {

struct WindowCallbacks {
  std::function<void()> display, overlay_display;
  std::function<void(int, int)> reshape, position;
  std::function<void(unsigned char, int, int)> keyboard, keyboard_up;
  std::function<void(int, int, int)> special, special_up;
  std::function<void(int, int, int, int)> mouse, wheel;
  std::function<void(int, int)> motion, passive;
  std::function<void(int)> entry, visibility, window_status;
  std::function<void()> close, wm_close;
  // Devices this build has none of (GLUT 3.7's spaceball, dials, tablet, joystick): kept, never
  // called, as GLUT does on a machine without them.
  std::function<void(int, int, int)> spaceball_motion, spaceball_rotate;
  std::function<void(int, int)> spaceball_button, button_box, dials, tablet_motion;
  std::function<void(int, int, int, int)> tablet_button;
  std::function<void(unsigned, int, int, int)> joystick;
};

struct MenuEntry {
  std::string label;
  int value = 0;    // the callback's argument (entries)
  int submenu = 0;  // the submenu's id (submenu entries), 0 for an entry
};

struct Menu {
  int id = 0;
  std::function<void(int)> callback;
  std::vector<MenuEntry> entries;
  std::function<void()> destroy;  // glutMenuDestroyFunc
  void* user_data = nullptr;
  int font = 6;  // glutSetMenuFont: a raster::BitmapFontId (Helvetica 18, freeglut's)
};

struct Window {
  int id = 0;
  int parent = 0;  // 0 for a top-level window
  std::vector<int> children;
  std::string title, icon_title;
  int x = 0, y = 0;  // on the screen (top-level) or in the parent (subwindows)
  int width = 300, height = 300;
  unsigned display_mode = mode::kDefault;
  std::unique_ptr<Surface> surface;
  WindowCallbacks cb;
  int menu[3] = {0, 0, 0};  // attached to the left, middle, right button
  int cursor = kCursorInherit;
  bool visible = true;
  bool fullscreen = false;
  int saved_x = 0, saved_y = 0, saved_width = 0, saved_height = 0;  // before full screen
  // Pending work, done by process_work in this order.
  bool needs_init = true;  // not shown yet: reshape and window status come first
  bool needs_reshape = false;
  bool needs_redisplay = false;
  bool needs_visibility = false;
  Image<u8> frame;  // the last presented picture of this window alone (RGBA)
  void* user_data = nullptr;
  int buttons_down = 0;  // bit per button
  int pointer_x = 0, pointer_y = 0;
  bool destroyed = false;
};

// An open pop-up menu (the menu chosen with the mouse, drawn by viscomp in its window).
struct OpenMenu {
  int window = 0;  // the top-level window it is drawn in
  int button = 0;  // the button that opened it
  struct Level {
    int menu = 0;
    int x = 0, y = 0;  // top-left corner in the window
    int highlighted = -1;
  };
  std::vector<Level> levels;  // the menu, then open submenus
  int press_x = 0, press_y = 0;
  bool moved = false;         // the pointer left the press point (a drag selects on release)
  bool opening_press = true;  // the press that opened it has not been released yet
};

class Glut {
 public:
  using ErrorHandler = std::function<void(const std::string& message)>;
  using ExitHandler = std::function<void(int status)>;

  Glut();
  ~Glut();
  Glut(const Glut&) = delete;
  Glut& operator=(const Glut&) = delete;

  // --- the process's side effects, replaceable (tests; glutInitErrorFunc) ---
  // Fatal errors: the default prints "freeglut (PROGRAM): MESSAGE" on stderr and exits(1).
  void set_error_handler(ErrorHandler h) { error_ = std::move(h); }
  void set_warning_handler(ErrorHandler h) { warning_ = std::move(h); }
  // Ends the program (after the last scripted event, GLUT_ACTION_EXIT): default std::exit.
  void set_exit_handler(ExitHandler h) { exit_ = std::move(h); }
  // Makes the surface of each new window (the C API's contexts); default make_gl_surface.
  void set_surface_factory(std::function<std::unique_ptr<Surface>(const SurfaceConfig&)> f) {
    surface_factory_ = std::move(f);
  }
  // Uses this backend instead of choosing one at init (tests).
  void set_backend(std::unique_ptr<Backend> backend);

  // --- initialisation ---
  // glutInit: takes GLUT's options out of argv (-display, -geometry WxH+X+Y, -iconic,
  // -direct, -indirect, -gldebug, -sync), reads VC_GLUT_* and picks the backend. Throws
  // vc::Error for an unreadable or malformed events file (the C layer turns that into exit 2).
  void init(int* argc, char** argv);
  bool initialised() const { return initialised_; }
  void init_window_position(int x, int y);
  void init_window_size(int width, int height);
  void init_display_mode(unsigned mode);
  void init_display_string(const std::string& s);
  unsigned init_display_mode() const { return init_mode_; }
  bool headless() const;

  // --- windows ---
  int create_window(const std::string& title);
  int create_subwindow(int parent, int x, int y, int width, int height);
  void destroy_window(int id);
  void set_window(int id);
  int get_window() const { return current_window_; }
  Window* window(int id);  // nullptr for an unknown or destroyed id
  const Window* window(int id) const;
  std::vector<int> window_ids() const;    // live windows, in creation order
  Window& current(const char* function);  // the current window, or the fatal error
  // The current window's GL context (C++ programs draw through it).
  gl::Context& gl() { return current("gl").surface->gl(); }
  void set_window_title(const std::string& title);
  void set_icon_title(const std::string& title);
  void reshape_window(int width, int height);
  void position_window(int x, int y);
  void show_window();
  void hide_window();
  void iconify_window();
  void push_window() {}  // stacking order: one window system decides; no effect headless
  void pop_window() {}
  void full_screen();
  void leave_full_screen();
  void full_screen_toggle();
  void set_cursor(int cursor);
  void warp_pointer(int x, int y);
  void post_redisplay();
  void post_window_redisplay(int id);
  void swap_buffers();

  // --- callbacks of the current window (set_window_callbacks) and the global ones ---
  WindowCallbacks& callbacks(const char* function) { return current(function).cb; }
  void display_func(std::function<void()> f);  // NULL is GLUT's fatal error
  void idle_func(std::function<void()> f) { idle_ = std::move(f); }
  void timer_func(unsigned ms, std::function<void(int)> f, int value);
  void menu_status_func(std::function<void(int, int, int)> f) { menu_status_ = std::move(f); }

  // --- menus ---
  int create_menu(std::function<void(int)> callback);
  void destroy_menu(int id);
  int get_menu() const { return current_menu_; }
  void set_menu(int id);
  Menu* menu(int id);
  Menu& current_menu(const char* function);
  void add_menu_entry(const std::string& label, int value);
  void add_sub_menu(const std::string& label, int submenu);
  void change_to_menu_entry(int item, const std::string& label, int value);
  void change_to_sub_menu(int item, const std::string& label, int submenu);
  void remove_menu_item(int item);
  void attach_menu(int button);
  void detach_menu(int button);
  const std::optional<OpenMenu>& open_menu() const { return open_menu_; }

  // --- state ---
  // glutGet, glutDeviceGet, glutGetModifiers, glutLayerGet (GLUT's enum values).
  int get(int what);
  int device_get(int what);
  int get_modifiers();
  int layer_get(int what);
  void ignore_key_repeat(bool ignore) { ignore_key_repeat_ = ignore; }
  void set_key_repeat(int mode) { key_repeat_ = mode; }
  // glutSetOption (GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_INIT_WINDOW_*, GLUT_INIT_DISPLAY_MODE,
  // GLUT_RENDERING_CONTEXT, GLUT_DIRECT_RENDERING, ...).
  void set_option(int what, int value);
  long long elapsed_ms() const;

  // --- the main loop ---
  void main_loop();
  void main_loop_event();
  void leave_main_loop();
  // glutExit: destroys every window (close callbacks) and menu; GLUT can be initialised again.
  void exit_glut();

  // --- what backends and scripts deliver ---
  void deliver(const InputEvent& e);
  // The scripted `menu BUTTON I J ...`: chooses entry I (1-based) of the menu attached to the
  // button, J of its submenu, ...; false when there is no such entry.
  bool choose_menu(int window, int button, const std::vector<int>& path);

  // Frames presented so far, the number of the next capture.
  long long frames_presented() const { return frames_; }

  // Reports a fatal error as freeglut does (handler; exit 1 by default) and warnings.
  [[noreturn]] void fatal(const std::string& message);
  void warning(const std::string& message);
  // " ERROR:  Function <name> called without first calling 'glutInit'." unless initialised.
  void require_init(const char* function);
  const std::string& program_name() const { return program_; }

 private:
  struct Timer {
    long long due = 0;
    long long order = 0;
    std::function<void(int)> f;
    int value = 0;
  };
  void make_current(Window& w);
  void call(Window& w, const std::function<void()>& f);  // with w current
  void process_work();
  void process_window(Window& w);
  void present(Window& w);
  void present_composed(Window& top);
  Image<u8> compose(const Window& top) const;
  void resize_window(Window& w, int width, int height);
  bool fire_timers();
  bool animation_pass();
  void run_script();
  void deliver_script_event(const ScriptEvent& e);
  void headless_loop();
  void windowed_pass(bool wait);
  void really_destroy(int id);
  void flush_destroyed();
  void stop_loop_after_close();
  bool any_top_level() const;
  int script_window() const;
  Window& top_level(Window& w);
  void finish(int status);
  bool stop_requested_by_frames() const;
  [[noreturn]] void script_error(int line, const std::string& reason);
  void draw_menu_overlay(Image<u8>& picture) const;
  // Menus in use (menu.cpp).
  bool menu_pointer(Window& w, int button, int state, int x, int y, bool is_button);
  void open_menu_at(Window& top, int button, int menu, int x, int y);
  void close_menu();
  void execute_menu_entry(int window, int menu, int value);
  void redraw_menu();
  void input_callbacks(Window& w, const InputEvent& e);

  bool initialised_ = false;
  std::string program_;
  int init_x_ = -1, init_y_ = -1, init_w_ = 300, init_h_ = 300;
  unsigned init_mode_ = mode::kDefault;
  bool init_iconic_ = false;
  std::unique_ptr<Backend> backend_;
  std::function<std::unique_ptr<Surface>(const SurfaceConfig&)> surface_factory_;
  ErrorHandler error_, warning_;
  ExitHandler exit_;

  std::map<int, Window> windows_;
  int next_window_ = 1;
  int current_window_ = 0;
  std::map<int, Menu> menus_;
  int next_menu_ = 1;
  int current_menu_ = 0;
  std::optional<OpenMenu> open_menu_;

  std::function<void()> idle_;
  std::function<void(int, int, int)> menu_status_;
  std::vector<Timer> timers_;
  long long timer_order_ = 0;
  int modifiers_ = -1;  // valid only inside input callbacks
  bool ignore_key_repeat_ = false;
  int key_repeat_ = 2;
  int action_on_close_ = kActionExit;
  bool running_ = false;
  int dispatch_depth_ = 0;
  std::vector<int> to_destroy_;

  // Headless and capture settings (VC_GLUT_*).
  long long virtual_ms_ = 0;
  int frame_ms_ = 16;
  long long max_frames_ = -1;
  std::string capture_;
  std::vector<ScriptEvent> script_;
  bool have_script_ = false;
  std::size_t script_pos_ = 0;
  long long script_frames_left_ = 0;
  bool first_frame_done_ = false;
  long long frames_ = 0;
  std::string script_name_;
  int grab_window_ = 0;    // the window holding the pointer while a button is down
  int target_window_ = 0;  // `window N` in the script
  int game_mode_window_ = 0;

 public:
  // Game mode (glutGameModeString / glutEnterGameMode ...): a full-screen window.
  void game_mode_string(const std::string& s);
  int enter_game_mode();
  void leave_game_mode();
  int game_mode_get(int what);

 private:
  int game_w_ = 0, game_h_ = 0, game_bpp_ = 24, game_hz_ = 60;
};

}  // namespace vc::app
