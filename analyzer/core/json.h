// JSON helpers shared by the reports: key order is insertion order and numbers
// are printed the same way everywhere, so the same input gives the same bytes.
#pragma once

#include <cmath>

#include <nlohmann/json.hpp>

namespace tierlint {

using Json = nlohmann::ordered_json;

// Integral values print as integers, others rounded to three decimals.
inline Json Number(double value) {
  if (!std::isfinite(value)) return nullptr;
  double rounded = std::round(value);
  if (std::fabs(value - rounded) < 1e-9 && std::fabs(rounded) < 9e15)
    return static_cast<int64_t>(rounded);
  return std::round(value * 1000.0) / 1000.0;
}

}  // namespace tierlint
