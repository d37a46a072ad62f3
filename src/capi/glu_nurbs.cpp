// GLU's NURBS interface (GLU 1.3 spec, chapter 7): NOT IMPLEMENTED in this version. The object,
// its properties and callbacks are real (a program builds, sets them and reads them back); the
// calls that would evaluate and draw a curve, surface or trim curve draw nothing, report
// GLU_INVALID_OPERATION to the program's GLU_NURBS_ERROR callback and say so once on stderr,
// so that a program says what it lacks instead of drawing wrongly in silence
// (docs/gl-c-api.md lists it).
#include <GL/glu.h>

#include <cstdio>
#include <mutex>
#include <new>
#include <set>
#include <string>

class GLUnurbs {
 public:
  GLfloat sampling_tolerance = 50.0f;
  GLfloat parametric_tolerance = 0.5f;
  GLfloat display_mode = GLfloat(GLU_FILL);
  GLfloat sampling_method = GLfloat(GLU_PATH_LENGTH);
  GLfloat u_step = 100.0f, v_step = 100.0f;
  GLfloat culling = GL_FALSE, auto_load_matrix = GL_TRUE;
  GLfloat nurbs_mode = GLfloat(GLU_NURBS_RENDERER);
  void* user_data = nullptr;
  void(GLAPIENTRYP error)(GLenum) = nullptr;
};

namespace {

void not_implemented(GLUnurbs* n, const char* name) {
  static std::mutex m;
  static std::set<std::string> told;
  {
    const std::lock_guard<std::mutex> lock(m);
    if (told.insert(name).second)
      std::fprintf(stderr,
                   "viscomp-gl: %s is not implemented in this version (GLU_INVALID_OPERATION)\n",
                   name);
  }
  if (n && n->error) n->error(GLU_INVALID_OPERATION);
}

// The property a name selects, or nullptr.
GLfloat* property(GLUnurbs* n, GLenum which) {
  switch (which) {
    case GLU_SAMPLING_TOLERANCE:
      return &n->sampling_tolerance;
    case GLU_PARAMETRIC_TOLERANCE:
      return &n->parametric_tolerance;
    case GLU_DISPLAY_MODE:
      return &n->display_mode;
    case GLU_SAMPLING_METHOD:
      return &n->sampling_method;
    case GLU_U_STEP:
      return &n->u_step;
    case GLU_V_STEP:
      return &n->v_step;
    case GLU_CULLING:
      return &n->culling;
    case GLU_AUTO_LOAD_MATRIX:
      return &n->auto_load_matrix;
    case GLU_NURBS_MODE:
      return &n->nurbs_mode;
    default:
      return nullptr;
  }
}

}  // namespace

extern "C" {

GLUnurbs* GLAPIENTRY gluNewNurbsRenderer(void) {
  return new (std::nothrow) GLUnurbs;
}
void GLAPIENTRY gluDeleteNurbsRenderer(GLUnurbs* n) {
  delete n;
}

void GLAPIENTRY gluNurbsProperty(GLUnurbs* n, GLenum which, GLfloat value) {
  if (!n) return;
  GLfloat* p = property(n, which);
  if (!p) {
    if (n->error) n->error(GLU_INVALID_ENUM);
    return;
  }
  *p = value;
}

void GLAPIENTRY gluGetNurbsProperty(GLUnurbs* n, GLenum which, GLfloat* value) {
  if (!n || !value) return;
  const GLfloat* p = property(n, which);
  if (!p) {
    if (n->error) n->error(GLU_INVALID_ENUM);
    return;
  }
  *value = *p;
}

void GLAPIENTRY gluNurbsCallback(GLUnurbs* n, GLenum which, _GLUfuncptr fn) {
  if (!n) return;
  // GLU_NURBS_ERROR is kept; the tessellator-mode callbacks are accepted and never called, as
  // nothing is tessellated.
  if (which == GLU_NURBS_ERROR) n->error = reinterpret_cast<void(GLAPIENTRYP)(GLenum)>(fn);
}
void GLAPIENTRY gluNurbsCallbackData(GLUnurbs* n, GLvoid* data) {
  if (n) n->user_data = data;
}
void GLAPIENTRY gluNurbsCallbackDataEXT(GLUnurbs* n, GLvoid* data) {
  if (n) n->user_data = data;
}

void GLAPIENTRY gluLoadSamplingMatrices(GLUnurbs* n, const GLfloat*, const GLfloat*, const GLint*) {
  not_implemented(n, "gluLoadSamplingMatrices");
}
void GLAPIENTRY gluBeginCurve(GLUnurbs* n) {
  not_implemented(n, "gluBeginCurve");
}
void GLAPIENTRY gluEndCurve(GLUnurbs* n) {
  not_implemented(n, "gluEndCurve");
}
void GLAPIENTRY gluBeginSurface(GLUnurbs* n) {
  not_implemented(n, "gluBeginSurface");
}
void GLAPIENTRY gluEndSurface(GLUnurbs* n) {
  not_implemented(n, "gluEndSurface");
}
void GLAPIENTRY gluBeginTrim(GLUnurbs* n) {
  not_implemented(n, "gluBeginTrim");
}
void GLAPIENTRY gluEndTrim(GLUnurbs* n) {
  not_implemented(n, "gluEndTrim");
}
void GLAPIENTRY gluNurbsCurve(GLUnurbs* n, GLint, GLfloat*, GLint, GLfloat*, GLint, GLenum) {
  not_implemented(n, "gluNurbsCurve");
}
void GLAPIENTRY gluNurbsSurface(GLUnurbs* n, GLint, GLfloat*, GLint, GLfloat*, GLint, GLint,
                                GLfloat*, GLint, GLint, GLenum) {
  not_implemented(n, "gluNurbsSurface");
}
void GLAPIENTRY gluPwlCurve(GLUnurbs* n, GLint, GLfloat*, GLint, GLenum) {
  not_implemented(n, "gluPwlCurve");
}

}  // extern "C"
