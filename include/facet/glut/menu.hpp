// A GLUT pop-up menu: its callback and its items, each an entry (a label and the value the
// callback is given) or a sub-menu (a label and the menu it opens). Menus are attached to a
// window's mouse buttons; a button with a menu opens it instead of reaching the mouse callback.
#pragma once

#include <string>
#include <vector>

#include "facet/glut/callback.hpp"

namespace facet::glut {

struct MenuItem {
  std::string label;
  int value = 0;    // an entry's value
  int submenu = 0;  // a sub-menu's id (0: an entry)
};

struct Menu {
  int id = 0;
  Callback<int> callback;  // the chosen entry's value
  std::vector<MenuItem> items;
  Callback<> destroyed;  // glutMenuDestroyFunc
  void* data = nullptr;  // glutSetMenuData
  void* font = nullptr;  // glutSetMenuFont: the bitmap font its items are drawn in
};

}  // namespace facet::glut
