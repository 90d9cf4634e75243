// FACET_GLUT_EVENTS played (event_script.hpp): each event as its turn comes, a wait of N frames
// over when N more frames are presented, or, in a program that presents none meanwhile, when
// the clock has run N frames' time on.
#pragma once

#include <vector>

#include "facet/glut/event_script.hpp"

namespace facet::glut {

class ScriptPlayer {
 public:
  ScriptPlayer() = default;
  // A wait of N frames lasts by the clock N × frame_ms, and `patience_ms` more: on a real clock,
  // long enough that a frame still being drawn (a slow machine, a sanitizer's build) ends it
  // first, as it would headless.
  ScriptPlayer(std::vector<ScriptStep> steps, double frame_ms, double patience_ms = 0)
      : steps_(std::move(steps)), frame_ms_(frame_ms), patience_ms_(patience_ms) {}

  bool done() const noexcept { return next_ >= steps_.size(); }
  // The events due, appended to `out`, up to a wait not yet over (whose end it then sets):
  // `frames` presented so far, the clock at `now_ms`.
  void play(int frames, double now_ms, std::vector<Event>& out);
  // When the wait under way ends by the clock (a negative number: none under way).
  double wait_end_ms() const noexcept { return wait_until_ms_; }
  // The mouse buttons the events played so far hold (bit b: button b).
  int buttons_held() const noexcept { return buttons_held_; }

 private:
  std::vector<ScriptStep> steps_;
  double frame_ms_ = 1000.0 / 60;
  double patience_ms_ = 0;
  std::size_t next_ = 0;
  double wait_until_ms_ = -1;  // the end of the wait at next_ (−1: not begun)
  int wait_until_frame_ = 0;   // the frame that ends it
  int buttons_held_ = 0;
};

}  // namespace facet::glut
