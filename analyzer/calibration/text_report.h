// `tierlint calibrate --format text`: per target and stage which reference
// column stands for which tierlint quantity and why, the agreement table
// (train and held out, before and after the fit), the worst shaders, and what
// the fit changed.
#pragma once

#include <string>

#include "calibration/calibration_report.h"

namespace tierlint {

// Lists the `worst` shaders per group with the largest relative cycle error.
std::string CalibrationText(const CalibrationReport& report, size_t worst = 5);

}  // namespace tierlint
