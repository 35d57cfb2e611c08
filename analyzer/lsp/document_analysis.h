// One open document analyzed as the CLI's `lint` would analyze the file, but
// from the editor's text (unsaved edits included; driver/inputs.h
// InputOptions::unsaved_sources): its .tierlint.json found upward from its
// path, includes resolved from its folder, every variant compiled in the
// isolated CompilerPool, scored on the chosen GPUs and linted. The result is
// the run's JSON report plus the per-line cycles the editor features show.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/json.h"
#include "frontend/isolated_compiler.h"
#include "models/gpu_model.h"

namespace tierlint {

// What the client's settings choose (docs/lsp.md, "Settings"): from
// initializationOptions and workspace/didChangeConfiguration.
struct LspSettings {
  std::vector<std::string> gpus;  // model ids; empty = as the document's config chooses
  std::optional<Tier> tier;       // with or without `gpus`, as --tier
  // Inlay hints: a line gets one when, on one of the chosen GPUs, it takes at
  // least this share of the cycles the document's own lines take.
  double inlay_min_share = 0.02;
  size_t inlay_max_gpus = 3;  // GPUs named in one hint (hover lists them all)
  int debounce_ms = 50;       // from a didChange to its analysis
};

// Reads `settings` (the "tierlint" object of didChangeConfiguration's
// settings, or initializationOptions) over `base`; a key of the wrong type is
// a problem for `problems` and keeps base's value.
LspSettings SettingsFromJson(const Json& settings, const LspSettings& base,
                             std::vector<std::string>* problems);

// One chosen GPU as the features show it. (nlohmann::json members: their
// constructors are not noexcept.)
struct ChosenModel {  // NOLINT(bugprone-exception-escape)
  std::string id;
  std::string tier;
  Json score;  // the variant's gpus[] entry in the report (cycles, registers, budget)
};

// What one source line issues, as the report's profile.lines counts it.
struct LineWork {
  double simple = 0;               // scalar simple ALU ops
  double complex = 0;              // complex ALU ops (transcendentals, ...)
  double vector_instructions = 0;  // vector ALU instructions
  double tex = 0;                  // texture fetches
};

// A document line's cycles on each chosen GPU (in `models` order, from the
// report's gpus[].lines), and what the line issues.
struct LineCost {
  LineWork work;
  std::vector<double> alu, tex;
};

struct DocumentAnalysis {  // NOLINT(bugprone-exception-escape): as ChosenModel
  std::string path;
  Json report;  // docs/report-format.md, with "findings"
  // The variant the per-line costs and totals are of: the first one analyzed
  // (its index in report["inputs"], -1 when none could be).
  int variant_input = -1;
  std::string variant_name;
  size_t variant_count = 0;
  std::vector<ChosenModel> models;
  std::map<int, LineCost> lines;  // by 1-based line of the document
  // Shown to the user: a config that does not load, unknown GPU ids.
  std::vector<std::string> problems;
};

class DocumentAnalyzer {
 public:
  // `pool` (may be null: in-process) must outlive the analyzer.
  DocumentAnalyzer(ModelSet models, CompilerPool* pool) : models_(std::move(models)), pool_(pool) {}

  // Thread-safe (the pool is; the models are read only).
  DocumentAnalysis Analyze(const std::string& path, const std::string& text,
                           const LspSettings& settings) const;

  const ModelSet& models() const { return models_; }

 private:
  ModelSet models_;
  CompilerPool* pool_;
};

// "3.1", "0.42", "12": cycles as the editor shows them (two significant
// digits below 1, one decimal below 100, none above).
std::string FormatCycles(double cycles);

}  // namespace tierlint
