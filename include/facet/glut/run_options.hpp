// What the FACET_GLUT_* variables ask of a GLUT program's run, on either back end (docs/glut.md):
//
//   FACET_GLUT_HEADLESS=1       no window even where there is a display
//   FACET_GLUT_OUTPUT=FILE.png  each presented frame written there, as PNG or as a Netpbm file
//                               by the name's extension (a %d in the name numbers them from 1,
//                               else the last one wins); in a window, the frame as the display
//                               shows it, read back from it
//   FACET_GLUT_FRAMES=N         the program ends (exit 0) once N frames are presented
//   FACET_GLUT_FPS=R            the headless frame rate (default 60), and the length of a
//                               script's wait where no frame ends it
//   FACET_GLUT_EVENTS="..."     input played after the first frame (event_script.hpp)
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "facet/gl/window_system.hpp"
#include "facet/glut/event_script.hpp"

namespace facet::glut {

struct RunOptions {
  bool headless = false;
  std::string output;  // empty: no files
  int frames = 0;      // 0: no limit
  double fps = 60;
  std::vector<ScriptStep> events;
};

// The options from the environment; std::nullopt, with `error` saying which variable is wrong
// and why, for a value that is not one it takes.
std::optional<RunOptions> run_options_from_environment(std::string& error);

// FACET_GLUT_OUTPUT's name for frame n (from 1): the pattern with its %d replaced by n.
std::string frame_file_name(const std::string& pattern, int n);

// Frame n of the run written where `pattern` says, RGB (a window's colour buffer's alpha is not
// its transparency); a file that cannot be written is one error line and exit 1.
void write_frame_file(const std::string& pattern, int n, const FacetWindowImage& image);

}  // namespace facet::glut
