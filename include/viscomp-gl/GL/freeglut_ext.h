/*
 * GL/freeglut_ext.h: the freeglut extensions to GLUT that viscomp implements, with freeglut's
 * names and values (GL/freeglut.h includes this and GL/glut.h).
 */
#ifndef VISCOMP_FREEGLUT_EXT_H
#define VISCOMP_FREEGLUT_EXT_H

#include <GL/glut.h>
#include <stdarg.h>

#ifdef __cplusplus
extern "C" {
#endif

/* More special keys and modifiers. */
#define GLUT_KEY_NUM_LOCK 0x006D
#define GLUT_KEY_BEGIN 0x006E
#define GLUT_KEY_DELETE 0x006F
#define GLUT_KEY_SHIFT_L 0x0070
#define GLUT_KEY_SHIFT_R 0x0071
#define GLUT_KEY_CTRL_L 0x0072
#define GLUT_KEY_CTRL_R 0x0073
#define GLUT_KEY_ALT_L 0x0074
#define GLUT_KEY_ALT_R 0x0075
#define GLUT_KEY_SUPER_L 0x0076
#define GLUT_KEY_SUPER_R 0x0077
#define GLUT_ACTIVE_SUPER 0x0008

/* glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, ...) and the context options. */
#define GLUT_ACTION_EXIT 0
#define GLUT_ACTION_GLUTMAINLOOP_RETURNS 1
#define GLUT_ACTION_CONTINUE_EXECUTION 2
#define GLUT_CREATE_NEW_CONTEXT 0
#define GLUT_USE_CURRENT_CONTEXT 1
#define GLUT_FORCE_INDIRECT_CONTEXT 0
#define GLUT_ALLOW_DIRECT_CONTEXT 1
#define GLUT_TRY_DIRECT_CONTEXT 2
#define GLUT_FORCE_DIRECT_CONTEXT 3

/* More glutGet / glutSetOption names. */
#define GLUT_INIT_STATE 0x007C
#define GLUT_WINDOW_SRGB 0x007D
#define GLUT_ACTION_ON_WINDOW_CLOSE 0x01F9
#define GLUT_WINDOW_BORDER_WIDTH 0x01FA
#define GLUT_WINDOW_BORDER_HEIGHT 0x01FB
#define GLUT_WINDOW_HEADER_HEIGHT 0x01FB
#define GLUT_VERSION 0x01FC
#define GLUT_RENDERING_CONTEXT 0x01FD
#define GLUT_DIRECT_RENDERING 0x01FE
#define GLUT_FULL_SCREEN 0x01FF
#define GLUT_INIT_MAJOR_VERSION 0x0200
#define GLUT_INIT_MINOR_VERSION 0x0201
#define GLUT_INIT_FLAGS 0x0202
#define GLUT_INIT_PROFILE 0x0203
#define GLUT_SKIP_STALE_MOTION_EVENTS 0x0204
#define GLUT_GEOMETRY_VISUALIZE_NORMALS 0x0205
#define GLUT_STROKE_FONT_DRAW_JOIN_DOTS 0x0206
#define GLUT_ALLOW_NEGATIVE_WINDOW_POSITION 0x0207

/* Display-mode bits, context flags and profiles. */
#define GLUT_AUX 0x1000
#define GLUT_AUX1 0x1000
#define GLUT_AUX2 0x2000
#define GLUT_AUX3 0x4000
#define GLUT_AUX4 0x8000
#define GLUT_CAPTIONLESS 0x0400
#define GLUT_BORDERLESS 0x0800
#define GLUT_SRGB 0x1000
#define GLUT_DEBUG 0x0001
#define GLUT_FORWARD_COMPATIBLE 0x0002
#define GLUT_CORE_PROFILE 0x0001
#define GLUT_COMPATIBILITY_PROFILE 0x0002

/* The loop. */
FGAPI void glutMainLoopEvent(void);
FGAPI void glutLeaveMainLoop(void);
FGAPI void glutExit(void);

/* Windows. */
FGAPI void glutFullScreenToggle(void);
FGAPI void glutLeaveFullScreen(void);
FGAPI void glutSetMenuFont(int menuID, void *font);
FGAPI void glutMouseWheelFunc(void (*callback)(int, int, int, int));
FGAPI void glutPositionFunc(void (*callback)(int, int));
FGAPI void glutCloseFunc(void (*callback)(void));
FGAPI void glutWMCloseFunc(void (*callback)(void));
FGAPI void glutMenuDestroyFunc(void (*callback)(void));
FGAPI void glutSetOption(GLenum option_flag, int value);
FGAPI int *glutGetModeValues(GLenum mode, int *size);
FGAPI void *glutGetWindowData(void);
FGAPI void glutSetWindowData(void *data);
FGAPI void *glutGetMenuData(void);
FGAPI void glutSetMenuData(void *data);

/* Fonts. */
FGAPI int glutBitmapHeight(void *font);
FGAPI GLfloat glutStrokeHeight(void *font);
FGAPI void glutBitmapString(void *font, const unsigned char *string);
FGAPI void glutStrokeString(void *font, const unsigned char *string);

/* More solids (freeglut's rhombic dodecahedron, Sierpinski sponge, teacup and teaspoon are not
 * in this version). */
FGAPI void glutWireCylinder(double radius, double height, GLint slices, GLint stacks);
FGAPI void glutSolidCylinder(double radius, double height, GLint slices, GLint stacks);

/* Procedures by name (GLUT's, then GL's). */
typedef void (*GLUTproc)(void);
FGAPI GLUTproc glutGetProcAddress(const char *procName);

/* Context creation: GL 1.x compatibility contexts are what this implementation has. */
FGAPI void glutInitContextVersion(int majorVersion, int minorVersion);
FGAPI void glutInitContextFlags(int flags);
FGAPI void glutInitContextProfile(int profile);
FGAPI void glutInitErrorFunc(void (*callback)(const char *fmt, va_list ap));
FGAPI void glutInitWarningFunc(void (*callback)(const char *fmt, va_list ap));

#ifdef __cplusplus
}
#endif

#endif /* VISCOMP_FREEGLUT_EXT_H */
