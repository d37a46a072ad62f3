// Pop-up menus (fg_menu.c's part of GLUT): the menu list and GLUT's current-menu rules, menus
// attached to buttons, and the menu in use — opened by a press of its button, highlighted as
// the pointer moves, chosen by a release over an entry (or a click on it), drawn by viscomp
// over the window's picture in Helvetica 18 as freeglut draws its menus.
#include <algorithm>

#include "vc/app/glut.hpp"
#include "vc/raster/drawing.hpp"
#include "vc/raster/font.hpp"
#include "vc/raster/text.hpp"

namespace vc::app {

namespace {

constexpr int kBorder = 2;  // freeglut's FREEGLUT_MENU_BORDER
constexpr int kArrow = 12;  // room for a submenu's arrow

struct MenuBox {
  int width = 0, height = 0, item_height = 0;
};

MenuBox box_of(const Menu& m) {
  const raster::BitmapFont font(raster::BitmapFontId(m.font));
  MenuBox b;
  b.item_height = font.height() + 2 * kBorder;
  int widest = 0;
  bool any_sub = false;
  for (const MenuEntry& e : m.entries) {
    int w = 0;
    for (unsigned char c : e.label) w += font.advance(c);
    widest = std::max(widest, w);
    any_sub = any_sub || e.submenu != 0;
  }
  b.width = widest + 4 * kBorder + (any_sub ? kArrow : 0);
  b.height = int(m.entries.size()) * b.item_height + 2 * kBorder;
  return b;
}

}  // namespace

// --- the menu list ---

int Glut::create_menu(std::function<void(int)> callback) {
  require_init("glutCreateMenu");
  if (open_menu_) fatal("Menu manipulation not allowed while menus in use.");
  const int id = next_menu_++;
  Menu& m = menus_[id];
  m.id = id;
  m.callback = std::move(callback);
  current_menu_ = id;
  return id;
}

Menu* Glut::menu(int id) {
  const auto it = menus_.find(id);
  return it == menus_.end() ? nullptr : &it->second;
}

Menu& Glut::current_menu(const char* function) {
  require_init(function);
  Menu* m = menu(current_menu_);
  if (!m)
    fatal(std::string(" ERROR:  Function <") + function + "> called with no current menu defined.");
  return *m;
}

void Glut::destroy_menu(int id) {
  require_init("glutDestroyMenu");
  Menu* m = menu(id);
  if (!m) return;
  if (open_menu_) fatal("Menu manipulation not allowed while menus in use.");
  if (m->destroy) m->destroy();
  // Detach it everywhere and drop the entries that lead to it, as freeglut does.
  for (auto& [wid, w] : windows_)
    for (int& b : w.menu)
      if (b == id) b = 0;
  for (auto& [mid, other] : menus_) {
    auto& es = other.entries;
    es.erase(
        std::remove_if(es.begin(), es.end(), [&](const MenuEntry& e) { return e.submenu == id; }),
        es.end());
  }
  menus_.erase(id);
  if (current_menu_ == id) current_menu_ = 0;
}

void Glut::set_menu(int id) {
  require_init("glutSetMenu");
  if (menu(id)) current_menu_ = id;
}

void Glut::add_menu_entry(const std::string& label, int value) {
  Menu& m = current_menu("glutAddMenuEntry");
  if (open_menu_) fatal("Menu manipulation not allowed while menus in use.");
  m.entries.push_back({label, value, 0});
}

void Glut::add_sub_menu(const std::string& label, int submenu) {
  Menu& m = current_menu("glutAddSubMenu");
  if (open_menu_) fatal("Menu manipulation not allowed while menus in use.");
  if (!menu(submenu)) return;
  m.entries.push_back({label, 0, submenu});
}

void Glut::change_to_menu_entry(int item, const std::string& label, int value) {
  Menu& m = current_menu("glutChangeToMenuEntry");
  if (open_menu_) fatal("Menu manipulation not allowed while menus in use.");
  if (item < 1 || item > int(m.entries.size())) {
    warning("Current menu has no item " + std::to_string(item));
    return;
  }
  m.entries[std::size_t(item - 1)] = {label, value, 0};
}

void Glut::change_to_sub_menu(int item, const std::string& label, int submenu) {
  Menu& m = current_menu("glutChangeToSubMenu");
  if (open_menu_) fatal("Menu manipulation not allowed while menus in use.");
  if (!menu(submenu)) return;
  if (item < 1 || item > int(m.entries.size())) {
    warning("Current menu has no item " + std::to_string(item));
    return;
  }
  m.entries[std::size_t(item - 1)] = {label, 0, submenu};
}

void Glut::remove_menu_item(int item) {
  Menu& m = current_menu("glutRemoveMenuItem");
  if (open_menu_) fatal("Menu manipulation not allowed while menus in use.");
  if (item < 1 || item > int(m.entries.size())) {
    warning("Current menu has no item " + std::to_string(item));
    return;
  }
  m.entries.erase(m.entries.begin() + (item - 1));
}

void Glut::attach_menu(int button) {
  Window& w = current("glutAttachMenu");
  Menu& m = current_menu("glutAttachMenu");
  if (open_menu_) fatal("Menu manipulation not allowed while menus in use.");
  if (button < 0 || button > 2) return;
  w.menu[button] = m.id;
}

void Glut::detach_menu(int button) {
  Window& w = current("glutDetachMenu");
  if (open_menu_) fatal("Menu manipulation not allowed while menus in use.");
  if (button < 0 || button > 2) return;
  w.menu[button] = 0;
}

// --- choosing ---

// The callback of the menu holding the chosen entry runs with that menu current and the
// window the menu was used in current; the current menu is restored afterwards (freeglut).
void Glut::execute_menu_entry(int window_id, int menu_id, int value) {
  Menu* m = menu(menu_id);
  Window* w = window(window_id);
  if (!m || !w || !m->callback) return;
  const int saved = current_menu_;
  current_menu_ = menu_id;
  const std::function<void(int)> cb = m->callback;
  call(*w, [&] { cb(value); });
  if (menu(saved)) current_menu_ = saved;
}

bool Glut::choose_menu(int window_id, int button, const std::vector<int>& path) {
  Window* w = window(window_id);
  if (!w || button < 0 || button > 2 || path.empty()) return false;
  int mid = w->menu[button];
  for (std::size_t i = 0; i < path.size(); ++i) {
    Menu* m = menu(mid);
    if (!m || path[i] < 1 || path[i] > int(m->entries.size())) return false;
    const MenuEntry& e = m->entries[std::size_t(path[i] - 1)];
    const bool last = i + 1 == path.size();
    if (e.submenu != 0) {
      if (last) return false;  // a submenu is opened, not chosen
      mid = e.submenu;
      continue;
    }
    if (!last) return false;
    const int value = e.value, x = w->pointer_x, y = w->pointer_y;
    if (menu_status_) call(*w, [&] { menu_status_(kMenuInUse, x, y); });
    execute_menu_entry(window_id, mid, value);
    if (Window* again = window(window_id); again && menu_status_)
      call(*again, [&] { menu_status_(kMenuNotInUse, x, y); });
    return true;
  }
  return false;
}

// --- the menu in use, with the pointer ---

void Glut::open_menu_at(Window& top, int button, int menu_id, int x, int y) {
  Menu* m = menu(menu_id);
  if (!m) return;
  OpenMenu om;
  om.window = top.id;
  om.button = button;
  const MenuBox b = box_of(*m);
  // The corner at the pointer, moved inside the window where it would leave it.
  const int mx = std::max(0, std::min(x, top.width - b.width));
  const int my = std::max(0, std::min(y, top.height - b.height));
  om.levels.push_back({menu_id, mx, my, -1});
  om.press_x = x;
  om.press_y = y;
  if (menu_status_) call(top, [&] { menu_status_(kMenuInUse, x, y); });
  open_menu_ = om;
  redraw_menu();
}

void Glut::close_menu() {
  if (!open_menu_) return;
  const OpenMenu om = *open_menu_;
  open_menu_.reset();
  if (Window* top = window(om.window)) {
    if (menu_status_)
      call(*top, [&] { menu_status_(kMenuNotInUse, top->pointer_x, top->pointer_y); });
    if ((top = window(om.window))) present_composed(*top);
  }
}

void Glut::redraw_menu() {
  if (!open_menu_) return;
  if (Window* top = window(open_menu_->window)) present_composed(*top);
}

// Pointer events while a menu is in use (or a press that opens none): true when the menu took
// the event.
bool Glut::menu_pointer(Window& top, int button, int state, int x, int y, bool is_button) {
  if (!open_menu_ || open_menu_->window != top.id) return false;
  OpenMenu& om = *open_menu_;
  if (std::abs(x - om.press_x) > 2 || std::abs(y - om.press_y) > 2) om.moved = true;
  // Which level and entry the pointer is over (deepest level first).
  int level = -1, entry = -1;
  for (int l = int(om.levels.size()) - 1; l >= 0 && level < 0; --l) {
    const Menu* m = menu(om.levels[std::size_t(l)].menu);
    if (!m) continue;
    const MenuBox b = box_of(*m);
    const int lx = om.levels[std::size_t(l)].x, ly = om.levels[std::size_t(l)].y;
    if (x >= lx && x < lx + b.width && y >= ly && y < ly + b.height) {
      level = l;
      const int dy = y - ly - kBorder;
      const int i = dy < 0 ? -1 : dy / b.item_height;
      entry = i >= 0 && i < int(m->entries.size()) ? i : -1;
    }
  }
  if (!is_button) {
    if (level < 0) return true;
    bool changed =
        om.levels[std::size_t(level)].highlighted != entry || int(om.levels.size()) > level + 1;
    OpenMenu::Level& L = om.levels[std::size_t(level)];
    const Menu* m = menu(L.menu);
    const int keep = level + 1;
    // Hovering a submenu entry opens it beside the entry; anything else closes deeper levels.
    int sub = entry >= 0 ? m->entries[std::size_t(entry)].submenu : 0;
    if (int(om.levels.size()) > keep && sub != 0 && om.levels[std::size_t(keep)].menu == sub &&
        L.highlighted == entry) {
      changed = false;
    } else {
      om.levels.resize(std::size_t(keep));
      if (sub != 0 && menu(sub)) {
        const MenuBox pb = box_of(*m), sb = box_of(*menu(sub));
        int sx = L.x + pb.width;
        if (sx + sb.width > top.width) sx = std::max(0, L.x - sb.width);
        int sy = L.y + entry * pb.item_height;
        sy = std::max(0, std::min(sy, top.height - sb.height));
        om.levels.push_back({sub, sx, sy, -1});
      }
    }
    L.highlighted = entry;
    if (changed) redraw_menu();
    return true;
  }
  if (state == kDown) {
    if (level < 0) close_menu();  // a press outside every level dismisses the menu
    return true;
  }
  // Release. The release of the press that opened the menu chooses only after a drag (a click
  // opens the menu and leaves it open for the next click).
  const bool opening = om.opening_press;
  om.opening_press = false;
  if (opening && !om.moved) return true;
  if (level >= 0 && entry >= 0) {
    const Menu* m = menu(om.levels[std::size_t(level)].menu);
    const MenuEntry& e = m->entries[std::size_t(entry)];
    if (e.submenu != 0) return true;
    const int wid = om.window, mid = m->id, value = e.value;
    // Freeglut runs the callback, then takes the menu down.
    const OpenMenu saved = om;
    open_menu_.reset();
    execute_menu_entry(wid, mid, value);
    open_menu_ = saved;
    close_menu();
    return true;
  }
  close_menu();  // released off the menu
  (void)button;
  return true;
}

void Glut::draw_menu_overlay(Image<u8>& picture) const {
  if (!open_menu_) return;
  const raster::Colour back{179, 179, 179, 255}, light{230, 230, 230, 255}, dark{89, 89, 89, 255},
      ink{0, 0, 0, 255}, hback{38, 38, 115, 255}, hink{255, 255, 255, 255};
  ImageView<u8> view = picture.view();
  for (const OpenMenu::Level& L : open_menu_->levels) {
    const auto it = menus_.find(L.menu);
    if (it == menus_.end()) continue;
    const Menu& m = it->second;
    const MenuBox b = box_of(m);
    const raster::BitmapFont font(raster::BitmapFontId(m.font));
    raster::FontChoice fc;
    fc.bitmap = true;
    fc.bitmap_id = raster::BitmapFontId(m.font);
    raster::rectangle(view, Rect{L.x, L.y, b.width, b.height}, back, {raster::kFilled});
    raster::line(view, {L.x, L.y}, {L.x + b.width - 1, L.y}, light);
    raster::line(view, {L.x, L.y}, {L.x, L.y + b.height - 1}, light);
    raster::line(view, {L.x, L.y + b.height - 1}, {L.x + b.width - 1, L.y + b.height - 1}, dark);
    raster::line(view, {L.x + b.width - 1, L.y}, {L.x + b.width - 1, L.y + b.height - 1}, dark);
    for (int i = 0; i < int(m.entries.size()); ++i) {
      const MenuEntry& e = m.entries[std::size_t(i)];
      const int top = L.y + kBorder + i * b.item_height;
      const bool hi = i == L.highlighted;
      if (hi)
        raster::rectangle(view, Rect{L.x + kBorder, top, b.width - 2 * kBorder, b.item_height},
                          hback, {raster::kFilled});
      const int baseline = top + kBorder + font.ascent();
      raster::put_text(view, e.label, {L.x + 2 * kBorder, baseline}, fc, 1.0, hi ? hink : ink);
      if (e.submenu != 0) {
        const int ax = L.x + b.width - kBorder - kArrow + 3, cy = top + b.item_height / 2;
        const raster::Point tri[3] = {{ax, cy - 4}, {ax + 6, cy}, {ax, cy + 4}};
        raster::fill_convex_poly(view, std::span<const raster::Point>(tri, 3), hi ? hink : ink);
      }
    }
  }
}

}  // namespace vc::app
