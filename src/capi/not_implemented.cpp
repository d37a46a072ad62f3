// The GL 1.x entry points that link but whose work this version does not do yet: each sets
// GL_INVALID_OPERATION and notes its name once on stderr, so that a program that uses one
// builds, runs, and says what it lacks instead of drawing wrongly in silence. docs/gl-c-api.md
// lists them; each moves to its own file as it is implemented.
#include <GL/gl.h>

#include "context.hpp"

using vc::capi::Context;

namespace {

void missing(const char* name) {
  vc::capi::gl_call([&](Context& c) { vc::capi::not_implemented(c, name); });
}

}  // namespace

extern "C" {

void GLAPIENTRY glCompressedTexImage1D(GLenum, GLint, GLenum, GLsizei, GLint, GLsizei,
                                       const void*) {
  missing("glCompressedTexImage1D");
}
void GLAPIENTRY glCompressedTexImage2D(GLenum, GLint, GLenum, GLsizei, GLsizei, GLint, GLsizei,
                                       const void*) {
  missing("glCompressedTexImage2D");
}
void GLAPIENTRY glCompressedTexImage3D(GLenum, GLint, GLenum, GLsizei, GLsizei, GLsizei, GLint,
                                       GLsizei, const void*) {
  missing("glCompressedTexImage3D");
}
void GLAPIENTRY glCompressedTexSubImage1D(GLenum, GLint, GLint, GLsizei, GLenum, GLsizei,
                                          const void*) {
  missing("glCompressedTexSubImage1D");
}
void GLAPIENTRY glCompressedTexSubImage2D(GLenum, GLint, GLint, GLint, GLsizei, GLsizei, GLenum,
                                          GLsizei, const void*) {
  missing("glCompressedTexSubImage2D");
}
void GLAPIENTRY glCompressedTexSubImage3D(GLenum, GLint, GLint, GLint, GLint, GLsizei, GLsizei,
                                          GLsizei, GLenum, GLsizei, const void*) {
  missing("glCompressedTexSubImage3D");
}
void GLAPIENTRY glCopyPixels(GLint, GLint, GLsizei, GLsizei, GLenum) {
  missing("glCopyPixels");
}
void GLAPIENTRY glCopyTexSubImage3D(GLenum, GLint, GLint, GLint, GLint, GLint, GLint, GLsizei,
                                    GLsizei) {
  missing("glCopyTexSubImage3D");
}
void GLAPIENTRY glDrawPixels(GLsizei, GLsizei, GLenum, GLenum, const void*) {
  missing("glDrawPixels");
}
void GLAPIENTRY glEvalCoord1d(GLdouble) {
  missing("glEvalCoord1d");
}
void GLAPIENTRY glEvalCoord1dv(const GLdouble*) {
  missing("glEvalCoord1dv");
}
void GLAPIENTRY glEvalCoord1f(GLfloat) {
  missing("glEvalCoord1f");
}
void GLAPIENTRY glEvalCoord1fv(const GLfloat*) {
  missing("glEvalCoord1fv");
}
void GLAPIENTRY glEvalCoord2d(GLdouble, GLdouble) {
  missing("glEvalCoord2d");
}
void GLAPIENTRY glEvalCoord2dv(const GLdouble*) {
  missing("glEvalCoord2dv");
}
void GLAPIENTRY glEvalCoord2f(GLfloat, GLfloat) {
  missing("glEvalCoord2f");
}
void GLAPIENTRY glEvalCoord2fv(const GLfloat*) {
  missing("glEvalCoord2fv");
}
void GLAPIENTRY glEvalMesh1(GLenum, GLint, GLint) {
  missing("glEvalMesh1");
}
void GLAPIENTRY glEvalMesh2(GLenum, GLint, GLint, GLint, GLint) {
  missing("glEvalMesh2");
}
void GLAPIENTRY glEvalPoint1(GLint) {
  missing("glEvalPoint1");
}
void GLAPIENTRY glEvalPoint2(GLint, GLint) {
  missing("glEvalPoint2");
}
void GLAPIENTRY glFeedbackBuffer(GLsizei, GLenum, GLfloat*) {
  missing("glFeedbackBuffer");
}
void GLAPIENTRY glGetCompressedTexImage(GLenum, GLint, void*) {
  missing("glGetCompressedTexImage");
}
void GLAPIENTRY glGetMapdv(GLenum, GLenum, GLdouble*) {
  missing("glGetMapdv");
}
void GLAPIENTRY glGetMapfv(GLenum, GLenum, GLfloat*) {
  missing("glGetMapfv");
}
void GLAPIENTRY glGetMapiv(GLenum, GLenum, GLint*) {
  missing("glGetMapiv");
}
void GLAPIENTRY glGetPixelMapfv(GLenum, GLfloat*) {
  missing("glGetPixelMapfv");
}
void GLAPIENTRY glGetPixelMapuiv(GLenum, GLuint*) {
  missing("glGetPixelMapuiv");
}
void GLAPIENTRY glGetPixelMapusv(GLenum, GLushort*) {
  missing("glGetPixelMapusv");
}
void GLAPIENTRY glGetTexImage(GLenum, GLint, GLenum, GLenum, void*) {
  missing("glGetTexImage");
}
void GLAPIENTRY glInitNames(void) {
  missing("glInitNames");
}
void GLAPIENTRY glLoadName(GLuint) {
  missing("glLoadName");
}
void GLAPIENTRY glMap1d(GLenum, GLdouble, GLdouble, GLint, GLint, const GLdouble*) {
  missing("glMap1d");
}
void GLAPIENTRY glMap1f(GLenum, GLfloat, GLfloat, GLint, GLint, const GLfloat*) {
  missing("glMap1f");
}
void GLAPIENTRY glMap2d(GLenum, GLdouble, GLdouble, GLint, GLint, GLdouble, GLdouble, GLint, GLint,
                        const GLdouble*) {
  missing("glMap2d");
}
void GLAPIENTRY glMap2f(GLenum, GLfloat, GLfloat, GLint, GLint, GLfloat, GLfloat, GLint, GLint,
                        const GLfloat*) {
  missing("glMap2f");
}
void GLAPIENTRY glMapGrid1d(GLint, GLdouble, GLdouble) {
  missing("glMapGrid1d");
}
void GLAPIENTRY glMapGrid1f(GLint, GLfloat, GLfloat) {
  missing("glMapGrid1f");
}
void GLAPIENTRY glMapGrid2d(GLint, GLdouble, GLdouble, GLint, GLdouble, GLdouble) {
  missing("glMapGrid2d");
}
void GLAPIENTRY glMapGrid2f(GLint, GLfloat, GLfloat, GLint, GLfloat, GLfloat) {
  missing("glMapGrid2f");
}
void GLAPIENTRY glPassThrough(GLfloat) {
  missing("glPassThrough");
}
void GLAPIENTRY glPixelMapfv(GLenum, GLsizei, const GLfloat*) {
  missing("glPixelMapfv");
}
void GLAPIENTRY glPixelMapuiv(GLenum, GLsizei, const GLuint*) {
  missing("glPixelMapuiv");
}
void GLAPIENTRY glPixelMapusv(GLenum, GLsizei, const GLushort*) {
  missing("glPixelMapusv");
}
void GLAPIENTRY glPixelTransferf(GLenum, GLfloat) {
  missing("glPixelTransferf");
}
void GLAPIENTRY glPixelTransferi(GLenum, GLint) {
  missing("glPixelTransferi");
}
void GLAPIENTRY glPixelZoom(GLfloat, GLfloat) {
  missing("glPixelZoom");
}
void GLAPIENTRY glPopAttrib(void) {
  missing("glPopAttrib");
}
void GLAPIENTRY glPopClientAttrib(void) {
  missing("glPopClientAttrib");
}
void GLAPIENTRY glPopName(void) {
  missing("glPopName");
}
void GLAPIENTRY glPushAttrib(GLbitfield) {
  missing("glPushAttrib");
}
void GLAPIENTRY glPushClientAttrib(GLbitfield) {
  missing("glPushClientAttrib");
}
void GLAPIENTRY glPushName(GLuint) {
  missing("glPushName");
}
GLint GLAPIENTRY glRenderMode(GLenum) {
  missing("glRenderMode");
  return 0;
}
void GLAPIENTRY glSelectBuffer(GLsizei, GLuint*) {
  missing("glSelectBuffer");
}
void GLAPIENTRY glTexImage3D(GLenum, GLint, GLint, GLsizei, GLsizei, GLsizei, GLint, GLenum, GLenum,
                             const void*) {
  missing("glTexImage3D");
}
void GLAPIENTRY glTexSubImage3D(GLenum, GLint, GLint, GLint, GLint, GLsizei, GLsizei, GLsizei,
                                GLenum, GLenum, const void*) {
  missing("glTexSubImage3D");
}
}  // extern "C"
