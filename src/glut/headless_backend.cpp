// GLUT's headless back end (headless_backend.hpp).
#include "facet/glut/headless_backend.hpp"

#include <cmath>

namespace facet::glut {

void HeadlessBackend::open_window(int, const std::string&, int, int, int, int) {}
void HeadlessBackend::close_window(int) {}
void HeadlessBackend::set_title(int, const std::string&) {}

void HeadlessBackend::resize_window(int id, int width, int height) {
  Event e;
  e.kind = Event::Kind::kReshape;
  e.window = id;
  e.width = width;
  e.height = height;
  pending_.push_back(e);
}

void HeadlessBackend::warp_pointer(int id, int x, int y) {
  Event e;
  e.kind = Event::Kind::kMotion;
  e.window = id;
  e.x = x;
  e.y = y;
  e.buttons = script_.buttons_held();
  pending_.push_back(e);
}

void HeadlessBackend::show(int, const FacetWindowImage& image) {
  ++frames_;
  now_ms_ += 1000.0 / options_.fps;
  if (!options_.output.empty()) write_frame_file(options_.output, frames_, image);
}

bool HeadlessBackend::poll(std::vector<Event>& out, double wait_ms) {
  const std::size_t before = out.size();
  out.insert(out.end(), pending_.begin(), pending_.end());
  pending_.clear();
  // The script plays from the first frame on.
  const bool playing = frames_ > 0 && !script_.done();
  if (playing) script_.play(frames_, now_ms_, out);
  if (out.size() > before || wait_ms <= 0) return true;
  // Nothing yet: the clock runs on to the end of the script's wait, or by the wait asked;
  // with no script left, an endless wait never ends.
  if (playing) {
    if (script_.wait_end_ms() - now_ms_ <= wait_ms) {
      now_ms_ = script_.wait_end_ms();
      script_.play(frames_, now_ms_, out);
      return true;
    }
  } else if (std::isinf(wait_ms)) {
    return false;
  }
  now_ms_ += wait_ms;
  return true;
}

void* HeadlessBackend::display() const {
  static char handle;  // (its address alone is the handle)
  return &handle;
}

}  // namespace facet::glut
