#include "reports/report_tools.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "core/diagnostic_json.h"
#include "core/file_io.h"
#include "core/format.h"
#include "findings/finding_set.h"
#include "findings/variant_notes.h"
#include "reports/profile_json.h"

namespace tierlint {

Result<Json> ReadReport(const std::string& path) {
  // Parsed as it streams in (not core/file_io's ReadFile): a report can be
  // large, and a read error (a folder given as the report) is an exception
  // the message below names.
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": error: cannot read the report"};
  try {
    Json j = Json::parse(in);
    if (!j.is_object() || !j.contains("schema") ||
        j["schema"].value("name", "") != "tierlint-report")
      return Error{path + ": error: not a tierlint JSON report (schema.name != tierlint-report)"};
    return j;
  } catch (const std::exception& e) {
    return Error{path + ": error: malformed JSON report: " + e.what()};
  }
}

namespace {

// A saved report may have been edited by hand: a malformed diagnostic is
// skipped rather than thrown across the library's boundary.
std::vector<Diagnostic> DiagnosticsOf(const Json& list) {
  std::vector<Diagnostic> out;
  if (!list.is_array()) return out;
  for (const Json& d : list) {
    try {
      out.push_back(DiagnosticFromJson(d));
    } catch (const std::exception&) {
    }
  }
  return out;
}

}  // namespace

std::vector<Diagnostic> ReportDiagnostics(const Json& report) {
  std::vector<Diagnostic> out = DiagnosticsOf(report.value("diagnostics", Json::array()));
  for (Diagnostic& diagnostic : InputDiagnostics(report)) out.push_back(std::move(diagnostic));
  return out;
}

std::vector<Diagnostic> InputDiagnostics(const Json& report) {
  std::vector<Diagnostic> out;
  const Json inputs = report.value("inputs", Json::array());
  for (size_t begin = 0; begin < inputs.size();) {
    // One file's variants are consecutive entries.
    size_t end = begin + 1;
    while (end < inputs.size() &&
           inputs[end].value("file_index", 0) == inputs[begin].value("file_index", 0) &&
           inputs[end].value("file", "") == inputs[begin].value("file", ""))
      ++end;
    std::vector<std::pair<std::string, std::vector<Diagnostic>>> per_variant;
    for (size_t i = begin; i < end; ++i)
      per_variant.emplace_back(inputs[i].value("variant", Json::object()).value("name", ""),
                               DiagnosticsOf(inputs[i].value("diagnostics", Json::array())));
    for (Diagnostic& diagnostic : DiagnosticsOnce(per_variant))
      out.push_back(std::move(diagnostic));
    begin = end;
  }
  return out;
}

bool ReportHasFailures(const Json& report) {
  for (const Json& input : report.value("inputs", Json::array()))
    if (input.value("status", "ok") != "ok") return true;
  return HasErrors(DiagnosticsOf(report.value("diagnostics", Json::array())));
}

namespace {

std::string ShardName(const Json& shard) {
  return std::to_string(shard.value("index", 0)) + "/" + std::to_string(shard.value("count", 0));
}

// Whether `reports` are the shards of one run; an error naming the files if not.
Result<bool> CheckShardSet(const std::vector<Json>& reports, const std::vector<std::string>& names,
                           const MergeOptions& options, std::vector<std::string>* warnings) {
  auto name = [&](size_t i) {
    return i < names.size() ? names[i] : "report " + std::to_string(i + 1);
  };
  const Json& first = reports.front();
  for (size_t i = 1; i < reports.size(); ++i) {
    const Json& r = reports[i];
    if (r.value("tool", Json()) != first.value("tool", Json()))
      return Error{name(i) + " and " + name(0) + " were made by different tool versions"};
    if (r.value("models", Json()) != first.value("models", Json()))
      return Error{name(i) + " and " + name(0) + " were made with different GPU models"};
    if (r.value("baseline", Json()) != first.value("baseline", Json()))
      return Error{name(i) + " and " + name(0) + " were made with different --baseline shaders"};
  }
  // Reports made without --shard (or with --shard 1/1) are whole runs: one
  // merges to itself, two would count their shared inputs twice.
  std::vector<size_t> sharded, whole;
  for (size_t i = 0; i < reports.size(); ++i)
    (reports[i].contains("shard") ? sharded : whole).push_back(i);
  if (!whole.empty() && !sharded.empty())
    return Error{name(whole.front()) + " was made without --shard but " + name(sharded.front()) +
                 " is shard " + ShardName(reports[sharded.front()]["shard"]) +
                 ": merge combines the --shard K/N reports of one run"};
  if (whole.size() > 1)
    return Error{name(whole[0]) + " and " + name(whole[1]) +
                 " were made without --shard: merge combines the --shard K/N reports of one run"};
  if (sharded.empty()) return true;
  const Json& shard0 = first["shard"];
  const int count = shard0.value("count", 0);
  std::map<int, size_t> by_index;
  for (size_t i = 0; i < reports.size(); ++i) {
    const Json& shard = reports[i]["shard"];
    if (shard.value("count", 0) != count)
      return Error{name(i) + " is shard " + ShardName(shard) + " but " + name(0) + " is shard " +
                   ShardName(shard0) + ": the shards of one run have the same N"};
    if (shard.value("run", "") != shard0.value("run", ""))
      return Error{name(i) + " and " + name(0) +
                   " were made with different options or inputs (paths, -D, -I, --variant, "
                   "--config, lint or analyze...): they are not shards of one run"};
    auto [it, inserted] = by_index.emplace(shard.value("index", 0), i);
    if (!inserted)
      return Error{name(it->second) + " and " + name(i) + " are both shard " + ShardName(shard) +
                   (name(it->second) == name(i) ? " (the same file given twice)" : "")};
  }
  std::string missing;
  int missing_count = 0;
  for (int k = 1; k <= count; ++k)
    if (!by_index.count(k)) {
      missing += (missing.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(count);
      ++missing_count;
    }
  if (missing_count > 0) {
    const std::string what = (missing_count == 1 ? "shard " : "shards ") + missing + " missing";
    if (!options.allow_missing_shards)
      return Error{what + " (" + std::to_string(by_index.size()) + " of " + std::to_string(count) +
                   " given); pass --allow-missing-shards to merge the others"};
    if (warnings) warnings->push_back(what + ": the merged report lacks their inputs");
  }
  return true;
}

}  // namespace

Result<Json> MergeReports(const std::vector<Json>& shards, const std::vector<std::string>& names,
                          const MergeOptions& options, std::vector<std::string>* warnings) {
  if (shards.empty()) return Error{"merge needs at least one report"};
  auto checked = CheckShardSet(shards, names, options, warnings);
  if (!checked) return Error{checked.error()};
  const Json& first = shards.front();
  Json merged;
  merged["schema"] = first["schema"];
  merged["tool"] = first["tool"];
  merged["models"] = first["models"];
  if (first.contains("baseline")) merged["baseline"] = first["baseline"];
  std::vector<Json> inputs;
  // Every shard gives the run's own diagnostics (a missing input, a bad config):
  // once each, in the order an unsharded run gives them.
  Json diagnostics = Json::array();
  for (const Json& shard : shards)
    for (const Json& d : shard.value("diagnostics", Json::array()))
      if (std::find(diagnostics.begin(), diagnostics.end(), d) == diagnostics.end())
        diagnostics.push_back(d);
  if (!diagnostics.empty()) merged["diagnostics"] = diagnostics;
  bool any_findings = false;
  FindingSet findings;
  std::vector<std::string> model_order;
  for (const Json& m : first["models"]) model_order.push_back(m["id"].get<std::string>());
  for (const Json& shard : shards) {
    for (const Json& input : shard["inputs"]) inputs.push_back(input);
    if (shard.contains("findings")) {
      any_findings = true;
      for (const Json& f : shard["findings"]) findings.AddRendered(f);
    }
  }
  std::stable_sort(inputs.begin(), inputs.end(), [](const Json& a, const Json& b) {
    return std::make_tuple(a.value("file_index", 0), a["variant"].value("index", 0)) <
           std::make_tuple(b.value("file_index", 0), b["variant"].value("index", 0));
  });
  merged["inputs"] = inputs;
  if (any_findings) merged["findings"] = findings.ToJson(model_order);
  return merged;
}

namespace {

std::string Label(const Json& input) {
  std::string label = input["file"].get<std::string>();
  const std::string variant = input["variant"]["name"].get<std::string>();
  if (!variant.empty()) label += " [" + variant + "]";
  return label;
}

}  // namespace

ReportDiff DiffReports(const Json& old_report, const Json& new_report) {
  ReportDiff diff;
  std::map<std::string, const Json*> old_inputs, new_inputs;
  for (const Json& i : old_report["inputs"]) old_inputs[Label(i)] = &i;
  for (const Json& i : new_report["inputs"]) new_inputs[Label(i)] = &i;
  Json changes = Json::array(), added = Json::array(), removed = Json::array();
  for (const auto& [label, input] : new_inputs) {
    auto old = old_inputs.find(label);
    if (old == old_inputs.end()) {
      added.push_back(label);
      diff.text += "added: " + label + "\n";
      continue;
    }
    if (!input->contains("gpus") || !old->second->contains("gpus")) continue;
    std::map<std::string, const Json*> old_gpus;
    for (const Json& g : (*old->second)["gpus"]) old_gpus[g["id"].get<std::string>()] = &g;
    for (const Json& g : (*input)["gpus"]) {
      auto og = old_gpus.find(g["id"].get<std::string>());
      if (og == old_gpus.end()) continue;
      const double before = (*og->second)["cycles"]["longest"]["total"].get<double>();
      const double after = g["cycles"]["longest"]["total"].get<double>();
      const double reg_before = (*og->second)["registers"]["peak"].get<double>();
      const double reg_after = g["registers"]["peak"].get<double>();
      if (before == after && reg_before == reg_after) continue;
      const double percent = before > 0 ? 100.0 * (after - before) / before : 0;
      diff.worst_increase_percent = std::max(diff.worst_increase_percent, percent);
      changes.push_back({{"input", label},
                         {"model", g["id"]},
                         {"cycles_before", Number(before)},
                         {"cycles_after", Number(after)},
                         {"percent", Number(percent)},
                         {"registers_before", Number(reg_before)},
                         {"registers_after", Number(reg_after)}});
      diff.text += label + " on " + g["id"].get<std::string>() + ": " + FormatFixed(before, 2) +
                   " -> " + FormatFixed(after, 2) + " cycles (" + (percent >= 0 ? "+" : "") +
                   FormatFixed(percent, 1) + "%), registers " + FormatFixed(reg_before, 0) +
                   " -> " + FormatFixed(reg_after, 0) + "\n";
    }
  }
  for (const auto& [label, input] : old_inputs)
    if (!new_inputs.count(label)) {
      removed.push_back(label);
      diff.text += "removed: " + label + "\n";
    }
  if (diff.text.empty()) diff.text = "no cost changes\n";
  diff.json = {{"changes", changes},
               {"added", added},
               {"removed", removed},
               {"worst_increase_percent", Number(diff.worst_increase_percent)}};
  return diff;
}

size_t FilterBaselineFindings(Json* report, const Json& baseline) {
  if (!report->contains("findings")) return 0;
  std::set<std::tuple<std::string, std::string, std::string>> known;
  for (const Json& f : baseline.value("findings", Json::array()))
    known.insert({f.value("rule", ""), f.value("file", ""), f.value("fingerprint", "")});
  Json kept = Json::array();
  size_t dropped = 0;
  for (const Json& f : (*report)["findings"]) {
    if (known.count({f["rule"].get<std::string>(), f["file"].get<std::string>(),
                     f["fingerprint"].get<std::string>()}))
      ++dropped;
    else
      kept.push_back(f);
  }
  (*report)["findings"] = kept;
  return dropped;
}

}  // namespace tierlint
