// The model file `tierlint calibrate --fit --out FILE` writes: the original
// model file with every fitted number replaced by a sourced number whose
// source names the reference and the agreement it reached, and whose note says
// how it was fitted and what it was before.
#pragma once

#include <string>

#include "calibration/calibration_report.h"
#include "core/result.h"
#include "models/gpu_model.h"

namespace tierlint {

// The fitted model document of `report` (fitted, with something changed),
// based on the file `original` was loaded from. It is checked to load as a
// model named <id>.json; an error when the original cannot be read or parsed.
Result<std::string> FittedModelDocument(const CalibrationReport& report, const GpuModel& original);

}  // namespace tierlint
