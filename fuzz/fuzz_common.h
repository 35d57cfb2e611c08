// Shared by the fuzz targets: runs every analysis, the cost engine on every GPU
// model, the rules and the JSON renderers over one analyzed shader, the way a
// `tierlint lint --format json` run does.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "analyses/shader_analysis.h"
#include "core/hash.h"
#include "cost/cost_engine.h"
#include "driver/config.h"
#include "driver/inputs.h"
#include "findings/finding_set.h"
#include "frontend/isolated_compiler.h"
#include "models/gpu_model.h"
#include "reports/profile_json.h"
#include "reports/score_json.h"

namespace tierlint::fuzz {

inline const ModelSet& Models() {
  static const ModelSet* models = [] {
    auto loaded = LoadModels();
    if (!loaded) __builtin_trap();  // the built-in models must load
    return new ModelSet(std::move(loaded.value()));
  }();
  return *models;
}

// glslang and SPIRV-Tools run as in the product, in isolated workers: a crash
// inside them is handled (the input reports "crashed") instead of ending the
// run, so what the fuzzer finds are crashes in tierlint's own code.
// TIERLINT_FUZZ_IN_PROCESS=1 compiles in-process instead, to hunt for crashes
// in the libraries too (run with -fork=1 -ignore_crashes=1, triage the stacks).
inline CompilerPool*& Pool() {
  static CompilerPool* pool = nullptr;
  return pool;
}

// From LLVMFuzzerInitialize, before libFuzzer starts its threads.
inline void Initialize() {
  InitializeFrontEnd();
  (void)Models();
  const char* in_process = std::getenv("TIERLINT_FUZZ_IN_PROCESS");
  if (in_process && std::string(in_process) == "1") return;
  IsolationOptions options;
  options.max_workers = 1;
  options.timeout_seconds = 20;
  auto pool = CompilerPool::Create(options);
  if (pool) Pool() = pool.value().release();  // lives as long as the process
}

// An input that crashed or hung the isolated compiler is no bug in tierlint
// (the run goes on), but worth knowing: with TIERLINT_FUZZ_CONTAINED_DIR set
// it is saved there as <status>-<hash>, for triage and for a report upstream.
inline void RecordContained(const AnalyzedInput& input, const uint8_t* data, size_t size) {
  if (input.status != InputStatus::kCrashed && input.status != InputStatus::kTimeout) return;
  const char* dir = std::getenv("TIERLINT_FUZZ_CONTAINED_DIR");
  if (!dir || !*dir) return;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  std::ofstream(std::string(dir) + "/" + InputStatusName(input.status) + "-" + HashHex(bytes),
                std::ios::binary)
      << bytes;
}

inline void ExerciseAnalysis(ShaderAnalysis& analysis, const AnalyzedInput& input) {
  (void)analysis.profile();
  (void)analysis.register_pressure();
  (void)analysis.lane_usage();
  (void)analysis.value_ranges();
  (void)analysis.fp16_hazards();
  const auto replace = Json::error_handler_t::replace;
  (void)ProfileToJson(analysis).dump(-1, ' ', false, replace);
  std::vector<const GpuModel*> selected;
  std::vector<GpuScore> scores;
  for (const GpuModel& model : Models().models) {
    selected.push_back(&model);
    scores.push_back(ScoreOnModel(analysis, model, Models().budget(model.tier)));
    (void)ScoreToJson(scores.back(), input.file).dump(-1, ' ', false, replace);
  }
  const LintConfig config;
  for (const Finding& finding : RunRules(analysis, input, selected, scores, config.rules))
    (void)FindingToJson(finding).dump(-1, ' ', false, replace);
  (void)ParseSuppressions(input.source, input.file);
}

}  // namespace tierlint::fuzz
