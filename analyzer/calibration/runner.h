// `tierlint calibrate`: reads reference statistics, analyzes the same shaders
// in-process, compares tierlint's numbers with the reference's (Spearman rho,
// median relative error, bias) on a training part and a held-out part, and
// with `fit` proposes model numbers and writes them as a model file.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "calibration/fit.h"
#include "calibration/reference.h"
#include "calibration/statistics.h"
#include "calibration/targets.h"
#include "core/json.h"

namespace tierlint {

struct CalibrateOptions {
  std::string reference;             // --against: shader-db CSV or malioc JSON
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

// One shader on one model version (before or after the fit), in the units of
// the reference; NaN where the reference has nothing to compare with.
struct ModelNumbers {
  double cycles = 0;                     // the compared cycle quantity
  double alu = 0, tex = 0, varying = 0;  // the static pipes, same units
  double registers = 0;                  // at most the register file
  double registers_peak = 0;             // live-value peak, unclamped
  double complex = 0;                    // scalar complex ops in the emitted code
  double texture = 0;                    // fetches (malioc: texture-pipe cycles)
  double occupancy = 0;                  // threads in flight / the most
  bool spills = false;
};

struct ShaderResult {
  std::string shader;  // as the reference writes it
  std::string path;    // resolved
  std::string set, variant, target;
  Stage stage = Stage::kFragment;
  int line = 0;  // of the reference row
  bool held_out = false;
  std::string error;  // why tierlint could not analyze it ("" = analyzed)
  double ref_cycles = 0, ref_registers = 0, ref_complex = 0, ref_texture = 0, ref_occupancy = 0,
         ref_spills = 0;  // NaN = not printed
  // Shape of the shader, for explaining errors: the emitted code's op counts.
  PathCounts counts;
  double simple_ops = 0, fp16_share = 0, dependent_fetches = 0, cube_fetches = 0;
  ModelNumbers before, after;
};

struct QuantitySummary {
  Agreement cycles, registers, complex, texture, occupancy;
  size_t spill_pairs = 0, spill_agree = 0, spill_model_only = 0, spill_reference_only = 0;
};

// One target and stage: the unit the figures are given for.
struct GroupReport {
  std::string target;
  Stage stage = Stage::kFragment;
  std::string why;  // why this target calibrates the model
  ReferenceProfile profile;
  size_t train = 0, held_out = 0, failed = 0;
  QuantitySummary before_train, before_held_out, after_train, after_held_out;
};

struct CalibrationReport {
  std::string reference_file;
  ReferenceFormat format = ReferenceFormat::kShaderDbCsv;
  std::string gpu_id, gpu_name, holdout, label;
  size_t skipped_rows = 0;  // status not ok
  std::vector<GroupReport> groups;
  std::vector<ShaderResult> shaders;
  bool fitted = false;
  std::vector<std::pair<Stage, StageFit>> fits;
  std::string model_document;  // the fitted model file (fitted only)
  std::vector<std::string> notes;
};

Result<CalibrationReport> Calibrate(const CalibrateOptions& options);

// The worst `worst` shaders per group, by relative cycle error of the final
// model (after the fit when there is one).
Json CalibrationJson(const CalibrationReport& report, size_t worst = 5);
std::string CalibrationText(const CalibrationReport& report, size_t worst = 5);

}  // namespace tierlint
