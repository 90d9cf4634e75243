// FACET_GLUT_EVENTS: a script of input for the headless back end, played after the program's
// first frame (docs/glut.md has the grammar). Words separated by spaces, commas or semicolons:
//
//   key K, keydown K, keyup K        a character (a single one, or space, enter, escape, tab,
//                                    backspace, delete), with modifiers as shift+, ctrl+, alt+
//   special S, specialdown S, specialup S
//                                    f1 to f12, left, up, right, down, page-up, page-down,
//                                    home, end, insert (modifiers as above)
//   press B X Y, release B X Y, click B X Y
//                                    a mouse button (left, middle, right; modifiers as above)
//                                    at window coordinates, y from the top
//   move X Y                         the pointer (a drag while a button is held)
//   wheel up|down X Y
//   reshape W H                      the window resized
//   menu V                           the entry of value V chosen from the window's menus
//   close                            the window's close box
//   window N                         the window the words after it address (first: 1)
//   wait N                           N frames' time passes (1000/FACET_GLUT_FPS ms each)
//
// `key`, `special` and `click` are a press and its release. Keys and pointer positions are
// reported at the pointer's last position.
#pragma once

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "facet/glut/event.hpp"

namespace facet::glut {

// One step of a script: an event, or a wait of `frames` frames before the next.
struct ScriptStep {
  bool wait = false;
  int frames = 0;
  Event event;
};

// The steps of `text`, or the error: which word is wrong and why.
std::variant<std::vector<ScriptStep>, std::string> parse_event_script(std::string_view text);

}  // namespace facet::glut
