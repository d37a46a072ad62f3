// GL/glut.h's state queries and the rest: glutGet, glutDeviceGet, glutGetModifiers,
// glutLayerGet, glutSetOption, glutGetModeValues, overlays (none are possible), game mode,
// video resizing (not possible), colour maps (windows are RGBA), key repeat, extensions,
// errors and procedures by name.
#include <GL/freeglut.h>
#include <GL/osmesa.h>

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "glut_state.hpp"

using vc::capi::glut;

namespace {

// Calls a glutInitErrorFunc / glutInitWarningFunc callback with the message as its format's
// argument.
void call_with(void (*f)(const char*, va_list), const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  f(fmt, ap);
  va_end(ap);
}

}  // namespace

extern "C" {

int glutGet(GLenum what) {
  return glut().get(int(what));
}
int glutDeviceGet(GLenum what) {
  return glut().device_get(int(what));
}
int glutGetModifiers(void) {
  return glut().get_modifiers();
}
int glutLayerGet(GLenum what) {
  return glut().layer_get(int(what));
}
void glutSetOption(GLenum what, int value) {
  glut().set_option(int(what), value);
}

// Multisample counts and aux buffer counts this implementation offers: none of either.
int* glutGetModeValues(GLenum mode, int* size) {
  glut().require_init("glutGetModeValues");
  if (size) *size = 0;
  (void)mode;
  return nullptr;
}

void glutIgnoreKeyRepeat(int ignore) {
  glut().require_init("glutIgnoreKeyRepeat");
  glut().ignore_key_repeat(ignore != 0);
}
void glutSetKeyRepeat(int mode) {
  glut().require_init("glutSetKeyRepeat");
  if (mode < GLUT_KEY_REPEAT_OFF || mode > GLUT_KEY_REPEAT_DEFAULT) {
    glut().fatal("Invalid glutSetKeyRepeat mode: " + std::to_string(mode));
  }
  glut().set_key_repeat(mode);
}

// Overlays: GLUT_OVERLAY_POSSIBLE is 0, so, as freeglut, these do nothing.
void glutEstablishOverlay(void) {}
void glutRemoveOverlay(void) {}
void glutUseLayer(GLenum) {}
void glutPostOverlayRedisplay(void) {}
void glutPostWindowOverlayRedisplay(int) {}
void glutShowOverlay(void) {}
void glutHideOverlay(void) {}

// Video resizing: GLUT_VIDEO_RESIZE_POSSIBLE is 0.
int glutVideoResizeGet(GLenum) {
  return 0;
}
void glutSetupVideoResizing(void) {}
void glutStopVideoResizing(void) {}
void glutVideoResize(int, int, int, int) {}
void glutVideoPan(int, int, int, int) {}

// Colour maps: windows are RGBA, so there is none (freeglut answers -1).
void glutSetColor(int, GLfloat, GLfloat, GLfloat) {}
GLfloat glutGetColor(int, int) {
  return -1.f;
}
void glutCopyColormap(int) {}

void glutGameModeString(const char* s) {
  glut().game_mode_string(s ? s : "");
}
int glutEnterGameMode(void) {
  return glut().enter_game_mode();
}
void glutLeaveGameMode(void) {
  glut().leave_game_mode();
}
int glutGameModeGet(GLenum what) {
  return glut().game_mode_get(int(what));
}

int glutExtensionSupported(const char* extension) {
  glut().require_init("glutExtensionSupported");
  if (!extension || !*extension || std::strchr(extension, ' ')) return 0;
  const char* all = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  if (!all) return 0;
  const std::size_t n = std::strlen(extension);
  for (const char* p = all; (p = std::strstr(p, extension)); p += n)
    if ((p == all || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return 1;
  return 0;
}

void glutReportErrors(void) {
  glut().require_init("glutReportErrors");
  for (GLenum e; (e = glGetError()) != GL_NO_ERROR;) {
    const char* s = e == GL_INVALID_ENUM        ? "invalid enumerant"
                    : e == GL_INVALID_VALUE     ? "invalid value"
                    : e == GL_INVALID_OPERATION ? "invalid operation"
                    : e == GL_STACK_OVERFLOW    ? "stack overflow"
                    : e == GL_STACK_UNDERFLOW   ? "stack underflow"
                    : e == GL_OUT_OF_MEMORY     ? "out of memory"
                                                : "unknown GL error";
    glut().warning(std::string("GL error: ") + s);
  }
}

void glutInitErrorFunc(void (*f)(const char*, va_list)) {
  if (!f) return glut().set_error_handler({});
  glut().set_error_handler([f](const std::string& m) { call_with(f, "%s", m.c_str()); });
}
void glutInitWarningFunc(void (*f)(const char*, va_list)) {
  if (!f) return glut().set_warning_handler({});
  glut().set_warning_handler([f](const std::string& m) { call_with(f, "%s", m.c_str()); });
}

}  // extern "C"

namespace {

struct Proc {
  const char* name;
  GLUTproc address;
};

#define VC_PROC(f) \
  { #f, reinterpret_cast < GLUTproc>(&f) }
const Proc kProcs[] = {
    VC_PROC(glutInit),
    VC_PROC(glutInitWindowPosition),
    VC_PROC(glutInitWindowSize),
    VC_PROC(glutInitDisplayMode),
    VC_PROC(glutInitDisplayString),
    VC_PROC(glutMainLoop),
    VC_PROC(glutMainLoopEvent),
    VC_PROC(glutLeaveMainLoop),
    VC_PROC(glutExit),
    VC_PROC(glutCreateWindow),
    VC_PROC(glutCreateSubWindow),
    VC_PROC(glutDestroyWindow),
    VC_PROC(glutSetWindow),
    VC_PROC(glutGetWindow),
    VC_PROC(glutSetWindowTitle),
    VC_PROC(glutSetIconTitle),
    VC_PROC(glutReshapeWindow),
    VC_PROC(glutPositionWindow),
    VC_PROC(glutShowWindow),
    VC_PROC(glutHideWindow),
    VC_PROC(glutIconifyWindow),
    VC_PROC(glutPushWindow),
    VC_PROC(glutPopWindow),
    VC_PROC(glutFullScreen),
    VC_PROC(glutLeaveFullScreen),
    VC_PROC(glutFullScreenToggle),
    VC_PROC(glutPostRedisplay),
    VC_PROC(glutPostWindowRedisplay),
    VC_PROC(glutSwapBuffers),
    VC_PROC(glutWarpPointer),
    VC_PROC(glutSetCursor),
    VC_PROC(glutDisplayFunc),
    VC_PROC(glutReshapeFunc),
    VC_PROC(glutKeyboardFunc),
    VC_PROC(glutKeyboardUpFunc),
    VC_PROC(glutSpecialFunc),
    VC_PROC(glutSpecialUpFunc),
    VC_PROC(glutMouseFunc),
    VC_PROC(glutMouseWheelFunc),
    VC_PROC(glutMotionFunc),
    VC_PROC(glutPassiveMotionFunc),
    VC_PROC(glutEntryFunc),
    VC_PROC(glutVisibilityFunc),
    VC_PROC(glutWindowStatusFunc),
    VC_PROC(glutIdleFunc),
    VC_PROC(glutTimerFunc),
    VC_PROC(glutCloseFunc),
    VC_PROC(glutWMCloseFunc),
    VC_PROC(glutMenuStatusFunc),
    VC_PROC(glutMenuStateFunc),
    VC_PROC(glutCreateMenu),
    VC_PROC(glutDestroyMenu),
    VC_PROC(glutGetMenu),
    VC_PROC(glutSetMenu),
    VC_PROC(glutAddMenuEntry),
    VC_PROC(glutAddSubMenu),
    VC_PROC(glutChangeToMenuEntry),
    VC_PROC(glutChangeToSubMenu),
    VC_PROC(glutRemoveMenuItem),
    VC_PROC(glutAttachMenu),
    VC_PROC(glutDetachMenu),
    VC_PROC(glutGet),
    VC_PROC(glutDeviceGet),
    VC_PROC(glutGetModifiers),
    VC_PROC(glutLayerGet),
    VC_PROC(glutSetOption),
    VC_PROC(glutBitmapCharacter),
    VC_PROC(glutBitmapString),
    VC_PROC(glutBitmapWidth),
    VC_PROC(glutBitmapLength),
    VC_PROC(glutBitmapHeight),
    VC_PROC(glutStrokeCharacter),
    VC_PROC(glutStrokeString),
    VC_PROC(glutStrokeWidth),
    VC_PROC(glutStrokeLength),
    VC_PROC(glutStrokeHeight),
    VC_PROC(glutSolidSphere),
    VC_PROC(glutWireSphere),
    VC_PROC(glutSolidCube),
    VC_PROC(glutWireCube),
    VC_PROC(glutSolidCone),
    VC_PROC(glutWireCone),
    VC_PROC(glutSolidTorus),
    VC_PROC(glutWireTorus),
    VC_PROC(glutSolidTeapot),
    VC_PROC(glutWireTeapot),
    VC_PROC(glutSolidCylinder),
    VC_PROC(glutWireCylinder),
    VC_PROC(glutReportErrors),
    VC_PROC(glutExtensionSupported),
};
#undef VC_PROC

}  // namespace

extern "C" GLUTproc glutGetProcAddress(const char* name) {
  if (!name) return nullptr;
  for (const Proc& p : kProcs)
    if (!std::strcmp(p.name, name)) return p.address;
  return reinterpret_cast<GLUTproc>(OSMesaGetProcAddress(name));
}
