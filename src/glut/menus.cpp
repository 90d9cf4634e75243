// GLUT's pop-up menus: making and destroying them, the current menu, its entries and sub-menus,
// attaching them to the current window's buttons, and the status callbacks. As in freeglut, a
// call that needs a current menu (or window) and has none does nothing.
#include <GL/freeglut.h>

#include "entry.hpp"

namespace glut = facet::glut;
namespace entry = facet::glut::entry;

namespace {

// The current menu's item `item` (from 1), or null.
glut::MenuItem* item_of(glut::Menu* m, int item) {
  if (m == nullptr || item < 1 || item > static_cast<int>(m->items.size())) return nullptr;
  return &m->items[static_cast<std::size_t>(item - 1)];
}

// Whether there is a current window and `button` is one of its three.
bool button_of(glut::Runtime& r, int button) {
  return r.current() != nullptr && button >= 0 && button < 3;
}

}  // namespace

extern "C" {

int glutCreateMenu(void (*callback)(int)) {
  return entry::initialized("glutCreateMenu").create_menu(callback);
}
int glutCreateMenuUcall(void (*callback)(int, void*), void* data) {
  return entry::initialized("glutCreateMenuUcall").create_menu({callback, data});
}

void glutDestroyMenu(int menu) {
  glut::Runtime& r = entry::initialized("glutDestroyMenu");
  if (r.menu(menu) != nullptr) r.destroy_menu(menu);
}

int glutGetMenu() {
  glut::Runtime& r = entry::initialized("glutGetMenu");
  return r.current_menu() != nullptr ? r.current_menu()->id : 0;
}

void glutSetMenu(int menu) {
  glut::Runtime& r = entry::initialized("glutSetMenu");
  if (r.menu(menu) != nullptr) r.set_current_menu(menu);
}

void glutAddMenuEntry(const char* label, int value) {
  glut::Runtime& r = entry::initialized("glutAddMenuEntry");
  if (r.current_menu() != nullptr)
    r.current_menu()->items.push_back({label != nullptr ? label : "", value, 0});
}

void glutAddSubMenu(const char* label, int submenu) {
  glut::Runtime& r = entry::initialized("glutAddSubMenu");
  if (r.current_menu() != nullptr && r.menu(submenu) != nullptr)
    r.current_menu()->items.push_back({label != nullptr ? label : "", 0, submenu});
}

void glutChangeToMenuEntry(int item, const char* label, int value) {
  glut::Runtime& r = entry::initialized("glutChangeToMenuEntry");
  if (glut::MenuItem* i = item_of(r.current_menu(), item); i != nullptr)
    *i = {label != nullptr ? label : "", value, 0};
}

void glutChangeToSubMenu(int item, const char* label, int submenu) {
  glut::Runtime& r = entry::initialized("glutChangeToSubMenu");
  glut::MenuItem* i = item_of(r.current_menu(), item);
  if (i != nullptr && r.menu(submenu) != nullptr) *i = {label != nullptr ? label : "", 0, submenu};
}

void glutRemoveMenuItem(int item) {
  glut::Runtime& r = entry::initialized("glutRemoveMenuItem");
  if (item_of(r.current_menu(), item) != nullptr)
    r.current_menu()->items.erase(r.current_menu()->items.begin() + (item - 1));
}

void glutAttachMenu(int button) {
  glut::Runtime& r = entry::initialized("glutAttachMenu");
  if (button_of(r, button) && r.current_menu() != nullptr)
    r.current()->menus[static_cast<std::size_t>(button)] = r.current_menu()->id;
}

void glutDetachMenu(int button) {
  glut::Runtime& r = entry::initialized("glutDetachMenu");
  if (button_of(r, button)) r.current()->menus[static_cast<std::size_t>(button)] = 0;
}

void glutMenuStatusFunc(void (*callback)(int, int, int)) {
  entry::initialized("glutMenuStatusFunc").menu_status = callback;
}
void glutMenuStatusFuncUcall(void (*callback)(int, int, int, void*), void* data) {
  entry::initialized("glutMenuStatusFuncUcall").menu_status = {callback, data};
}

void glutMenuStateFunc(void (*callback)(int)) {
  entry::initialized("glutMenuStateFunc").menu_state = callback;
}

// The current menu's: called as it is destroyed, with it current.
void glutMenuDestroyFunc(void (*callback)()) {
  glut::Runtime& r = entry::initialized("glutMenuDestroyFunc");
  if (r.current_menu() != nullptr) r.current_menu()->destroyed = callback;
}
void glutMenuDestroyFuncUcall(void (*callback)(void*), void* data) {
  glut::Runtime& r = entry::initialized("glutMenuDestroyFuncUcall");
  if (r.current_menu() != nullptr) r.current_menu()->destroyed = {callback, data};
}

void glutSetMenuData(void* data) {
  glut::Runtime& r = entry::initialized("glutSetMenuData");
  if (r.current_menu() != nullptr) r.current_menu()->data = data;
}
void* glutGetMenuData() {
  glut::Runtime& r = entry::initialized("glutGetMenuData");
  return r.current_menu() != nullptr ? r.current_menu()->data : nullptr;
}

// The font menu `menu`'s items are drawn in: kept for the menus a display shows.
void glutSetMenuFont(int menu, void* font) {
  glut::Runtime& r = entry::initialized("glutSetMenuFont");
  if (glut::Menu* m = r.menu(menu)) m->font = font;
}

}  // extern "C"
