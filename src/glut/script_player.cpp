// FACET_GLUT_EVENTS played (script_player.hpp).
#include "facet/glut/script_player.hpp"

namespace facet::glut {

void ScriptPlayer::play(int frames, double now_ms, std::vector<Event>& out) {
  for (; next_ < steps_.size(); ++next_) {
    const ScriptStep& s = steps_[next_];
    if (!s.wait) {
      out.push_back(s.event);
      if (s.event.kind == Event::Kind::kButtonDown) buttons_held_ |= 1 << s.event.button;
      if (s.event.kind == Event::Kind::kButtonUp) buttons_held_ &= ~(1 << s.event.button);
      continue;
    }
    if (wait_until_ms_ < 0) {
      wait_until_ms_ = now_ms + s.frames * frame_ms_ + patience_ms_;
      wait_until_frame_ = frames + s.frames;
    }
    // (Over by the frames presented, which the clock's sum of frame times may fall short of
    // by a rounding, or by the clock where it jumped.)
    if (frames < wait_until_frame_ && now_ms < wait_until_ms_) return;
    wait_until_ms_ = -1;
  }
}

}  // namespace facet::glut
