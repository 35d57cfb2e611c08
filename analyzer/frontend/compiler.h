// The front end: a shader source (GLSL ES, desktop GLSL, Vulkan GLSL, HLSL) or a
// SPIR-V binary in, validated and optimized SPIR-V out, compiled in-process
// with glslang and SPIRV-Tools. Debug line info is kept so every counted
// operation can be attributed to a source line.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "core/diagnostic.h"
#include "core/result.h"
#include "frontend/shader_source.h"

namespace tierlint {

class CompilerPool;  // frontend/isolated_compiler.h

struct CompileOptions {
  std::vector<std::string> include_dirs;
  // Folders an #include may read from, besides the main file's folder and the
  // include_dirs, after symlinks are resolved: a pull request's shader must
  // not pull /etc/passwd into a report. Empty: anywhere.
  std::vector<std::string> include_roots;
  std::vector<std::pair<std::string, std::string>> defines;  // NAME, VALUE ("" = defined)
  // What the application puts in front of the source (--preamble, config
  // "preamble"), in order: glslang reads it after the #version line. A
  // #version line in it says the version of files without one.
  struct PreambleFile {
    std::string path;  // for diagnostics
    std::string text;
  };
  std::vector<PreambleFile> preamble;
  // The version of files without #version (--glsl-version); before a
  // preamble's. Unset: a guess from the built-ins used.
  std::optional<GlslVersion> glsl_version;
  std::string entry_point = "main";
  int max_include_depth = 32;
  // Most tokens one macro use may expand to (frontend/macro_expansion.h); 0 = no limit.
  uint64_t max_macro_expansion = 262144;
  bool optimize = true;
  // When set, Compile() and Preprocess() run in one of this pool's worker
  // processes, so a crash or a hang in glslang or SPIRV-Tools costs only this
  // input. Null: in-process (unit tests, fuzzers).
  CompilerPool* isolation = nullptr;
};

struct CompileInput {
  std::string path;    // for diagnostics and include resolution
  std::string source;  // text, or the binary's bytes for SPIR-V
  Stage stage = Stage::kFragment;
  SourceKind kind = SourceKind::kGlsl;
};

// Why a compile produced nothing at all (an isolated worker's fate).
enum class CompileFault {
  kNone,
  kCrashed,      // the worker died from a signal
  kTimeout,      // the worker ran past the per-input time limit
  kOutOfMemory,  // the worker hit its memory limit
};

struct CompiledShader {
  bool ok = false;
  CompileFault fault = CompileFault::kNone;  // set only when isolated
  Stage stage = Stage::kFragment;
  LanguageInfo language;
  std::vector<uint32_t> spirv;  // optimized
  std::vector<Diagnostic> diagnostics;
  std::vector<std::string> included_files;
};

// Process-wide glslang set-up; safe to call more than once.
void InitializeFrontEnd();

// What glslang builds its built-in symbol tables for: once per process for
// each language version and client it compiles for, at 60-150 ms each (all
// stages at once). A process that forks compile workers builds them first,
// so that its workers share them (frontend/isolated_compiler.h WarmUp).
struct BuiltInTablesKey {
  int version = 100;
  bool es = false;
  uint8_t client = 0;  // 0: none (a check in the shader's own language), 1: OpenGL, 2: Vulkan
  bool operator<(const BuiltInTablesKey& o) const {
    return std::tie(version, es, client) < std::tie(o.version, o.es, o.client);
  }
  bool operator==(const BuiltInTablesKey& o) const {
    return std::tie(version, es, client) == std::tie(o.version, o.es, o.client);
  }
};
// The tables compiling `input` first needs (none for SPIR-V and HLSL, and none
// for a version glslang does not know).
std::vector<BuiltInTablesKey> BuiltInTablesFor(const CompileInput& input,
                                               const CompileOptions& options);
// Builds the tables of `keys` in this process, by compiling an empty shader
// for each: nothing of a user's shader runs.
void BuildBuiltInTables(const std::vector<BuiltInTablesKey>& keys);

// Compiles in this process, or in options.isolation's workers when it is set.
CompiledShader Compile(const CompileInput& input, const CompileOptions& options);

// The preprocessed text of a source shader (defines, includes and lifting
// applied): what variant deduplication hashes. Isolated like Compile().
Result<std::string> Preprocess(const CompileInput& input, const CompileOptions& options);

// spirv-val; the message names the file. Returns no diagnostics when valid.
std::vector<Diagnostic> ValidateSpirv(const std::vector<uint32_t>& words, const std::string& path);

// Bytes of a .spv file to words; an error when the size is not a multiple of 4.
bool BytesToWords(const std::string& bytes, std::vector<uint32_t>* words);

}  // namespace tierlint
