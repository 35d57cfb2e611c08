// Helpers for analysis unit tests: tiny shaders in, analyses out.
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "driver/inputs.h"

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
