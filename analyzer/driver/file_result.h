// What one input file contributes to a run's report: an entry per variant
// (profile, scores, hazards), its findings and suppressions, whether it failed,
// and the files it included with their hashes. Computed on a worker thread, or
// read back from the result cache, and merged by Run() in file order.
#pragma once

#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "core/json.h"
#include "cost/cost_engine.h"
#include "driver/config.h"
#include "driver/run.h"
#include "findings/suppressions.h"
#include "models/gpu_model.h"
#include "rules/rule.h"

namespace tierlint {

// Everything one input file contributes to the report; computed on a worker
// thread (or read from the cache) and merged in file order.
struct FileResult {
  std::vector<Json> entries;
  std::vector<std::tuple<Finding, std::string, std::string>> findings;  // finding, file, variant
  std::vector<Suppression> suppressions;
  bool bad_input = false;
  std::vector<std::pair<std::string, std::string>> included;  // path, content hash
};

// Analyzes every variant of `file` (the `file_index`-th input), scores it on
// `selected`, and lints it when options.lint: on the GPUs its config chose,
// unless --gpu / --tier chose for every input.
FileResult ProcessFile(const std::string& file, size_t file_index, const RunOptions& options,
                       const ModelSet& models, const std::vector<const GpuModel*>& selected,
                       const std::vector<GpuScore>& baseline_scores, const LintConfig& config);

// A FileResult as a cache entry keeps it, and back (throws on a malformed entry).
// The entries (the bulk: every variant's profile and scores) are moved, not
// copied: FileResultToJson moves them into the JSON, TakeBackEntries returns
// them once it is encoded, and FileResultFromJson takes them from a decoded
// entry.
Json FileResultToJson(FileResult& result);
void TakeBackEntries(Json& json, FileResult& result);
FileResult FileResultFromJson(Json&& json);

}  // namespace tierlint
