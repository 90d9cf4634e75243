// FACET_GLUT_EVENTS's parser (event_script.hpp).
#include "facet/glut/event_script.hpp"

#include <GL/freeglut.h>

#include <array>
#include <charconv>
#include <optional>
#include <utility>

namespace facet::glut {

namespace {

using Kind = Event::Kind;

struct Named {
  std::string_view name;
  int code;
};

constexpr std::array kSpecialKeys{
    Named{"f1", GLUT_KEY_F1},           Named{"f2", GLUT_KEY_F2},
    Named{"f3", GLUT_KEY_F3},           Named{"f4", GLUT_KEY_F4},
    Named{"f5", GLUT_KEY_F5},           Named{"f6", GLUT_KEY_F6},
    Named{"f7", GLUT_KEY_F7},           Named{"f8", GLUT_KEY_F8},
    Named{"f9", GLUT_KEY_F9},           Named{"f10", GLUT_KEY_F10},
    Named{"f11", GLUT_KEY_F11},         Named{"f12", GLUT_KEY_F12},
    Named{"left", GLUT_KEY_LEFT},       Named{"up", GLUT_KEY_UP},
    Named{"right", GLUT_KEY_RIGHT},     Named{"down", GLUT_KEY_DOWN},
    Named{"page-up", GLUT_KEY_PAGE_UP}, Named{"page-down", GLUT_KEY_PAGE_DOWN},
    Named{"home", GLUT_KEY_HOME},       Named{"end", GLUT_KEY_END},
    Named{"insert", GLUT_KEY_INSERT}};

constexpr std::array kCharacters{Named{"space", ' '},      Named{"enter", '\r'},
                                 Named{"escape", 27},      Named{"tab", '\t'},
                                 Named{"backspace", '\b'}, Named{"delete", 127}};

constexpr std::array kButtons{Named{"left", GLUT_LEFT_BUTTON}, Named{"middle", GLUT_MIDDLE_BUTTON},
                              Named{"right", GLUT_RIGHT_BUTTON}};

template <std::size_t M>
std::optional<int> find(const std::array<Named, M>& table, std::string_view name) {
  for (const Named& n : table)
    if (n.name == name) return n.code;
  return std::nullopt;
}

std::string names(auto const& table) {
  std::string s;
  for (const Named& n : table) s += (s.empty() ? "" : ", ") + std::string(n.name);
  return s;
}

// The script's words, and where the parser stands.
class Words {
 public:
  explicit Words(std::string_view text) {
    std::size_t i = 0;
    const auto separator = [](char c) {
      return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == ',' || c == ';';
    };
    while (i < text.size()) {
      while (i < text.size() && separator(text[i])) ++i;
      const std::size_t start = i;
      while (i < text.size() && !separator(text[i])) ++i;
      if (i > start) words_.push_back(text.substr(start, i - start));
    }
  }
  bool done() const { return next_ >= words_.size(); }
  std::size_t number() const { return next_; }  // the last word taken, from 1
  // The next word, or null at the end.
  std::optional<std::string_view> take() {
    if (done()) return std::nullopt;
    return words_[next_++];
  }

 private:
  std::vector<std::string_view> words_;
  std::size_t next_ = 0;
};

// A parse failure: the message, naming the word.
struct Failure {
  std::string message;
};

class Parser {
 public:
  explicit Parser(std::string_view text) : words_(text) {}

  std::vector<ScriptStep> parse() {
    while (!words_.done()) step();
    return steps_;
  }

 private:
  [[noreturn]] void fail(std::string_view word, const std::string& why) {
    throw Failure{"word " + std::to_string(words_.number()) + " \"" + std::string(word) + "\" " +
                  why};
  }
  std::string_view argument(std::string_view after, const char* what) {
    const auto w = words_.take();
    if (!w) throw Failure{"\"" + std::string(after) + "\" at the end needs " + what};
    return *w;
  }
  int number(std::string_view after, const char* what, int min, int max) {
    const std::string_view w = argument(after, what);
    int v = 0;
    const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec != std::errc{} || end != w.data() + w.size() || v < min || v > max)
      fail(w, std::string("is not ") + what + " (a whole number from " + std::to_string(min) +
                  " to " + std::to_string(max) + ")");
    return v;
  }
  // Modifier prefixes (shift+, ctrl+, alt+) off `w`, into `modifiers`.
  static std::string_view strip_modifiers(std::string_view w, int& modifiers) {
    for (bool again = true; again;) {
      again = false;
      for (const auto& [prefix, bit] :
           {std::pair<std::string_view, int>{"shift+", GLUT_ACTIVE_SHIFT},
            {"ctrl+", GLUT_ACTIVE_CTRL},
            {"alt+", GLUT_ACTIVE_ALT}}) {
        if (w.size() > prefix.size() && w.substr(0, prefix.size()) == prefix) {
          modifiers |= bit;
          w.remove_prefix(prefix.size());
          again = true;
        }
      }
    }
    return w;
  }
  void emit(Event e) {
    e.window = window_;
    if (e.kind != Kind::kReshape) {
      if (e.kind == Kind::kButtonDown || e.kind == Kind::kButtonUp || e.kind == Kind::kMotion ||
          e.kind == Kind::kWheel) {
        x_ = e.x;
        y_ = e.y;
      }
      e.x = x_;
      e.y = y_;
    }
    if (e.kind == Kind::kButtonDown) buttons_ |= 1 << e.button;
    if (e.kind == Kind::kButtonUp) buttons_ &= ~(1 << e.button);
    e.buttons = buttons_;
    steps_.push_back({false, 0, e});
  }

  void step() {
    const std::string_view word = *words_.take();
    Event e;
    if (word == "key" || word == "keydown" || word == "keyup") {
      const std::string_view k = strip_modifiers(argument(word, "a key"), e.modifiers);
      int c = 0;
      if (k.size() == 1) {
        c = static_cast<unsigned char>(k[0]);
      } else if (const auto named = find(kCharacters, k)) {
        c = *named;
      } else {
        fail(k, "is not a key (a character, or " + names(kCharacters) + ")");
      }
      // Control with a letter gives its control character, as X reports it to freeglut.
      if ((e.modifiers & GLUT_ACTIVE_CTRL) != 0 &&
          ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z')))
        c = (c | 0x20) - 'a' + 1;
      e.key = c;
      keys(word, "key", Kind::kKeyDown, Kind::kKeyUp, e);
    } else if (word == "special" || word == "specialdown" || word == "specialup") {
      const std::string_view k = strip_modifiers(argument(word, "a special key"), e.modifiers);
      const auto code = find(kSpecialKeys, k);
      if (!code) fail(k, "is not a special key (" + names(kSpecialKeys) + ")");
      e.key = *code;
      keys(word, "special", Kind::kSpecialDown, Kind::kSpecialUp, e);
    } else if (word == "press" || word == "release" || word == "click") {
      const std::string_view b = strip_modifiers(argument(word, "a button"), e.modifiers);
      const auto button = find(kButtons, b);
      if (!button) fail(b, "is not a mouse button (" + names(kButtons) + ")");
      e.button = *button;
      e.x = number(word, "an x coordinate", -100000, 100000);
      e.y = number(word, "a y coordinate", -100000, 100000);
      if (word != "release") {
        e.kind = Kind::kButtonDown;
        emit(e);
      }
      if (word != "press") {
        e.kind = Kind::kButtonUp;
        emit(e);
      }
    } else if (word == "move") {
      e.kind = Kind::kMotion;
      e.x = number(word, "an x coordinate", -100000, 100000);
      e.y = number(word, "a y coordinate", -100000, 100000);
      emit(e);
    } else if (word == "wheel") {
      const std::string_view d = argument(word, "a direction (up or down)");
      if (d != "up" && d != "down") fail(d, "is not a wheel direction (up or down)");
      e.kind = Kind::kWheel;
      e.value = d == "up" ? 1 : -1;
      e.x = number(word, "an x coordinate", -100000, 100000);
      e.y = number(word, "a y coordinate", -100000, 100000);
      emit(e);
    } else if (word == "reshape") {
      e.kind = Kind::kReshape;
      e.width = number(word, "a width", 1, 16384);
      e.height = number(word, "a height", 1, 16384);
      emit(e);
    } else if (word == "menu") {
      e.kind = Kind::kMenuChoice;
      e.value = number(word, "a menu entry's value", -(1 << 30), 1 << 30);
      emit(e);
    } else if (word == "close") {
      e.kind = Kind::kClose;
      emit(e);
    } else if (word == "window") {
      window_ = number(word, "a window number", 1, 1 << 30);
    } else if (word == "wait") {
      steps_.push_back({true, number(word, "a number of frames", 0, 1 << 30), {}});
    } else {
      fail(word,
           "is not an event (key, keydown, keyup, special, specialdown, specialup, press, "
           "release, click, move, wheel, reshape, menu, close, window, wait)");
    }
  }
  // A key word: its press, its release, or both.
  void keys(std::string_view word, std::string_view both, Kind down, Kind up, Event e) {
    if (word != std::string(both) + "up") {
      e.kind = down;
      emit(e);
    }
    if (word != std::string(both) + "down") {
      e.kind = up;
      emit(e);
    }
  }

  Words words_;
  std::vector<ScriptStep> steps_;
  int window_ = 1;
  int x_ = 0, y_ = 0;
  int buttons_ = 0;
};

}  // namespace

std::variant<std::vector<ScriptStep>, std::string> parse_event_script(std::string_view text) {
  try {
    return Parser(text).parse();
  } catch (const Failure& f) {
    return f.message;
  }
}

}  // namespace facet::glut
