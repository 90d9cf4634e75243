// GLUT's headless back end (headless_backend.hpp).
#include "facet/glut/headless_backend.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string_view>
#include <variant>

#include "facet/core/error.hpp"
#include "facet/core/image.hpp"
#include "facet/core/image_file.hpp"

namespace facet::glut {

namespace {

// A whole number in [1, max] or a real in (0, max], from all of `text`.
template <typename T>
std::optional<T> positive(std::string_view text, T max) {
  T v{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc{} || end != text.data() + text.size() || !(v > 0) || v > max)
    return std::nullopt;
  return v;
}

}  // namespace

std::optional<HeadlessOptions> headless_options_from_environment(std::string& error) {
  HeadlessOptions o;
  if (const char* out = std::getenv("FACET_GLUT_OUTPUT"); out != nullptr) {
    o.output = out;
    try {
      format_for_path(o.output);
    } catch (const Error&) {
      error = std::string("FACET_GLUT_OUTPUT=") + out +
              " names no image format this writes (.png, .ppm, .pgm, .pnm)";
      return std::nullopt;
    }
  }
  if (const char* frames = std::getenv("FACET_GLUT_FRAMES"); frames != nullptr) {
    const auto n = positive<int>(frames, std::numeric_limits<int>::max());
    if (!n) {
      error = std::string("FACET_GLUT_FRAMES=") + frames + " is not a whole number of frames ≥ 1";
      return std::nullopt;
    }
    o.frames = *n;
  }
  if (const char* fps = std::getenv("FACET_GLUT_FPS"); fps != nullptr) {
    const auto r = positive<double>(fps, 1000.0);
    if (!r) {
      error = std::string("FACET_GLUT_FPS=") + fps + " is not a frame rate in (0, 1000]";
      return std::nullopt;
    }
    o.fps = *r;
  }
  if (const char* events = std::getenv("FACET_GLUT_EVENTS"); events != nullptr) {
    auto script = parse_event_script(events);
    if (const auto* why = std::get_if<std::string>(&script)) {
      error = "FACET_GLUT_EVENTS: " + *why;
      return std::nullopt;
    }
    o.events = std::move(std::get<std::vector<ScriptStep>>(script));
  }
  return o;
}

std::string frame_file_name(const std::string& pattern, int n) {
  const std::size_t at = pattern.find("%d");
  if (at == std::string::npos) return pattern;
  return pattern.substr(0, at) + std::to_string(n) + pattern.substr(at + 2);
}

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
  e.buttons = buttons_held_;
  pending_.push_back(e);
}

void HeadlessBackend::show(int, const FacetWindowImage& image) {
  ++frames_;
  now_ms_ += 1000.0 / options_.fps;
  if (options_.output.empty()) return;
  // RGB, as a window shows it: the colour buffer's alpha is not the window's transparency.
  ImageRgb8 rgb(image.width, image.height);
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* p = image.pixels + static_cast<std::size_t>(y) * image.stride;
    for (Rgb8& q : rgb.row(y)) {
      q = {p[0], p[1], p[2]};
      p += 4;
    }
  }
  const std::string path = frame_file_name(options_.output, frames_);
  try {
    write_image(path, rgb);
  } catch (const Error& e) {
    std::fprintf(stderr, "facet glut: FACET_GLUT_OUTPUT: %s\n", e.what());
    std::exit(1);
  }
}

void HeadlessBackend::play(std::vector<Event>& out) {
  const std::vector<ScriptStep>& steps = options_.events;
  for (; next_step_ < steps.size(); ++next_step_) {
    const ScriptStep& s = steps[next_step_];
    if (!s.wait) {
      out.push_back(s.event);
      if (s.event.kind == Event::Kind::kButtonDown) buttons_held_ |= 1 << s.event.button;
      if (s.event.kind == Event::Kind::kButtonUp) buttons_held_ &= ~(1 << s.event.button);
      continue;
    }
    if (wait_until_ms_ < 0) {
      wait_until_ms_ = now_ms_ + s.frames * 1000.0 / options_.fps;
      wait_until_frame_ = frames_ + s.frames;
    }
    // (Over by the frames presented, which the clock's sum of frame times may fall short of
    // by a rounding, or by the clock where it jumped.)
    if (frames_ < wait_until_frame_ && now_ms_ < wait_until_ms_) return;
    wait_until_ms_ = -1;
  }
}

bool HeadlessBackend::poll(std::vector<Event>& out, double wait_ms) {
  const std::size_t before = out.size();
  out.insert(out.end(), pending_.begin(), pending_.end());
  pending_.clear();
  // The script plays from the first frame on.
  const bool playing = frames_ > 0 && next_step_ < options_.events.size();
  if (playing) play(out);
  if (out.size() > before || wait_ms <= 0) return true;
  // Nothing yet: the clock runs on to the end of the script's wait, or by the wait asked;
  // with no script left, an endless wait never ends.
  if (playing) {
    if (wait_until_ms_ - now_ms_ <= wait_ms) {
      now_ms_ = wait_until_ms_;
      play(out);
      return true;
    }
  } else if (std::isinf(wait_ms)) {
    return false;
  }
  now_ms_ += wait_ms;
  return true;
}

}  // namespace facet::glut
