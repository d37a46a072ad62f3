/*
 * planet.c: a Red-Book-style GLUT program (after the OpenGL Programming Guide's planet.c and
 * its lit-sphere examples), written here as such programs are written: gluPerspective in the
 * reshape callback, gluLookAt in display, GLU quadrics for a sun with a ring and a planet with
 * a moon on a stalk, keys to turn the day and the year. C89 with GLU's untyped callbacks as the
 * era wrote them (built as gnu17). It compiles unchanged against viscomp
 * (`cc planet.c $(pkg-config --cflags --libs viscomp-gl) -lm`) and against freeglut + Mesa.
 *
 *   d / D   turn the planet about its axis      y / Y   move it along its orbit
 *   s       toggle GLU_LINE / GLU_FILL           q, Esc  quit
 */
#include <GL/glut.h>
#include <stdlib.h>

static int year = 0, day = 0, wire = 0;
static GLUquadricObj *quad;

static void quadric_error(GLenum code) { (void)code; exit(3); }

static void init(void) {
  GLfloat light[] = {1.0f, 1.0f, 1.0f, 0.0f};
  GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
  glClearColor(0.0f, 0.0f, 0.1f, 0.0f);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
  quad = gluNewQuadric();
  gluQuadricCallback(quad, GLU_ERROR, quadric_error);
  gluQuadricNormals(quad, GLU_SMOOTH);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gluQuadricDrawStyle(quad, wire ? GLU_LINE : GLU_FILL);
  glPushMatrix();
  glColor3f(1.0f, 0.8f, 0.2f);
  gluSphere(quad, 1.0, 20, 16); /* the sun */
  glPushMatrix();
  glRotatef(70.0f, 1.0f, 0.0f, 0.0f);
  glColor3f(0.8f, 0.5f, 0.3f);
  gluDisk(quad, 1.3, 1.6, 24, 2); /* its ring */
  glPopMatrix();
  glRotatef((GLfloat)year, 0.0f, 1.0f, 0.0f);
  glTranslatef(2.4f, 0.0f, 0.0f);
  glRotatef((GLfloat)day, 0.0f, 1.0f, 0.0f);
  glColor3f(0.3f, 0.5f, 1.0f);
  gluSphere(quad, 0.3, 12, 10); /* the planet */
  glColor3f(0.7f, 0.7f, 0.7f);
  glPushMatrix();
  glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
  gluCylinder(quad, 0.04, 0.02, 0.6, 8, 1); /* a stalk to the moon */
  glPopMatrix();
  glTranslatef(0.0f, 0.6f, 0.0f);
  gluSphere(quad, 0.1, 10, 8);
  glPopMatrix();
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, (GLsizei)w, (GLsizei)h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(60.0, (GLfloat)w / (GLfloat)h, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.0, 2.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  switch (key) {
    case 'd': day = (day + 10) % 360; break;
    case 'D': day = (day - 10) % 360; break;
    case 'y': year = (year + 5) % 360; break;
    case 'Y': year = (year - 5) % 360; break;
    case 's': wire = !wire; break;
    case 'q':
    case 27: gluDeleteQuadric(quad); exit(0);
    default: return;
  }
  glutPostRedisplay();
}

int main(int argc, char **argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(200, 150);
  glutInitWindowPosition(100, 100);
  glutCreateWindow("planet");
  init();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutMainLoop();
  return 0;
}
