// gluErrorString, gluGetString and gluCheckExtension (GLU 1.3 spec, chapters 2 and 8). The
// error strings are those of SGI's reference libGLU (and Mesa's), which programs print.
#include <GL/glu.h>

#include <cstring>

namespace {

const char* const kNurbsErrors[37] = {
    "spline order un-supported",
    "too few knots",
    "valid knot range is empty",
    "decreasing knot sequence knot",
    "knot multiplicity greater than order of spline",
    "gluEndCurve() must follow gluBeginCurve()",
    "gluBeginCurve() must precede gluEndCurve()",
    "missing or extra geometric data",
    "can't draw piecewise linear trimming curves",
    "missing or extra domain data",
    "missing or extra domain data",
    "gluEndTrim() must precede gluEndSurface()",
    "gluBeginSurface() must precede gluEndSurface()",
    "curve of improper type passed as trim curve",
    "gluBeginSurface() must precede gluBeginTrim()",
    "gluEndTrim() must follow gluBeginTrim()",
    "gluBeginTrim() must precede gluEndTrim()",
    "invalid or missing trim curve",
    "gluBeginTrim() must precede gluPwlCurve()",
    "piecewise linear trimming curve referenced twice",
    "piecewise linear trimming curve and nurbs curve mixed",
    "improper usage of trim data type",
    "nurbs curve referenced twice",
    "nurbs curve and piecewise linear trimming curve mixed",
    "nurbs surface referenced twice",
    "invalid property",
    "gluEndSurface() must follow gluBeginSurface()",
    "intersecting or misoriented trim curves",
    "intersecting trim curves",
    "UNUSED",
    "unconnected trim curves",
    "unknown knot error",
    "negative vertex count encountered",
    "negative byte-stride encounteed",
    "unknown type descriptor",
    "null control point reference",
    "duplicate point on piecewise linear trimming curve",
};

const char* const kTessErrors[6] = {
    "gluTessBeginPolygon() must precede a gluTessEndPolygon()",
    "gluTessBeginContour() must precede a gluTessEndContour()",
    "gluTessEndPolygon() must follow a gluTessBeginPolygon()",
    "gluTessEndContour() must follow a gluTessBeginContour()",
    "a coordinate is too large",
    "need combine callback",
};

const GLubyte* text(const char* s) {
  return reinterpret_cast<const GLubyte*>(s);
}

}  // namespace

extern "C" {

const GLubyte* GLAPIENTRY gluErrorString(GLenum error) {
  switch (error) {
    case GL_NO_ERROR:
      return text("no error");
    case GL_INVALID_ENUM:
    case GLU_INVALID_ENUM:
      return text("invalid enumerant");
    case GL_INVALID_VALUE:
    case GLU_INVALID_VALUE:
      return text("invalid value");
    case GL_INVALID_OPERATION:
    case GLU_INVALID_OPERATION:
      return text("invalid operation");
    case GL_STACK_OVERFLOW:
      return text("stack overflow");
    case GL_STACK_UNDERFLOW:
      return text("stack underflow");
    case GL_OUT_OF_MEMORY:
    case GLU_OUT_OF_MEMORY:
      return text("out of memory");
    case 0x8031:  // GL_TABLE_TOO_LARGE (ARB_imaging)
      return text("table too large");
    case GLU_INCOMPATIBLE_GL_VERSION:
      return text("incompatible gl version");
    default:
      break;
  }
  if (error >= GLU_NURBS_ERROR1 && error <= GLU_NURBS_ERROR37)
    return text(kNurbsErrors[error - GLU_NURBS_ERROR1]);
  if (error >= GLU_TESS_ERROR1 && error <= GLU_TESS_ERROR6)
    return text(kTessErrors[error - GLU_TESS_ERROR1]);
  return nullptr;
}

const GLubyte* GLAPIENTRY gluGetString(GLenum name) {
  // No extension is claimed: GLU_EXT_object_space_tess and GLU_EXT_nurbs_tessellator are
  // NURBS features (docs/gl-c-api.md).
  if (name == GLU_VERSION) return text("1.3");
  if (name == GLU_EXTENSIONS) return text("");
  return nullptr;
}

GLboolean GLAPIENTRY gluCheckExtension(const GLubyte* ext_name, const GLubyte* ext_string) {
  if (!ext_name || !ext_string) return GL_FALSE;
  const char* name = reinterpret_cast<const char*>(ext_name);
  const char* p = reinterpret_cast<const char*>(ext_string);
  const std::size_t len = std::strlen(name);
  if (len == 0 || std::strchr(name, ' ')) return GL_FALSE;
  while (*p) {
    const std::size_t n = std::strcspn(p, " ");
    if (n == len && std::strncmp(p, name, n) == 0) return GL_TRUE;
    p += n;
    while (*p == ' ') ++p;
  }
  return GL_FALSE;
}

}  // extern "C"
