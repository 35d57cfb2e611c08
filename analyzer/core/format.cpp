#include "core/format.h"

#include <cstdio>

namespace tierlint {

std::string FormatFixed(double value, int decimals) {
  char buffer[512];  // DBL_MAX has 309 digits before the point
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

}  // namespace tierlint
