// GLUT's pop-up menus as the user works them: a press of a button a menu is attached to opens
// the menu at the pointer, drawn by Facet over the window's picture in the menu's font
// (glutSetMenuFont; freeglut's Helvetica 18 by default); moving the pointer highlights the item
// under it and opens a sub-menu beside its item; releasing the button over an entry chooses it
// (the menu's callback gets its value, the status callbacks tell the menu in use and not),
// anywhere else closes the menus. The window's own mouse callbacks see none of it.
//
// The look is freeglut's: a light grey panel with a bevelled border, the highlighted item dark
// blue with white text, a sub-menu's item marked with an arrow.
#pragma once

#include <cstdint>
#include <vector>

namespace facet::glut {

class Runtime;
struct Menu;

class PopupMenus {
 public:
  bool open() const noexcept { return !open_.empty(); }
  // The window the menus are open over (0: none).
  int window() const noexcept { return window_; }

  // A press of `button` at (x, y) of window `window`, whose menu for it is `menu`.
  void press(Runtime& r, int window, int button, int menu, int x, int y);
  // The pointer at (x, y) of the menus' window: the highlight follows it.
  void motion(Runtime& r, int x, int y);
  // The button released at (x, y): the entry under it chosen, or the menus closed.
  void release(Runtime& r, int button, int x, int y);
  // Closes the menus without a choice (the window or a menu destroyed under them).
  void close(Runtime& r);
  // Closes them for a choice made otherwise (FACET_GLUT_EVENTS' menu V), without the status
  // callbacks' "not in use", which the choice gives.
  void dismiss(Runtime& r);

  // The open menus drawn over `picture` (RGBA8, width × height, row 0 at the bottom).
  void draw(const Runtime& r, std::vector<std::uint8_t>& picture, int width, int height) const;

 private:
  struct Panel {
    int menu = 0;
    int x = 0, y = 0, width = 0, height = 0;  // in the window, y down
    int highlighted = -1;                     // the item under the pointer (−1: none)
    int line = 1, items = 0;                  // each item's height, and how many
  };

  Panel layout(const Runtime& r, int menu, int x, int y, int window_width, int window_height) const;
  // The panel and item at (x, y), or false.
  bool hit(int x, int y, std::size_t& panel, int& item) const;
  void finish(Runtime& r, int x, int y);

  std::vector<Panel> open_;  // the menu, then each sub-menu opened from it
  int window_ = 0;
  int button_ = -1;
};

}  // namespace facet::glut
