/* The scripted-input rules of viscomp's headless GLUT (docs/glut.md) applied to a program
 * built against freeglut, so that the same program and events file can be run on freeglut +
 * Mesa and the frames compared. The program is linked with -Wl,--wrap for the functions below:
 * the wrappers note the callbacks and menus, glutMainLoop is replaced by a loop that shows the
 * first frame, then delivers each event of $VC_GLUT_EVENTS by calling the callback (as freeglut
 * would on that input) followed by glutMainLoopEvent, and glutSwapBuffers reads the back buffer
 * first. The picture of each step that swapped is written to $VC_GLUT_CAPTURE (a printf pattern
 * with one integer, PPM). Supported events: key, special, mouse, motion, passive, menu, frames. */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

void __real_glutSwapBuffers(void);
void __real_glutIdleFunc(void (*f)(void));
void __real_glutKeyboardFunc(void (*f)(unsigned char, int, int));
void __real_glutSpecialFunc(void (*f)(int, int, int));
void __real_glutMouseFunc(void (*f)(int, int, int, int));
void __real_glutMotionFunc(void (*f)(int, int));
void __real_glutPassiveMotionFunc(void (*f)(int, int));
int __real_glutCreateMenu(void (*f)(int));
void __real_glutAddMenuEntry(const char* label, int value);
void __real_glutAddSubMenu(const char* label, int submenu);
void __real_glutAttachMenu(int button);

enum { kMaxMenus = 64, kMaxEntries = 64 };
static struct {
  void (*callback)(int);
  int count, value[kMaxEntries], submenu[kMaxEntries];
} menus[kMaxMenus];
static int attached[3];
static void (*idle)(void);
static void (*keyboard)(unsigned char, int, int);
static void (*special)(int, int, int);
static void (*mouse)(int, int, int, int);
static void (*motion)(int, int);
static void (*passive)(int, int);
static unsigned char* picture;
static int picture_w, picture_h, swapped, frame;

static void fail(int line, const char* why) {
  fprintf(stderr, "freeglut_driver: events line %d: %s\n", line, why);
  exit(3);
}

void __wrap_glutIdleFunc(void (*f)(void)) {
  idle = f;
  __real_glutIdleFunc(f);
}
void __wrap_glutKeyboardFunc(void (*f)(unsigned char, int, int)) {
  keyboard = f;
  __real_glutKeyboardFunc(f);
}
void __wrap_glutSpecialFunc(void (*f)(int, int, int)) {
  special = f;
  __real_glutSpecialFunc(f);
}
void __wrap_glutMouseFunc(void (*f)(int, int, int, int)) {
  mouse = f;
  __real_glutMouseFunc(f);
}
void __wrap_glutMotionFunc(void (*f)(int, int)) {
  motion = f;
  __real_glutMotionFunc(f);
}
void __wrap_glutPassiveMotionFunc(void (*f)(int, int)) {
  passive = f;
  __real_glutPassiveMotionFunc(f);
}
int __wrap_glutCreateMenu(void (*f)(int)) {
  int id = __real_glutCreateMenu(f);
  if (id > 0 && id < kMaxMenus) menus[id].callback = f;
  return id;
}
static void add_entry(int value, int submenu) {
  int m = glutGetMenu();
  if (m > 0 && m < kMaxMenus && menus[m].count < kMaxEntries) {
    menus[m].value[menus[m].count] = value;
    menus[m].submenu[menus[m].count++] = submenu;
  }
}
void __wrap_glutAddMenuEntry(const char* label, int value) {
  add_entry(value, 0);
  __real_glutAddMenuEntry(label, value);
}
void __wrap_glutAddSubMenu(const char* label, int submenu) {
  add_entry(0, submenu);
  __real_glutAddSubMenu(label, submenu);
}
void __wrap_glutAttachMenu(int button) {
  if (button >= 0 && button < 3) attached[button] = glutGetMenu();
  __real_glutAttachMenu(button);
}

void __wrap_glutSwapBuffers(void) {
  int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
  if (w != picture_w || h != picture_h) {
    free(picture);
    picture = malloc((size_t)w * h * 3);
    picture_w = w;
    picture_h = h;
  }
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, picture);
  swapped = 1;
  __real_glutSwapBuffers();
}

/* Writes the step's picture (top row first) if the step swapped. */
static void step_done(void) {
  const char* pattern = getenv("VC_GLUT_CAPTURE");
  char path[4096];
  FILE* f;
  int y;
  if (!swapped) return;
  swapped = 0;
  if (!pattern) return;
  snprintf(path, sizeof path, pattern, frame++);
  f = fopen(path, "wb");
  if (!f) {
    perror(path);
    exit(1);
  }
  fprintf(f, "P6\n%d %d\n255\n", picture_w, picture_h);
  for (y = picture_h - 1; y >= 0; --y)
    fwrite(picture + (size_t)y * picture_w * 3, 1, (size_t)picture_w * 3, f);
  fclose(f);
}

static int button_of(const char* s, int line) {
  if (!strcmp(s, "left")) return GLUT_LEFT_BUTTON;
  if (!strcmp(s, "middle")) return GLUT_MIDDLE_BUTTON;
  if (!strcmp(s, "right")) return GLUT_RIGHT_BUTTON;
  fail(line, "unknown button");
  return 0;
}

static int special_of(const char* s, int line) {
  static const struct {
    const char* name;
    int key;
  } keys[] = {
      {"LEFT", GLUT_KEY_LEFT}, {"RIGHT", GLUT_KEY_RIGHT},     {"UP", GLUT_KEY_UP},
      {"DOWN", GLUT_KEY_DOWN}, {"PAGE_UP", GLUT_KEY_PAGE_UP}, {"PAGE_DOWN", GLUT_KEY_PAGE_DOWN},
      {"HOME", GLUT_KEY_HOME}, {"END", GLUT_KEY_END},         {"INSERT", GLUT_KEY_INSERT}};
  size_t i;
  for (i = 0; i < sizeof keys / sizeof keys[0]; ++i)
    if (!strcmp(s, keys[i].name)) return keys[i].key;
  if (s[0] == 'F' && atoi(s + 1) >= 1 && atoi(s + 1) <= 12) return atoi(s + 1);
  fail(line, "unknown special key");
  return 0;
}

static int key_of(const char* s, int line) {
  if (!strcmp(s, "SPACE")) return ' ';
  if (!strcmp(s, "ESC")) return 27;
  if (!strcmp(s, "ENTER")) return 13;
  if (!strcmp(s, "TAB")) return 9;
  if (!strcmp(s, "BACKSPACE")) return 8;
  if (!strcmp(s, "DEL")) return 127;
  if (strlen(s) != 1) fail(line, "a key is one character");
  return (unsigned char)s[0];
}

static void choose(int button, char* rest, int line) {
  int m = attached[button], window = glutGetWindow();
  char* tok;
  for (tok = strtok(rest, " \t\n"); tok; tok = strtok(NULL, " \t\n")) {
    int i = atoi(tok) - 1;
    if (m <= 0 || i < 0 || i >= menus[m].count) fail(line, "no such menu entry");
    if (menus[m].submenu[i]) {
      m = menus[m].submenu[i];
      continue;
    }
    glutSetMenu(m);
    glutSetWindow(window);
    menus[m].callback(menus[m].value[i]);
    return;
  }
  fail(line, "the menu path ends at a submenu");
}

void __wrap_glutMainLoop(void) {
  const char* events = getenv("VC_GLUT_EVENTS");
  char text[1024], word[64], arg[64];
  int line = 0, tries, x, y;
  FILE* f = events ? fopen(events, "r") : NULL;
  if (!f) {
    fprintf(stderr, "freeglut_driver: VC_GLUT_EVENTS cannot be read\n");
    exit(1);
  }
  /* The first frame: the window is mapped, reshaped and drawn. */
  for (tries = 0; !swapped && tries < 5000; ++tries) {
    glutMainLoopEvent();
    if (!swapped) usleep(1000);
  }
  if (!swapped) {
    fprintf(stderr, "freeglut_driver: no first frame\n");
    exit(1);
  }
  step_done();
  while (fgets(text, sizeof text, f)) {
    int n;
    char* rest;
    ++line;
    if (sscanf(text, "%63s%n", word, &n) != 1 || word[0] == '#') continue;
    rest = text + n;
    if (!strcmp(word, "frames")) {
      int i, count = atoi(rest);
      for (i = 0; i < count; ++i) {
        if (idle) idle();
        glutMainLoopEvent();
        step_done();
      }
      continue;
    }
    if (!strcmp(word, "key") && sscanf(rest, "%63s", arg) == 1) {
      if (keyboard) keyboard((unsigned char)key_of(arg, line), 0, 0);
    } else if (!strcmp(word, "special") && sscanf(rest, "%63s", arg) == 1) {
      if (special) special(special_of(arg, line), 0, 0);
    } else if (!strcmp(word, "mouse") && sscanf(rest, "%63s %63s %d %d", arg, word, &x, &y) == 4) {
      if (mouse) mouse(button_of(arg, line), !strcmp(word, "down") ? GLUT_DOWN : GLUT_UP, x, y);
    } else if (!strcmp(word, "motion") && sscanf(rest, "%d %d", &x, &y) == 2) {
      if (motion) motion(x, y);
    } else if (!strcmp(word, "passive") && sscanf(rest, "%d %d", &x, &y) == 2) {
      if (passive) passive(x, y);
    } else if (!strcmp(word, "menu") && sscanf(rest, "%63s%n", arg, &n) == 1) {
      choose(button_of(arg, line), rest + n, line);
    } else {
      fail(line, "not an event this driver delivers");
    }
    glutMainLoopEvent();
    step_done();
  }
  fclose(f);
  exit(0);
}
