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

// Fills analysis->models and ->lines from the first analyzed variant: what
// each line issues from profile.lines, its cycles on each model from that
// model's gpus[].lines (rows of another file than the document are skipped).
void ReadLineCosts(DocumentAnalysis* analysis) {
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
  const auto own_line = [&](const std::string& file, int line) {
    return (file.empty() || file == analysis->path) ? line : -1;
  };
  for (const Json& line : input.at("profile").at("lines")) {
    const int n = own_line(line.value("file", ""), line.value("line", 0));
    if (n > 0) analysis->lines[n].work = WorkOf(line);
  }
  for (const Json& gpu : input.at("gpus")) {
    ChosenModel model;
    model.id = gpu.value("id", "");
    model.tier = gpu.value("tier", "");
    model.score = gpu;
    for (auto& [line, cost] : analysis->lines) {
      cost.alu.push_back(0);
      cost.tex.push_back(0);
    }
    const Json& rows = gpu.contains("lines") ? gpu["lines"].value("rows", Json::array()) : Json();
    for (const Json& row : rows) {
      // [line, instructions, alu, tex(, file)]
      if (!row.is_array() || row.size() < 4) continue;
      const std::string file =
          row.size() > 4 && row[4].is_string() ? row[4].get<std::string>() : "";
      const int n = own_line(file, row[0].get<int>());
      auto it = analysis->lines.find(n);
      if (n <= 0 || it == analysis->lines.end()) continue;
      it->second.alu.back() += row[2].get<double>();
      it->second.tex.back() += row[3].get<double>();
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
  ReadLineCosts(&analysis);
  return analysis;
}

std::string FormatCycles(double cycles) {
  if (cycles < 1) return FormatFixed(cycles, 2);
  if (cycles < 100) return FormatFixed(cycles, 1);
  return FormatFixed(cycles, 0);
}

}  // namespace tierlint
