// Numbers quoted in messages: as the user would write them ("40", "39.999", "597.688"), not "%f" noise.
#pragma once

#include <cstdio>
#include <string>

namespace vrg::optics {

// `digits` significant digits, trailing zeros dropped.
inline std::string short_number(double v, int digits = 6) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

}  // namespace vrg::optics
