#pragma once
// VC_GLUT_EVENTS: the scripted input of a headless GLUT program, one event a line
// (docs/glut.md):
//
//   key C                      a character (one byte; or SPACE, ESC, ENTER, TAB, BACKSPACE, DEL)
//   special LEFT|RIGHT|UP|DOWN|PAGE_UP|PAGE_DOWN|HOME|END|INSERT|F1..F12
//   mouse left|middle|right down|up X Y
//   motion X Y                 the pointer moved with a button held
//   passive X Y                ... with none held
//   wheel UP|DOWN X Y
//   menu left|middle|right I [J ...]   entry I (1-based) of the attached menu, J of its submenu
//   reshape W H
//   frames N                   N frames of idle and timer animation
//   window N                   later events go to GLUT window N (default: the first window)
//   # a comment; blank lines are ignored
//
// Parsing checks the syntax and the ranges that do not depend on the program (coordinates
// are checked against the window when the event is delivered).

#include <string>
#include <string_view>
#include <vector>

namespace vc::app {

struct ScriptEvent {
  enum class Kind { Key, Special, Mouse, Motion, Passive, Wheel, Menu, Reshape, Frames, Window };
  Kind kind = Kind::Key;
  int line = 0;  // 1-based line of the file
  int key = 0;   // the character, or the GLUT_KEY_* code
  int button = 0, state = 0;
  int x = 0, y = 0;
  int direction = 0;          // wheel: +1 up, -1 down
  std::vector<int> path;      // menu: 1-based entries
  long long count = 0;        // frames; window id; reshape width
  int width = 0, height = 0;  // reshape
};

// Parses the text of an events file; `name` is used in messages. Throws vc::Error
// (InvalidArgument) "NAME:LINE: REASON" for the first bad line.
std::vector<ScriptEvent> parse_events(std::string_view text, const std::string& name);
// Reads and parses a file (vc::Error Io when it cannot be read; files over 64 MiB are refused).
std::vector<ScriptEvent> read_events_file(const std::string& path);

// The VC_GLUT_CAPTURE path of frame n: "%d" (or "%0Nd", N <= 9) replaced by n, "%%" by "%".
std::string capture_path(const std::string& pattern, long long n);

}  // namespace vc::app
