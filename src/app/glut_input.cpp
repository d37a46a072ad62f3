// Input (fg_callbacks.c's dispatch): events from a backend or a script turned into GLUT's
// callbacks, with GLUT's rules — pointer events go to the subwindow under the pointer (or the
// one holding the button), glutGetModifiers is valid only inside input callbacks, key repeats
// are dropped when asked, a wheel without a wheel callback reaches the mouse callback as
// buttons 3 and 4 (freeglut), and a button with a menu attached opens the menu instead.
#include <cstdio>

#include "vc/app/glut.hpp"

namespace vc::app {

namespace {

// Modifiers a US keyboard needs for a character (what an X server reports for xdotool's keys).
int modifiers_of_key(int c) {
  if (c >= 'A' && c <= 'Z') return kActiveShift;
  for (const char* s = "~!@#$%^&*()_+{}|:\"<>?"; *s; ++s)
    if (c == static_cast<unsigned char>(*s)) return kActiveShift;
  if (c >= 1 && c <= 26 && c != 8 && c != 9 && c != 13) return kActiveCtrl;
  return 0;
}

}  // namespace

int Glut::get_modifiers() {
  require_init("glutGetModifiers");
  if (modifiers_ < 0) {
    warning("glutGetModifiers() called outside an input callback");
    return 0;
  }
  return modifiers_;
}

// The deepest visible subwindow of `top` containing window point (x, y), with the point in its
// coordinates.
static Window* hit(Glut& g, Window& top, int& x, int& y) {
  Window* w = &top;
  for (bool found = true; found;) {
    found = false;
    for (auto it = w->children.rbegin(); it != w->children.rend(); ++it) {
      Window* c = g.window(*it);
      if (c && c->visible && x >= c->x && y >= c->y && x < c->x + c->width &&
          y < c->y + c->height) {
        x -= c->x;
        y -= c->y;
        w = c;
        found = true;
        break;
      }
    }
  }
  return w;
}

void Glut::input_callbacks(Window& w, const InputEvent& e) {
  const int id = w.id;
  auto with_modifiers = [&](const std::function<void()>& f) {
    modifiers_ = e.modifiers;
    call(w, f);
    modifiers_ = -1;
  };
  switch (e.kind) {
    case InputEvent::Kind::Key:
      if (w.cb.keyboard) with_modifiers([&] { w.cb.keyboard((unsigned char)e.key, e.x, e.y); });
      break;
    case InputEvent::Kind::KeyUp:
      if (w.cb.keyboard_up)
        with_modifiers([&] { w.cb.keyboard_up((unsigned char)e.key, e.x, e.y); });
      break;
    case InputEvent::Kind::Special:
      if (w.cb.special) with_modifiers([&] { w.cb.special(e.key, e.x, e.y); });
      break;
    case InputEvent::Kind::SpecialUp:
      if (w.cb.special_up) with_modifiers([&] { w.cb.special_up(e.key, e.x, e.y); });
      break;
    case InputEvent::Kind::Button:
      if (w.cb.mouse) with_modifiers([&] { w.cb.mouse(e.button, e.state, e.x, e.y); });
      break;
    case InputEvent::Kind::Motion:
      if (e.drag == 1 || (e.drag < 0 && w.buttons_down)) {
        if (w.cb.motion) call(w, [&] { w.cb.motion(e.x, e.y); });
      } else if (w.cb.passive) {
        call(w, [&] { w.cb.passive(e.x, e.y); });
      }
      break;
    case InputEvent::Kind::Wheel:
      if (w.cb.wheel) {
        with_modifiers([&] { w.cb.wheel(0, e.state, e.x, e.y); });
      } else if (w.cb.mouse) {
        const int b = e.state > 0 ? 3 : 4;
        with_modifiers([&] { w.cb.mouse(b, kDown, e.x, e.y); });
        if (Window* again = window(id); again && again->cb.mouse)
          with_modifiers([&] { again->cb.mouse(b, kUp, e.x, e.y); });
      }
      break;
    default:
      break;
  }
}

void Glut::deliver(const InputEvent& e) {
  Window* top = window(e.window);
  if (!top) return;
  using K = InputEvent::Kind;
  switch (e.kind) {
    case K::Key:
    case K::KeyUp:
    case K::Special:
    case K::SpecialUp: {
      if (e.repeat && (ignore_key_repeat_ || key_repeat_ == 0)) return;
      if (open_menu_) return;  // a menu in use takes the keyboard (as freeglut's grab)
      int x = e.x, y = e.y;
      Window* w = hit(*this, *top, x, y);
      InputEvent local = e;
      local.x = x;
      local.y = y;
      input_callbacks(*w, local);
      return;
    }
    case K::Button:
    case K::Motion:
    case K::Wheel: {
      top->pointer_x = e.x;
      top->pointer_y = e.y;
      if (e.kind != K::Wheel &&
          menu_pointer(*top, e.button, e.state, e.x, e.y, e.kind == K::Button))
        return;
      int x = e.x, y = e.y;
      Window* w = hit(*this, *top, x, y);
      if (grab_window_ && (e.kind == K::Motion || (e.kind == K::Button && e.state == kUp))) {
        // The window that took the press keeps the pointer until the last button is released.
        if (Window* g = window(grab_window_)) {
          w = g;
          x = e.x;
          y = e.y;
          for (Window* p = g; p->parent; p = window(p->parent)) {
            x -= p->x;
            y -= p->y;
          }
        }
      }
      if (e.kind == K::Button) {
        if (e.state == kDown && e.button >= 0 && e.button < 3 && w->menu[e.button]) {
          open_menu_at(*top, e.button, w->menu[e.button], e.x, e.y);
          return;
        }
        const int bit = 1 << std::min(e.button, 30);
        if (e.state == kDown) {
          w->buttons_down |= bit;
          grab_window_ = w->id;
        } else {
          w->buttons_down &= ~bit;
          if (!w->buttons_down) grab_window_ = 0;
        }
      }
      w->pointer_x = x;
      w->pointer_y = y;
      InputEvent local = e;
      local.x = x;
      local.y = y;
      input_callbacks(*w, local);
      return;
    }
    case K::Entry:
      if (top->cb.entry) call(*top, [&] { top->cb.entry(e.state); });
      return;
    case K::Resize:
      if (e.width != top->width || e.height != top->height) resize_window(*top, e.width, e.height);
      return;
    case K::Move:
      top->x = e.x;
      top->y = e.y;
      if (top->cb.position) call(*top, [&] { top->cb.position(e.x, e.y); });
      return;
    case K::Close: {
      const int id = top->id;
      if (top->cb.wm_close) call(*top, top->cb.wm_close);
      destroy_window(id);
      flush_destroyed();
      if (action_on_close_ == kActionExit) {
        finish(0);
      } else if (action_on_close_ == kActionMainLoopReturns) {
        running_ = false;
      }
      return;
    }
    case K::Shown:
    case K::Hidden: {
      const bool vis = e.kind == K::Shown;
      if (top->visible == vis) return;
      top->visible = vis;
      top->needs_visibility = true;
      if (vis) top->needs_redisplay = true;
      return;
    }
    case K::Expose:
      top->needs_redisplay = true;
      return;
  }
}

// --- scripted events (VC_GLUT_EVENTS) ---

void Glut::script_error(int line, const std::string& reason) {
  warning_("VC_GLUT_EVENTS: " + script_name_ + ":" + std::to_string(line) + ": " + reason);
  exit_(2);
  std::exit(2);
}

void Glut::deliver_script_event(const ScriptEvent& e) {
  using K = ScriptEvent::Kind;
  if (e.kind == K::Window) {
    const Window* w = window(int(e.count));
    if (!w || w->parent != 0)
      script_error(e.line, "window " + std::to_string(e.count) + " is not a top-level window");
    target_window_ = int(e.count);
    return;
  }
  const int id = script_window();
  Window* w = window(id);
  if (!w) return;
  auto check_point = [&](int x, int y) {
    if (x >= w->width || y >= w->height)
      script_error(e.line, "(" + std::to_string(x) + ", " + std::to_string(y) +
                               ") is outside window " + std::to_string(id) + " of " +
                               std::to_string(w->width) + " x " + std::to_string(w->height));
  };
  InputEvent in;
  in.window = id;
  in.x = w->pointer_x;
  in.y = w->pointer_y;
  switch (e.kind) {
    case K::Key:
      in.kind = InputEvent::Kind::Key;
      in.key = e.key;
      in.modifiers = modifiers_of_key(e.key);
      deliver(in);
      in.kind = InputEvent::Kind::KeyUp;
      if (window(id)) deliver(in);
      break;
    case K::Special:
      in.kind = InputEvent::Kind::Special;
      in.key = e.key;
      deliver(in);
      in.kind = InputEvent::Kind::SpecialUp;
      if (window(id)) deliver(in);
      break;
    case K::Mouse:
      check_point(e.x, e.y);
      in.kind = InputEvent::Kind::Button;
      in.button = e.button;
      in.state = e.state;
      in.x = e.x;
      in.y = e.y;
      deliver(in);
      break;
    case K::Motion:
    case K::Passive: {
      check_point(e.x, e.y);
      // `motion` is a drag and `passive` a move with no button: the script says which.
      in.drag = e.kind == K::Motion ? 1 : 0;
      in.kind = InputEvent::Kind::Motion;
      in.x = e.x;
      in.y = e.y;
      deliver(in);
      break;
    }
    case K::Wheel:
      check_point(e.x, e.y);
      in.kind = InputEvent::Kind::Wheel;
      in.state = e.direction;
      in.x = e.x;
      in.y = e.y;
      deliver(in);
      break;
    case K::Menu:
      if (!choose_menu(id, e.button, e.path)) {
        std::string p;
        for (int i : e.path) p += " " + std::to_string(i);
        script_error(e.line,
                     "window " + std::to_string(id) + " has no menu entry" + p + " on that button");
      }
      break;
    case K::Reshape:
      resize_window(*w, e.width, e.height);
      if (w->parent == 0) backend_->set_geometry(w->id, w->x, w->y, w->width, w->height);
      break;
    case K::Frames:
    case K::Window:
      break;
  }
}

}  // namespace vc::app
