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

std::string Trace::to_text() const {
  std::string out;
  for (const TraceStep& s : steps_) {
    out += s.label;
    out += ": ";
    out += s.detail;
    if (!s.values.empty()) {
      out += "  [";
      for (std::size_t i = 0; i < s.values.size(); ++i) {
        if (i) out += ", ";
        out += s.values[i].name + " = " + format_number(s.values[i].value);
      }
      out += "]";
    }
    out += '\n';
  }
  return out;
}

}  // namespace facet
