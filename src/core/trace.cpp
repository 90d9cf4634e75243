// Text rendering of traces.
#include "facet/core/trace.hpp"

#include <cmath>
#include <cstdio>

namespace facet {

std::string format_number(double v) {
  if (v == 0) return "0";  // also turns −0 into 0
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

std::string to_text(const TraceStep& step) {
  std::string out = step.label + ": " + step.detail;
  if (!step.values.empty()) {
    out += "  [";
    for (std::size_t i = 0; i < step.values.size(); ++i) {
      if (i) out += ", ";
      out += step.values[i].name + " = " + format_number(step.values[i].value);
    }
    out += "]";
  }
  return out;
}

std::string Trace::to_text() const {
  std::string out;
  for (const TraceStep& s : steps_) out += facet::to_text(s) + '\n';
  return out;
}

}  // namespace facet
