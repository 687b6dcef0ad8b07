// Small formatting helpers the pipeline stages share for their log lines.
#pragma once

#include <cstdio>
#include <string>

namespace flexwave::detail {

// printf-style formatting of one number, e.g. fmt("%.3g", 0.1234).
inline std::string fmt(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

}  // namespace flexwave::detail
