// The VC_GLUT_EVENTS file format (events_file.hpp) and the VC_GLUT_CAPTURE path pattern.
#include "vc/app/events_file.hpp"

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "vc/app/types.hpp"
#include "vc/core/error.hpp"

namespace vc::app {

namespace {

constexpr long long kMaxCoordinate = 16384;  // the largest window side
constexpr long long kMaxFrames = 100000000;

struct Line {
  std::string name;
  int number;
  std::vector<std::string_view> words;
  [[noreturn]] void fail(const std::string& reason) const {
    throw Error(ErrorCode::InvalidArgument, "VC_GLUT_EVENTS", name + ":" + std::to_string(number),
                reason);
  }
  void arity(std::size_t n, const char* usage) const {
    if (words.size() != n) fail(std::string("expected '") + usage + "'");
  }
  long long integer(std::size_t i, long long lo, long long hi, const char* what) const {
    const std::string_view w = words[i];
    long long v = 0;
    const auto r = std::from_chars(w.data(), w.data() + w.size(), v);
    if (r.ec != std::errc() || r.ptr != w.data() + w.size())
      fail(std::string(what) + " '" + std::string(w) + "' is not an integer");
    if (v < lo || v > hi)
      fail(std::string(what) + " " + std::string(w) + " is out of range [" + std::to_string(lo) +
           ", " + std::to_string(hi) + "]");
    return v;
  }
  int button(std::size_t i) const {
    const std::string_view w = words[i];
    if (w == "left") return kLeftButton;
    if (w == "middle") return kMiddleButton;
    if (w == "right") return kRightButton;
    fail("unknown button '" + std::string(w) + "' (left, middle, right)");
  }
  void point(std::size_t i, ScriptEvent& e) const {
    e.x = int(integer(i, 0, kMaxCoordinate - 1, "x"));
    e.y = int(integer(i + 1, 0, kMaxCoordinate - 1, "y"));
  }
};

int key_of(const Line& l, std::string_view w) {
  if (w.size() == 1) return static_cast<unsigned char>(w[0]);
  static const struct {
    const char* name;
    int code;
  } named[] = {{"SPACE", ' '}, {"ESC", 27},      {"ESCAPE", 27}, {"ENTER", 13},  {"RETURN", 13},
               {"TAB", 9},     {"BACKSPACE", 8}, {"DEL", 127},   {"DELETE", 127}};
  for (const auto& n : named)
    if (w == n.name) return n.code;
  l.fail("key '" + std::string(w) + "' is not one character (or SPACE, ESC, ENTER, TAB, " +
         "BACKSPACE, DEL)");
}

int special_of(const Line& l, std::string_view w) {
  static const struct {
    const char* name;
    int code;
  } named[] = {{"LEFT", key::kLeft},     {"RIGHT", key::kRight},     {"UP", key::kUp},
               {"DOWN", key::kDown},     {"PAGE_UP", key::kPageUp},  {"PAGE_DOWN", key::kPageDown},
               {"HOME", key::kHome},     {"END", key::kEnd},         {"INSERT", key::kInsert},
               {"DELETE", key::kDelete}, {"NUM_LOCK", key::kNumLock}};
  for (const auto& n : named)
    if (w == n.name) return n.code;
  if (w.size() >= 2 && w[0] == 'F') {
    int f = 0;
    const auto r = std::from_chars(w.data() + 1, w.data() + w.size(), f);
    if (r.ec == std::errc() && r.ptr == w.data() + w.size() && f >= 1 && f <= 12) return f;
  }
  l.fail("unknown special key '" + std::string(w) +
         "' (LEFT, RIGHT, UP, DOWN, PAGE_UP, PAGE_DOWN, HOME, END, INSERT, F1..F12)");
}

ScriptEvent parse_line(const Line& l) {
  ScriptEvent e;
  e.line = l.number;
  const std::string_view what = l.words[0];
  if (what == "key") {
    l.arity(2, "key C");
    e.kind = ScriptEvent::Kind::Key;
    e.key = key_of(l, l.words[1]);
  } else if (what == "special") {
    l.arity(2, "special KEY");
    e.kind = ScriptEvent::Kind::Special;
    e.key = special_of(l, l.words[1]);
  } else if (what == "mouse") {
    l.arity(5, "mouse left|middle|right down|up X Y");
    e.kind = ScriptEvent::Kind::Mouse;
    e.button = l.button(1);
    if (l.words[2] == "down")
      e.state = kDown;
    else if (l.words[2] == "up")
      e.state = kUp;
    else
      l.fail("unknown button state '" + std::string(l.words[2]) + "' (down, up)");
    l.point(3, e);
  } else if (what == "motion" || what == "passive") {
    l.arity(3, what == "motion" ? "motion X Y" : "passive X Y");
    e.kind = what == "motion" ? ScriptEvent::Kind::Motion : ScriptEvent::Kind::Passive;
    l.point(1, e);
  } else if (what == "wheel") {
    l.arity(4, "wheel UP|DOWN X Y");
    e.kind = ScriptEvent::Kind::Wheel;
    if (l.words[1] == "UP")
      e.direction = 1;
    else if (l.words[1] == "DOWN")
      e.direction = -1;
    else
      l.fail("unknown wheel direction '" + std::string(l.words[1]) + "' (UP, DOWN)");
    l.point(2, e);
  } else if (what == "menu") {
    if (l.words.size() < 3) l.fail("expected 'menu left|middle|right I [J ...]'");
    e.kind = ScriptEvent::Kind::Menu;
    e.button = l.button(1);
    for (std::size_t i = 2; i < l.words.size(); ++i)
      e.path.push_back(int(l.integer(i, 1, 100000, "menu entry")));
  } else if (what == "reshape") {
    l.arity(3, "reshape W H");
    e.kind = ScriptEvent::Kind::Reshape;
    e.width = int(l.integer(1, 1, kMaxCoordinate, "width"));
    e.height = int(l.integer(2, 1, kMaxCoordinate, "height"));
  } else if (what == "frames") {
    l.arity(2, "frames N");
    e.kind = ScriptEvent::Kind::Frames;
    e.count = l.integer(1, 0, kMaxFrames, "frame count");
  } else if (what == "window") {
    l.arity(2, "window N");
    e.kind = ScriptEvent::Kind::Window;
    e.count = l.integer(1, 1, 1 << 30, "window");
  } else {
    l.fail("unknown event '" + std::string(what) +
           "' (key, special, mouse, motion, passive, wheel, menu, reshape, frames, window)");
  }
  return e;
}

}  // namespace

std::vector<ScriptEvent> parse_events(std::string_view text, const std::string& name) {
  std::vector<ScriptEvent> events;
  int number = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    Line l{name, number, {}};
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
      if (i >= line.size()) break;
      std::size_t j = i;
      // `key` takes any one character, a space included when it is written as SPACE.
      while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
      l.words.push_back(line.substr(i, j - i));
      i = j;
    }
    if (l.words.empty() || l.words[0][0] == '#') continue;
    events.push_back(parse_line(l));
  }
  return events;
}

std::vector<ScriptEvent> read_events_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCode::Io, "VC_GLUT_EVENTS", path, "cannot be read");
  std::ostringstream text;
  constexpr std::streamsize kLimit = 64 << 20;
  char buf[65536];
  std::streamsize total = 0;
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    total += in.gcount();
    if (total > kLimit)
      throw Error(ErrorCode::LimitExceeded, "VC_GLUT_EVENTS", path, "is larger than 64 MiB");
    text.write(buf, in.gcount());
  }
  if (in.bad()) throw Error(ErrorCode::Io, "VC_GLUT_EVENTS", path, "cannot be read");
  return parse_events(text.str(), path);
}

std::string capture_path(const std::string& pattern, long long n) {
  std::string out;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%' || i + 1 >= pattern.size()) {
      out += pattern[i];
      continue;
    }
    if (pattern[i + 1] == '%') {
      out += '%';
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    int width = 0;
    if (pattern[j] == '0') {
      ++j;
      if (j < pattern.size() && pattern[j] >= '1' && pattern[j] <= '9') width = pattern[j++] - '0';
    }
    if (j < pattern.size() && pattern[j] == 'd') {
      std::string digits = std::to_string(n);
      if (int(digits.size()) < width) digits.insert(0, std::size_t(width) - digits.size(), '0');
      out += digits;
      i = j;
    } else {
      out += pattern[i];
    }
  }
  return out;
}

}  // namespace vc::app
