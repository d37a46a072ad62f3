/*
 * quadric_calls OUT: the GL calls GLU's quadrics make, written one a line to OUT. Built twice
 * (tests/CMakeLists.txt): with viscomp's src/capi/glu_quadric.cpp and with Mesa's libGLU; this
 * program defines the GL entry points the quadrics call, so each GLU's calls land here and are
 * recorded, and calls.sh requires the two streams to be identical: the same primitives, and
 * the same normals, texture coordinates and vertices in the same order, to the float.
 * Every shape, draw style, normal mode, orientation and texture setting; flat normals not in
 * point and silhouette style, where Mesa's libGLU reads tables it never filled.
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <stdio.h>
#include <stdlib.h>

static FILE* out;

void GLAPIENTRY glBegin(GLenum mode) {
  fprintf(out, "begin %u\n", mode);
}
void GLAPIENTRY glEnd(void) {
  fprintf(out, "end\n");
}
void GLAPIENTRY glNormal3f(GLfloat x, GLfloat y, GLfloat z) {
  fprintf(out, "normal %.9g %.9g %.9g\n", x, y, z);
}
void GLAPIENTRY glTexCoord2f(GLfloat s, GLfloat t) {
  fprintf(out, "texcoord %.9g %.9g\n", s, t);
}
void GLAPIENTRY glVertex3f(GLfloat x, GLfloat y, GLfloat z) {
  fprintf(out, "vertex %.9g %.9g %.9g\n", x, y, z);
}

static void on_error(GLenum e) {
  fprintf(out, "glu error %u\n", e);
}

int main(int argc, char** argv) {
  static const GLenum styles[4] = {GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT};
  static const GLenum normals[3] = {GLU_SMOOTH, GLU_FLAT, GLU_NONE};
  GLUquadric* q;
  int st, n, o, t, shape;
  if (argc < 2 || !(out = fopen(argv[1], "w"))) return 2;
  q = gluNewQuadric();
  gluQuadricCallback(q, GLU_ERROR, (_GLUfuncptr)on_error);
  for (st = 0; st < 4; ++st)
    for (n = 0; n < 3; ++n)
      for (o = 0; o < 2; ++o)
        for (t = 0; t < 2; ++t) {
          if (normals[n] == GLU_FLAT && (styles[st] == GLU_POINT || styles[st] == GLU_SILHOUETTE))
            continue;
          gluQuadricDrawStyle(q, styles[st]);
          gluQuadricNormals(q, normals[n]);
          gluQuadricOrientation(q, o ? GLU_INSIDE : GLU_OUTSIDE);
          gluQuadricTexture(q, (GLboolean)t);
          for (shape = 0; shape < 7; ++shape) {
            fprintf(out, "# style %u normals %u inside %d texture %d shape %d\n", styles[st],
                    normals[n], o, t, shape);
            switch (shape) {
              case 0:
                gluSphere(q, 1.5, 5, 4);
                break;
              case 1:
                gluCylinder(q, 1.0, 0.25, 2.0, 5, 3);
                break;
              case 2:
                gluCylinder(q, 0.0, 1.0, 1.0, 3, 1);
                break;
              case 3:
                gluDisk(q, 0.5, 1.25, 5, 2);
                break;
              case 4:
                gluDisk(q, 0.0, 1.0, 4, 3);
                break;
              case 5:
                gluPartialDisk(q, 0.25, 1.0, 4, 2, 30.0, 135.0);
                break;
              default:
                gluPartialDisk(q, 0.0, 2.0, 3, 2, 200.0, -500.0);
                break;
            }
          }
        }
  /* More slices than GLU's tables hold (clamped to 239), and GLU's errors. */
  gluQuadricDrawStyle(q, GLU_SILHOUETTE);
  gluQuadricNormals(q, GLU_NONE);
  gluQuadricTexture(q, GL_FALSE);
  gluDisk(q, 0.0, 1.0, 300, 1);
  gluQuadricDrawStyle(q, 5);
  gluSphere(q, -1.0, 8, 8);
  gluCylinder(q, 0.0, 0.0, 0.0, 8, 1);
  gluPartialDisk(q, 1.0, 0.5, 8, 1, 0.0, 90.0);
  gluDisk(q, 0.0, 1.0, 1, 1);
  gluDeleteQuadric(q);
  return fclose(out) == 0 ? 0 : 1;
}
