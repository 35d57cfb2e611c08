// Turning command-line paths into analyzed inputs: directory walks, file limits,
// stage and language detection, compilation, and the per-input record the
// reports print. One bad input never stops the others.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analyses/shader_analysis.h"
#include "core/diagnostic.h"
#include "frontend/compiler.h"

namespace tierlint {

struct InputOptions {
  CompileOptions compile;
  std::optional<Stage> stage;        // --stage, for .glsl / .hlsl
  size_t max_file_bytes = 4u << 20;  // larger inputs are refused with a message
};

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

// Expands directories (sorted, shader files only) and keeps files as given.
// Paths that do not exist become diagnostics. A file is left out when an
// `excludes` glob matches it as in .gitignore: a pattern without '/' matches
// any name in the path (`third_party`, `*_gen.frag`), one with '/' the path or
// a leading folder of it (`shaders/gen`, `*/generated/*`).
std::vector<std::string> CollectInputs(const std::vector<std::string>& paths,
                                       std::vector<Diagnostic>* diagnostics,
                                       const std::vector<std::string>& excludes = {});

AnalyzedInput AnalyzeInput(const std::string& path, const InputOptions& options);

// A file read and classified, before compilation (variants compile it several times).
struct LoadedFile {
  std::string path;
  std::string source;
  Stage stage = Stage::kFragment;
  SourceKind kind = SourceKind::kGlsl;
};
// On failure, `failed` holds the record to report.
bool LoadInput(const std::string& path, const InputOptions& options, LoadedFile* file,
               AnalyzedInput* failed);

// Analyzes source text that is already in memory (tests, fuzzers, variants).
AnalyzedInput AnalyzeSource(const std::string& path, const std::string& source, Stage stage,
                            SourceKind kind, const CompileOptions& options);

}  // namespace tierlint
