// GL/glut.h and GL/freeglut_ext.h: initialisation, windows, the main loop and the callbacks,
// each a thin call into vc::app::Glut (src/app, docs/glut.md).
#include <GL/freeglut.h>

#include <cstdio>

#include "glut_state.hpp"
#include "vc/core/error.hpp"

using vc::capi::callback;
using vc::capi::glut;

namespace {

vc::app::WindowCallbacks& cbs(const char* function) {
  return glut().callbacks(function);
}

}  // namespace

extern "C" {

void glutInit(int* pargc, char** argv) {
  try {
    glut().init(pargc, argv);
  } catch (const vc::Error& e) {
    // Bad VC_GLUT_* settings are bad usage.
    std::fprintf(stderr, "freeglut (%s): %s\n", argv && argv[0] ? argv[0] : "", e.what());
    std::exit(2);
  }
}
void glutInitWindowPosition(int x, int y) {
  glut().init_window_position(x, y);
}
void glutInitWindowSize(int width, int height) {
  glut().init_window_size(width, height);
}
void glutInitDisplayMode(unsigned int mode) {
  glut().init_display_mode(mode);
}
void glutInitDisplayString(const char* s) {
  glut().init_display_string(s ? s : "");
}
void glutInitContextVersion(int, int) {}
void glutInitContextFlags(int) {}
void glutInitContextProfile(int) {}

void glutMainLoop(void) {
  glut().main_loop();
}
void glutMainLoopEvent(void) {
  glut().main_loop_event();
}
void glutLeaveMainLoop(void) {
  glut().leave_main_loop();
}
void glutExit(void) {
  glut().exit_glut();
}

int glutCreateWindow(const char* title) {
  return glut().create_window(title ? title : "");
}
int glutCreateSubWindow(int window, int x, int y, int width, int height) {
  return glut().create_subwindow(window, x, y, width, height);
}
void glutDestroyWindow(int window) {
  glut().destroy_window(window);
}
void glutSetWindow(int window) {
  glut().set_window(window);
}
int glutGetWindow(void) {
  glut().require_init("glutGetWindow");
  return glut().get_window();
}
void glutSetWindowTitle(const char* title) {
  glut().set_window_title(title ? title : "");
}
void glutSetIconTitle(const char* title) {
  glut().set_icon_title(title ? title : "");
}
void glutReshapeWindow(int width, int height) {
  glut().reshape_window(width, height);
}
void glutPositionWindow(int x, int y) {
  glut().position_window(x, y);
}
void glutShowWindow(void) {
  glut().show_window();
}
void glutHideWindow(void) {
  glut().hide_window();
}
void glutIconifyWindow(void) {
  glut().iconify_window();
}
void glutPushWindow(void) {
  glut().current("glutPushWindow");
}
void glutPopWindow(void) {
  glut().current("glutPopWindow");
}
void glutFullScreen(void) {
  glut().full_screen();
}
void glutLeaveFullScreen(void) {
  glut().leave_full_screen();
}
void glutFullScreenToggle(void) {
  glut().full_screen_toggle();
}
void glutPostWindowRedisplay(int window) {
  glut().post_window_redisplay(window);
}
void glutPostRedisplay(void) {
  glut().post_redisplay();
}
void glutSwapBuffers(void) {
  glut().swap_buffers();
}
void glutWarpPointer(int x, int y) {
  glut().warp_pointer(x, y);
}
void glutSetCursor(int cursor) {
  glut().set_cursor(cursor);
}
void* glutGetWindowData(void) {
  return glut().current("glutGetWindowData").user_data;
}
void glutSetWindowData(void* data) {
  glut().current("glutSetWindowData").user_data = data;
}

void glutDisplayFunc(void (*f)(void)) {
  glut().display_func(callback(f));
}
void glutReshapeFunc(void (*f)(int, int)) {
  cbs("glutReshapeFunc").reshape = callback(f);
}
void glutPositionFunc(void (*f)(int, int)) {
  cbs("glutPositionFunc").position = callback(f);
}
void glutKeyboardFunc(void (*f)(unsigned char, int, int)) {
  cbs("glutKeyboardFunc").keyboard = callback(f);
}
void glutKeyboardUpFunc(void (*f)(unsigned char, int, int)) {
  cbs("glutKeyboardUpFunc").keyboard_up = callback(f);
}
void glutSpecialFunc(void (*f)(int, int, int)) {
  cbs("glutSpecialFunc").special = callback(f);
}
void glutSpecialUpFunc(void (*f)(int, int, int)) {
  cbs("glutSpecialUpFunc").special_up = callback(f);
}
void glutMouseFunc(void (*f)(int, int, int, int)) {
  cbs("glutMouseFunc").mouse = callback(f);
}
void glutMouseWheelFunc(void (*f)(int, int, int, int)) {
  cbs("glutMouseWheelFunc").wheel = callback(f);
}
void glutMotionFunc(void (*f)(int, int)) {
  cbs("glutMotionFunc").motion = callback(f);
}
void glutPassiveMotionFunc(void (*f)(int, int)) {
  cbs("glutPassiveMotionFunc").passive = callback(f);
}
void glutEntryFunc(void (*f)(int)) {
  cbs("glutEntryFunc").entry = callback(f);
}
void glutVisibilityFunc(void (*f)(int)) {
  cbs("glutVisibilityFunc").visibility = callback(f);
}
void glutWindowStatusFunc(void (*f)(int)) {
  cbs("glutWindowStatusFunc").window_status = callback(f);
}
// freeglut: the close and window-manager close callbacks are one.
void glutCloseFunc(void (*f)(void)) {
  auto& c = cbs("glutCloseFunc");
  c.close = callback(f);
}
void glutWMCloseFunc(void (*f)(void)) {
  auto& c = cbs("glutWMCloseFunc");
  c.close = callback(f);
}
void glutOverlayDisplayFunc(void (*f)(void)) {
  cbs("glutOverlayDisplayFunc").overlay_display = callback(f);
}
void glutSpaceballMotionFunc(void (*f)(int, int, int)) {
  cbs("glutSpaceballMotionFunc").spaceball_motion = callback(f);
}
void glutSpaceballRotateFunc(void (*f)(int, int, int)) {
  cbs("glutSpaceballRotateFunc").spaceball_rotate = callback(f);
}
void glutSpaceballButtonFunc(void (*f)(int, int)) {
  cbs("glutSpaceballButtonFunc").spaceball_button = callback(f);
}
void glutButtonBoxFunc(void (*f)(int, int)) {
  cbs("glutButtonBoxFunc").button_box = callback(f);
}
void glutDialsFunc(void (*f)(int, int)) {
  cbs("glutDialsFunc").dials = callback(f);
}
void glutTabletMotionFunc(void (*f)(int, int)) {
  cbs("glutTabletMotionFunc").tablet_motion = callback(f);
}
void glutTabletButtonFunc(void (*f)(int, int, int, int)) {
  cbs("glutTabletButtonFunc").tablet_button = callback(f);
}
void glutJoystickFunc(void (*f)(unsigned int, int, int, int), int) {
  cbs("glutJoystickFunc").joystick = callback(f);
}
void glutForceJoystickFunc(void) {
  glut().current("glutForceJoystickFunc");
}

void glutIdleFunc(void (*f)(void)) {
  glut().require_init("glutIdleFunc");
  glut().idle_func(callback(f));
}
void glutTimerFunc(unsigned int ms, void (*f)(int), int value) {
  glut().timer_func(ms, callback(f), value);
}
void glutMenuStatusFunc(void (*f)(int, int, int)) {
  glut().require_init("glutMenuStatusFunc");
  glut().menu_status_func(callback(f));
}
void glutMenuStateFunc(void (*f)(int)) {
  glut().require_init("glutMenuStateFunc");
  if (!f) return glut().menu_status_func({});
  glut().menu_status_func([f](int status, int, int) { f(status); });
}

}  // extern "C"
