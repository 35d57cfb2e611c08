#include "reports/report_diff.h"

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

#include "core/diagnostic.h"
#include "reports/report_tools.h"

namespace tierlint {
namespace {

std::vector<std::string> ModelIds(const Json& report) {
  std::vector<std::string> ids;
  for (const Json& m : report.value("models", Json::array())) ids.push_back(m.value("id", ""));
  return ids;
}

// The ids in `ids` that `others` lacks, in the order of `ids`.
std::vector<std::string> Missing(const std::vector<std::string>& ids,
                                 const std::vector<std::string>& others) {
  std::vector<std::string> missing;
  for (const std::string& id : ids)
    if (std::find(others.begin(), others.end(), id) == others.end()) missing.push_back(id);
  return missing;
}

bool OverItsBudget(const Json& gpu) {
  const Json& budget = gpu.value("budget", Json(nullptr));
  return budget.is_object() && !budget.value("pass", true);
}

// The models whose tier budget the input's scores exceed, in report order.
std::vector<std::string> OverBudget(const Json& input) {
  std::vector<std::string> models;
  for (const Json& g : ArrayMember(input, "gpus"))
    if (OverItsBudget(g)) models.push_back(g["id"].get<std::string>());
  return models;
}

std::optional<double> BudgetShare(const Json& gpu) {
  const Json& budget = gpu.value("budget", Json(nullptr));
  if (!budget.is_object() || !budget.contains("frame_share") || !budget["frame_share"].is_number())
    return std::nullopt;
  return budget["frame_share"].get<double>();
}

int SeverityRank(const std::string& name) {
  const std::optional<Severity> severity = ParseSeverity(name);
  return severity ? static_cast<int>(*severity) : -1;
}

using FindingKey = std::tuple<std::string, std::string, std::string>;  // rule, file, fingerprint

FindingKey KeyOf(const Json& finding) {
  return {finding.value("rule", ""), finding.value("file", ""), finding.value("fingerprint", "")};
}

FindingDiff FindingOf(FindingDiff::Kind kind, const Json& finding) {
  FindingDiff diff;
  diff.kind = kind;
  diff.rule = finding.value("rule", "");
  diff.severity = finding.value("severity", "");
  diff.file = finding.value("file", "");
  diff.message = finding.value("message", "");
  diff.line = finding.value("line", 0);
  for (const Json& m : finding.value("models", Json::array()))
    if (m.is_string()) diff.models.push_back(m.get<std::string>());
  return diff;
}

// New, fixed and moved findings, when both reports have findings (a lint run;
// an analyze run has none, which is not "all fixed").
std::vector<FindingDiff> DiffFindings(const Json& old_report, const Json& new_report,
                                      const std::string& fail_on) {
  std::vector<FindingDiff> out;
  if (!old_report.contains("findings") || !new_report.contains("findings")) return out;
  std::map<FindingKey, const Json*> old_findings, new_findings;
  for (const Json& f : old_report["findings"]) old_findings.emplace(KeyOf(f), &f);
  for (const Json& f : new_report["findings"]) new_findings.emplace(KeyOf(f), &f);
  const int gate = fail_on.empty() || fail_on == "never" ? -1 : SeverityRank(fail_on);
  for (const auto& [key, finding] : new_findings) {
    auto old = old_findings.find(key);
    if (old == old_findings.end()) {
      FindingDiff added = FindingOf(FindingDiff::Kind::kNew, *finding);
      added.regressed = gate >= 0 && SeverityRank(added.severity) >= gate;
      out.push_back(added);
    } else if (old->second->value("line", 0) != finding->value("line", 0)) {
      FindingDiff moved = FindingOf(FindingDiff::Kind::kMoved, *finding);
      moved.old_line = old->second->value("line", 0);
      out.push_back(moved);
    }
  }
  for (const auto& [key, finding] : old_findings)
    if (!new_findings.count(key)) out.push_back(FindingOf(FindingDiff::Kind::kFixed, *finding));
  std::stable_sort(out.begin(), out.end(), [](const FindingDiff& a, const FindingDiff& b) {
    return std::tie(a.file, a.line, a.rule) < std::tie(b.file, b.line, b.rule);
  });
  return out;
}

}  // namespace

ReportDiff DiffReports(const Json& old_report, const Json& new_report, const DiffOptions& options) {
  ReportDiff diff;
  diff.fail_above = options.fail_above;
  diff.fail_on = options.fail_on == "never" ? "" : options.fail_on;
  const bool gated = options.fail_above >= 0;
  // What counts as slower or faster in the helped/hurt counts: the gate's
  // threshold, any change without one.
  const double threshold = gated ? options.fail_above : 0;
  std::map<std::string, const Json*> old_inputs, new_inputs;
  for (const Json& i : old_report["inputs"]) old_inputs[InputLabel(i)] = &i;
  for (const Json& i : new_report["inputs"]) new_inputs[InputLabel(i)] = &i;
  // A model in one report only has nothing to compare with: said, not skipped
  // silently (the later run may have dropped the GPU a regression was on).
  const std::vector<std::string> old_models = ModelIds(old_report);
  const std::vector<std::string> new_models = ModelIds(new_report);
  diff.models_only_in_old = Missing(old_models, new_models);
  diff.models_only_in_new = Missing(new_models, old_models);
  std::map<std::string, std::string> tier_of;
  for (const Json& m : new_report.value("models", Json::array()))
    if (std::find(old_models.begin(), old_models.end(), m.value("id", "")) != old_models.end())
      tier_of[m.value("id", "")] = m.value("tier", "");
  diff.models_compared = tier_of.size();
  std::map<std::string, TierSummary> tiers;
  for (const auto& [model, tier] : tier_of) {
    tiers[tier].tier = tier;
    ++tiers[tier].models;
  }
  std::set<std::string> old_files, compared_files;
  for (const auto& [label, input] : old_inputs)
    old_files.insert((*input)["file"].get<std::string>());
  for (const auto& [label, input] : new_inputs) {
    InputDiff entry;
    entry.label = label;
    entry.file = (*input)["file"].get<std::string>();
    if (old_files.count(entry.file)) compared_files.insert(entry.file);
    auto old = old_inputs.find(label);
    const bool has_cost = input->contains("gpus");
    const bool had_cost = old != old_inputs.end() && old->second->contains("gpus");
    // A shader with no earlier cost (new, or compiling only now) regresses when
    // it is over a budget: a pull request that adds a too-slow shader fails as
    // one that slows an existing shader down does.
    if (old == old_inputs.end() || (!had_cost && has_cost)) {
      entry.kind =
          old == old_inputs.end() ? InputDiff::Kind::kAdded : InputDiff::Kind::kCompilesNow;
      entry.over_budget = OverBudget(*input);
      entry.regressed = gated && !entry.over_budget.empty();
      diff.inputs.push_back(entry);
      continue;
    }
    if (had_cost && !has_cost) {
      entry.kind = InputDiff::Kind::kFailsNow;
      entry.regressed = gated;
      diff.inputs.push_back(entry);
      continue;
    }
    if (!has_cost) continue;
    ++diff.variants_compared;
    std::map<std::string, const Json*> old_gpus;
    for (const Json& g : (*old->second)["gpus"]) old_gpus[g["id"].get<std::string>()] = &g;
    for (const Json& g : (*input)["gpus"]) {
      auto og = old_gpus.find(g["id"].get<std::string>());
      if (og == old_gpus.end()) continue;
      const Json& was = *og->second;
      CostChange change;
      change.model = g["id"].get<std::string>();
      change.cycles_before = was["cycles"]["longest"]["total"].get<double>();
      change.cycles_after = g["cycles"]["longest"]["total"].get<double>();
      change.registers_before = was["registers"]["peak"].get<double>();
      change.registers_after = g["registers"]["peak"].get<double>();
      TierSummary& tier = tiers[tier_of[change.model]];
      ++tier.compared;
      tier.total_before += change.cycles_before;
      tier.total_after += change.cycles_after;
      if (!OverItsBudget(was) && OverItsBudget(g)) entry.over_budget_now.push_back(change.model);
      if (change.cycles_before == change.cycles_after &&
          change.registers_before == change.registers_after)
        continue;
      change.percent =
          change.cycles_before > 0
              ? 100.0 * (change.cycles_after - change.cycles_before) / change.cycles_before
              : 0;
      change.bound_before = was.value("bound", "");
      change.bound_after = g.value("bound", "");
      change.budget_share_before = BudgetShare(was);
      change.budget_share_after = BudgetShare(g);
      change.regressed = gated && change.percent > options.fail_above;
      diff.worst_increase_percent = std::max(diff.worst_increase_percent, change.percent);
      diff.regressed += change.regressed;
      if (change.cycles_before != change.cycles_after) {
        tier.affected_before += change.cycles_before;
        tier.affected_after += change.cycles_after;
      }
      tier.hurt += change.percent > threshold;
      tier.helped += change.percent < -threshold;
      entry.changes.push_back(change);
    }
    if (!entry.changes.empty() || !entry.over_budget_now.empty()) diff.inputs.push_back(entry);
  }
  for (const auto& [label, input] : old_inputs)
    if (!new_inputs.count(label)) {
      InputDiff entry;
      entry.kind = InputDiff::Kind::kRemoved;
      entry.label = label;
      entry.file = (*input)["file"].get<std::string>();
      diff.inputs.push_back(entry);
    }
  for (const InputDiff& entry : diff.inputs) diff.regressed += entry.regressed;
  diff.files_compared = compared_files.size();
  for (const char* name : {"low", "mid", "high"})
    if (tiers.count(name)) diff.tiers.push_back(tiers[name]);
  diff.findings = DiffFindings(old_report, new_report, diff.fail_on);
  for (const FindingDiff& finding : diff.findings) diff.regressed += finding.regressed;
  return diff;
}

}  // namespace tierlint
