// Working with finished JSON reports: merging shard reports into the report an
// unsharded run prints, diffing two runs per shader, variant and GPU model, and
// filtering findings against a baseline report.
#pragma once

#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "core/json.h"
#include "core/result.h"

namespace tierlint {

Result<Json> ReadReport(const std::string& path);

// The diagnostics the run that made `report` printed, in its order: the run's
// own, then each file's, given once per file with a note naming the variants
// when only some of them gave it.
std::vector<Diagnostic> ReportDiagnostics(const Json& report);
// The part of ReportDiagnostics that the inputs gave (compile errors, missing
// includes), without the run's own.
std::vector<Diagnostic> InputDiagnostics(const Json& report);

// True when the run that made `report` exited 2: an input failed, or the run
// itself reported an error (a missing input, a bad config).
bool ReportHasFailures(const Json& report);

struct MergeOptions {
  bool allow_missing_shards = false;  // else a missing shard is an error
};

// The reports of `--shard K/N` runs (`names`: the files they came from, for
// messages) as the one report the unsharded run prints, byte-identical to it
// when the shards are all there. An error naming the files when they are not
// the shards of one run: a shard given twice, different N, a report made
// without --shard among them, different options, inputs, models or tool
// versions; a missing shard too unless allowed, then a line in `warnings`.
Result<Json> MergeReports(const std::vector<Json>& shards, const std::vector<std::string>& names,
                          const MergeOptions& options, std::vector<std::string>* warnings);

struct DiffOptions {
  // `--fail-above PCT`: a cost that grows by more than PCT percent is a
  // regression; so are a shader new in the later report (or compiling only
  // there) over a model's tier budget and a shader that compiled before and
  // fails now. Negative: no threshold (nothing is a regression).
  double fail_above = -1;
};

struct ReportDiff {  // NOLINT(bugprone-exception-escape): nlohmann::json members
  // {"changes": [...], "added": [...], "removed": [...], "new_over_budget":
  // [...], "failing_now": [...], "models_only_in_old": [...],
  // "models_only_in_new": [...], "regressed": N, ...}
  Json json;
  // The models only one report has, one line per change (those over the
  // threshold marked), the added and removed shaders, then a closing line.
  std::string text;
  double worst_increase_percent = 0;
  size_t regressed = 0;  // with a threshold: the regressions, as DiffOptions says
};
// Per input (file and variant) and model both reports have: the change in
// longest-path cycles and peak registers.
ReportDiff DiffReports(const Json& old_report, const Json& new_report,
                       const DiffOptions& options = {});

// Drops the findings whose (rule, file, fingerprint) the baseline report has
// on every model they fire on; one that fires on more models now keeps only
// those (its notes and numbers for them only). Returns how many were dropped.
size_t FilterBaselineFindings(Json* report, const Json& baseline);

}  // namespace tierlint
