// Helpers for analysis unit tests: tiny shaders in, analyses out.
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cost/cost_engine.h"
#include "driver/inputs.h"
#include "models/gpu_model.h"

namespace tierlint::testing {

inline AnalyzedInput Analyze(const std::string& source, Stage stage = Stage::kFragment,
                             SourceKind kind = SourceKind::kGlsl,
                             const std::string& path = "test.frag",
                             const CompileOptions& options = {}) {
  return AnalyzeSource(path, source, stage, kind, options);
}

// Analyzes and fails the test with the diagnostics when the shader does not compile.
inline AnalyzedInput AnalyzeOk(const std::string& source, Stage stage = Stage::kFragment,
                               SourceKind kind = SourceKind::kGlsl) {
  AnalyzedInput input = Analyze(source, stage, kind);
  std::string messages;
  for (const Diagnostic& d : input.diagnostics) messages += FormatDiagnostic(d) + "\n";
  EXPECT_EQ(input.status, InputStatus::kOk) << messages;
  return input;
}

inline double ComplexCount(const PathCounts& c, ComplexOp op) {
  return c.alu.Sum().complex[static_cast<size_t>(op)];
}

// The built-in models, loaded once for the test binary (a load failure fails
// the test that asked).
inline const ModelSet& BuiltInModels() {
  static const ModelSet* models = [] {
    auto loaded = LoadModels();
    EXPECT_TRUE(loaded) << (loaded ? "" : loaded.error());
    return loaded ? new ModelSet(std::move(loaded.value())) : new ModelSet();
  }();
  return *models;
}

// The instructions one thread issues (gpus[].instructions.total) for a shader
// on a built-in model.
inline double InstructionsPerThread(const std::string& source, const std::string& model_id,
                                    Stage stage = Stage::kFragment) {
  const AnalyzedInput input = AnalyzeOk(source, stage);
  const GpuModel* model = BuiltInModels().Find(model_id);
  EXPECT_NE(model, nullptr) << model_id;
  if (!model || !input.analysis) return 0;
  return ScoreOnModel(*input.analysis, *model, BuiltInModels().budget(model->tier))
      .instructions.total;
}

inline std::string SourceDir() { return TIERLINT_SOURCE_DIR; }
inline std::string SharedDir() { return TIERLINT_SHARED_DIR; }

// The ids of the bundled models, from the files in gpu_models/ (sorted), so a
// test that covers every model needs no edit when a model file is added.
inline std::vector<std::string> BundledModelIds() {
  std::vector<std::string> ids;
  for (const auto& entry : std::filesystem::directory_iterator(SourceDir() + "/gpu_models"))
    if (entry.path().extension() == ".json" && entry.path().filename() != "tiers.json")
      ids.push_back(entry.path().stem().string());
  std::sort(ids.begin(), ids.end());
  return ids;
}

}  // namespace tierlint::testing
