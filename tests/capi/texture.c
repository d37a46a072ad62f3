/*
 * Texturing through the C API, held to Mesa: texture objects (glGenTextures, glBindTexture,
 * glIsTexture, glDeleteTextures), glTexImage2D from RGBA bytes, RGB with a row length and
 * alignment, luminance shorts, alpha floats and a packed 5_6_5 type; a mipmap chain drawn
 * minified with LINEAR_MIPMAP_LINEAR; GL_CLAMP and CLAMP_TO_BORDER with a border colour; the
 * MODULATE, REPLACE, DECAL, BLEND and ADD environments over several base formats;
 * glTexSubImage2D, glCopyTexImage2D and glCopyTexSubImage2D; a 1D texture with OBJECT_LINEAR
 * and EYE_LINEAR coordinate generation and the texture matrix; sphere mapping on a lit
 * sphere; and the parameter, level and environment queries with GL's errors.
 *
 * Tolerance: 1 % of pixels may differ by more than 2 levels. llvmpipe computes the level of
 * detail per 2x2 quad with its own log2 approximation and filters in 8-bit fixed point, so
 * where two mipmap levels or two texels mix, a channel may round one level off (more where a
 * level boundary falls between the sides' quads); the geometry is GL's.
 */
#include <GL/gl.h>
#include <math.h>
#include <string.h>

#include "record.h"

#define W 64
#define H 48

static void ortho(void) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, W, 0, H, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

/* An n x n RGBA checker with colour ramps. */
static void checker(unsigned char *t, int n, int seed) {
  int x, y;
  for (y = 0; y < n; ++y)
    for (x = 0; x < n; ++x) {
      unsigned char *p = t + (y * n + x) * 4;
      int on = ((x ^ y) & 1) != 0;
      p[0] = (unsigned char)(on ? 240 : 20 + seed * 40);
      p[1] = (unsigned char)(x * 255 / (n - 1 > 0 ? n - 1 : 1));
      p[2] = (unsigned char)(y * 255 / (n - 1 > 0 ? n - 1 : 1));
      p[3] = (unsigned char)(on ? 255 : 96);
    }
}

/* Corners off the pixel grid by a fraction, so that no pixel centre falls exactly on a texel
 * boundary (where a nearest filter may go either way on either side). */
static void quad(float x0, float y0, float x1, float y1, float s0, float t0, float s1, float t1) {
  x0 += 0.31f, x1 += 0.31f, y0 += 0.17f, y1 += 0.17f;
  glBegin(GL_QUADS);
  glTexCoord2f(s0, t0);
  glVertex2f(x0, y0);
  glTexCoord2f(s1, t0);
  glVertex2f(x1, y0);
  glTexCoord2f(s1, t1);
  glVertex2f(x1, y1);
  glTexCoord2f(s0, t1);
  glVertex2f(x0, y1);
  glEnd();
}

/* Four formats and types side by side, magnified, nearest and linear. */
static void formats(GLuint *names) {
  static unsigned char rgba[8 * 8 * 4], rgb[8 * 12]; /* rgb: 7 x 7 in rows of 12 bytes */
  static unsigned short lum[6 * 6];
  static float alpha[5 * 3];
  static unsigned short p565[4 * 4];
  int i;
  checker(rgba, 8, 0);
  for (i = 0; i < 8 * 12; ++i) rgb[i] = (unsigned char)(i * 37 + 11);
  for (i = 0; i < 36; ++i) lum[i] = (unsigned short)(i * 1800 + 300);
  for (i = 0; i < 15; ++i) alpha[i] = (float)i / 14.f;
  for (i = 0; i < 16; ++i) p565[i] = (unsigned short)(i * 4099 + 17);
  glClearColor(0.1f, 0.1f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

  glBindTexture(GL_TEXTURE_2D, names[0]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glColor3f(1.f, 0.8f, 0.6f);
  quad(1, 1, 31, 23, 0, 0, 1, 1);

  glBindTexture(GL_TEXTURE_2D, names[1]);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4); /* 7 * 3 = 21 bytes, rows padded to 24 */
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 4);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 3, 3, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  quad(33, 1, 63, 23, 0, 0, 1, 1);

  glBindTexture(GL_TEXTURE_2D, names[2]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 6, 6, 0, GL_LUMINANCE, GL_UNSIGNED_SHORT, lum);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glColor3f(0.4f, 1.f, 0.7f);
  quad(1, 25, 21, 47, 0, 0, 1, 1);

  glBindTexture(GL_TEXTURE_2D, names[3]);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, 5, 3, 0, GL_ALPHA, GL_FLOAT, alpha);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColor3f(1.f, 1.f, 0.2f);
  quad(22, 25, 42, 47, 0, 0, 1, 1);
  glDisable(GL_BLEND);

  glBindTexture(GL_TEXTURE_2D, names[4]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, p565);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glColor3f(1.f, 1.f, 1.f);
  quad(43, 25, 63, 47, 0, 0, 1, 1);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glDisable(GL_TEXTURE_2D);
}

/* A 16 x 16 mipmap chain, each level the 2 x 2 box average of the one before (as
 * gluBuild2DMipmaps makes them), drawn minified on a receding plane so that every level
 * shows, trilinear. (Levels of unrelated colours would turn the small differences of the two
 * sides' per-quad level of detail, which llvmpipe computes with its own arithmetic, into
 * large colour differences; filtered levels keep GL's meaning and the check.) */
static void mipmaps(GLuint name) {
  static unsigned char t[16 * 16 * 4], next[8 * 8 * 4];
  int level, size, i, x, y, k;
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glBindTexture(GL_TEXTURE_2D, name);
  checker(t, 16, 3);
  for (i = 0; i < 16 * 16; ++i) t[i * 4 + 3] = 255;
  for (level = 0, size = 16; size >= 1; ++level, size /= 2) {
    glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA8, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
    for (y = 0; y < size / 2; ++y)
      for (x = 0; x < size / 2; ++x)
        for (k = 0; k < 4; ++k) {
          const unsigned char *p = t + ((2 * y) * size + 2 * x) * 4 + k;
          next[(y * (size / 2) + x) * 4 + k] =
              (unsigned char)((p[0] + p[4] + p[size * 4] + p[size * 4 + 4] + 2) / 4);
        }
    memcpy(t, next, sizeof next);
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  glFrustum(-0.5, 0.5, -0.375, 0.375, 1, 40);
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glLoadIdentity();
  glTranslatef(0.f, -1.f, -2.f);
  glRotatef(-80.f, 1.f, 0.f, 0.f);
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex3f(-2, 0, 0);
  glTexCoord2f(6, 0);
  glVertex3f(2, 0, 0);
  glTexCoord2f(6, 16);
  glVertex3f(2, 12, 0);
  glTexCoord2f(0, 16);
  glVertex3f(-2, 12, 0);
  glEnd();
  glPopMatrix();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  glDisable(GL_TEXTURE_2D);
}

/* Wrap modes with a border colour, the BLEND and ADD environments, and texture updates
 * from memory and from the framebuffer. */
static void wraps_envs_updates(GLuint *names) {
  static const float border[4] = {0.9f, 0.2f, 0.1f, 1.f};
  static const float env[4] = {0.1f, 0.8f, 0.3f, 1.f};
  static unsigned char t[4 * 4 * 4], patch[2 * 2 * 4];
  int i;
  checker(t, 4, 1);
  for (i = 0; i < 16; ++i) patch[i] = (unsigned char)(i * 16);
  glClearColor(0.2f, 0.2f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_TEXTURE_2D);
  glColor3f(1.f, 1.f, 1.f);

  glBindTexture(GL_TEXTURE_2D, names[0]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  quad(1, 1, 21, 23, -0.5f, -0.5f, 1.5f, 1.5f);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, patch);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  quad(22, 1, 42, 23, -0.5f, -0.5f, 1.5f, 1.5f);

  /* BLEND over luminance-alpha, ADD over intensity, DECAL over RGBA. */
  glBindTexture(GL_TEXTURE_2D, names[1]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env);
  glColor3f(0.9f, 0.3f, 0.6f);
  quad(43, 1, 63, 23, 0, 0, 1, 1);
  glBindTexture(GL_TEXTURE_2D, names[2]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_INTENSITY, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  glColor3f(0.1f, 0.3f, 0.2f);
  quad(1, 25, 21, 47, 0, 0, 1, 1);
  glBindTexture(GL_TEXTURE_2D, names[0]);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  quad(22, 25, 42, 47, 0, 0, 1, 1);

  /* The lower-left 8 x 8 of what is drawn so far, copied into a texture, part of it
   * replaced from the framebuffer again, drawn at the top right. */
  glDisable(GL_TEXTURE_2D);
  glFinish();
  glBindTexture(GL_TEXTURE_2D, names[3]);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 8, 8, 0);
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 44, 4, 4, 4);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  quad(43, 25, 63, 47, 0, 0, 1, 1);
  glDisable(GL_TEXTURE_2D);
}

/* A 1D ramp texture by coordinate generation: object-linear stripes on one quad, eye-linear
 * through a scaled texture matrix on another; sphere mapping on a lit sphere. */
static void generation(GLuint name2d, GLuint name1d) {
  static unsigned char ramp[16 * 4], env[8 * 8 * 4];
  static const float splane[4] = {0.05f, 0.02f, 0.f, 0.1f};
  static const float eplane[4] = {0.f, 0.04f, 0.f, 0.f};
  int i, j, k;
  for (i = 0; i < 16; ++i) {
    ramp[i * 4 + 0] = (unsigned char)(i * 16);
    ramp[i * 4 + 1] = (unsigned char)(255 - i * 16);
    ramp[i * 4 + 2] = (unsigned char)((i & 3) * 80);
    ramp[i * 4 + 3] = 255;
  }
  checker(env, 8, 2);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glBindTexture(GL_TEXTURE_1D, name1d);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, ramp);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_1D);
  glEnable(GL_TEXTURE_GEN_S);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGenfv(GL_S, GL_OBJECT_PLANE, splane);
  glColor3f(1, 1, 1);
  glBegin(GL_TRIANGLES);
  glVertex2f(1, 1);
  glVertex2f(31, 3);
  glVertex2f(12, 23);
  glEnd();
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  glPushMatrix();
  glTranslatef(3.f, 0.f, 0.f);
  glTexGenfv(GL_S, GL_EYE_PLANE, eplane); /* stored with this modelview's inverse */
  glPopMatrix();
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glScalef(1.5f, 1.f, 1.f);
  glMatrixMode(GL_MODELVIEW);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  quad(33, 1, 63, 23, 0, 0, 0, 0);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glDisable(GL_TEXTURE_GEN_S);
  glDisable(GL_TEXTURE_1D);

  /* Sphere map on a lit sphere in the upper half. */
  glBindTexture(GL_TEXTURE_2D, name2d);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, env);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glPushMatrix();
  glTranslatef(32.f, 36.f, 0.f);
  glScalef(11.f, 11.f, 0.5f);
  for (j = 0; j < 8; ++j) {
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 12; ++i)
      for (k = 1; k >= 0; --k) {
        const float th = 3.14159265f * (float)(j + k) / 8.f, ph = 6.2831853f * (float)i / 12.f;
        const float x = sinf(th) * cosf(ph), y = cosf(th), z = sinf(th) * sinf(ph);
        glNormal3f(x, y, z);
        glVertex3f(x, y, z);
      }
    glEnd();
  }
  glPopMatrix();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_GEN_S);
  glDisable(GL_TEXTURE_GEN_T);
  glDisable(GL_TEXTURE_2D);
}

static void queries(void) {
  GLuint names[3], unused = 0;
  GLint v[8], i;
  GLfloat f[5];
  unsigned char t[4 * 4 * 4];
  memset(t, 0x80, sizeof t);
  glGenTextures(3, names);
  v[0] = glIsTexture(names[0]); /* reserved, not a texture until bound */
  glBindTexture(GL_TEXTURE_2D, names[0]);
  v[1] = glIsTexture(names[0]);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &v[2]);
  v[2] = v[2] == (GLint)names[0];
  glBindTexture(GL_TEXTURE_1D, names[1]);
  glGetIntegerv(GL_TEXTURE_BINDING_1D, &v[3]);
  v[3] = v[3] == (GLint)names[1];
  rec_ints("names", 4, v);
  rec_error("names_error");
  glBindTexture(GL_TEXTURE_1D, names[0]); /* a 2D texture */
  rec_error("bind_other_target");
  glBindTexture(GL_TEXTURE_ENV, names[2]);
  rec_error("bind_bad_target");

  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
  glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v[0]);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_HEIGHT, &v[1]);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v[2]);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_BORDER, &v[3]);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE, &v[4]);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_ALPHA_SIZE, &v[5]);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 3, GL_TEXTURE_WIDTH, &v[6]);
  rec_ints("level_parameters", 7, v);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (float)GL_LINEAR_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 5);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 0.25f);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &v[0]);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, &v[1]);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &v[2]);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, &v[3]);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, &v[4]);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, &v[5]);
  rec_ints("parameters", 6, v);
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, f);
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, f + 1);
  rec_floats("priority_border", 5, f);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &v[0]);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glGetTexGeniv(GL_T, GL_TEXTURE_GEN_MODE, &v[1]);
  glGetTexGeniv(GL_R, GL_TEXTURE_GEN_MODE, &v[2]);
  rec_ints("env_gen", 3, v);
  glGetTexGenfv(GL_S, GL_OBJECT_PLANE, f);
  rec_floats("object_plane", 4, f);
  rec_error("queries_error");

  /* GL's errors; each leaves the state as it was. */
  glTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
  v[0] = (GLint)glGetError();
  glTexImage2D(GL_TEXTURE_2D, 0, 7, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
  v[1] = (GLint)glGetError();
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
  v[2] = (GLint)glGetError();
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, t);
  v[3] = (GLint)glGetError();
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, 0x1234, GL_UNSIGNED_BYTE, t);
  v[4] = (GLint)glGetError();
  glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 3, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, t);
  v[5] = (GLint)glGetError();
  glTexSubImage2D(GL_TEXTURE_2D, 4, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, t);
  v[6] = (GLint)glGetError();
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  v[7] = (GLint)glGetError();
  rec_ints("errors", 8, v);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_LINEAR);
  v[0] = (GLint)glGetError();
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  v[1] = (GLint)glGetError();
  glGenTextures(-1, names);
  v[2] = (GLint)glGetError();
  glBegin(GL_TRIANGLES);
  glBindTexture(GL_TEXTURE_2D, 0);
  glEnd();
  v[3] = (GLint)glGetError();
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v[4]);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, &v[5]);
  rec_ints("errors_more", 6, v);

  glDeleteTextures(3, names);
  glDeleteTextures(1, &unused);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &v[0]);
  v[1] = glIsTexture(names[0]);
  rec_ints("deleted", 2, v);
  for (i = 0; i < 8; ++i) v[i] = 0;
  rec_error("final_error");
}

int main(int argc, char **argv) {
  OSMesaContext ctx;
  GLuint names[8];
  rec_open(argc, argv);
  ctx = rec_context(W, H);
  ortho();
  glGenTextures(8, names);
  formats(names);
  rec_frame("formats", W, H, 0.01, 2);
  mipmaps(names[5]);
  /* 3 levels here: llvmpipe filters 8-bit textures in 8-bit fixed point, and a trilinear
   * texel is three such interpolations (s, t, then the two levels), each weight rounded to
   * 1/256; viscomp filters in float. The differences have no sign (mean below 0.3 level). */
  rec_frame("mipmaps", W, H, 0.01, 3);
  wraps_envs_updates(names);
  rec_frame("wraps_envs_updates", W, H, 0.01, 2);
  generation(names[6], names[7]);
  rec_frame("generation", W, H, 0.01, 2);
  rec_error("draw_error");
  queries();
  OSMesaDestroyContext(ctx);
  free(rec_buffer_mem);
  rec_close();
  return 0;
}
