/*
 * GL/osmesa.h: viscomp's OSMesa-compatible off-screen rendering interface.
 *
 * The OSMesa API (Mesa's off-screen interface, version 11.2): a context renders into a buffer
 * the program owns. Programs written for Mesa's libOSMesa compile unchanged against this
 * header and switch to viscomp by relinking (pkg-config viscomp-gl). Written for viscomp from
 * the interface's documentation; the names and values are the interface's.
 */
#ifndef OSMESA_H
#define OSMESA_H

#include <GL/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

#define OSMESA_MAJOR_VERSION 11
#define OSMESA_MINOR_VERSION 2
#define OSMESA_PATCH_VERSION 0

/* Colour buffer formats (the format argument of OSMesaCreateContext*). */
#define OSMESA_COLOR_INDEX GL_COLOR_INDEX
#define OSMESA_RGBA GL_RGBA
#define OSMESA_BGRA 0x1
#define OSMESA_ARGB 0x2
#define OSMESA_RGB GL_RGB
#define OSMESA_BGR 0x4
#define OSMESA_RGB_565 0x5

/* OSMesaPixelStore parameters. */
#define OSMESA_ROW_LENGTH 0x10
#define OSMESA_Y_UP 0x11

/* OSMesaGetIntegerv parameters. */
#define OSMESA_WIDTH 0x20
#define OSMESA_HEIGHT 0x21
#define OSMESA_FORMAT 0x22
#define OSMESA_TYPE 0x23
#define OSMESA_MAX_WIDTH 0x24
#define OSMESA_MAX_HEIGHT 0x25

/* OSMesaCreateContextAttribs attributes. */
#define OSMESA_DEPTH_BITS 0x30
#define OSMESA_STENCIL_BITS 0x31
#define OSMESA_ACCUM_BITS 0x32
#define OSMESA_PROFILE 0x33
#define OSMESA_CORE_PROFILE 0x34
#define OSMESA_COMPAT_PROFILE 0x35
#define OSMESA_CONTEXT_MAJOR_VERSION 0x36
#define OSMESA_CONTEXT_MINOR_VERSION 0x37

typedef struct osmesa_context *OSMesaContext;

/* A context with a colour buffer of `format` (OSMESA_RGBA ...), a 16-bit depth buffer, an
 * 8-bit stencil buffer and a 16-bit accumulation buffer; sharelist is ignored (no sharing). */
GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContext(GLenum format, OSMesaContext sharelist);

/* The same with the buffer depths given (depthBits 0, 16, 24 or 32; stencilBits 0 or 8;
 * accumBits 0 or 16). */
GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextExt(GLenum format, GLint depthBits,
                                                      GLint stencilBits, GLint accumBits,
                                                      OSMesaContext sharelist);

/* The same from a list of (attribute, value) pairs ended by 0: OSMESA_FORMAT,
 * OSMESA_DEPTH_BITS, OSMESA_STENCIL_BITS, OSMESA_ACCUM_BITS, OSMESA_PROFILE (only the
 * compatibility profile exists), OSMESA_CONTEXT_MAJOR/MINOR_VERSION (at most 1.3). */
GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextAttribs(const int *attribList,
                                                          OSMesaContext sharelist);

GLAPI void GLAPIENTRY OSMesaDestroyContext(OSMesaContext ctx);

/* Makes ctx current on the calling thread, rendering into `buffer` of width × height pixels
 * of `type` (GL_UNSIGNED_BYTE, or GL_FLOAT for RGBA/BGRA/ARGB/RGB/BGR; GL_UNSIGNED_SHORT_5_6_5
 * for OSMESA_RGB_565). The buffer receives the rendering at glFinish, glFlush and when the
 * context stops being current. ctx NULL releases the current context. GL_TRUE on success. */
GLAPI GLboolean GLAPIENTRY OSMesaMakeCurrent(OSMesaContext ctx, void *buffer, GLenum type,
                                             GLsizei width, GLsizei height);

GLAPI OSMesaContext GLAPIENTRY OSMesaGetCurrentContext(void);

/* OSMESA_ROW_LENGTH (pixels per row of the buffer, 0 = width) and OSMESA_Y_UP (non-zero:
 * row 0 of the buffer is the bottom row, the default). */
GLAPI void GLAPIENTRY OSMesaPixelStore(GLint pname, GLint value);

GLAPI void GLAPIENTRY OSMesaGetIntegerv(GLint pname, GLint *value);

/* The depth buffer of c: *buffer points to width × height values of *bytesPerValue bytes
 * (2 for a 16-bit depth buffer, else 4), row 0 the bottom row, 0 = near, all ones = far.
 * GL_FALSE when c has no depth buffer. */
GLAPI GLboolean GLAPIENTRY OSMesaGetDepthBuffer(OSMesaContext c, GLint *width, GLint *height,
                                                GLint *bytesPerValue, void **buffer);

/* The colour buffer c renders into (the user buffer, brought up to date first). */
GLAPI GLboolean GLAPIENTRY OSMesaGetColorBuffer(OSMesaContext c, GLint *width, GLint *height,
                                                GLint *format, void **buffer);

typedef void (*OSMESAproc)();

/* The address of a GL or OSMesa entry point by name, or NULL. */
GLAPI OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char *funcName);

/* Colour clamping of float buffers (always clamped here; accepted for compatibility). */
GLAPI void GLAPIENTRY OSMesaColorClamp(GLboolean enable);

#ifdef __cplusplus
}
#endif

#endif /* OSMESA_H */
