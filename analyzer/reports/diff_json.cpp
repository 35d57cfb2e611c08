#include <optional>

#include "reports/diff_formats.h"

namespace tierlint {
namespace {

Json OptionalNumber(const std::optional<double>& value) {
  return value ? Number(*value) : Json(nullptr);
}

const char* FindingKindName(FindingDiff::Kind kind) {
  switch (kind) {
    case FindingDiff::Kind::kNew:
      return "new";
    case FindingDiff::Kind::kFixed:
      return "fixed";
    case FindingDiff::Kind::kMoved:
      return "moved";
  }
  return "new";
}

}  // namespace

Json DiffJson(const ReportDiff& diff) {
  using Kind = InputDiff::Kind;
  Json changes = Json::array(), added = Json::array(), removed = Json::array();
  Json compiling_now = Json::array(), failing_now = Json::array();
  Json new_over_budget = Json::array(), over_budget_now = Json::array();
  for (const InputDiff& input : diff.inputs) {
    if (input.kind == Kind::kAdded) added.push_back(input.label);
    if (input.kind == Kind::kCompilesNow) compiling_now.push_back(input.label);
    if (input.kind == Kind::kFailsNow) failing_now.push_back(input.label);
    if (input.kind == Kind::kRemoved) removed.push_back(input.label);
    if (!input.over_budget.empty())
      new_over_budget.push_back({{"input", input.label}, {"models", input.over_budget}});
    if (!input.over_budget_now.empty())
      over_budget_now.push_back({{"input", input.label}, {"models", input.over_budget_now}});
    for (const CostChange& c : input.changes)
      changes.push_back({{"input", input.label},
                         {"file", input.file},
                         {"model", c.model},
                         {"cycles_before", Number(c.cycles_before)},
                         {"cycles_after", Number(c.cycles_after)},
                         {"percent", Number(c.percent)},
                         {"registers_before", Number(c.registers_before)},
                         {"registers_after", Number(c.registers_after)},
                         {"bound_before", c.bound_before},
                         {"bound_after", c.bound_after},
                         {"budget_share_before", OptionalNumber(c.budget_share_before)},
                         {"budget_share_after", OptionalNumber(c.budget_share_after)},
                         {"regressed", c.regressed}});
  }
  Json findings = Json::array();
  for (const FindingDiff& f : diff.findings) {
    Json entry = {{"kind", FindingKindName(f.kind)},
                  {"rule", f.rule},
                  {"severity", f.severity},
                  {"file", f.file},
                  {"line", f.line}};
    if (f.kind == FindingDiff::Kind::kMoved) entry["old_line"] = f.old_line;
    entry["message"] = f.message;
    entry["models"] = f.models;
    entry["regressed"] = f.regressed;
    findings.push_back(entry);
  }
  Json tiers = Json::array();
  for (const TierSummary& t : diff.tiers)
    tiers.push_back({{"tier", t.tier},
                     {"models", t.models},
                     {"compared", t.compared},
                     {"hurt", t.hurt},
                     {"helped", t.helped},
                     {"total_cycles_before", Number(t.total_before)},
                     {"total_cycles_after", Number(t.total_after)},
                     {"affected_cycles_before", Number(t.affected_before)},
                     {"affected_cycles_after", Number(t.affected_after)}});
  return {{"schema", {{"name", "tierlint-diff"}, {"version", 1}}},
          {"changes", changes},
          {"added", added},
          {"removed", removed},
          {"compiling_now", compiling_now},
          {"failing_now", failing_now},
          {"new_over_budget", new_over_budget},
          {"over_budget_now", over_budget_now},
          {"findings", findings},
          {"models_only_in_old", diff.models_only_in_old},
          {"models_only_in_new", diff.models_only_in_new},
          {"compared",
           {{"files", diff.files_compared},
            {"variants", diff.variants_compared},
            {"models", diff.models_compared}}},
          {"tiers", tiers},
          {"worst_increase_percent", Number(diff.worst_increase_percent)},
          {"fail_above", diff.fail_above >= 0 ? Json(Number(diff.fail_above)) : Json(nullptr)},
          {"fail_on", diff.fail_on.empty() ? Json(nullptr) : Json(diff.fail_on)},
          {"regressed", diff.regressed}};
}

}  // namespace tierlint
