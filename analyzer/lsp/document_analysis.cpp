#include "lsp/document_analysis.h"

#include <algorithm>
#include <cmath>

#include "core/format.h"
#include "driver/config.h"
#include "driver/model_selection.h"
#include "driver/run.h"

namespace tierlint {
namespace {

// What the report's per-line counts say a line issues (profile.lines).
LineWork WorkOf(const Json& line) {
  LineWork work;
  const Json& alu = line.at("alu");
  work.simple = alu.value("simple", 0.0);
  work.complex = alu.value("complex", 0.0);
  work.vector_instructions = alu.value("vector_instructions", 0.0);
  work.tex = line.value("tex", 0.0);
  return work;
}

PipeTotals TotalsOf(const Json& gpu) {
  PipeTotals totals;
  const Json& total = gpu.at("cycles").at("total");
  totals.alu = total.value("alu", 0.0);
  totals.alu_simple = total.value("alu_simple", 0.0);
  totals.alu_complex = total.value("alu_complex", 0.0);
  totals.tex = total.value("tex", 0.0);
  return totals;
}

bool IsVectorAlu(const std::string& alu) { return alu == "vec4" || alu == "wide_vector"; }

// Fills analysis->models and ->lines from the first analyzed variant.
void ShareCyclesOverLines(DocumentAnalysis* analysis) {
  const Json& inputs = analysis->report.at("inputs");
  analysis->variant_count = inputs.size();
  for (size_t i = 0; i < inputs.size(); ++i) {
    if (inputs[i].contains("profile") && inputs[i].contains("gpus")) {
      analysis->variant_input = static_cast<int>(i);
      break;
    }
  }
  if (analysis->variant_input < 0) return;
  const Json& input = inputs[analysis->variant_input];
  analysis->variant_name = input.at("variant").value("name", "");
  std::map<std::string, bool> vector_alu;
  for (const Json& m : analysis->report.at("models"))
    vector_alu[m.value("id", "")] = IsVectorAlu(m.value("alu", ""));
  // Every line counts in the sharing (an include's lines take their part of
  // the totals); only the document's own are kept.
  const Json& profile_lines = input.at("profile").at("lines");
  std::vector<LineWork> work;
  std::vector<int> document_line;  // -1: a line of another file
  for (const Json& line : profile_lines) {
    work.push_back(WorkOf(line));
    const std::string file = line.value("file", "");
    document_line.push_back(file.empty() || file == analysis->path ? line.value("line", 0) : -1);
  }
  for (size_t k = 0; k < document_line.size(); ++k)
    if (document_line[k] > 0) analysis->lines[document_line[k]].work = work[k];
  for (const Json& gpu : input.at("gpus")) {
    ChosenModel model;
    model.id = gpu.value("id", "");
    model.tier = gpu.value("tier", "");
    model.score = gpu;
    const LineCycles cycles = DistributeCyclesOverLines(work, TotalsOf(gpu), vector_alu[model.id]);
    for (auto& [line, cost] : analysis->lines) {
      cost.alu.push_back(0);
      cost.tex.push_back(0);
    }
    for (size_t k = 0; k < document_line.size(); ++k) {
      if (document_line[k] <= 0) continue;
      LineCost& cost = analysis->lines[document_line[k]];
      cost.alu.back() += cycles.alu[k];
      cost.tex.back() += cycles.tex[k];
    }
    analysis->models.push_back(std::move(model));
  }
}

}  // namespace

LspSettings SettingsFromJson(const Json& settings, const LspSettings& base,
                             std::vector<std::string>* problems) {
  LspSettings out = base;
  if (!settings.is_object()) return out;
  const Json& s = settings.contains("tierlint") && settings["tierlint"].is_object()
                      ? settings["tierlint"]
                      : settings;
  const auto wrong = [&](const std::string& key, const std::string& want) {
    problems->push_back("tierlint: the setting \"" + key + "\" should be " + want +
                        "; it is ignored");
  };
  if (s.contains("gpus")) {
    const Json& gpus = s["gpus"];
    bool strings = gpus.is_array();
    if (strings)
      for (const Json& g : gpus) strings &= g.is_string();
    if (strings)
      out.gpus = gpus.get<std::vector<std::string>>();
    else if (!gpus.is_null())
      wrong("gpus", "an array of GPU model ids");
    else
      out.gpus.clear();
  }
  if (s.contains("tier")) {
    const Json& tier = s["tier"];
    if (tier.is_null() || (tier.is_string() && tier.get<std::string>().empty()))
      out.tier.reset();
    else if (tier.is_string() && ParseTier(tier.get<std::string>()))
      out.tier = ParseTier(tier.get<std::string>());
    else
      wrong("tier", "\"low\", \"mid\" or \"high\"");
  }
  if (s.contains("inlayHints")) {
    const Json& hints = s["inlayHints"];
    if (!hints.is_object()) {
      wrong("inlayHints", "an object");
    } else {
      if (hints.contains("minShare")) {
        if (hints["minShare"].is_number() && hints["minShare"].get<double>() >= 0 &&
            hints["minShare"].get<double>() <= 1)
          out.inlay_min_share = hints["minShare"].get<double>();
        else
          wrong("inlayHints.minShare", "a number from 0 to 1");
      }
      if (hints.contains("maxGpus")) {
        if (hints["maxGpus"].is_number_integer() && hints["maxGpus"].get<int64_t>() >= 1)
          out.inlay_max_gpus = hints["maxGpus"].get<size_t>();
        else
          wrong("inlayHints.maxGpus", "a whole number from 1");
      }
    }
  }
  if (s.contains("debounceMs")) {
    if (s["debounceMs"].is_number_integer() && s["debounceMs"].get<int64_t>() >= 0 &&
        s["debounceMs"].get<int64_t>() <= 10000)
      out.debounce_ms = s["debounceMs"].get<int>();
    else
      wrong("debounceMs", "a whole number of milliseconds up to 10000");
  }
  return out;
}

DocumentAnalysis DocumentAnalyzer::Analyze(const std::string& path, const std::string& text,
                                           const LspSettings& settings) const {
  DocumentAnalysis analysis;
  analysis.path = path;
  // The config as the CLI finds it: the nearest .tierlint.json above the file.
  LintConfig config;
  if (std::optional<std::string> config_path = FindConfigFor(path)) {
    auto loaded = LoadConfig(*config_path);
    if (loaded)
      config = std::move(loaded.value());
    else
      analysis.problems.push_back(loaded.error() + " (the defaults apply)");
  }
  RunOptions options;
  ResolvedInputs inputs;
  inputs.files = {path};
  inputs.configs = {config};
  inputs.config_of_file = {0};
  options.inputs = std::move(inputs);
  options.input.unsaved_sources[path] = text;
  options.input.compile.isolation = pool_;
  options.lint = true;
  options.jobs = 1;
  // The settings' GPUs stand for --gpu / --tier; else the config chooses.
  std::vector<const GpuModel*> selected;
  if (!settings.gpus.empty() || settings.tier) {
    auto chosen = SelectModels(models_, settings.gpus, settings.tier);
    if (chosen) {
      selected = std::move(chosen.value());
      options.models_from_command_line = true;
    } else {
      analysis.problems.push_back("tierlint: the settings' GPUs: " + chosen.error() +
                                  " (the config's GPUs apply)");
    }
  }
  if (!options.models_from_command_line) {
    auto chosen = ModelsChosenByConfigs(models_, options.inputs->configs);
    if (chosen) {
      selected = std::move(chosen.value());
    } else {
      analysis.problems.push_back(chosen.error() + " (every GPU applies)");
      for (const GpuModel& m : models_.models) selected.push_back(&m);
    }
  }
  RunResult result = Run(options, models_, selected);
  analysis.report = std::move(result.report);
  ShareCyclesOverLines(&analysis);
  return analysis;
}

std::string FormatCycles(double cycles) {
  if (cycles < 1) return FormatFixed(cycles, 2);
  if (cycles < 100) return FormatFixed(cycles, 1);
  return FormatFixed(cycles, 0);
}

}  // namespace tierlint
