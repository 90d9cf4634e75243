// GLUT without a display: the same program runs with no window, its frames written to files,
// its time virtual, its input a script (run_options.hpp, docs/glut.md).
//
// Time advances by 1000/FACET_GLUT_FPS milliseconds per presented frame, and jumps to a timer's
// due time when nothing else is left to do, so an animation gives the same frames on every run.
// A program with nothing left to do (no redisplay, idle function, timer or input to come) ends.
#pragma once

#include <string>

#include "facet/glut/backend.hpp"
#include "facet/glut/run_options.hpp"
#include "facet/glut/script_player.hpp"

namespace facet::glut {

class HeadlessBackend final : public Backend {
 public:
  explicit HeadlessBackend(RunOptions options)
      : options_(std::move(options)), script_(options_.events, 1000.0 / options_.fps) {}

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
  bool shows_menus() const override { return false; }
  void refresh(int, const FacetWindowImage&) override {}

  // A screen of 1920 × 1080.
  int screen_width() const override { return 1920; }
  int screen_height() const override { return 1080; }
  void* display() const override;

  int frames_shown() const noexcept { return frames_; }

 private:
  RunOptions options_;
  ScriptPlayer script_;
  double now_ms_ = 0;
  int frames_ = 0;
  std::vector<Event> pending_;  // reshapes the windows asked for, warps
};

}  // namespace facet::glut
