// Lighting (GL 1.x §2.13–2.14): glLight, glLightModel, glMaterial, glColorMaterial,
// glShadeModel and their queries. The scalar forms (glLightf, glLightModelf, glMaterialf) take
// any parameter as the vector (param, 0, 0, 0), as Mesa does, where the specification names
// GL_INVALID_ENUM for a vector parameter: programs written against Mesa rely on it. Integer colours
// map [-2^31, 2^31 - 1] onto [-1, 1] (GL's rule for glLightiv/glMaterialiv colours); integer
// positions and scalars convert as they are.
#include <GL/gl.h>

#include "context.hpp"
#include "int_colour.hpp"

using vc::capi::Context;
using vc::capi::gl_call;
using vc::capi::gl_call_outside_begin;
using vc::capi::int_colour;
using vc::math::Vec3;
using vc::math::Vec4;

namespace {

// How many values a pname takes, 0 when it is not a light parameter.
int light_values(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_POSITION:
      return 4;
    case GL_SPOT_DIRECTION:
      return 3;
    case GL_SPOT_EXPONENT:
    case GL_SPOT_CUTOFF:
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION:
      return 1;
    default:
      return 0;
  }
}

bool is_colour(GLenum pname) {
  return pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR ||
         pname == GL_EMISSION || pname == GL_AMBIENT_AND_DIFFUSE || pname == GL_LIGHT_MODEL_AMBIENT;
}

// p: the values as floats (4 of them; the scalar forms pad with zeros).
void light(GLenum light, GLenum pname, const float* p) {
  gl_call_outside_begin([&](Context& c) {
    if (light < GL_LIGHT0 || light >= GL_LIGHT0 + vc::gl::kMaxLights)
      return c.set_error(GL_INVALID_ENUM);
    const int n = light_values(pname);
    if (n == 0) return c.set_error(GL_INVALID_ENUM);
    if (!p) return c.set_error(GL_INVALID_VALUE);
    const int i = int(light - GL_LIGHT0);
    vc::gl::Context& g = c.gl();
    const vc::gl::Light& l = g.light(i);
    switch (pname) {
      case GL_AMBIENT:
        return g.light_ambient(i, Vec4(p[0], p[1], p[2], p[3]));
      case GL_DIFFUSE:
        return g.light_diffuse(i, Vec4(p[0], p[1], p[2], p[3]));
      case GL_SPECULAR:
        return g.light_specular(i, Vec4(p[0], p[1], p[2], p[3]));
      case GL_POSITION:
        return g.light_position(i, Vec4(p[0], p[1], p[2], p[3]));
      case GL_SPOT_DIRECTION:
        return g.light_spot_direction(i, Vec3(p[0], p[1], p[2]));
      case GL_SPOT_EXPONENT:
        if (!(p[0] >= 0.f && p[0] <= 128.f)) return c.set_error(GL_INVALID_VALUE);
        return g.light_spot_exponent(i, p[0]);
      case GL_SPOT_CUTOFF:
        if (!((p[0] >= 0.f && p[0] <= 90.f) || p[0] == 180.f)) return c.set_error(GL_INVALID_VALUE);
        return g.light_spot_cutoff(i, p[0]);
      default: {
        if (!(p[0] >= 0.f)) return c.set_error(GL_INVALID_VALUE);
        float k[3] = {l.constant_attenuation, l.linear_attenuation, l.quadratic_attenuation};
        k[pname - GL_CONSTANT_ATTENUATION] = p[0];
        return g.light_attenuation(i, k[0], k[1], k[2]);
      }
    }
  });
}

void light_iv(GLenum l, GLenum pname, const GLint* v) {
  if (!v) return light(l, pname, nullptr);
  float f[4] = {};
  const int n = light_values(pname);
  for (int k = 0; k < n; ++k) f[k] = is_colour(pname) ? int_colour(v[k]) : float(v[k]);
  light(l, pname, n ? f : nullptr);
}

// Writes light parameter pname into out (as floats).
bool get_light(Context& c, GLenum light, GLenum pname, float* out) {
  if (light < GL_LIGHT0 || light >= GL_LIGHT0 + vc::gl::kMaxLights) {
    c.set_error(GL_INVALID_ENUM);
    return false;
  }
  const vc::gl::Light& l = c.gl().light(int(light - GL_LIGHT0));
  auto put = [&](const float* v, int n) {
    for (int k = 0; k < n; ++k) out[k] = v[k];
    return true;
  };
  switch (pname) {
    case GL_AMBIENT:
      return put(&l.ambient.x, 4);
    case GL_DIFFUSE:
      return put(&l.diffuse.x, 4);
    case GL_SPECULAR:
      return put(&l.specular.x, 4);
    case GL_POSITION:
      return put(&l.position_eye.x, 4);
    case GL_SPOT_DIRECTION:
      return put(&l.spot_direction_eye.x, 3);
    case GL_SPOT_EXPONENT:
      return put(&l.spot_exponent, 1);
    case GL_SPOT_CUTOFF:
      return put(&l.spot_cutoff, 1);
    case GL_CONSTANT_ATTENUATION:
      return put(&l.constant_attenuation, 1);
    case GL_LINEAR_ATTENUATION:
      return put(&l.linear_attenuation, 1);
    case GL_QUADRATIC_ATTENUATION:
      return put(&l.quadratic_attenuation, 1);
    default:
      c.set_error(GL_INVALID_ENUM);
      return false;
  }
}

void light_model(GLenum pname, const float* p) {
  gl_call_outside_begin([&](Context& c) {
    if (!p) return c.set_error(GL_INVALID_VALUE);
    vc::gl::Context& g = c.gl();
    switch (pname) {
      case GL_LIGHT_MODEL_AMBIENT:
        return g.light_model_ambient(Vec4(p[0], p[1], p[2], p[3]));
      case GL_LIGHT_MODEL_LOCAL_VIEWER:
        return g.light_model_local_viewer(p[0] != 0.f);
      case GL_LIGHT_MODEL_TWO_SIDE:
        return g.light_model_two_side(p[0] != 0.f);
      case GL_LIGHT_MODEL_COLOR_CONTROL:
        if (p[0] == float(GL_SEPARATE_SPECULAR_COLOR)) return g.light_model_separate_specular(true);
        if (p[0] == float(GL_SINGLE_COLOR)) return g.light_model_separate_specular(false);
        return c.set_error(GL_INVALID_ENUM);
      default:
        return c.set_error(GL_INVALID_ENUM);
    }
  });
}

void light_model_iv(GLenum pname, const GLint* v) {
  if (!v) return light_model(pname, nullptr);
  float f[4] = {float(v[0]), 0.f, 0.f, 0.f};
  if (pname == GL_LIGHT_MODEL_AMBIENT)
    for (int k = 0; k < 4; ++k) f[k] = int_colour(v[k]);
  light_model(pname, f);
}

// glMaterial is allowed between glBegin and glEnd; its value applies to the whole batch here
// (vc::gl takes the material at the draw), where GL changes it from the next vertex on.
void material(GLenum face, GLenum pname, const float* p) {
  gl_call([&](Context& c) {
    vc::gl::Face f;
    if (!vc::capi::to_face(face, f)) return c.set_error(GL_INVALID_ENUM);
    if (!p) return c.set_error(GL_INVALID_VALUE);
    vc::gl::Context& g = c.gl();
    const Vec4 v(p[0], p[1], p[2], p[3]);
    switch (pname) {
      case GL_AMBIENT:
        return g.material_ambient(f, v);
      case GL_DIFFUSE:
        return g.material_diffuse(f, v);
      case GL_AMBIENT_AND_DIFFUSE:
        g.material_ambient(f, v);
        return g.material_diffuse(f, v);
      case GL_SPECULAR:
        return g.material_specular(f, v);
      case GL_EMISSION:
        return g.material_emission(f, v);
      case GL_SHININESS:
        if (!(p[0] >= 0.f && p[0] <= 128.f)) return c.set_error(GL_INVALID_VALUE);
        return g.material_shininess(f, p[0]);
      case GL_COLOR_INDEXES:
        return;  // colour-index lighting: accepted, not drawn (RGBA only)
      default:
        return c.set_error(GL_INVALID_ENUM);
    }
  });
}

void material_iv(GLenum face, GLenum pname, const GLint* v) {
  if (!v) return material(face, pname, nullptr);
  float f[4] = {float(v[0]), 0.f, 0.f, 0.f};
  if (is_colour(pname))
    for (int k = 0; k < 4; ++k) f[k] = int_colour(v[k]);
  else if (pname == GL_COLOR_INDEXES)
    for (int k = 0; k < 3; ++k) f[k] = float(v[k]);
  material(face, pname, f);
}

bool get_material(Context& c, GLenum face, GLenum pname, float* out) {
  if (face != GL_FRONT && face != GL_BACK) {
    c.set_error(GL_INVALID_ENUM);
    return false;
  }
  const vc::gl::Material& m =
      c.gl().material(face == GL_FRONT ? vc::gl::Face::Front : vc::gl::Face::Back);
  auto put = [&](const float* v, int n) {
    for (int k = 0; k < n; ++k) out[k] = v[k];
    return true;
  };
  switch (pname) {
    case GL_AMBIENT:
      return put(&m.ambient.x, 4);
    case GL_DIFFUSE:
      return put(&m.diffuse.x, 4);
    case GL_SPECULAR:
      return put(&m.specular.x, 4);
    case GL_EMISSION:
      return put(&m.emission.x, 4);
    case GL_SHININESS:
      return put(&m.shininess, 1);
    case GL_COLOR_INDEXES: {
      const float idx[3] = {0.f, 1.f, 1.f};  // GL's initial colour indexes
      return put(idx, 3);
    }
    default:
      c.set_error(GL_INVALID_ENUM);
      return false;
  }
}

// GL's float -> int for a colour query: [-1, 1] onto the whole int range; others rounded.
GLint colour_to_int(float f) {
  const double v = (double(f) * 4294967295.0 - 1.0) / 2.0;
  return v >= 2147483647.0 ? 2147483647 : v <= -2147483648.0 ? GLint(-2147483647 - 1) : GLint(v);
}

int material_values(GLenum pname) {
  return pname == GL_SHININESS ? 1 : pname == GL_COLOR_INDEXES ? 3 : 4;
}

}  // namespace

extern "C" {

void GLAPIENTRY glLightf(GLenum l, GLenum pname, GLfloat param) {
  const float p[4] = {param, 0.f, 0.f, 0.f};
  light(l, pname, p);
}
void GLAPIENTRY glLightfv(GLenum l, GLenum pname, const GLfloat* params) {
  light(l, pname, params);
}
void GLAPIENTRY glLighti(GLenum l, GLenum pname, GLint param) {
  const GLint p[4] = {param, 0, 0, 0};
  light_iv(l, pname, p);
}
void GLAPIENTRY glLightiv(GLenum l, GLenum pname, const GLint* params) {
  light_iv(l, pname, params);
}

void GLAPIENTRY glGetLightfv(GLenum l, GLenum pname, GLfloat* params) {
  gl_call_outside_begin([&](Context& c) {
    if (!params) return c.set_error(GL_INVALID_VALUE);
    get_light(c, l, pname, params);
  });
}
void GLAPIENTRY glGetLightiv(GLenum l, GLenum pname, GLint* params) {
  gl_call_outside_begin([&](Context& c) {
    if (!params) return c.set_error(GL_INVALID_VALUE);
    float f[4];
    if (!get_light(c, l, pname, f)) return;
    const int n = light_values(pname);
    for (int k = 0; k < n; ++k) params[k] = is_colour(pname) ? colour_to_int(f[k]) : GLint(f[k]);
  });
}

void GLAPIENTRY glLightModelf(GLenum pname, GLfloat param) {
  const float p[4] = {param, 0.f, 0.f, 0.f};
  light_model(pname, p);
}
void GLAPIENTRY glLightModelfv(GLenum pname, const GLfloat* params) {
  light_model(pname, params);
}
void GLAPIENTRY glLightModeli(GLenum pname, GLint param) {
  const GLint p[4] = {param, 0, 0, 0};
  light_model_iv(pname, p);
}
void GLAPIENTRY glLightModeliv(GLenum pname, const GLint* params) {
  light_model_iv(pname, params);
}

void GLAPIENTRY glMaterialf(GLenum face, GLenum pname, GLfloat param) {
  const float p[4] = {param, 0.f, 0.f, 0.f};
  material(face, pname, p);
}
void GLAPIENTRY glMaterialfv(GLenum face, GLenum pname, const GLfloat* params) {
  material(face, pname, params);
}
void GLAPIENTRY glMateriali(GLenum face, GLenum pname, GLint param) {
  const GLint p[4] = {param, 0, 0, 0};
  material_iv(face, pname, p);
}
void GLAPIENTRY glMaterialiv(GLenum face, GLenum pname, const GLint* params) {
  material_iv(face, pname, params);
}

void GLAPIENTRY glGetMaterialfv(GLenum face, GLenum pname, GLfloat* params) {
  gl_call_outside_begin([&](Context& c) {
    if (!params) return c.set_error(GL_INVALID_VALUE);
    get_material(c, face, pname, params);
  });
}
void GLAPIENTRY glGetMaterialiv(GLenum face, GLenum pname, GLint* params) {
  gl_call_outside_begin([&](Context& c) {
    if (!params) return c.set_error(GL_INVALID_VALUE);
    float f[4];
    if (!get_material(c, face, pname, f)) return;
    for (int k = 0; k < material_values(pname); ++k)
      params[k] = is_colour(pname) ? colour_to_int(f[k]) : GLint(f[k]);
  });
}

void GLAPIENTRY glColorMaterial(GLenum face, GLenum mode) {
  gl_call_outside_begin([&](Context& c) {
    vc::gl::Face f;
    if (!vc::capi::to_face(face, f)) return c.set_error(GL_INVALID_ENUM);
    using CM = vc::gl::ColourMaterial;
    CM m;
    switch (mode) {
      case GL_AMBIENT:
        m = CM::Ambient;
        break;
      case GL_DIFFUSE:
        m = CM::Diffuse;
        break;
      case GL_SPECULAR:
        m = CM::Specular;
        break;
      case GL_EMISSION:
        m = CM::Emission;
        break;
      case GL_AMBIENT_AND_DIFFUSE:
        m = CM::AmbientAndDiffuse;
        break;
      default:
        return c.set_error(GL_INVALID_ENUM);
    }
    c.gl().colour_material(f, m);
  });
}

void GLAPIENTRY glShadeModel(GLenum mode) {
  gl_call_outside_begin([&](Context& c) {
    if (mode == GL_FLAT) return c.gl().shade_model(vc::gl::ShadeModel::Flat);
    if (mode == GL_SMOOTH) return c.gl().shade_model(vc::gl::ShadeModel::Smooth);
    c.set_error(GL_INVALID_ENUM);
  });
}

}  // extern "C"
