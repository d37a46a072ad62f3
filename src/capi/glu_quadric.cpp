// GLU's quadrics (GLU 1.3 spec, chapter 6) drawn through the current GL context the way SGI's
// reference libGLU (quad.c, which Mesa's libGLU ships) draws them: the same primitives, the same
// glNormal3f / glTexCoord2f / glVertex3f calls in the same order, computed in single precision
// from the same angle tables, so that a display list records what it records with Mesa's libGLU
// and the pictures agree vertex for vertex (tests/capi/glu_calls.c checks the call stream).
//
// Where quad.c reads a normal table it never filled (gluSphere and gluCylinder with GLU_FLAT
// normals in GLU_SILHOUETTE style take the smooth table for the lines along z), the smooth
// normals are used here.
#include <GL/glu.h>

#include <cmath>
#include <new>

class GLUquadric {
 public:
  GLenum draw_style = GLU_FILL;
  GLenum orientation = GLU_OUTSIDE;
  GLenum normals = GLU_SMOOTH;
  GLboolean texture = GL_FALSE;
  void(GLAPIENTRYP error)(GLenum) = nullptr;
};

namespace {

// quad.c's table size: more slices or stacks than 239 are drawn as 239.
constexpr int kCacheSize = 240;
constexpr double kPi = 3.14159265358979323846;

void quadric_error(GLUquadric* q, GLenum e) {
  if (q->error) q->error(e);
}

bool outside(const GLUquadric* q) {
  return q->orientation == GLU_OUTSIDE;
}

// Texture coordinates go out only when gluQuadricTexture is on.
void tex(const GLUquadric* q, float s, float t) {
  if (q->texture) glTexCoord2f(s, t);
}

}  // namespace

extern "C" {

GLUquadric* GLAPIENTRY gluNewQuadric(void) {
  return new (std::nothrow) GLUquadric;
}

void GLAPIENTRY gluDeleteQuadric(GLUquadric* q) {
  delete q;
}

void GLAPIENTRY gluQuadricCallback(GLUquadric* q, GLenum which, _GLUfuncptr fn) {
  if (!q) return;
  if (which != GLU_ERROR) return quadric_error(q, GLU_INVALID_ENUM);
  q->error = reinterpret_cast<void(GLAPIENTRYP)(GLenum)>(fn);
}

void GLAPIENTRY gluQuadricDrawStyle(GLUquadric* q, GLenum draw) {
  if (!q) return;
  if (draw != GLU_FILL && draw != GLU_LINE && draw != GLU_SILHOUETTE && draw != GLU_POINT)
    return quadric_error(q, GLU_INVALID_ENUM);
  q->draw_style = draw;
}

void GLAPIENTRY gluQuadricNormals(GLUquadric* q, GLenum normal) {
  if (!q) return;
  if (normal != GLU_SMOOTH && normal != GLU_FLAT && normal != GLU_NONE)
    return quadric_error(q, GLU_INVALID_ENUM);
  q->normals = normal;
}

void GLAPIENTRY gluQuadricOrientation(GLUquadric* q, GLenum orientation) {
  if (!q) return;
  if (orientation != GLU_OUTSIDE && orientation != GLU_INSIDE)
    return quadric_error(q, GLU_INVALID_ENUM);
  q->orientation = orientation;
}

void GLAPIENTRY gluQuadricTexture(GLUquadric* q, GLboolean texture) {
  if (q) q->texture = texture;
}

void GLAPIENTRY gluCylinder(GLUquadric* q, GLdouble base, GLdouble top, GLdouble height,
                            GLint slices, GLint stacks) {
  if (!q) return;
  if (slices >= kCacheSize) slices = kCacheSize - 1;
  if (slices < 2 || stacks < 1 || !(base >= 0.0) || !(top >= 0.0) || !(height >= 0.0))
    return quadric_error(q, GLU_INVALID_VALUE);
  const float delta_radius = float(base - top);
  const float length = float(std::sqrt(double(delta_radius) * delta_radius + height * height));
  if (length == 0.0f) return quadric_error(q, GLU_INVALID_VALUE);
  // Vertex directions (sin, cos), smooth normals (2) and face normals half a slice back (3).
  float s1[kCacheSize], c1[kCacheSize], s2[kCacheSize], c2[kCacheSize], s3[kCacheSize],
      c3[kCacheSize];
  const float xy_ratio = float(height / length), z_normal = delta_radius / length;
  const float sign = outside(q) ? 1.0f : -1.0f;
  for (int i = 0; i < slices; ++i) {
    const double a = float(2 * kPi * i / slices);
    s1[i] = float(std::sin(a)), c1[i] = float(std::cos(a));
    s2[i] = float(sign * xy_ratio * std::sin(a)), c2[i] = float(sign * xy_ratio * std::cos(a));
    const double a3 = float(2 * kPi * (i - 0.5) / slices);
    s3[i] = float(sign * xy_ratio * std::sin(a3)), c3[i] = float(sign * xy_ratio * std::cos(a3));
  }
  s1[slices] = s1[0], c1[slices] = c1[0], s2[slices] = s2[0], c2[slices] = c2[0];
  s3[slices] = s3[0], c3[slices] = c3[0];
  auto normal = [&](int i) {
    if (q->normals == GLU_FLAT) glNormal3f(s3[i], c3[i], z_normal);
    if (q->normals == GLU_SMOOTH) glNormal3f(s2[i], c2[i], z_normal);
  };
  auto z_at = [&](int j) { return float(j * height / stacks); };
  auto r_at = [&](int j) { return float(base - delta_radius * (float(j) / float(stacks))); };
  const float fs = float(slices), ft = float(stacks);
  // One ring at stack j as a line strip (GLU_LINE, GLU_SILHOUETTE).
  auto ring = [&](int j) {
    const float z = z_at(j), r = r_at(j);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= slices; ++i) {
      normal(i);
      tex(q, 1 - float(i) / fs, float(j) / ft);
      glVertex3f(r * s1[i], r * c1[i], z);
    }
    glEnd();
  };
  switch (q->draw_style) {
    case GLU_FILL:
      for (int j = 0; j < stacks; ++j) {
        const float z_low = z_at(j), z_high = z_at(j + 1);
        const float r_low = r_at(j), r_high = r_at(j + 1);
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= slices; ++i) {
          normal(i);
          const float s = 1 - float(i) / fs;
          auto low = [&] {
            tex(q, s, float(j) / ft);
            glVertex3f(r_low * s1[i], r_low * c1[i], z_low);
          };
          auto high = [&] {
            tex(q, s, float(j + 1) / ft);
            glVertex3f(r_high * s1[i], r_high * c1[i], z_high);
          };
          if (outside(q))
            low(), high();
          else
            high(), low();
        }
        glEnd();
      }
      break;
    case GLU_POINT:
      glBegin(GL_POINTS);
      for (int i = 0; i < slices; ++i) {
        if (q->normals != GLU_NONE) glNormal3f(s2[i], c2[i], z_normal);
        for (int j = 0; j <= stacks; ++j) {
          tex(q, 1 - float(i) / fs, float(j) / ft);
          glVertex3f(r_at(j) * s1[i], r_at(j) * c1[i], z_at(j));
        }
      }
      glEnd();
      break;
    case GLU_LINE:
    case GLU_SILHOUETTE:
      if (q->draw_style == GLU_LINE)
        for (int j = 1; j < stacks; ++j) ring(j);
      ring(0);
      ring(stacks);
      for (int i = 0; i < slices; ++i) {
        if (q->normals != GLU_NONE) glNormal3f(s2[i], c2[i], 0.0f);
        glBegin(GL_LINE_STRIP);
        for (int j = 0; j <= stacks; ++j) {
          tex(q, 1 - float(i) / fs, float(j) / ft);
          glVertex3f(r_at(j) * s1[i], r_at(j) * c1[i], z_at(j));
        }
        glEnd();
      }
      break;
    default:
      break;
  }
}

void GLAPIENTRY gluPartialDisk(GLUquadric* q, GLdouble inner, GLdouble outer, GLint slices,
                               GLint loops, GLdouble start, GLdouble sweep) {
  if (!q) return;
  if (slices >= kCacheSize) slices = kCacheSize - 1;
  if (slices < 2 || loops < 1 || !(outer > 0.0) || !(inner >= 0.0) || inner > outer)
    return quadric_error(q, GLU_INVALID_VALUE);
  if (sweep < -360.0) sweep = 360.0;
  if (sweep > 360.0) sweep = 360.0;
  if (sweep < 0) start += sweep, sweep = -sweep;
  const bool full = sweep == 360.0;
  const int slices2 = full ? slices : slices + 1;
  const float delta_radius = float(outer - inner);
  float s1[kCacheSize], c1[kCacheSize];
  const float offset = float(start / 180.0 * kPi);
  for (int i = 0; i <= slices; ++i) {
    const double a = float(offset + ((kPi * sweep) / 180.0) * i / slices);
    s1[i] = float(std::sin(a)), c1[i] = float(std::cos(a));
  }
  if (full) s1[slices] = s1[0], c1[slices] = c1[0];
  if (q->normals != GLU_NONE) glNormal3f(0.0f, 0.0f, outside(q) ? 1.0f : -1.0f);
  auto r_at = [&](int j) { return float(outer - delta_radius * (float(j) / float(loops))); };
  // A vertex at radius r in direction i, with its texture coordinate (radius over the outer
  // radius, centred on (0.5, 0.5)).
  auto vertex = [&](float r, int i) {
    const float t = float(r / outer / 2);
    tex(q, t * s1[i] + 0.5f, t * c1[i] + 0.5f);
    glVertex3f(r * s1[i], r * c1[i], 0.0f);
  };
  auto ring = [&](float r) {
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= slices; ++i) vertex(r, i);
    glEnd();
  };
  auto spoke = [&](int i) {
    glBegin(GL_LINE_STRIP);
    for (int j = 0; j <= loops; ++j) vertex(r_at(j), i);
    glEnd();
  };
  switch (q->draw_style) {
    case GLU_FILL: {
      int finish = loops;
      if (inner == 0.0) {
        finish = loops - 1;
        glBegin(GL_TRIANGLE_FAN);
        tex(q, 0.5f, 0.5f);
        glVertex3f(0.0f, 0.0f, 0.0f);
        const float r = r_at(loops - 1);
        if (outside(q))
          for (int i = slices; i >= 0; --i) vertex(r, i);
        else
          for (int i = 0; i <= slices; ++i) vertex(r, i);
        glEnd();
      }
      for (int j = 0; j < finish; ++j) {
        const float r_low = r_at(j), r_high = r_at(j + 1);
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= slices; ++i) {
          if (outside(q))
            vertex(r_low, i), vertex(r_high, i);
          else
            vertex(r_high, i), vertex(r_low, i);
        }
        glEnd();
      }
      break;
    }
    case GLU_POINT:
      glBegin(GL_POINTS);
      for (int i = 0; i < slices2; ++i)
        for (int j = 0; j <= loops; ++j) vertex(r_at(j), i);
      glEnd();
      break;
    case GLU_LINE:
      if (inner == outer) {
        ring(float(inner));
        break;
      }
      for (int j = 0; j <= loops; ++j) ring(r_at(j));
      for (int i = 0; i < slices2; ++i) spoke(i);
      break;
    case GLU_SILHOUETTE:
      if (sweep < 360.0) spoke(0), spoke(slices);
      ring(r_at(0));
      if (inner != outer) ring(r_at(loops));
      break;
    default:
      break;
  }
}

void GLAPIENTRY gluDisk(GLUquadric* q, GLdouble inner, GLdouble outer, GLint slices, GLint loops) {
  gluPartialDisk(q, inner, outer, slices, loops, 0.0, 360.0);
}

void GLAPIENTRY gluSphere(GLUquadric* q, GLdouble radius, GLint slices, GLint stacks) {
  if (!q) return;
  if (slices >= kCacheSize) slices = kCacheSize - 1;
  if (stacks >= kCacheSize) stacks = kCacheSize - 1;
  if (slices < 2 || stacks < 1 || !(radius >= 0.0)) return quadric_error(q, GLU_INVALID_VALUE);
  // Tables around z (a) and down from +z (b): vertex (1), smooth normal (2), face normal half a
  // step back (3).
  float s1a[kCacheSize], c1a[kCacheSize], s3a[kCacheSize], c3a[kCacheSize];
  float s1b[kCacheSize], c1b[kCacheSize], s2b[kCacheSize], c2b[kCacheSize], s3b[kCacheSize],
      c3b[kCacheSize];
  const float sign = outside(q) ? 1.0f : -1.0f;
  for (int i = 0; i < slices; ++i) {
    const double a = float(2 * kPi * i / slices);
    const double a3 = float(2 * kPi * (i - 0.5) / slices);
    s1a[i] = float(std::sin(a)), c1a[i] = float(std::cos(a));
    s3a[i] = float(std::sin(a3)), c3a[i] = float(std::cos(a3));
  }
  for (int j = 0; j <= stacks; ++j) {
    const double a = float(kPi * j / stacks);
    const double a3 = float(kPi * (j - 0.5) / stacks);
    s2b[j] = sign * float(std::sin(a)), c2b[j] = sign * float(std::cos(a));
    s1b[j] = float(radius * std::sin(a)), c1b[j] = float(radius * std::cos(a));
    s3b[j] = sign * float(std::sin(a3)), c3b[j] = sign * float(std::cos(a3));
  }
  s1b[0] = 0, s1b[stacks] = 0;  // the poles are points
  s1a[slices] = s1a[0], c1a[slices] = c1a[0], s3a[slices] = s3a[0], c3a[slices] = c3a[0];
  const float* const s2a = s1a;  // the smooth normal's angle around z is the vertex's
  const float* const c2a = c1a;
  const float fs = float(slices), ft = float(stacks);
  const GLenum nm = q->normals;
  const float r = float(radius);
  switch (q->draw_style) {
    case GLU_FILL: {
      int start = 0, finish = stacks;
      if (!q->texture) {
        // The caps as triangle fans (not when texturing: the apex's texture coordinate would
        // differ for every triangle).
        start = 1, finish = stacks - 1;
        auto cap = [&](int ring, int normal_row, float apex_z, bool reverse) {
          const float sr = s1b[ring], z = c1b[ring];
          float sn = 0, cn = 0;
          if (nm == GLU_FLAT) sn = s3b[normal_row], cn = c3b[normal_row];
          if (nm == GLU_SMOOTH) sn = s2b[ring], cn = c2b[ring];
          glBegin(GL_TRIANGLE_FAN);
          glVertex3f(0.0f, 0.0f, apex_z);
          auto fan_vertex = [&](int i, int flat_i) {
            if (nm == GLU_SMOOTH) glNormal3f(s2a[i] * sn, c2a[i] * sn, cn);
            if (nm == GLU_FLAT && flat_i >= 0) glNormal3f(s3a[flat_i] * sn, c3a[flat_i] * sn, cn);
            glVertex3f(sr * s1a[i], sr * c1a[i], z);
          };
          if (reverse)
            for (int i = slices; i >= 0; --i) fan_vertex(i, i != slices ? i + 1 : -1);
          else
            for (int i = 0; i <= slices; ++i) fan_vertex(i, i);
          glEnd();
        };
        if (nm == GLU_SMOOTH) glNormal3f(s2a[0] * s2b[0], c2a[0] * s2b[0], c2b[0]);
        cap(1, 1, r, outside(q));
        if (nm == GLU_SMOOTH)
          glNormal3f(s2a[stacks] * s2b[stacks], c2a[stacks] * s2b[stacks], c2b[stacks]);
        cap(stacks - 1, stacks, -r, !outside(q));
      }
      for (int j = start; j < finish; ++j) {
        const float z_low = c1b[j], z_high = c1b[j + 1];
        const float sr_low = s1b[j], sr_high = s1b[j + 1];
        float s3 = 0, c3 = 0, s4 = 0, c4 = 0;
        if (nm == GLU_FLAT) s4 = s3b[j + 1], c4 = c3b[j + 1];
        if (nm == GLU_SMOOTH) {
          const int first = outside(q) ? j + 1 : j, second = outside(q) ? j : j + 1;
          s3 = s2b[first], c3 = c2b[first], s4 = s2b[second], c4 = c2b[second];
        }
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= slices; ++i) {
          const float s = 1 - float(i) / fs;
          auto high = [&] {
            tex(q, s, 1 - float(j + 1) / ft);
            glVertex3f(sr_high * s1a[i], sr_high * c1a[i], z_high);
          };
          auto low = [&] {
            tex(q, s, 1 - float(j) / ft);
            glVertex3f(sr_low * s1a[i], sr_low * c1a[i], z_low);
          };
          if (nm == GLU_SMOOTH) glNormal3f(s2a[i] * s3, c2a[i] * s3, c3);
          outside(q) ? high() : low();
          if (nm == GLU_SMOOTH) glNormal3f(s2a[i] * s4, c2a[i] * s4, c4);
          if (nm == GLU_FLAT) glNormal3f(s3a[i] * s4, c3a[i] * s4, c4);
          outside(q) ? low() : high();
        }
        glEnd();
      }
      break;
    }
    case GLU_POINT:
      glBegin(GL_POINTS);
      for (int j = 0; j <= stacks; ++j)
        for (int i = 0; i < slices; ++i) {
          if (nm != GLU_NONE) glNormal3f(s2a[i] * s2b[j], c2a[i] * s2b[j], c2b[j]);
          tex(q, 1 - float(i) / fs, 1 - float(j) / ft);
          glVertex3f(s1b[j] * s1a[i], s1b[j] * c1a[i], c1b[j]);
        }
      glEnd();
      break;
    case GLU_LINE:
    case GLU_SILHOUETTE:
      for (int j = 1; j < stacks; ++j) {
        glBegin(GL_LINE_STRIP);
        for (int i = 0; i <= slices; ++i) {
          if (nm == GLU_FLAT) glNormal3f(s3a[i] * s2b[j], c3a[i] * s2b[j], c2b[j]);
          if (nm == GLU_SMOOTH) glNormal3f(s2a[i] * s2b[j], c2a[i] * s2b[j], c2b[j]);
          tex(q, 1 - float(i) / fs, 1 - float(j) / ft);
          glVertex3f(s1b[j] * s1a[i], s1b[j] * c1a[i], c1b[j]);
        }
        glEnd();
      }
      for (int i = 0; i < slices; ++i) {
        glBegin(GL_LINE_STRIP);
        for (int j = 0; j <= stacks; ++j) {
          if (nm == GLU_FLAT) glNormal3f(s2a[i] * s3b[j], c2a[i] * s3b[j], c3b[j]);
          if (nm == GLU_SMOOTH) glNormal3f(s2a[i] * s2b[j], c2a[i] * s2b[j], c2b[j]);
          tex(q, 1 - float(i) / fs, 1 - float(j) / ft);
          glVertex3f(s1a[i] * s1b[j], c1a[i] * s1b[j], c1b[j]);
        }
        glEnd();
      }
      break;
    default:
      break;
  }
}

}  // extern "C"
