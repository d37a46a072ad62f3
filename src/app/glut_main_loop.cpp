// The main loop (fg_main.c's part of GLUT): window work (reshape, visibility, display) with
// redisplays coalesced, presentation and capture, timers and idle on the clock, the loop on a
// display and the deterministic headless loop with scripted input (docs/glut.md).
#include <algorithm>
#include <cstdio>
#include <limits>

#include "vc/app/glut.hpp"
#include "vc/core/error.hpp"
#include "vc/io/image_io.hpp"

namespace vc::app {

long long Glut::elapsed_ms() const {
  if (!backend_) return 0;
  return backend_->headless() ? virtual_ms_ : backend_->elapsed_ms();
}

// --- window work ---

void Glut::process_window(Window& w) {
  const int id = w.id;
  if (w.needs_init) {
    w.needs_init = false;
    w.needs_reshape = true;
    w.needs_redisplay = true;
    w.needs_visibility = w.visible;
  }
  if (w.needs_reshape) {
    w.needs_reshape = false;
    w.surface->resize(w.width, w.height);
    if (w.cb.reshape) {
      call(w, [&] { w.cb.reshape(w.width, w.height); });
    } else {
      // GLUT's default reshape: the viewport is the whole window.
      make_current(w);
      w.surface->gl().viewport(0, 0, w.width, w.height);
    }
  }
  Window* p = window(id);
  if (!p) return;
  if (p->needs_visibility) {
    p->needs_visibility = false;
    const bool vis = p->visible;
    if (p->cb.window_status) call(*p, [&] { p->cb.window_status(vis ? kFullyRetained : kHidden); });
    if ((p = window(id)) && p->cb.visibility)
      call(*p, [&] { p->cb.visibility(vis ? kVisible : kNotVisible); });
    if (!(p = window(id))) return;
  }
  if (p->needs_redisplay && p->visible) {
    p->needs_redisplay = false;
    if (!p->cb.display)
      fatal("ERROR:  No display callback registered for window " + std::to_string(id));
    call(*p, p->cb.display);
    if ((p = window(id)) && !(p->display_mode & mode::kDouble)) present(*p);
  }
}

void Glut::process_work() {
  // Creation order: parents before their subwindows.
  for (int id : window_ids()) {
    Window* w = window(id);
    if (!w) continue;
    if (!w->needs_init && !w->needs_reshape && !w->needs_redisplay && !w->needs_visibility)
      continue;
    process_window(*w);
    if (stop_requested_by_frames()) break;
  }
  flush_destroyed();
  first_frame_done_ = true;
}

// --- presentation ---

Image<u8> Glut::compose(const Window& top) const {
  Image<u8> out = Image<u8>::zeros(top.width, top.height, 4);
  if (top.frame.width() == top.width && top.frame.height() == top.height) {
    for (Index y = 0; y < top.height; ++y) std::copy_n(top.frame.row(y), top.width * 4, out.row(y));
  } else {
    for (Index y = 0; y < top.height; ++y)
      for (Index x = 0; x < top.width; ++x) out.row(y)[x * 4 + 3] = 255;
  }
  // Subwindows over their parent, in creation order, at their offsets (clipped).
  struct Placed {
    const Window* w;
    int ox, oy;
  };
  std::vector<Placed> stack;
  for (int c : top.children)
    if (const Window* cw = window(c)) stack.push_back({cw, cw->x, cw->y});
  for (std::size_t i = 0; i < stack.size(); ++i) {
    const Placed pl = stack[i];
    const Window& cw = *pl.w;
    if (!cw.visible) continue;
    if (cw.frame.width() == cw.width && cw.frame.height() == cw.height) {
      for (Index y = 0; y < cw.height; ++y) {
        const Index ty = pl.oy + y;
        if (ty < 0 || ty >= top.height) continue;
        for (Index x = 0; x < cw.width; ++x) {
          const Index tx = pl.ox + x;
          if (tx < 0 || tx >= top.width) continue;
          std::copy_n(cw.frame.row(y) + x * 4, 4, out.row(ty) + tx * 4);
        }
      }
    }
    for (int c : cw.children)
      if (const Window* gw = window(c)) stack.push_back({gw, pl.ox + gw->x, pl.oy + gw->y});
  }
  return out;
}

void Glut::present(Window& w) {
  if (max_frames_ > 0 && frames_ >= max_frames_) return;  // the run is over
  w.frame = w.surface->gl().read_colour();
  present_composed(top_level(w));
}

void Glut::present_composed(Window& top) {
  if (!top.visible) return;
  Image<u8> picture = compose(top);
  if (open_menu_ && open_menu_->window == top.id) draw_menu_overlay(picture);
  const long long n = frames_++;
  if (!capture_.empty()) {
    // What the window shows: RGB (the alpha channel is not part of the picture).
    Image<u8> rgb(picture.width(), picture.height(), 3);
    for (Index y = 0; y < picture.height(); ++y)
      for (Index x = 0; x < picture.width(); ++x)
        std::copy_n(picture.row(y) + x * 4, 3, rgb.row(y) + x * 3);
    const std::string path = capture_path(capture_, n);
    try {
      io::write_image(path, ImageView<const u8>(rgb.view()));
    } catch (const Error& e) {
      fatal(std::string("VC_GLUT_CAPTURE: ") + e.what());
    }
  }
  backend_->present(top.id, picture);
  if (backend_->headless()) virtual_ms_ += frame_ms_;
  if (max_frames_ > 0 && frames_ >= max_frames_) running_ = false;
}

// --- timers ---

// Fires the timers due now, in order of due time and then of registration; timers registered
// by these callbacks wait for the next pass (so a 0 ms timer cannot starve the loop).
bool Glut::fire_timers() {
  const long long now = elapsed_ms();
  std::vector<Timer> due;
  for (auto it = timers_.begin(); it != timers_.end();) {
    if (it->due <= now) {
      due.push_back(std::move(*it));
      it = timers_.erase(it);
    } else {
      ++it;
    }
  }
  std::sort(due.begin(), due.end(), [](const Timer& a, const Timer& b) {
    return a.due != b.due ? a.due < b.due : a.order < b.order;
  });
  for (Timer& t : due) {
    ++dispatch_depth_;
    t.f(t.value);
    --dispatch_depth_;
    if (max_frames_ > 0 && frames_ >= max_frames_) break;
  }
  flush_destroyed();
  return !due.empty();
}

// --- leaving ---

void Glut::leave_main_loop() {
  require_init("glutLeaveMainLoop");
  running_ = false;
}

void Glut::exit_glut() {
  for (int id : window_ids())
    if (const Window* w = window(id); w && w->parent == 0) really_destroy(id);
  for (auto& [id, m] : menus_)
    if (m.destroy) m.destroy();
  menus_.clear();
  windows_.clear();
  timers_.clear();
  idle_ = nullptr;
  menu_status_ = nullptr;
  current_window_ = current_menu_ = 0;
  open_menu_.reset();
  initialised_ = false;
  backend_.reset();
  next_window_ = next_menu_ = 1;
  first_frame_done_ = false;
}

void Glut::finish(int status) {
  exit_glut();
  exit_(status);
}

bool Glut::stop_requested_by_frames() const {
  return max_frames_ > 0 && frames_ >= max_frames_;
}

// --- the headless loop ---

int Glut::script_window() const {
  if (target_window_ && window(target_window_)) return target_window_;
  for (const auto& [id, w] : windows_)
    if (!w.destroyed && w.parent == 0) return id;
  return 0;
}

// One frame of animation: due timers, the idle callback, then the window work. False when
// nothing could run (no idle callback, no timer, nothing to draw): the program waits for
// input that will never come.
bool Glut::animation_pass() {
  for (;;) {
    const long long before = frames_;
    bool any = fire_timers();
    if (idle_ && running_) {
      if (Window* w = window(current_window_); !w && !windows_.empty()) {
        const int first = script_window();
        if (Window* f = window(first)) make_current(*f);
      }
      ++dispatch_depth_;
      idle_();
      --dispatch_depth_;
      flush_destroyed();
      any = true;
    }
    if (running_) process_work();
    if (frames_ != before) return true;
    if (idle_) {
      virtual_ms_ += frame_ms_;  // an idle frame that showed nothing still takes a frame's time
      return true;
    }
    if (any) return true;
    if (timers_.empty()) return false;
    // Nothing to do until the next timer: the clock jumps there (the real loop would sleep)
    // and the frame is that timer's, so waiting costs no frame of the script's count.
    long long next = std::numeric_limits<long long>::max();
    for (const Timer& t : timers_) next = std::min(next, t.due);
    virtual_ms_ = std::max(virtual_ms_, next);
  }
}

void Glut::headless_loop() {
  process_work();  // the first frame: reshape with the requested size, display, present
  if (have_script_) {
    for (; script_pos_ < script_.size() && running_; ++script_pos_) {
      const ScriptEvent& e = script_[script_pos_];
      if (e.kind == ScriptEvent::Kind::Frames) {
        for (long long i = 0; i < e.count && running_; ++i)
          if (!animation_pass()) break;
      } else {
        deliver_script_event(e);
        if (running_) process_work();  // the redisplay the event posted
      }
      if (!any_top_level()) running_ = false;
    }
    running_ = false;  // after the last event the program ends
    return;
  }
  while (running_ && any_top_level())
    if (!animation_pass()) break;
  running_ = false;
}

// --- the loop on a display ---

void Glut::windowed_pass(bool may_wait) {
  std::vector<InputEvent> events;
  bool work = false;
  for (const auto& [id, w] : windows_)
    work = work || (!w.destroyed && (w.needs_init || w.needs_reshape || w.needs_visibility ||
                                     (w.needs_redisplay && w.visible)));
  if (may_wait && !work && !idle_) {
    int timeout = -1;
    if (!timers_.empty()) {
      long long next = std::numeric_limits<long long>::max();
      for (const Timer& t : timers_) next = std::min(next, t.due);
      timeout = int(std::clamp<long long>(next - elapsed_ms(), 0, 1000000));
    }
    events = backend_->wait(timeout);
  } else {
    events = backend_->poll();
  }
  for (const InputEvent& e : events) {
    deliver(e);
    flush_destroyed();
  }
  fire_timers();
  process_work();
}

void Glut::main_loop() {
  require_init("glutMainLoop");
  for (int id : window_ids())
    if (const Window* w = window(id); w && !w->cb.display)
      fatal("ERROR:  No display callback registered for window " + std::to_string(id));
  running_ = true;
  if (backend_->headless()) {
    headless_loop();
  } else {
    while (running_) {
      windowed_pass(true);
      if (!any_top_level()) break;
      if (idle_ && running_) {
        if (!window(current_window_))
          if (const auto ids = window_ids(); !ids.empty()) make_current(*window(ids.front()));
        ++dispatch_depth_;
        idle_();
        --dispatch_depth_;
        flush_destroyed();
      }
    }
  }
  running_ = false;
  // freeglut: leaving the loop ends the session; GLUT_ACTION_EXIT then exits the process.
  const int action = action_on_close_;
  exit_glut();
  if (action == kActionExit) exit_(0);
}

void Glut::main_loop_event() {
  require_init("glutMainLoopEvent");
  running_ = true;
  if (!backend_->headless()) {
    windowed_pass(false);
    return;
  }
  if (!first_frame_done_) {
    process_work();
  } else if (have_script_) {
    if (script_pos_ < script_.size()) {
      const ScriptEvent& e = script_[script_pos_];
      if (e.kind == ScriptEvent::Kind::Frames) {
        // The program's own loop animates: one frame of timers and window work per call.
        if (script_frames_left_ == 0) script_frames_left_ = e.count;
        if (script_frames_left_ > 0) {
          fire_timers();
          process_work();
          --script_frames_left_;
        }
        if (script_frames_left_ <= 0) {
          script_frames_left_ = 0;
          ++script_pos_;
        }
      } else {
        deliver_script_event(e);
        process_work();
        ++script_pos_;
      }
    } else {
      finish(0);
    }
  } else {
    if (!fire_timers() && !timers_.empty()) {
      bool work = false;
      for (const auto& [id, w] : windows_) work = work || (!w.destroyed && w.needs_redisplay);
      if (!work) {
        long long next = std::numeric_limits<long long>::max();
        for (const Timer& t : timers_) next = std::min(next, t.due);
        virtual_ms_ = std::max(virtual_ms_, next);
        fire_timers();
      }
    }
    process_work();
  }
  if (stop_requested_by_frames() || !any_top_level()) finish(0);
}

}  // namespace vc::app
