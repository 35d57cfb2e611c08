// From what a user asked (the command line, a test, an editor) to a run ready
// to start: the models loaded, each input's config found once, the GPUs
// chosen, the isolated compiler started. The CLI only parses flags into a
// RunRequest and prints what comes back.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/result.h"
#include "driver/run.h"
#include "frontend/isolated_compiler.h"
#include "models/gpu_model.h"

namespace tierlint {

struct RunRequest {
  std::vector<std::string> paths;
  std::vector<std::string> excludes;
  InputOptions input;
  std::vector<std::string> gpu_ids;  // --gpu ("a, b": spaces are trimmed)
  std::optional<Tier> tier;          // --tier
  std::string models_dir;            // --models: extra or overriding model files
  std::string config_file;           // --config: one config for every input
  std::string baseline_file;         // --baseline: the shader that costs 100%
  std::vector<std::string> variant_axes;
  size_t max_variants = 256;
  bool lint = false;
  size_t jobs = 0;              // 0 = the machine's cores
  double timeout_seconds = 20;  // one input's compile time in the isolated worker
  std::string cache_dir;        // "" = no cache
  size_t shard_index = 0, shard_count = 1;
  std::function<void(size_t done, size_t total, const std::string& file)> progress;
};

struct RunPlan {
  ModelSet models;
  std::vector<const GpuModel*> selected;
  RunOptions options;                           // with the inputs resolved
  std::string fail_on;                          // the first input's config "fail_on"
  std::unique_ptr<CompilerPool> compiler_pool;  // compile crashes and hangs stay in it
  std::vector<std::string> warnings;            // to print; the run goes on
};

// The plan, or the line to print when the request cannot run: models that do
// not load, a config that does not load or chooses no GPU, an unknown GPU id,
// a JSON report given as --baseline. Call before the process starts threads
// (the compiler pool forks).
Result<std::unique_ptr<RunPlan>> PlanRun(const RunRequest& request);

// RunPlan's run.
inline RunResult Run(const RunPlan& plan) { return Run(plan.options, plan.models, plan.selected); }
inline std::optional<AnswerKey> RunAnswerKey(const RunPlan& plan) {
  return RunAnswerKey(plan.options, plan.models, plan.selected);
}

}  // namespace tierlint
