#include "driver/file_result.h"

#include <algorithm>
#include <utility>

#include "analyses/coverage_annotation.h"
#include "core/diagnostic_json.h"
#include "core/file_io.h"
#include "core/hash.h"
#include "cost/gpu_support.h"
#include "driver/file_variants.h"
#include "driver/model_selection.h"
#include "findings/finding_set.h"
#include "reports/profile_json.h"
#include "reports/score_json.h"

namespace tierlint {
namespace {

// The tier's budget with the config's "budgets" overrides for that tier.
TierBudget BudgetFor(const ModelSet& models, Tier tier, const LintConfig& config) {
  TierBudget budget = models.budget(tier);
  auto override_it = config.budgets.find(TierName(tier));
  if (override_it != config.budgets.end()) {
    const BudgetOverride& o = override_it->second;
    if (o.width) budget.width = {*o.width, config.path, "estimated", "user budget"};
    if (o.height) budget.height = {*o.height, config.path, "estimated", "user budget"};
    if (o.fps) budget.fps = {*o.fps, config.path, "estimated", "user budget"};
    if (o.overdraw) budget.overdraw = {*o.overdraw, config.path, "estimated", "user budget"};
  }
  return budget;
}

// The share of the screen `file` covers and where that was said: its own
// `tierlint: coverage(...)` comment, else the config's first matching
// "coverage" glob (the comment is about this one shader, the glob about a
// folder of them), else nothing (the whole screen is assumed).
struct DeclaredCoverage {
  double share = 1.0;
  std::string source;
};

DeclaredCoverage CoverageOf(const std::string& file, const CoverageAnnotation& inline_coverage,
                            const LintConfig& config) {
  if (inline_coverage.share) {
    const SourceLocation& at = inline_coverage.location;
    return {*inline_coverage.share,
            at.file + ":" + std::to_string(at.line) + ":" + std::to_string(at.column)};
  }
  if (std::optional<ConfigCoverage> c = CoverageFor(config, file))
    return {c->share, config.path + ": coverage \"" + c->glob + "\""};
  return {};
}

}  // namespace

Json FileResultToJson(FileResult& r) {
  Json j;
  j["entries"] = std::move(r.entries);
  Json findings = Json::array();
  for (const auto& [f, file, variant] : r.findings)
    findings.push_back({{"finding", FindingToJson(f)}, {"file", file}, {"variant", variant}});
  j["findings"] = std::move(findings);
  Json suppressions = Json::array();
  for (const Suppression& s : r.suppressions) suppressions.push_back(SuppressionToJson(s));
  j["suppressions"] = std::move(suppressions);
  j["bad_input"] = r.bad_input;
  Json included = Json::array();
  for (const auto& [path, hash] : r.included) included.push_back({path, hash});
  j["included"] = std::move(included);
  return j;
}

void TakeBackEntries(Json& json, FileResult& r) {
  r.entries = std::move(json["entries"].get_ref<Json::array_t&>());
}

FileResult FileResultFromJson(Json&& j) {
  FileResult r;
  r.entries = std::move(j.at("entries").get_ref<Json::array_t&>());
  for (const Json& f : j.at("findings"))
    r.findings.emplace_back(FindingFromJson(f.at("finding")), f.at("file").get<std::string>(),
                            f.at("variant").get<std::string>());
  for (const Json& s : j.at("suppressions")) r.suppressions.push_back(SuppressionFromJson(s));
  r.bad_input = j.at("bad_input").get<bool>();
  for (const Json& i : j.at("included"))
    r.included.emplace_back(i.at(0).get<std::string>(), i.at(1).get<std::string>());
  return r;
}

FileResult ProcessFile(const std::string& file, size_t file_index, const RunOptions& options,
                       const ModelSet& models, const std::vector<const GpuModel*>& selected,
                       const std::vector<GpuScore>& baseline_scores, const LintConfig& config) {
  FileResult result;
  std::vector<AnalyzedInput> variants = AnalyzeFileVariants(file, options, config);
  // Every variant has the same source: its coverage comment is read once.
  std::optional<DeclaredCoverage> coverage;
  std::vector<std::string> included;
  bool suppressions_read = false;
  for (size_t v = 0; v < variants.size(); ++v) {
    AnalyzedInput& input = variants[v];
    if (input.status != InputStatus::kOk) result.bad_input = true;
    for (const std::string& inc : input.included_files)
      if (std::find(included.begin(), included.end(), inc) == included.end())
        included.push_back(inc);
    Json j = ObjectWithRoom(12);
    j["file"] = input.file;
    j["file_index"] = file_index;
    j["stage"] = StageName(input.stage);
    j["language"] = LanguageToJson(input.language);
    j["status"] = InputStatusName(input.status);
    j["variant"] = {{"name", input.variant_name}, {"index", v}, {"defines", input.variant_defines}};
    if (input.analysis && !coverage) {
      CoverageAnnotation annotation = ParseCoverageComment(input.source, input.file);
      coverage = CoverageOf(input.file, annotation, config);
      for (Diagnostic& d : annotation.problems) input.diagnostics.push_back(std::move(d));
    }
    j["diagnostics"] = DiagnosticsJson(input.diagnostics);
    if (input.identical_to >= 0)
      j["identical_to"] = {{"file", input.file},
                           {"variant", variants[input.identical_to].variant_name}};
    if (input.analysis) {
      input.analysis->set_user_ranges(config.ranges);
      if (options.lint && !suppressions_read) {
        suppressions_read = true;
        for (Suppression& s : ParseSuppressions(input.source, input.file))
          result.suppressions.push_back(std::move(s));
      }
      j["profile"] = ProfileToJson(*input.analysis);
      Json gpus = Json::array();
      std::vector<GpuScore> scores;
      for (size_t i = 0; i < selected.size(); ++i) {
        const GpuModel& m = *selected[i];
        TierBudget budget = BudgetFor(models, m.tier, config);
        budget.coverage = coverage->share;
        budget.coverage_source = coverage->source;
        GpuScore score = ScoreOnModel(*input.analysis, m, budget);
        score.unsupported = UnsupportedReason(m, input.language, *input.analysis);
        Json s = ScoreToJson(score, input.file);
        if (!baseline_scores.empty() && baseline_scores[i].stage == score.stage)
          s["percent_of_baseline"] = Number(PercentOfBaseline(score, baseline_scores[i]));
        gpus.push_back(std::move(s));
        scores.push_back(std::move(score));
      }
      j["gpus"] = std::move(gpus);
      j["hazards"] = HazardsToJson(*input.analysis, selected);
      if (options.lint) {
        // The rules judge the GPUs this input's config chose (the run scores
        // the union of every input's choice), unless --gpu / --tier chose.
        std::vector<const GpuModel*> judged;
        std::vector<GpuScore> judged_scores;
        for (size_t i = 0; i < selected.size(); ++i)
          if (options.models_from_command_line || ConfigWantsModel(config, *selected[i])) {
            judged.push_back(selected[i]);
            judged_scores.push_back(scores[i]);
          }
        for (Finding& f : RunRules(*input.analysis, input, judged, judged_scores, config.rules))
          result.findings.emplace_back(std::move(f), input.file, input.variant_name);
      }
      // The analysis is dropped here: only the JSON entry is kept (memory stays
      // flat however many variants a file has).
      input.analysis.reset();
    }
    result.entries.push_back(std::move(j));
  }
  for (const std::string& path : included) {
    const std::optional<std::string> bytes = ReadFile(path);
    result.included.emplace_back(path, bytes ? HashHex(*bytes) : "");
  }
  return result;
}

}  // namespace tierlint
