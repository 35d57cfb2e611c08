// Working with finished JSON reports: merging shard reports into the report an
// unsharded run prints, and filtering findings against a baseline report. (Two
// runs compared: reports/report_diff.h.)
#pragma once

#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "core/json.h"
#include "core/result.h"

namespace tierlint {

Result<Json> ReadReport(const std::string& path);

// "file" or "file [VARIANT]": how an input of a report is named in every
// text, table and summary.
std::string InputLabel(const Json& input);

// The diagnostics the run that made `report` printed, in its order: the run's
// own, then each file's, given once per file with a note naming the variants
// when only some of them gave it.
std::vector<Diagnostic> ReportDiagnostics(const Json& report);

// More than the bytes `report` takes as DumpReadable writes it, as a
// reservation (DumpReadable's size_hint): 8 KiB per input entry and per score
// in it, where the corpus' all-models reports average 3.7 KiB per score, per-line
// tables included. A longer shader only makes the string grow once more.
size_t ReportSizeHint(const Json& report);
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

// Drops the findings whose (rule, file, fingerprint) the baseline report has
// on every model they fire on; one that fires on more models now keeps only
// those (its notes and numbers for them only). Returns how many were dropped.
size_t FilterBaselineFindings(Json* report, const Json& baseline);

}  // namespace tierlint
