// A whole run: inputs -> analyses -> scores on every selected GPU model -> the
// JSON report that every output format (text, JSON, per-model files, SARIF,
// HTML) is rendered from. The report is the contract: docs/report.schema.json.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "driver/config.h"
#include "driver/inputs.h"
#include "models/gpu_model.h"
#include "reports/json_util.h"

namespace tierlint {

struct RunOptions {
  std::vector<std::string> paths;
  std::vector<std::string> excludes;  // --exclude globs (driver/inputs.h)
  InputOptions input;
  std::vector<std::string> gpu_ids;       // empty: every model
  std::optional<Tier> tier;               // only models of this tier
  std::string baseline_file;              // --baseline: costs relative to this shader
  bool include_lines = true;              // per-line costs in the profile
  std::vector<std::string> variant_axes;  // --variant 'A,B' (each one axis)
  size_t max_variants = 256;
  bool lint = false;                 // run the rules, fill report["findings"]
  std::optional<LintConfig> config;  // --config: for every input (else found upward per input)
  // --gpu / --tier chose the models: the configs' "models" and "tiers" are not applied.
  bool models_from_command_line = false;
  size_t jobs = 1;                          // worker threads
  std::string cache_dir;                    // "" = no cache
  size_t shard_index = 0, shard_count = 1;  // --shard K/N: files with hash % N == K - 1
  // Called after each file (from worker threads, serialized by the caller).
  std::function<void(size_t done, size_t total, const std::string& file)> progress;
};

// Every variant of one file: the distinct ones analyzed, the others marked
// identical_to the first variant with the same preprocessed text.
std::vector<AnalyzedInput> AnalyzeFileVariants(const std::string& path, const RunOptions& options,
                                               const LintConfig& config);

struct RunResult {
  Json report;
  bool bad_input = false;               // an input failed: exit status 2
  bool baseline_failed = false;         // --baseline cannot be analyzed: nothing else was
  std::vector<Diagnostic> diagnostics;  // to print on stderr, in input order
};

// Models selected by --gpu / --tier; an unknown id is an error naming it.
Result<std::vector<const GpuModel*>> SelectModels(const ModelSet& models,
                                                  const std::vector<std::string>& ids,
                                                  std::optional<Tier> tier);

// Whether a config's "models" and "tiers" (each empty = all) include `model`.
bool ConfigWantsModel(const LintConfig& config, const GpuModel& model);

Json ModelSummaryJson(const GpuModel& model);

// A diagnostic from a loader's "file[:line:col]: error: message" text.
Diagnostic DiagnosticFromError(const std::string& file, const std::string& error);

RunResult Run(const RunOptions& options, const ModelSet& models,
              const std::vector<const GpuModel*>& selected);

}  // namespace tierlint
