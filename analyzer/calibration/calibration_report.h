// The result of one `tierlint calibrate` run: per shader the reference's and
// tierlint's numbers, per target and stage the agreement figures, and the fit.
// Written by the run (runner.h), read by the text and JSON renderers
// (text_report.h, json_report.h) and by the fitted-model writer
// (model_writer.h), which share the views and number formats declared here.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "calibration/fit.h"
#include "calibration/reference.h"
#include "calibration/statistics.h"
#include "calibration/targets.h"

namespace tierlint {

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
  // From a --check-on reference: never fitted, reported in its own column
  // (real shaders beside a generator's, say).
  bool apart = false;
  std::string error;  // why tierlint could not analyze it ("" = analyzed)
  double ref_cycles = 0, ref_registers = 0, ref_complex = 0, ref_texture = 0, ref_occupancy = 0,
         ref_spills = 0;  // NaN = not printed
  // Shape of the shader, for explaining errors: the emitted code's op counts.
  PathCounts counts;
  double simple_ops = 0, fp16_share = 0, dependent_fetches = 0, cube_fetches = 0;
  // The plain op count (simple + complex ALU ops + fetches of the emitted
  // code): the baseline a model has to beat, scaled by one factor per group.
  double op_count = 0;
  ModelNumbers before, after;
};

struct QuantitySummary {
  Agreement cycles, registers, complex, texture, occupancy;
  // Cycles against two references of honesty, each scaled by one factor the
  // group's training shaders fit (CountFactors): the model's cycles (its shape
  // without its absolute size) and the plain op count (the baseline).
  Agreement scaled_cycles, baseline_cycles;
  size_t spill_pairs = 0, spill_agree = 0, spill_model_only = 0, spill_reference_only = 0;
};

// One target and stage: the unit the figures are given for.
struct GroupReport {
  std::string target;
  Stage stage = Stage::kFragment;
  std::string why;  // why this target calibrates the model
  ReferenceProfile profile;
  size_t train = 0, held_out = 0, apart = 0, failed = 0;
  // The one factor per group, fitted on the training shaders: reference
  // cycles / op count, and reference cycles / model cycles before and after.
  double baseline_factor = 0, before_factor = 0, after_factor = 0;
  QuantitySummary before_train, before_held_out, before_apart;
  QuantitySummary after_train, after_held_out, after_apart;
};

struct CalibrationReport {
  std::string reference_file;
  std::vector<std::string> apart_files;  // --check-on
  std::string apart_label;               // their sets ("raylib"), or "apart"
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

// The `count` shaders of `group` with the largest relative cycle error of the
// final model (after the fit when there is one), largest first.
std::vector<const ShaderResult*> WorstShaders(const CalibrationReport& report,
                                              const GroupReport& group, size_t count);

// What a shader has that the model may miss ("the compiler spilled", "3
// dependent fetches"), for the worst-shader lists.
std::vector<std::string> ShaderHints(const ShaderResult& shader);

// Numbers as the calibration output prints them; "n/a" when not finite.
std::string FormatPercent(double fraction);             // 0.123 -> "12%", 0.05 -> "5.0%"
std::string FormatFixedOrNa(double value, int digits);  // fixed-point, `digits` decimals
std::string FormatShort(double value);                  // the shortest form, as in JSON

}  // namespace tierlint
