/* A classic GLUT program, written as the course's labs are: a lit teapot that spins in the idle
 * callback, keys and arrow keys to turn it, a right-click menu with a submenu to change the
 * shape, the material and the spin, and a text label in a bitmap font. Nothing in it knows
 * about viscomp: tests/glut/teapot.sh builds it against viscomp (and freeglut) and drives it
 * with a script of events. */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static float angle_x = 20.0f, angle_y = 30.0f;
static int spinning = 1, wire = 0, shape = 0, material = 0;
static char label[64] = "teapot";

enum {
  MENU_SPIN = 1,
  MENU_WIRE,
  MENU_QUIT,
  MENU_TEAPOT = 10,
  MENU_TORUS,
  MENU_SPHERE,
  MENU_RED = 20,
  MENU_GOLD
};

static void set_material(void) {
  static const GLfloat red[] = {0.8f, 0.1f, 0.1f, 1.0f}, gold[] = {0.8f, 0.6f, 0.2f, 1.0f};
  static const GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, material ? gold : red);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
}

static void draw_text(int x, int y, const char* s) {
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  glOrtho(0, glutGet(GLUT_WINDOW_WIDTH), 0, glutGet(GLUT_WINDOW_HEIGHT), -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glLoadIdentity();
  glColor3f(1.0f, 1.0f, 0.6f);
  glRasterPos2i(x, y);
  while (*s) glutBitmapCharacter(GLUT_BITMAP_HELVETICA_18, *s++);
  glPopMatrix();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
}

static void display(void) {
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -5.0f);
  glRotatef(angle_x, 1.0f, 0.0f, 0.0f);
  glRotatef(angle_y, 0.0f, 1.0f, 0.0f);
  set_material();
  switch (shape) {
    case 0:
      if (wire)
        glutWireTeapot(1.0);
      else
        glutSolidTeapot(1.0);
      break;
    case 1:
      if (wire)
        glutWireTorus(0.35, 1.0, 16, 32);
      else
        glutSolidTorus(0.35, 1.0, 16, 32);
      break;
    default:
      if (wire)
        glutWireSphere(1.2, 24, 16);
      else
        glutSolidSphere(1.2, 24, 16);
      break;
  }
  draw_text(8, 8, label);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  /* gluPerspective(40, aspect, 1, 20): tan(20 degrees) = 0.36397 */
  glFrustum(-0.36397 * w / (h ? h : 1), 0.36397 * w / (h ? h : 1), -0.36397, 0.36397, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
}

static void idle(void) {
  if (!spinning) return;
  angle_y += 3.0f;
  if (angle_y >= 360.0f) angle_y -= 360.0f;
  glutPostRedisplay();
}

static void keyboard(unsigned char key, int x, int y) {
  (void)x;
  (void)y;
  switch (key) {
    case 27:
    case 'q':
      exit(0);
    case ' ':
      spinning = !spinning;
      break;
    case 'w':
      wire = !wire;
      break;
    default:
      sprintf(label, "key %c", key);
      break;
  }
  glutPostRedisplay();
}

static void special(int key, int x, int y) {
  (void)x;
  (void)y;
  switch (key) {
    case GLUT_KEY_LEFT:
      angle_y -= 10.0f;
      break;
    case GLUT_KEY_RIGHT:
      angle_y += 10.0f;
      break;
    case GLUT_KEY_UP:
      angle_x -= 10.0f;
      break;
    case GLUT_KEY_DOWN:
      angle_x += 10.0f;
      break;
    default:
      break;
  }
  glutPostRedisplay();
}

static void menu(int value) {
  switch (value) {
    case MENU_SPIN:
      spinning = !spinning;
      break;
    case MENU_WIRE:
      wire = !wire;
      break;
    case MENU_QUIT:
      exit(0);
    case MENU_TEAPOT:
    case MENU_TORUS:
    case MENU_SPHERE:
      shape = value - MENU_TEAPOT;
      break;
    case MENU_RED:
    case MENU_GOLD:
      material = value - MENU_RED;
      break;
    default:
      break;
  }
  sprintf(label, "menu %d", value);
  glutPostRedisplay();
}

int main(int argc, char** argv) {
  static const GLfloat light_pos[] = {2.0f, 3.0f, 4.0f, 0.0f};
  int shapes, colours;
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
  glutInitWindowSize(240, 180);
  glutCreateWindow("teapot");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutSpecialFunc(special);
  glutIdleFunc(idle);

  shapes = glutCreateMenu(menu);
  glutAddMenuEntry("Teapot", MENU_TEAPOT);
  glutAddMenuEntry("Torus", MENU_TORUS);
  glutAddMenuEntry("Sphere", MENU_SPHERE);
  colours = glutCreateMenu(menu);
  glutAddMenuEntry("Red", MENU_RED);
  glutAddMenuEntry("Gold", MENU_GOLD);
  glutCreateMenu(menu);
  glutAddMenuEntry("Spin on/off", MENU_SPIN);
  glutAddMenuEntry("Wireframe on/off", MENU_WIRE);
  glutAddSubMenu("Shape", shapes);
  glutAddSubMenu("Colour", colours);
  glutAddMenuEntry("Quit", MENU_QUIT);
  glutAttachMenu(GLUT_RIGHT_BUTTON);

  glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
  glShadeModel(GL_SMOOTH);
  glutMainLoop();
  return 0;
}
