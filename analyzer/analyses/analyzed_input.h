// One input variant as the later stages see it: where it came from, what the
// front end said about it, and its analyses (null when it did not compile).
// The cost engine, the rules, the findings stage and the reports all read it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "analyses/shader_analysis.h"
#include "core/diagnostic.h"
#include "frontend/shader_source.h"

namespace tierlint {

// kCrashed / kTimeout: the isolated compiler died on the input or ran past
// --timeout (see frontend/isolated_compiler.h); the run goes on either way.
enum class InputStatus { kOk, kError, kCrashed, kTimeout };
const char* InputStatusName(InputStatus status);  // "ok", "error", "crashed", "timeout"

struct AnalyzedInput {
  std::string file;
  std::string variant_name;  // "" = no keyword
  std::vector<std::string> variant_defines;
  int identical_to = -1;  // index of the variant of the same file it duplicates
  Stage stage = Stage::kFragment;
  LanguageInfo language;
  InputStatus status = InputStatus::kError;
  std::vector<Diagnostic> diagnostics;
  std::string source;  // for carets in text output
  std::vector<std::string> included_files;
  std::unique_ptr<ShaderAnalysis> analysis;  // null when status is error
};

}  // namespace tierlint
