// Trace — the worked solution an algorithm leaves behind when asked: an ordered list of steps,
// each a label, a sentence saying what was done, and the named values it produced.
//
// Algorithms take an optional `Trace*`; with nullptr they skip the bookkeeping, so the traced and
// the fast path are one implementation. `facet trace` prints a Trace as text or JSON.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace facet {

struct TraceValue {
  std::string name;
  double value = 0;
};

struct TraceStep {
  std::string label;   // short heading: "max", "sector", "H"
  std::string detail;  // what was done, in words and formula
  std::vector<TraceValue> values;
};

// A value passed to trace_step: no allocation until a trace actually records it.
struct TraceArg {
  const char* name;
  double value;
};

class Trace {
 public:
  void step(std::string label, std::string detail, std::vector<TraceValue> values = {}) {
    steps_.push_back({std::move(label), std::move(detail), std::move(values)});
  }
  const std::vector<TraceStep>& steps() const noexcept { return steps_; }

  // One step per line: "label: detail  [name = value, ...]".
  std::string to_text() const;

 private:
  std::vector<TraceStep> steps_;
};

// Records a step when `trace` is non-null; with nullptr it costs a branch, so algorithms call it
// unconditionally on their fast path.
inline void trace_step(Trace* trace, const char* label, std::string_view detail,
                       std::initializer_list<TraceArg> values = {}) {
  if (trace == nullptr) return;
  std::vector<TraceValue> v;
  v.reserve(values.size());
  for (const TraceArg& a : values) v.push_back({a.name, a.value});
  trace->step(label, std::string(detail), std::move(v));
}

// "label: detail  [name = value, ...]" (no newline).
std::string to_text(const TraceStep& step);

// Shortest decimal form of `v` that keeps 6 significant digits ("0.5", "120", "1e-07").
std::string format_number(double v);

}  // namespace facet
