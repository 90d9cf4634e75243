// Word splitting, colours and typed arguments for draw scripts.
#include "draw/script_reader.hpp"

#include <charconv>
#include <cmath>
#include <map>

#include "facet/core/error.hpp"

namespace facet::draw {

std::vector<Word> split_words(std::string_view line) {
  std::vector<Word> words;
  std::size_t i = 0;
  while (i < line.size()) {
    const char c = line[i];
    if (c == ' ' || c == '\t' || c == '\r') {
      ++i;
    } else if (c == '#' && (words.empty() || i + 1 == line.size() || line[i + 1] == ' ' ||
                            line[i + 1] == '\t')) {
      break;  // a comment: '#' first on the line, or followed by a blank
    } else if (c == '"') {
      Word w{"", true};
      ++i;
      bool closed = false;
      while (i < line.size()) {
        if (line[i] == '\\' && i + 1 < line.size()) {
          w.text += line[i + 1];
          i += 2;
        } else if (line[i] == '"') {
          ++i;
          closed = true;
          break;
        } else {
          w.text += line[i++];
        }
      }
      if (!closed) throw Error(ErrorKind::kInput, "unterminated string (missing \")");
      words.push_back(std::move(w));
    } else {
      const std::size_t start = i;
      while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') {
        ++i;
      }
      words.push_back({std::string(line.substr(start, i - start)), false});
    }
  }
  return words;
}

namespace {

std::optional<int> parse_int(std::string_view s) {
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<double> parse_double(std::string_view s) {
  // from_chars for double is not in GCC 10's library everywhere; strtod on a copy is portable.
  const std::string copy(s);
  char* end = nullptr;
  const double v = std::strtod(copy.c_str(), &end);
  if (copy.empty() || end != copy.c_str() + copy.size()) return std::nullopt;
  return v;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

Rgba8 parse_color(std::string_view text) {
  static const std::map<std::string_view, Rgba8, std::less<>> kNames = {
      {"black", {0, 0, 0, 255}},       {"white", {255, 255, 255, 255}},
      {"red", {255, 0, 0, 255}},       {"green", {0, 128, 0, 255}},
      {"lime", {0, 255, 0, 255}},      {"blue", {0, 0, 255, 255}},
      {"yellow", {255, 255, 0, 255}},  {"cyan", {0, 255, 255, 255}},
      {"magenta", {255, 0, 255, 255}}, {"grey", {128, 128, 128, 255}},
      {"gray", {128, 128, 128, 255}},  {"orange", {255, 165, 0, 255}},
      {"purple", {128, 0, 128, 255}},  {"brown", {165, 42, 42, 255}},
      {"pink", {255, 192, 203, 255}},  {"navy", {0, 0, 128, 255}},
      {"teal", {0, 128, 128, 255}},    {"olive", {128, 128, 0, 255}},
      {"maroon", {128, 0, 0, 255}},    {"transparent", {0, 0, 0, 0}},
  };
  const auto bad = [&]() -> Rgba8 {
    throw Error(ErrorKind::kInput,
                str_cat("colour '", text, "': expected a name, #rrggbb[aa] or r,g,b[,a]"));
  };
  if (auto it = kNames.find(text); it != kNames.end()) return it->second;
  if (!text.empty() && text[0] == '#') {
    const std::string_view h = text.substr(1);
    std::vector<int> d;
    for (char c : h) {
      if (hex_digit(c) < 0) return bad();
      d.push_back(hex_digit(c));
    }
    auto u8 = [](int v) { return static_cast<std::uint8_t>(v); };
    if (d.size() == 3) return {u8(d[0] * 17), u8(d[1] * 17), u8(d[2] * 17), 255};
    if (d.size() == 6 || d.size() == 8) {
      Rgba8 c{u8(d[0] * 16 + d[1]), u8(d[2] * 16 + d[3]), u8(d[4] * 16 + d[5]), 255};
      if (d.size() == 8) c.a = u8(d[6] * 16 + d[7]);
      return c;
    }
    return bad();
  }
  std::vector<int> parts;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const auto v = parse_int(text.substr(start, comma - start));
    if (!v || *v < 0 || *v > 255) return bad();
    parts.push_back(*v);
    start = comma + 1;
  }
  if (parts.size() != 3 && parts.size() != 4) return bad();
  auto u8 = [](int v) { return static_cast<std::uint8_t>(v); };
  return {u8(parts[0]), u8(parts[1]), u8(parts[2]), u8(parts.size() == 4 ? parts[3] : 255)};
}

std::optional<std::string> Arguments::peek() const {
  if (empty() || words_[next_].quoted) return std::nullopt;
  return words_[next_].text;
}

bool Arguments::accept(std::string_view keyword) {
  if (peek() == keyword) {
    ++next_;
    return true;
  }
  return false;
}

void Arguments::fail(const std::string& message) const {
  throw Error(ErrorKind::kInput, str_cat(command_, ": ", message));
}

std::string Arguments::word(const char* what) {
  if (empty()) fail(str_cat("missing ", what));
  return words_[next_++].text;
}

std::string Arguments::string(const char* what) {
  return word(what);
}

double Arguments::number(const char* what) {
  const std::string w = word(what);
  const auto v = parse_double(w);
  if (!v || !std::isfinite(*v) || std::abs(*v) > 1e15) {
    fail(str_cat(what, " '", w, "' is not a finite number"));
  }
  return *v;
}

int Arguments::integer(const char* what, int lo, int hi) {
  const std::string w = word(what);
  const auto v = parse_int(w);
  if (!v || *v < lo || *v > hi)
    fail(str_cat(what, " '", w, "' must be an integer in [", lo, ", ", hi, "]"));
  return *v;
}

Rgba8 Arguments::color(const char* what) {
  const std::string w = word(what);
  try {
    return parse_color(w);
  } catch (const Error& e) {
    fail(e.what());
  }
}

int Arguments::choice(const char* what, std::initializer_list<std::string_view> choices) {
  const std::string w = word(what);
  int i = 0;
  std::string list;
  for (std::string_view c : choices) {
    if (w == c) return i;
    list += (i ? ", " : "") + std::string(c);
    ++i;
  }
  fail(str_cat(what, " '", w, "' must be one of ", list));
}

std::vector<double> Arguments::numbers(const char* what, std::size_t min_count,
                                       std::size_t multiple) {
  std::vector<double> v;
  while (!empty() && peek() && parse_double(*peek())) v.push_back(number(what));
  if (v.size() < min_count || v.size() % multiple != 0) {
    fail(str_cat("needs ", multiple == 2 ? "coordinate pairs" : "numbers", ", at least ",
                 min_count / multiple, multiple == 2 ? " points" : "", "; got ", v.size(),
                 " numbers"));
  }
  return v;
}

std::vector<double> Arguments::number_list(const char* what) {
  const std::string text = string(what);
  std::vector<double> v;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t end = std::min(text.find_first_of(" \t,", i), text.size());
    if (end > i) {
      const std::string_view item(text.data() + i, end - i);
      const auto x = parse_double(item);
      if (!x || !std::isfinite(*x) || std::abs(*x) > 1e15)
        fail(str_cat(what, ": '", item, "' is not a number"));
      v.push_back(*x);
    }
    i = end + 1;
  }
  return v;
}

void Arguments::finish() const {
  if (!empty()) fail(str_cat("unexpected '", words_[next_].text, "'"));
}

}  // namespace facet::draw
