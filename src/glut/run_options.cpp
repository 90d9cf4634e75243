// The FACET_GLUT_* variables (run_options.hpp).
#include "facet/glut/run_options.hpp"

#include <charconv>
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

std::optional<RunOptions> run_options_from_environment(std::string& error) {
  RunOptions o;
  if (const char* headless = std::getenv("FACET_GLUT_HEADLESS"); headless != nullptr) {
    const std::string_view v = headless;
    if (v != "0" && v != "1") {
      error = std::string("FACET_GLUT_HEADLESS=") + headless + " is neither 0 nor 1";
      return std::nullopt;
    }
    o.headless = v == "1";
  }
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

void write_frame_file(const std::string& pattern, int n, const FacetWindowImage& image) {
  ImageRgb8 rgb(image.width, image.height);
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* p = image.pixels + static_cast<std::size_t>(y) * image.stride;
    for (Rgb8& q : rgb.row(y)) {
      q = {p[0], p[1], p[2]};
      p += 4;
    }
  }
  const std::string path = frame_file_name(pattern, n);
  try {
    write_image(path, rgb);
  } catch (const Error& e) {
    std::fprintf(stderr, "facet glut: FACET_GLUT_OUTPUT: %s\n", e.what());
    std::exit(1);
  }
}

}  // namespace facet::glut
