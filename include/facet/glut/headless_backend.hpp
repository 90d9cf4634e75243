// GLUT without a display: the same program runs with no window, its frames written to files,
// its time virtual (docs/glut.md).
//
//   FACET_GLUT_OUTPUT=FILE.png  each presented frame written there, as PNG or as a Netpbm file
//                               by the name's extension (a %d in the name numbers them from 1,
//                               else the last one wins)
//   FACET_GLUT_FRAMES=N         the program ends (exit 0) once N frames are presented
//   FACET_GLUT_FPS=R            the virtual frame rate (default 60)
//   FACET_GLUT_EVENTS="..."     input played after the first frame (event_script.hpp)
//
// Time advances by 1000/R milliseconds per presented frame, and jumps to a timer's due time
// when nothing else is left to do, so an animation gives the same frames on every run. A
// program with nothing left to do (no redisplay, idle function, timer or input to come) ends.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "facet/glut/backend.hpp"
#include "facet/glut/event_script.hpp"

namespace facet::glut {

struct HeadlessOptions {
  std::string output;  // empty: no files
  int frames = 0;      // 0: no limit
  double fps = 60;
  std::vector<ScriptStep> events;
};

// The options from the environment; std::nullopt, with `error` saying which variable is wrong
// and why, for a value that is not a number in range.
std::optional<HeadlessOptions> headless_options_from_environment(std::string& error);

// FACET_GLUT_OUTPUT's name for frame n (from 1): the pattern with its %d replaced by n.
std::string frame_file_name(const std::string& pattern, int n);

class HeadlessBackend final : public Backend {
 public:
  explicit HeadlessBackend(HeadlessOptions options) : options_(std::move(options)) {}

  void open_window(int id, const std::string& title, int x, int y, int width, int height) override;
  void close_window(int id) override;
  void set_title(int id, const std::string& title) override;
  void resize_window(int id, int width, int height) override;
  // A kMotion event with the buttons the script holds.
  void warp_pointer(int id, int x, int y) override;
  // Writes the frame where FACET_GLUT_OUTPUT asks; a file that cannot be written is one error
  // line and exit 1.
  void show(int id, const FacetWindowImage& image) override;
  bool poll(std::vector<Event>& out, double wait_ms) override;
  double now_ms() override { return now_ms_; }
  bool finished() const override { return options_.frames > 0 && frames_ >= options_.frames; }

  // A screen of 1920 × 1080.
  int screen_width() const override { return 1920; }
  int screen_height() const override { return 1080; }

  int frames_shown() const noexcept { return frames_; }

 private:
  // The script's steps due now into `out`, up to a wait not yet over (whose end it then sets).
  void play(std::vector<Event>& out);

  HeadlessOptions options_;
  double now_ms_ = 0;
  int frames_ = 0;
  std::vector<Event> pending_;  // reshapes the windows asked for, warps
  int buttons_held_ = 0;        // by the script's events played so far
  std::size_t next_step_ = 0;
  double wait_until_ms_ = -1;  // the end of the wait at next_step_ (−1: not begun)
  int wait_until_frame_ = 0;   // the frame that ends it
};

}  // namespace facet::glut
