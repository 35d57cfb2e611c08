// `tierlint calibrate --format json` (schema "tierlint-calibration" version 1):
// the same content as the text report plus every shader's numbers and the
// emitted code's counts, for regressions and plots of one's own.
#pragma once

#include "calibration/calibration_report.h"
#include "core/json.h"

namespace tierlint {

// Lists the `worst` shaders per group with the largest relative cycle error.
Json CalibrationJson(const CalibrationReport& report, size_t worst = 5);

}  // namespace tierlint
