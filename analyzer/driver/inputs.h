// Turning command-line paths into analyzed inputs: directory walks, file limits,
// stage and language detection, compilation, and the per-input record the
// reports print. One bad input never stops the others.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analyses/analyzed_input.h"
#include "core/diagnostic.h"
#include "frontend/compiler.h"

namespace tierlint {

struct InputOptions {
  CompileOptions compile;
  // --include-root: where #include may read (with the shader's folder and the
  // -I folders); "" = IncludeRootFor's default.
  std::string include_root;
  std::optional<Stage> stage;        // --stage, for .glsl / .hlsl
  size_t max_file_bytes = 4u << 20;  // larger inputs are refused with a message
  // Text that stands for a file's bytes on disk, by path: an editor's unsaved
  // buffer (analyzer/lsp/), analyzed as the user sees it; the file need not exist.
  std::map<std::string, std::string> unsaved_sources;
};

// Expands directories (sorted, shader files only) and keeps files as given.
// Paths that do not exist become diagnostics. A file is left out when an
// `excludes` glob matches it as in .gitignore: a pattern without '/' matches
// any name in the path (`third_party`, `*_gen.frag`), one with '/' the path or
// a leading folder of it (`shaders/gen`, `*/generated/*`).
// A bare NAME.glsl is an include more often than a shader: a folder walk takes
// it only when `stage_given` (--stage says what it is), and says how many it
// left out otherwise.
std::vector<std::string> CollectInputs(const std::vector<std::string>& paths,
                                       std::vector<Diagnostic>* diagnostics,
                                       const std::vector<std::string>& excludes = {},
                                       bool stage_given = false);

// The folder an input's includes and its config's include_dirs and preamble
// files must lie in: --include-root, else the input's repository (the nearest
// folder at or above it holding .git: in CI, the checkout), else the working
// folder.
std::string IncludeRootFor(const std::string& input_path, const InputOptions& options);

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
