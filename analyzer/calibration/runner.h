// `tierlint calibrate`: reads reference statistics, analyzes the same shaders
// in-process, compares tierlint's numbers with the reference's (Spearman rho,
// median relative error, bias) on a training part and a held-out part, and
// with `fit` proposes model numbers and writes them as a model file
// (model_writer.h). The report is rendered by text_report.h and json_report.h.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "calibration/calibration_report.h"

namespace tierlint {

struct CalibrateOptions {
  std::string reference;  // --against: shader-db CSV or malioc JSON
  // --check-on: more references (real shaders, say) whose shaders are never
  // fitted and are reported in a column of their own beside train / held out.
  std::vector<std::string> check_on;
  std::string gpu;                   // --gpu: model id
  std::vector<std::string> targets;  // --target (empty: the model's default targets)
  std::string proxy;                 // --proxy: cycle proxy column instead of the default
  // --holdout: "fraction:F" (a stable hash of the shader path holds out about
  // F of the shaders), "set:NAME" (rows of that set), or "none".
  std::string holdout = "fraction:0.25";
  bool fit = false;
  std::vector<std::string> fit_only;  // --fit-params: keys to fit (default: every one exercised)
  // --fit-spilling: keep shaders the compiler spilled in the cycle fit. Off by
  // default: the model has no spill cost, so fitting rates to spilled code
  // would fold spill instructions into the ALU rates.
  bool fit_spilling = false;
  size_t min_shaders = 5;  // --min-shaders: training shaders a number must move to be fitted
  // --relaxed: "auto" (the target's profile says whether its compiler runs
  // mediump as highp), "fp32" (compare as if it did) or "model" (as the model says).
  std::string relaxed = "auto";
  std::string models_dir;  // --models
  std::string label;       // names the reference in the sources: "Mesa 22.3.6 lima"
  std::function<void(size_t done, size_t total, const std::string& file)> progress;
};

// Reads the reference, analyzes its shaders, compares and (with `fit`) fits;
// an error for bad options or input (unknown model or target, malformed
// reference, no comparable rows). Render the report with CalibrationText or
// CalibrationJson; write report.model_document to keep the fitted model.
Result<CalibrationReport> Calibrate(const CalibrateOptions& options);

}  // namespace tierlint
