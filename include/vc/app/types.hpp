#pragma once
// The vocabulary of vc::app shared by the GLUT state, the backends and the scripted events:
// GLUT's numbers for keys, buttons, display modes and window states (the values of GL/glut.h,
// so the C API passes them through unchanged), and the input events a backend delivers.

#include <cstdint>
#include <string>

namespace vc::app {

// glutInitDisplayMode's bits (GLUT_RGB = GLUT_RGBA = GLUT_SINGLE = 0).
namespace mode {
inline constexpr unsigned kIndex = 0x0001, kDouble = 0x0002, kAccum = 0x0004, kAlpha = 0x0008,
                          kDepth = 0x0010, kStencil = 0x0020, kMultisample = 0x0080,
                          kStereo = 0x0100, kLuminance = 0x0200;
// GLUT's default: RGBA | SINGLE | DEPTH.
inline constexpr unsigned kDefault = kDepth;
}  // namespace mode

// glutSpecialFunc's key codes.
namespace key {
inline constexpr int kF1 = 1, kF12 = 12, kLeft = 100, kUp = 101, kRight = 102, kDown = 103,
                     kPageUp = 104, kPageDown = 105, kHome = 106, kEnd = 107, kInsert = 108,
                     kNumLock = 109, kBegin = 110, kDelete = 111, kShiftL = 112, kShiftR = 113,
                     kCtrlL = 114, kCtrlR = 115, kAltL = 116, kAltR = 117, kSuperL = 118,
                     kSuperR = 119;
}  // namespace key

// Buttons (GLUT_LEFT_BUTTON ...; freeglut reports wheel steps as buttons 3 and 4 to the mouse
// callback when no wheel callback is set), states and modifiers.
inline constexpr int kLeftButton = 0, kMiddleButton = 1, kRightButton = 2;
inline constexpr int kDown = 0, kUp = 1;
inline constexpr int kActiveShift = 1, kActiveCtrl = 2, kActiveAlt = 4;
// glutEntryFunc, glutVisibilityFunc, glutWindowStatusFunc, glutMenuStatusFunc.
inline constexpr int kLeft = 0, kEntered = 1;
inline constexpr int kNotVisible = 0, kVisible = 1;
inline constexpr int kHidden = 0, kFullyRetained = 1, kPartiallyRetained = 2, kFullyCovered = 3;
inline constexpr int kMenuNotInUse = 0, kMenuInUse = 1;
// glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, ...).
inline constexpr int kActionExit = 0, kActionMainLoopReturns = 1, kActionContinueExecution = 2;
// glutSetCursor's GLUT_CURSOR_INHERIT and GLUT_CURSOR_NONE.
inline constexpr int kCursorRightArrow = 0, kCursorInherit = 100, kCursorNone = 101;

// What a backend (a real window system, or the headless script) reports; the GLUT state turns
// each into callbacks (Glut::deliver). Coordinates are window pixels, origin top-left.
struct InputEvent {
  enum class Kind {
    Key,  // key (a character), down
    KeyUp,
    Special,  // key (GLUT_KEY_*), down
    SpecialUp,
    Button,  // button, state
    Motion,  // the pointer moved (motion or passive, by the buttons held)
    Wheel,   // direction +1 up, -1 down
    Entry,   // state kEntered / kLeft
    Resize,  // width, height: the window system resized the window
    Move,    // x, y: the window system moved it
    Close,   // the user asked to close the window
    Shown,   // mapped or restored
    Hidden,  // unmapped or iconified
    Expose,  // the window system lost the picture: redisplay
  };
  Kind kind = Kind::Key;
  int window = 0;  // GLUT window id
  int key = 0;
  int button = 0, state = 0;
  int x = 0, y = 0;
  int width = 0, height = 0;
  int modifiers = 0;
  bool repeat = false;  // a key held down (glutIgnoreKeyRepeat drops these)
  int drag = -1;        // Motion: 1 a drag, 0 a passive move, -1 by the buttons held
};

}  // namespace vc::app
