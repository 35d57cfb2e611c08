// Two JSON reports compared per shader, variant and GPU model: the one diff
// computation that `tierlint diff` renders as text, Markdown (a pull-request
// comment or job summary) and JSON (reports/diff_formats.h).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/json.h"

namespace tierlint {

struct DiffOptions {
  // `--fail-above PCT`: a cost that grows by more than PCT percent is a
  // regression; so are a shader new in the later report (or compiling only
  // there) over a model's tier budget and a shader that compiled before and
  // fails now. Negative: no threshold (nothing is a regression).
  double fail_above = -1;
  // `--fail-on SEVERITY` ("error", "warning", "note"; empty or "never": off): a
  // finding the later report has and the earlier one does not, at this
  // severity or above, is a regression too.
  std::string fail_on;
};

// One variant on one GPU model both reports have, whose cycles or registers
// changed.
struct CostChange {
  std::string model;
  double cycles_before = 0, cycles_after = 0;
  double percent = 0;  // of cycles_before; 0 when it was 0
  double registers_before = 0, registers_after = 0;
  std::string bound_before, bound_after;  // "alu", "tex", "varying"
  // Needed / available cycles of the model's tier budget (1 = all of it);
  // none when the report has no budget for the stage.
  std::optional<double> budget_share_before, budget_share_after;
  bool regressed = false;  // over --fail-above
};

// A shader variant (`file [VARIANT]`) that differs between the reports.
struct InputDiff {
  enum class Kind { kChanged, kAdded, kCompilesNow, kFailsNow, kRemoved };
  Kind kind = Kind::kChanged;
  std::string label;  // "file" or "file [VARIANT]", the key the reports are matched on
  std::string file;
  std::vector<CostChange> changes;  // kChanged: per model, in the later report's order
  // kAdded, kCompilesNow: the models whose tier budget it exceeds.
  std::vector<std::string> over_budget;
  // kChanged: the models whose budget it met before and exceeds now.
  std::vector<std::string> over_budget_now;
  bool regressed = false;  // kAdded/kCompilesNow over budget, kFailsNow, with a threshold
};

// A finding of one report that the other lacks, or that moved: matched on
// (rule, file, fingerprint), which do not depend on the line number.
struct FindingDiff {
  enum class Kind { kNew, kFixed, kMoved };
  Kind kind = Kind::kNew;
  std::string rule, severity, file, message;
  int line = 0;      // in the later report (kFixed: the earlier one)
  int old_line = 0;  // kMoved: where it was
  std::vector<std::string> models;
  bool regressed = false;  // kNew at or above DiffOptions::fail_on
};

// Helped/hurt counts and cycle totals over the variants of one tier's models
// that both reports cost, as Mesa shader-db's report.py gives them.
struct TierSummary {
  std::string tier;  // "low", "mid", "high"
  size_t models = 0;
  size_t compared = 0;  // variant x model pairs
  size_t hurt = 0;      // slower beyond the threshold (any slowdown without one)
  size_t helped = 0;    // faster beyond the threshold
  double total_before = 0, total_after = 0;        // over every compared pair
  double affected_before = 0, affected_after = 0;  // over the changed pairs only
};

struct ReportDiff {
  std::vector<std::string> models_only_in_old, models_only_in_new;
  std::vector<InputDiff> inputs;      // in label order, removed ones last
  std::vector<FindingDiff> findings;  // new, moved, fixed; each by file, line, rule
  std::vector<TierSummary> tiers;     // low, mid, high: those with a compared model
  size_t files_compared = 0;          // files both reports have
  size_t variants_compared = 0;       // variants both reports cost
  size_t models_compared = 0;
  double fail_above = -1;  // DiffOptions::fail_above
  std::string fail_on;     // DiffOptions::fail_on, "" when off
  double worst_increase_percent = 0;
  size_t regressed = 0;  // the regressions DiffOptions says: the exit status
};

// Per input (file and variant) and model both reports have: the change in
// longest-path cycles, peak registers, bound unit and budget share; the
// inputs only one has; the findings that are new, fixed or moved.
ReportDiff DiffReports(const Json& old_report, const Json& new_report,
                       const DiffOptions& options = {});

}  // namespace tierlint
