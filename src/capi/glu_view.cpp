// GLU's viewing and projection helpers (GLU 1.3 spec, chapter 4), as GLU computes them: the
// matrices in double, multiplied onto the current matrix with glMultMatrixd (gluPickMatrix with
// glTranslatef/glScalef, as SGI's and Mesa's libGLU do), so that the current matrix, a display
// list and glGet agree with Mesa's libGLU. Matrices are column-major, as GL's.
#include <GL/glu.h>

#include <cmath>

namespace {

constexpr double kPi = 3.14159265358979323846;

void identity(GLdouble m[16]) {
  for (int i = 0; i < 16; ++i) m[i] = (i % 5 == 0) ? 1.0 : 0.0;
}

// False (and v unchanged) for a zero vector.
bool normalize(double v[3]) {
  const double r = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (r == 0.0) return false;
  v[0] /= r, v[1] /= r, v[2] /= r;
  return true;
}

void cross(const double a[3], const double b[3], double out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

// out = m · in, m column-major.
void mult_vec(const GLdouble m[16], const double in[4], double out[4]) {
  for (int i = 0; i < 4; ++i)
    out[i] = in[0] * m[i] + in[1] * m[4 + i] + in[2] * m[8 + i] + in[3] * m[12 + i];
}

// r = a · b (column-major).
void mult_mat(const GLdouble a[16], const GLdouble b[16], GLdouble r[16]) {
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row)
      r[c * 4 + row] = a[row] * b[c * 4] + a[4 + row] * b[c * 4 + 1] + a[8 + row] * b[c * 4 + 2] +
                       a[12 + row] * b[c * 4 + 3];
}

// The inverse by cofactors; false for a singular matrix.
bool invert(const GLdouble m[16], GLdouble out[16]) {
  double inv[16];
  inv[0] = m[5] * m[10] * m[15] - m[5] * m[11] * m[14] - m[9] * m[6] * m[15] + m[9] * m[7] * m[14] +
           m[13] * m[6] * m[11] - m[13] * m[7] * m[10];
  inv[4] = -m[4] * m[10] * m[15] + m[4] * m[11] * m[14] + m[8] * m[6] * m[15] -
           m[8] * m[7] * m[14] - m[12] * m[6] * m[11] + m[12] * m[7] * m[10];
  inv[8] = m[4] * m[9] * m[15] - m[4] * m[11] * m[13] - m[8] * m[5] * m[15] + m[8] * m[7] * m[13] +
           m[12] * m[5] * m[11] - m[12] * m[7] * m[9];
  inv[12] = -m[4] * m[9] * m[14] + m[4] * m[10] * m[13] + m[8] * m[5] * m[14] -
            m[8] * m[6] * m[13] - m[12] * m[5] * m[10] + m[12] * m[6] * m[9];
  inv[1] = -m[1] * m[10] * m[15] + m[1] * m[11] * m[14] + m[9] * m[2] * m[15] -
           m[9] * m[3] * m[14] - m[13] * m[2] * m[11] + m[13] * m[3] * m[10];
  inv[5] = m[0] * m[10] * m[15] - m[0] * m[11] * m[14] - m[8] * m[2] * m[15] + m[8] * m[3] * m[14] +
           m[12] * m[2] * m[11] - m[12] * m[3] * m[10];
  inv[9] = -m[0] * m[9] * m[15] + m[0] * m[11] * m[13] + m[8] * m[1] * m[15] - m[8] * m[3] * m[13] -
           m[12] * m[1] * m[11] + m[12] * m[3] * m[9];
  inv[13] = m[0] * m[9] * m[14] - m[0] * m[10] * m[13] - m[8] * m[1] * m[14] + m[8] * m[2] * m[13] +
            m[12] * m[1] * m[10] - m[12] * m[2] * m[9];
  inv[2] = m[1] * m[6] * m[15] - m[1] * m[7] * m[14] - m[5] * m[2] * m[15] + m[5] * m[3] * m[14] +
           m[13] * m[2] * m[7] - m[13] * m[3] * m[6];
  inv[6] = -m[0] * m[6] * m[15] + m[0] * m[7] * m[14] + m[4] * m[2] * m[15] - m[4] * m[3] * m[14] -
           m[12] * m[2] * m[7] + m[12] * m[3] * m[6];
  inv[10] = m[0] * m[5] * m[15] - m[0] * m[7] * m[13] - m[4] * m[1] * m[15] + m[4] * m[3] * m[13] +
            m[12] * m[1] * m[7] - m[12] * m[3] * m[5];
  inv[14] = -m[0] * m[5] * m[14] + m[0] * m[6] * m[13] + m[4] * m[1] * m[14] - m[4] * m[2] * m[13] -
            m[12] * m[1] * m[6] + m[12] * m[2] * m[5];
  inv[3] = -m[1] * m[6] * m[11] + m[1] * m[7] * m[10] + m[5] * m[2] * m[11] - m[5] * m[3] * m[10] -
           m[9] * m[2] * m[7] + m[9] * m[3] * m[6];
  inv[7] = m[0] * m[6] * m[11] - m[0] * m[7] * m[10] - m[4] * m[2] * m[11] + m[4] * m[3] * m[10] +
           m[8] * m[2] * m[7] - m[8] * m[3] * m[6];
  inv[11] = -m[0] * m[5] * m[11] + m[0] * m[7] * m[9] + m[4] * m[1] * m[11] - m[4] * m[3] * m[9] -
            m[8] * m[1] * m[7] + m[8] * m[3] * m[5];
  inv[15] = m[0] * m[5] * m[10] - m[0] * m[6] * m[9] - m[4] * m[1] * m[10] + m[4] * m[2] * m[9] +
            m[8] * m[1] * m[6] - m[8] * m[2] * m[5];
  double det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12];
  if (det == 0.0 || !std::isfinite(det)) return false;
  det = 1.0 / det;
  for (int i = 0; i < 16; ++i) out[i] = inv[i] * det;
  return true;
}

// Window (x, y, z, w) through the inverse of proj · model; false when singular or w' = 0.
bool unproject(const double win[4], const GLdouble* model, const GLdouble* proj, const GLint* view,
               double out[4]) {
  if (!model || !proj || !view || view[2] == 0 || view[3] == 0) return false;
  GLdouble pm[16], inv[16];
  mult_mat(proj, model, pm);
  if (!invert(pm, inv)) return false;
  double in[4] = {(win[0] - view[0]) / view[2] * 2 - 1, (win[1] - view[1]) / view[3] * 2 - 1,
                  win[2] * 2 - 1, win[3]};
  mult_vec(inv, in, out);
  return true;
}

}  // namespace

extern "C" {

void GLAPIENTRY gluPerspective(GLdouble fovy, GLdouble aspect, GLdouble z_near, GLdouble z_far) {
  const double radians = fovy / 2 * kPi / 180;
  const double delta_z = z_far - z_near, sine = std::sin(radians);
  if (delta_z == 0 || sine == 0 || aspect == 0) return;  // GLU ignores the call
  const double cotangent = std::cos(radians) / sine;
  GLdouble m[16];
  identity(m);
  m[0] = cotangent / aspect;
  m[5] = cotangent;
  m[10] = -(z_far + z_near) / delta_z;
  m[11] = -1;
  m[14] = -2 * z_near * z_far / delta_z;
  m[15] = 0;
  glMultMatrixd(m);
}

void GLAPIENTRY gluLookAt(GLdouble eye_x, GLdouble eye_y, GLdouble eye_z, GLdouble center_x,
                          GLdouble center_y, GLdouble center_z, GLdouble up_x, GLdouble up_y,
                          GLdouble up_z) {
  double forward[3] = {center_x - eye_x, center_y - eye_y, center_z - eye_z};
  const double up_in[3] = {up_x, up_y, up_z};
  normalize(forward);
  double side[3], up[3];
  cross(forward, up_in, side);
  normalize(side);
  cross(side, forward, up);
  GLdouble m[16];
  identity(m);
  for (int i = 0; i < 3; ++i) {
    m[i * 4 + 0] = side[i];
    m[i * 4 + 1] = up[i];
    m[i * 4 + 2] = -forward[i];
  }
  glMultMatrixd(m);
  glTranslated(-eye_x, -eye_y, -eye_z);
}

void GLAPIENTRY gluOrtho2D(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top) {
  glOrtho(left, right, bottom, top, -1, 1);
}

void GLAPIENTRY gluPickMatrix(GLdouble x, GLdouble y, GLdouble del_x, GLdouble del_y,
                              GLint* viewport) {
  if (!viewport || del_x <= 0 || del_y <= 0) return;
  glTranslatef(GLfloat((viewport[2] - 2 * (x - viewport[0])) / del_x),
               GLfloat((viewport[3] - 2 * (y - viewport[1])) / del_y), 0);
  glScalef(GLfloat(viewport[2] / del_x), GLfloat(viewport[3] / del_y), 1.0f);
}

GLint GLAPIENTRY gluProject(GLdouble obj_x, GLdouble obj_y, GLdouble obj_z, const GLdouble* model,
                            const GLdouble* proj, const GLint* view, GLdouble* win_x,
                            GLdouble* win_y, GLdouble* win_z) {
  if (!model || !proj || !view || !win_x || !win_y || !win_z) return GL_FALSE;
  const double obj[4] = {obj_x, obj_y, obj_z, 1.0};
  double eye[4], clip[4];
  mult_vec(model, obj, eye);
  mult_vec(proj, eye, clip);
  if (clip[3] == 0.0) return GL_FALSE;
  for (int i = 0; i < 3; ++i) clip[i] = clip[i] / clip[3] * 0.5 + 0.5;
  *win_x = clip[0] * view[2] + view[0];
  *win_y = clip[1] * view[3] + view[1];
  *win_z = clip[2];
  return GL_TRUE;
}

GLint GLAPIENTRY gluUnProject(GLdouble win_x, GLdouble win_y, GLdouble win_z, const GLdouble* model,
                              const GLdouble* proj, const GLint* view, GLdouble* obj_x,
                              GLdouble* obj_y, GLdouble* obj_z) {
  const double win[4] = {win_x, win_y, win_z, 1.0};
  double out[4];
  if (!obj_x || !obj_y || !obj_z || !unproject(win, model, proj, view, out) || out[3] == 0.0)
    return GL_FALSE;
  *obj_x = out[0] / out[3];
  *obj_y = out[1] / out[3];
  *obj_z = out[2] / out[3];
  return GL_TRUE;
}

GLint GLAPIENTRY gluUnProject4(GLdouble win_x, GLdouble win_y, GLdouble win_z, GLdouble clip_w,
                               const GLdouble* model, const GLdouble* proj, const GLint* view,
                               GLdouble near_val, GLdouble far_val, GLdouble* obj_x,
                               GLdouble* obj_y, GLdouble* obj_z, GLdouble* obj_w) {
  if (far_val == near_val) return GL_FALSE;
  const double win[4] = {win_x, win_y, (win_z - near_val) / (far_val - near_val), clip_w};
  double out[4];
  if (!obj_x || !obj_y || !obj_z || !obj_w || !unproject(win, model, proj, view, out) ||
      out[3] == 0.0)
    return GL_FALSE;
  *obj_x = out[0];
  *obj_y = out[1];
  *obj_z = out[2];
  *obj_w = out[3];
  return GL_TRUE;
}

}  // extern "C"
