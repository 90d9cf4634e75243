// GLUT's windows on a display, through SDL2: each top-level GLUT window an SDL window, each
// frame its context presents copied to the window's surface (y flipped: GL's rows run from the
// bottom), SDL's input events turned into GLUT's (mouse y from the top, as GLUT has it; keys
// into characters or GLUT_KEY_* codes with the modifiers held), time the real clock's.
//
// The FACET_GLUT_* variables work here too (run_options.hpp): FACET_GLUT_OUTPUT writes each
// frame as the display shows it, read back from the X server; FACET_GLUT_FRAMES ends the
// program; FACET_GLUT_EVENTS is played as SDL events, given to SDL's queue and read back from it
// as the user's would be (a reshape as the window resized, a menu choice straight to GLUT).
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "facet/glut/backend.hpp"
#include "facet/glut/run_options.hpp"
#include "facet/glut/script_player.hpp"

struct SDL_Window;
union SDL_Event;

namespace facet::glut {

class SdlBackend final : public Backend {
 public:
  // The back end on SDL's video (the display $DISPLAY names); null where SDL cannot open one.
  static std::unique_ptr<SdlBackend> open(RunOptions options);
  // Why the last open failed (SDL's words).
  static std::string error();
  ~SdlBackend() override;
  SdlBackend(const SdlBackend&) = delete;
  SdlBackend& operator=(const SdlBackend&) = delete;

  void open_window(int id, const std::string& title, int x, int y, int width, int height) override;
  void close_window(int id) override;
  void set_title(int id, const std::string& title) override;
  void resize_window(int id, int width, int height) override;
  void warp_pointer(int id, int x, int y) override;
  void show(int id, const FacetWindowImage& image) override;
  void refresh(int id, const FacetWindowImage& image) override;
  bool poll(std::vector<Event>& out, double wait_ms) override;
  double now_ms() override;
  bool finished() const override { return options_.frames > 0 && frames_ >= options_.frames; }
  bool shows_menus() const override { return true; }
  int screen_width() const override { return screen_width_; }
  int screen_height() const override { return screen_height_; }
  void* display() const override { return display_; }

 private:
  struct Window {
    SDL_Window* window = nullptr;
    int width = 0, height = 0;  // the size GLUT last knew
  };

  explicit SdlBackend(RunOptions options);
  // GLUT's events for one of SDL's, appended to `out`.
  void translate(const SDL_Event& e, std::vector<Event>& out);
  // The script's events due, given to SDL's queue (or, for what SDL has no event for, to
  // `out`).
  void play(std::vector<Event>& out);
  void push(const Event& e, std::vector<Event>& out);
  // The picture on the window's surface.
  void update(int id, const FacetWindowImage& image);
  // The window's picture as the X server has it, written as frame n.
  void write_screenshot(int id, int n);
  int id_of(std::uint32_t sdl_window) const;

  RunOptions options_;
  ScriptPlayer script_;
  std::map<int, Window> windows_;
  std::uint64_t start_ticks_ = 0;
  // The script's events SDL has no event for — menu choices, and input to sub-windows, which
  // are not SDL's windows — queued here in order, each with an SDL event of this type in SDL's
  // queue, so that each comes in its turn among the others.
  std::uint32_t script_event_ = 0;
  std::deque<Event> script_events_;
  int frames_ = 0;
  int screen_width_ = 0, screen_height_ = 0;
  void* display_ = nullptr;  // X's, from the first window
  int buttons_ = 0;          // held, bit b: GLUT button b
  std::vector<Event> pending_;
};

}  // namespace facet::glut
