// A whole run: inputs -> analyses -> scores on every selected GPU model ->
// rules -> findings -> the JSON report that every output format (text, JSON,
// per-model files, SARIF, HTML) is rendered from. The report is the contract:
// docs/schema/report.schema.json.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/diagnostic.h"
#include "core/json.h"
#include "driver/config.h"
#include "driver/inputs.h"
#include "driver/model_selection.h"
#include "models/gpu_model.h"

namespace tierlint {

// Where a run's whole answer is cached, and what it must match: `slot` names
// the run (build, models, options, configs, the input paths), `digest` also
// has every input's bytes. One answer per slot is kept, so an edited tree
// replaces its last answer instead of adding one.
struct AnswerKey {
  std::string slot;
  std::string digest;
};

// The input files of a run, each with the config that applies to it: the
// folders walked and the configs found once, for choosing the GPUs and for
// the run itself.
struct ResolvedInputs {
  std::vector<std::string> files;
  // Distinct configs in the order inputs first use them, the built-in default
  // standing for inputs that have none (and alone when there is no input).
  std::vector<LintConfig> configs;
  std::vector<size_t> config_of_file;   // index into configs, per file
  std::vector<Diagnostic> diagnostics;  // missing paths, folders without shaders
  // Each config that could not be loaded: its path and what its loader said
  // ("file:line:col: error: ..."). Its files are judged with the defaults.
  std::vector<std::pair<std::string, std::string>> config_errors;
};

// Walks `paths` (driver/inputs.h CollectInputs) and gives each file
// `config` when set (--config), else the nearest .tierlint.json above it.
ResolvedInputs ResolveInputs(const std::vector<std::string>& paths,
                             const std::vector<std::string>& excludes,
                             const std::optional<LintConfig>& config, bool stage_given = false);

struct RunOptions {
  std::vector<std::string> paths;
  std::vector<std::string> excludes;  // --exclude globs (driver/inputs.h)
  // The files and their configs, when the caller resolved them already
  // (driver/run_plan.h does, to choose the GPUs); else Run() resolves `paths`.
  std::optional<ResolvedInputs> inputs;
  InputOptions input;
  std::string baseline_file;              // --baseline: costs relative to this shader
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

// (nlohmann::json members: their constructors are not noexcept.)
struct RunResult {  // NOLINT(bugprone-exception-escape)
  Json report;
  bool bad_input = false;        // an input failed: exit status 2
  bool baseline_failed = false;  // --baseline cannot be analyzed: nothing else was
  // To print on stderr: the run's own, then each file's once (with the
  // variants that gave it), in input order, as ReportDiagnostics(report) gives
  // them; when the baseline failed, the run's own only.
  std::vector<Diagnostic> diagnostics;
  // The key under which the output rendered from this run may be cached
  // (driver/answer_cache.h): set when a cache is in use and every input's
  // result is cacheable (read, no crash or time-out, no run diagnostics).
  std::optional<AnswerKey> answer_key;
  std::vector<std::pair<std::string, std::string>> included;  // path, content hash
};

RunResult Run(const RunOptions& options, const ModelSet& models,
              const std::vector<const GpuModel*>& selected);

// The answer key Run() would give now, from reading and hashing the inputs
// alone (options.inputs resolved, as driver/run_plan.h does); nullopt when it
// would give none. Equal keys mean equal reports: same build, models,
// options, configs and input bytes (included files are checked apart).
std::optional<AnswerKey> RunAnswerKey(const RunOptions& options, const ModelSet& models,
                                      const std::vector<const GpuModel*>& selected);

}  // namespace tierlint
