// Numbers as the text outputs print them.
#pragma once

#include <string>

namespace tierlint {

// `value` with exactly `decimals` digits after the point ("%.*f"): "3.10".
std::string FormatFixed(double value, int decimals);

}  // namespace tierlint
