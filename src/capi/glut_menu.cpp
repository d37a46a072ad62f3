// GL/glut.h's menus over vc::app::Glut (GLUT's current-menu rules are there).
#include <GL/freeglut.h>

#include "glut_font.hpp"
#include "glut_state.hpp"

using vc::capi::callback;
using vc::capi::glut;

extern "C" {

int glutCreateMenu(void (*f)(int)) {
  return glut().create_menu(callback(f));
}
void glutDestroyMenu(int menu) {
  glut().destroy_menu(menu);
}
int glutGetMenu(void) {
  glut().require_init("glutGetMenu");
  return glut().get_menu();
}
void glutSetMenu(int menu) {
  glut().set_menu(menu);
}
void glutAddMenuEntry(const char* label, int value) {
  glut().add_menu_entry(label ? label : "", value);
}
void glutAddSubMenu(const char* label, int submenu) {
  glut().add_sub_menu(label ? label : "", submenu);
}
void glutChangeToMenuEntry(int item, const char* label, int value) {
  glut().change_to_menu_entry(item, label ? label : "", value);
}
void glutChangeToSubMenu(int item, const char* label, int submenu) {
  glut().change_to_sub_menu(item, label ? label : "", submenu);
}
void glutRemoveMenuItem(int item) {
  glut().remove_menu_item(item);
}
void glutAttachMenu(int button) {
  glut().attach_menu(button);
}
void glutDetachMenu(int button) {
  glut().detach_menu(button);
}
void glutMenuDestroyFunc(void (*f)(void)) {
  glut().current_menu("glutMenuDestroyFunc").destroy = callback(f);
}
void* glutGetMenuData(void) {
  return glut().current_menu("glutGetMenuData").user_data;
}
void glutSetMenuData(void* data) {
  glut().current_menu("glutSetMenuData").user_data = data;
}
void glutSetMenuFont(int menu, void* font) {
  glut().require_init("glutSetMenuFont");
  vc::app::Menu* m = glut().menu(menu);
  const int id = vc::capi::bitmap_font_id(font);
  if (id < 0) {
    glut().warning(
        "glutChangeMenuFont: bitmap font not found. Make sure you're not passing a "
        "stroke font. Ignoring...");
    return;
  }
  if (m) m->font = id;
}

}  // extern "C"
