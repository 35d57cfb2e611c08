#include "frontend/compiler.h"

#include <unistd.h>
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <regex>
#include <sstream>
#include <unordered_map>

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <spirv-tools/libspirv.hpp>
#include <spirv-tools/optimizer.hpp>

#include "core/file_io.h"
#include "core/paths.h"
#include "core/stage_times.h"
#include "frontend/glsl_dialect.h"
#include "frontend/isolated_compiler.h"
#include "frontend/lifting.h"
#include "frontend/loop_unrolling.h"
#include "frontend/macro_expansion.h"
#include "frontend/matrix_reassociation.h"
#include "frontend/optimizer_passes.h"

namespace tierlint {
namespace fs = std::filesystem;
namespace {

EShLanguage ToGlslang(Stage stage) {
  switch (stage) {
    case Stage::kVertex:
      return EShLangVertex;
    case Stage::kFragment:
      return EShLangFragment;
    case Stage::kCompute:
      return EShLangCompute;
    case Stage::kGeometry:
      return EShLangGeometry;
    case Stage::kTessControl:
      return EShLangTessControl;
    case Stage::kTessEvaluation:
      return EShLangTessEvaluation;
  }
  return EShLangFragment;
}

// Resolves #include "x" against the including file's folder, then -I folders;
// #include <x> against -I folders only. With include roots, a file that
// resolves (symlinks followed) outside them, the main file's folder and the -I
// folders is refused, not read. Tracks the chain of open includes
// (glslang releases them in LIFO order when their text is consumed) so that a
// cycle is reported as one, naming the files, before the depth limit.
class Includer : public glslang::TShader::Includer {
 public:
  Includer(const std::string& main_path, const CompileOptions& options)
      : main_path_(main_path), dirs_(options.include_dirs), max_depth_(options.max_include_depth) {
    chain_.push_back({main_path, IdentityOf(main_path)});
    if (!options.include_roots.empty()) {
      allowed_ = options.include_roots;
      allowed_.push_back(fs::path(main_path).parent_path().string());
      allowed_.insert(allowed_.end(), dirs_.begin(), dirs_.end());
    }
  }

  IncludeResult* includeLocal(const char* header, const char* includer, size_t depth) override {
    fs::path base = fs::path(includer && *includer ? includer : main_path_).parent_path();
    if (auto* r = TryOpen(base / header, header, depth)) return r;
    return Search(header, depth, "next to the including file or in the -I folders");
  }

  IncludeResult* includeSystem(const char* header, const char*, size_t depth) override {
    return Search(header, depth, "in the -I folders");
  }

  void releaseInclude(IncludeResult* result) override {
    if (!result) return;
    if (!result->headerName.empty() && chain_.size() > 1) chain_.pop_back();
    delete static_cast<std::string*>(result->userData);
    delete result;
  }

  const std::vector<std::string>& included() const { return included_; }
  // The text of an included file by the name glslang's #line marks give it.
  const std::string* ContentOf(const std::string& name) const {
    auto it = contents_.find(name);
    return it == contents_.end() ? nullptr : &it->second;
  }

  // glslang reports a refused include only as "Could not process include
  // directive for header name: H"; this puts the reason in its place.
  void ExplainFailures(std::vector<Diagnostic>* diagnostics) const {
    static const std::string kGeneric = "Could not process include directive for header name: ";
    for (Diagnostic& d : *diagnostics) {
      if (d.message.rfind(kGeneric, 0) != 0) continue;
      std::string header = d.message.substr(kGeneric.size());
      const auto quote = header.rfind(" '#include'");
      if (quote != std::string::npos) header.resize(quote);
      for (const auto& [name, reason] : failures_) {
        if (name != header) continue;
        d.message = reason;  // the first: includeLocal's when glslang asked both
        break;
      }
    }
  }

 private:
  struct Open {
    std::string name;      // as shown in messages
    std::string identity;  // canonical path, for cycle detection
  };

  static std::string IdentityOf(const fs::path& path) {
    std::error_code ec;
    fs::path canonical = fs::weakly_canonical(path, ec);
    return (ec ? path.lexically_normal() : canonical).string();
  }

  std::string DepthMessage() const {
    return "#include nested deeper than " + std::to_string(max_depth_) + " levels";
  }

  // "a.frag -> b.glsl -> a.frag": the chain from the first open copy of
  // `identity` to the file about to be opened again.
  std::string CycleText(const std::string& identity, const std::string& name) const {
    std::string text;
    bool in_cycle = false;
    for (const Open& open : chain_) {
      in_cycle |= open.identity == identity;
      if (in_cycle) text += open.name + " -> ";
    }
    return text + name;
  }

  IncludeResult* Search(const std::string& header, size_t depth, const char* where) {
    for (const std::string& dir : dirs_)
      if (auto* r = TryOpen(fs::path(dir) / header, header, depth)) return r;
    if (depth > static_cast<size_t>(max_depth_)) return Fail(header, DepthMessage());
    failures_.emplace_back(header, "cannot find the included file '" + header + "' " + where +
                                       " (" + std::to_string(dirs_.size()) + " given)");
    return nullptr;
  }

  IncludeResult* TryOpen(const fs::path& path, const std::string& header, size_t depth) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return nullptr;
    const std::string name = path.lexically_normal().string();
    if (!allowed_.empty() && std::none_of(allowed_.begin(), allowed_.end(), [&](const auto& dir) {
          return IsWithinFolder(path, dir.empty() ? "." : dir);
        }))
      return Fail(header, "refusing to include '" + name +
                              "': it is, or links to, a file outside the include root '" +
                              allowed_.front() +
                              "', the shader's folder and the -I folders (--include-root sets "
                              "the root)");
    const std::string identity = IdentityOf(path);
    const auto open_copies = std::count_if(chain_.begin(), chain_.end(),
                                           [&](const Open& o) { return o.identity == identity; });
    std::optional<std::string> text = ReadFile(path.string());
    if (!text) return nullptr;
    // The same refusal as for the main file (driver/inputs.cpp): glslang
    // would read the mark as stray bytes and report follow-on errors.
    if (text->rfind("\xef\xbb\xbf", 0) == 0)
      return Fail(header, "the included file '" + name +
                              "' starts with a UTF-8 byte-order mark, which GLSL does not "
                              "allow; save it without one");
    auto* content = new std::string(std::move(*text));
    // A file re-entered while it is still open is legal once if an include
    // guard skips its text; a third open copy means the guard did not, and a
    // re-entered file with #version can never be guarded (glslang wants
    // #version first).
    if (open_copies >= 2 || (open_copies == 1 && FindVersionDirective(*content).version != 0)) {
      delete content;
      return Fail(header, "#include cycle: " + CycleText(identity, name));
    }
    if (depth > static_cast<size_t>(max_depth_)) {
      delete content;
      return Fail(header, DepthMessage() + ": " + CycleText(chain_.front().identity, name));
    }
    if (std::find(included_.begin(), included_.end(), name) == included_.end()) {
      included_.push_back(name);
      contents_.emplace(name, *content);
    }
    chain_.push_back({name, identity});
    return new IncludeResult(name, content->data(), content->size(), content);
  }
  IncludeResult* Fail(const std::string& header, const std::string& message) {
    failures_.emplace_back(header, message);
    auto* content = new std::string(message);
    return new IncludeResult("", content->data(), content->size(), content);
  }

  std::string main_path_;
  const std::vector<std::string>& dirs_;
  int max_depth_;
  std::vector<std::string> allowed_;  // empty: no confinement
  std::vector<std::string> included_;
  std::unordered_map<std::string, std::string> contents_;  // by name, as included
  std::vector<Open> chain_;  // the main file, then every include still being read
  std::vector<std::pair<std::string, std::string>> failures_;  // header name, reason
};

// Diagnostics end up in JSON, which must be UTF-8: bytes that are not (Latin-1
// comments, binary junk quoted by glslang) are shown as \xNN.
std::string ValidUtf8(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
  const size_t size = text.size();
  for (size_t i = 0; i < size;) {
    const unsigned char c = bytes[i];
    size_t length = c < 0x80           ? 1
                    : (c >> 5) == 0x6  ? 2
                    : (c >> 4) == 0xe  ? 3
                    : (c >> 3) == 0x1e ? 4
                                       : 0;
    bool valid = length > 0 && i + length <= size;
    for (size_t k = 1; valid && k < length; ++k) valid = (bytes[i + k] & 0xc0) == 0x80;
    if (valid && length == 2) valid = c >= 0xc2;  // overlong
    if (valid && length == 3)
      valid = !(c == 0xe0 && bytes[i + 1] < 0xa0) && !(c == 0xed && bytes[i + 1] >= 0xa0);
    if (valid && length == 4)
      valid =
          !(c == 0xf0 && bytes[i + 1] < 0x90) && !(c == 0xf4 && bytes[i + 1] >= 0x90) && c <= 0xf4;
    if (valid && (c >= 0x20 || c == '\t' || c == '\n')) {
      out.append(text, i, length);
      i += length;
      continue;
    }
    static const char kHex[] = "0123456789abcdef";
    out += "\\x";
    out += kHex[c >> 4];
    out += kHex[c & 0xf];
    ++i;
  }
  return out;
}

// glslang's info log: "ERROR: file:line: 'token' : message". The column comes
// from finding the quoted token on that line of the source.
void ParseInfoLog(const std::string& log, const std::string& main_path, const std::string& source,
                  std::vector<Diagnostic>* out) {
  static const std::regex kLine(
      R"(^(ERROR|WARNING|INTERNAL ERROR|UNIMPLEMENTED): (?:(.*?):(\d+): )?(.*)$)");
  std::istringstream in(log);
  std::string line;
  std::vector<std::string> source_lines;
  {
    std::istringstream s(source);
    std::string l;
    while (std::getline(s, l)) source_lines.push_back(l);
  }
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_match(line, m, kLine)) continue;
    std::string message = m[4].str();
    if (message.find("compilation errors.  No code generated") != std::string::npos) continue;
    if (message.find("compilation terminated") != std::string::npos) continue;
    Diagnostic d;
    d.severity = m[1] == "WARNING" ? Severity::kWarning : Severity::kError;
    std::string file = m[2].str();
    d.location.file = (file.empty() || file == "0" || file == main_path) ? main_path : file;
    d.location.line = m[3].matched ? std::stoi(m[3].str()) : 0;
    // "'tok' : message" -> "message: 'tok'" reads like a compiler.
    static const std::regex kToken(R"(^'([^']*)' :\s*(.*)$)");
    std::smatch t;
    std::string token;
    if (std::regex_match(message, t, kToken)) {
      token = t[1].str();
      message = t[2].str();
      // "Reserved word. 'flat'" reads better without the stop.
      while (!message.empty() && (message.back() == ' ' || message.back() == '.'))
        message.pop_back();
      if (!token.empty()) message += " '" + token + "'";
    }
    if (d.location.file == main_path && d.location.line > 0 &&
        d.location.line <= static_cast<int>(source_lines.size()) && !token.empty()) {
      size_t col = source_lines[d.location.line - 1].find(token);
      if (col != std::string::npos) d.location.column = static_cast<int>(col) + 1;
    }
    while (!message.empty() && message.front() == ' ') message.erase(message.begin());
    // Bison's words for its parser stack overflowing.
    if (message == "memory exhausted")
      message = "nesting too deep for glslang's parser (its stack is exhausted)";
    d.message = ValidUtf8(message);
    out->push_back(std::move(d));
  }
}

spv_target_env EnvForVersion(uint32_t version) {
  switch (version) {
    case 0x10000:
      return SPV_ENV_UNIVERSAL_1_0;
    case 0x10100:
      return SPV_ENV_UNIVERSAL_1_1;
    case 0x10200:
      return SPV_ENV_UNIVERSAL_1_2;
    case 0x10300:
      return SPV_ENV_UNIVERSAL_1_3;
    case 0x10400:
      return SPV_ENV_UNIVERSAL_1_4;
    case 0x10500:
      return SPV_ENV_UNIVERSAL_1_5;
    default:
      return SPV_ENV_UNIVERSAL_1_6;
  }
}

bool Optimize(std::vector<uint32_t>* words, bool hlsl, const std::string& path,
              std::vector<Diagnostic>* diagnostics) {
  if (words->size() < 5) return false;
  const spv_target_env env = EnvForVersion((*words)[1]);
  std::string messages;
  const auto run = [&](const std::vector<std::string>& flags, bool legalize) {
    spvtools::Optimizer optimizer(env);
    optimizer.SetMessageConsumer(
        [&](spv_message_level_t level, const char*, const spv_position_t&, const char* message) {
          if (level <= SPV_MSG_ERROR) messages += message;
        });
    if (legalize) optimizer.RegisterLegalizationPasses();
    optimizer.RegisterPassesFromFlags(flags);
    std::vector<uint32_t> optimized;
    spvtools::OptimizerOptions options;
    options.set_run_validator(false);
    if (!optimizer.Run(words->data(), words->size(), &optimized, options)) {
      diagnostics->push_back(
          {Severity::kError, {path}, "spirv-opt failed: " + ValidUtf8(messages)});
      return false;
    }
    *words = std::move(optimized);
    return true;
  };
  {
    const StageTimer timer(RunStage::kOptimizer);
    if (!run(SsaPassFlags(), hlsl)) return false;
    ReassociateMatrixVectorProducts(words);
    if (!run(CostPassFlags(), false)) return false;
  }
  const StageTimer timer(RunStage::kLoopUnrolling);
  UnrollConstantTripLoops(words, env);
  return true;
}

struct GlslangAttempt {
  bool ok = false;
  std::vector<uint32_t> spirv;
  std::vector<Diagnostic> diagnostics;
  std::vector<std::string> included;
};

// The arrays glslang keeps pointers to (it does not copy them): they must
// outlive the TShader, so they live beside it.
struct ShaderStrings {
  ShaderStrings(const std::string& text, const std::string& path)
      : strings{text.c_str()}, lengths{static_cast<int>(text.size())}, names{path.c_str()} {}
  const char* strings[1];
  int lengths[1];
  const char* names[1];
};

// Strings, preamble (the user's preamble and -D defines) and target
// environment of one glslang shader object; `text`, `preamble` and `strings`
// must outlive it. `target` kNone parses the shader in its own language with
// no SPIR-V rules, as glslangValidator -S STAGE FILE does.
enum class Target { kNone, kOpenGl, kVulkan };
EShMessages SetUpShader(glslang::TShader& shader, const CompileInput& input,
                        const CompileOptions& options, const std::string& text,
                        const std::string& preamble, Target target, bool hlsl,
                        const ShaderStrings& strings) {
  const EShLanguage stage = ToGlslang(input.stage);
  shader.setStringsWithLengthsAndNames(strings.strings, strings.lengths, strings.names, 1);
  shader.setPreamble(preamble.c_str());
  if (target == Target::kNone) {
    shader.setEnvInput(glslang::EShSourceGlsl, stage, glslang::EShClientNone, 0);
    return EShMsgDefault;
  }
  const bool vulkan = target == Target::kVulkan;
  shader.setAutoMapLocations(true);
  shader.setAutoMapBindings(true);
  if (hlsl) shader.setEntryPoint(options.entry_point.c_str());
  const bool ray = text.find("GL_EXT_ray_") != std::string::npos;
  if (vulkan || hlsl) {
    shader.setEnvInput(hlsl ? glslang::EShSourceHlsl : glslang::EShSourceGlsl, stage,
                       glslang::EShClientVulkan, 100);
    shader.setEnvClient(glslang::EShClientVulkan,
                        ray ? glslang::EShTargetVulkan_1_2 : glslang::EShTargetVulkan_1_0);
    shader.setEnvTarget(glslang::EShTargetSpv,
                        ray ? glslang::EShTargetSpv_1_4 : glslang::EShTargetSpv_1_0);
  } else {
    shader.setEnvInput(glslang::EShSourceGlsl, stage, glslang::EShClientOpenGL, 100);
    shader.setEnvClient(glslang::EShClientOpenGL, glslang::EShTargetOpenGL_450);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
  }
  return static_cast<EShMessages>(EShMsgSpvRules | EShMsgDebugInfo |
                                  (vulkan || hlsl ? EShMsgVulkanRules : EShMsgDefault) |
                                  (hlsl ? EShMsgReadHlsl : EShMsgDefault));
}

// The version glslang assumes for a source without #version.
struct DefaultVersion {
  int version = 100;
  EProfile profile = ENoProfile;
};
DefaultVersion DefaultVersionOf(const LanguageInfo& language) {
  if (language.kind != SourceKind::kGlsl || language.version == 0) return {};
  return {language.version, language.es ? EEsProfile : ENoProfile};
}

// The text glslang is given for a GLSL source. A source without #version in a
// language that must say it (ES 3.x, GLSL 3.30+; glslang refuses to assume
// them) gets the line, and a #line that keeps the user's numbering. ES 1.00
// and older GLSL need no line: glslang takes their default version.
std::string GlslangText(const std::string& source, const LanguageInfo& language) {
  if (FindVersionDirective(source).version) return source;
  const bool must_say = language.es ? language.version >= 300 : language.version >= 330;
  if (!must_say) return source;
  return "#version " + std::to_string(language.version) + (language.es ? " es" : "") +
         "\n#line 1\n" + source;
}

// A preamble's own #version line (the glTF viewer prepends `#version 300 es`
// and its defines) says the version of files without one; glslang wants no
// #version in a preamble, so the line is blanked.
std::optional<GlslVersion> TakePreambleVersion(std::string* preamble) {
  const VersionDirective directive = FindVersionDirective(*preamble);
  if (!directive.version) return std::nullopt;
  size_t begin = 0;
  for (int line = 1; line < directive.line; ++line) begin = preamble->find('\n', begin) + 1;
  const size_t end = preamble->find('\n', begin);
  preamble->replace(begin, end == std::string::npos ? std::string::npos : end - begin, "");
  return GlslVersion{directive.version, directive.es};
}

// The user's preamble (--preamble, config "preamble") as glslang should see
// it, and which file each of its lines came from.
struct UserPreamble {
  std::string text;
  std::optional<GlslVersion> version;
  std::vector<std::pair<std::string, int>> lines;  // file, line; by line of `text`
};
UserPreamble PrepareUserPreamble(const CompileOptions& options) {
  UserPreamble preamble;
  for (const auto& [path, file_text] : options.preamble) {
    std::string text = file_text;
    if (auto version = TakePreambleVersion(&text); version && !preamble.version)
      preamble.version = version;
    if (!text.empty() && text.back() != '\n') text += '\n';
    const auto count = std::count(text.begin(), text.end(), '\n');
    for (int line = 1; line <= count; ++line) preamble.lines.emplace_back(path, line);
    preamble.text += text;
  }
  if (options.glsl_version) preamble.version = options.glsl_version;
  return preamble;
}

// glslang numbers the preamble's lines on their own, as string -1: the
// preamble files' names and lines for them (the include extension line
// glslang needs comes first when `include_line`); the -D defines after them.
void LocatePreambleDiagnostics(const UserPreamble& user, bool include_line,
                               std::vector<Diagnostic>* diagnostics) {
  for (Diagnostic& d : *diagnostics) {
    if (d.location.file != "-1") continue;
    const int index = d.location.line - 1 - (include_line ? 1 : 0);
    if (index >= 0 && index < static_cast<int>(user.lines.size())) {
      d.location.file = user.lines[index].first;
      d.location.line = user.lines[index].second;
    } else {
      d.location.file = "<-D and config \"defines\">";
      d.location.line = 0;
    }
    d.location.column = 0;
  }
}

std::string FullPreamble(const std::string& preamble, const CompileOptions& options) {
  std::string full = preamble;
  for (const auto& [name, value] : options.defines)
    full += "#define " + name + (value.empty() ? "" : " " + value) + "\n";
  return full;
}

// The headers of the `#include "x"` (false, x) and `#include <x>` (true, x)
// lines of a text.
std::vector<std::pair<bool, std::string>> IncludeDirectives(const std::string& text) {
  std::vector<std::pair<bool, std::string>> out;
  for (size_t at = text.find("include"); at != std::string::npos;
       at = text.find("include", at + 7)) {
    size_t hash = at;
    while (hash > 0 && (text[hash - 1] == ' ' || text[hash - 1] == '\t')) --hash;
    if (hash == 0 || text[hash - 1] != '#') continue;
    size_t line = hash - 1;
    while (line > 0 && (text[line - 1] == ' ' || text[line - 1] == '\t')) --line;
    if (line > 0 && text[line - 1] != '\n') continue;
    size_t open = at + 7;
    while (open < text.size() && (text[open] == ' ' || text[open] == '\t')) ++open;
    if (open >= text.size() || (text[open] != '"' && text[open] != '<')) continue;
    const char close_char = text[open] == '<' ? '>' : '"';
    const size_t close = text.find_first_of(std::string(1, close_char) + "\n", open + 1);
    if (close == std::string::npos || text[close] != close_char) continue;
    out.emplace_back(close_char == '>', text.substr(open + 1, close - open - 1));
  }
  return out;
}

// The macro expansion bound (frontend/macro_expansion.h) over the preamble, the
// shader and every file it may include, found as glslang's includer finds them
// (each once; includes inside #if branches too: the bound is conservative).
std::optional<Diagnostic> CheckMacroExpansion(const CompileInput& input,
                                              const CompileOptions& options,
                                              const std::string& text,
                                              const std::string& full_preamble) {
  if (options.max_macro_expansion == 0) return std::nullopt;
  if (text.find('#') == std::string::npos && full_preamble.empty()) return std::nullopt;
  const StageTimer timer(RunStage::kMacroBound);
  std::vector<MacroSourceText> texts{{"", full_preamble}, {input.path, text}};
  Includer includer(input.path, options);
  constexpr size_t kMostFiles = 256;
  std::vector<std::string> seen;
  // Depth-first, as the preprocessor reads them; `releaseInclude` keeps the
  // includer's chain (its cycle check) in step. `content` is a copy: `texts` grows.
  std::function<void(std::string, const std::string&, size_t)> gather =
      [&](std::string content,  // NOLINT(performance-unnecessary-value-param): see above
          const std::string& from, size_t depth) {
        for (const auto& [system, header] : IncludeDirectives(content)) {
          if (texts.size() >= kMostFiles) return;
          auto* result = system ? includer.includeSystem(header.c_str(), from.c_str(), depth + 1)
                                : includer.includeLocal(header.c_str(), from.c_str(), depth + 1);
          if (!result) continue;
          if (!result->headerName.empty() &&
              std::find(seen.begin(), seen.end(), result->headerName) == seen.end()) {
            const std::string name = result->headerName;
            seen.push_back(name);
            texts.push_back({name, std::string(result->headerData, result->headerLength)});
            gather(texts.back().text, name, depth + 1);
          }
          includer.releaseInclude(result);
        }
      };
  if (text.find("#include") != std::string::npos) gather(text, input.path, 0);
  return FindOversizedMacroUse(texts, options.max_macro_expansion);
}

GlslangAttempt RunGlslang(const CompileInput& input, const CompileOptions& options,
                          const std::string& text, const std::string& full_preamble, Target target,
                          bool hlsl, DefaultVersion default_version) {
  GlslangAttempt attempt;
  const EShLanguage stage = ToGlslang(input.stage);
  glslang::TShader shader(stage);
  const ShaderStrings strings(text, input.path);
  const EShMessages messages =
      SetUpShader(shader, input, options, text, full_preamble, target, hlsl, strings);
  Includer includer(input.path, options);
  bool parsed = false;
  {
    const StageTimer timer(RunStage::kGlslangParse);
    parsed = shader.parse(GetDefaultResources(), default_version.version, default_version.profile,
                          false, false, messages, includer);
  }
  attempt.included = includer.included();
  ParseInfoLog(shader.getInfoLog(), input.path, input.source, &attempt.diagnostics);
  includer.ExplainFailures(&attempt.diagnostics);
  if (!parsed) {
    if (!HasErrors(attempt.diagnostics))
      attempt.diagnostics.push_back(
          {Severity::kError, {input.path}, "glslang rejected the shader"});
    return attempt;
  }
  if (target == Target::kNone) {  // a check in the shader's own language: no code
    attempt.ok = true;
    return attempt;
  }
  const StageTimer timer(RunStage::kSpirvGeneration);
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages)) {
    ParseInfoLog(program.getInfoLog(), input.path, input.source, &attempt.diagnostics);
    if (!HasErrors(attempt.diagnostics))
      attempt.diagnostics.push_back(
          {Severity::kError, {input.path}, "glslang could not link the shader"});
    return attempt;
  }
  // glslang links an HLSL shader whose entry point is missing with only a
  // warning, and makes an empty one: a shader that costs nothing would pass.
  if (std::string(program.getInfoLog()).find("Entry point not found") != std::string::npos) {
    attempt.diagnostics.push_back(
        {Severity::kError,
         {input.path},
         "no entry point function '" + options.entry_point + "' in this shader",
         {hlsl ? "--entry NAME names the HLSL entry point (default: main)"
               : "a GLSL shader's entry point is main()"}});
    return attempt;
  }
  glslang::SpvOptions spv_options;
  spv_options.generateDebugInfo = true;
  spv_options.disableOptimizer = true;
  spv_options.validate = false;
  spv::SpvBuildLogger logger;
  glslang::GlslangToSpv(*program.getIntermediate(stage), attempt.spirv, &logger, &spv_options);
  const std::string log = logger.getAllMessages();
  if (log.find("error") != std::string::npos || attempt.spirv.empty()) {
    attempt.diagnostics.push_back(
        {Severity::kError, {input.path}, "SPIR-V generation failed: " + log});
    return attempt;
  }
  attempt.ok = true;
  return attempt;
}

// glslang's preprocessed text of a GLSL source in its own language (defines,
// includes and the user's preamble applied; #line marks the included files),
// and the included files' texts by the names those marks give them.
struct PreprocessedSource {
  bool ok = false;
  std::string text;
  std::string log;
  std::unordered_map<std::string, std::string> files;
};
// glslang's preprocessed output puts the preamble's code first and then the
// source's lines, line L at L lines below the preamble's last token. That
// token is this marker, so the output can be split there: the preamble's
// lines get `#line` marks naming their files, and the source restarts at 1.
constexpr const char* kEndOfPreamble = "tierlint_end_of_preamble";

// `preamble_lines`: the preamble file and line of each line of the full preamble.
PreprocessedSource PreprocessInOwnLanguage(
    const CompileInput& input, const CompileOptions& options, const std::string& text,
    const std::string& full_preamble,
    const std::vector<std::pair<std::string, int>>& preamble_lines, const LanguageInfo& language) {
  PreprocessedSource out;
  glslang::TShader shader(ToGlslang(input.stage));
  const ShaderStrings strings(text, input.path);
  const std::string marked_preamble = full_preamble + kEndOfPreamble + "\n";
  const EShMessages messages =
      SetUpShader(shader, input, options, text, marked_preamble, Target::kNone, false, strings);
  Includer includer(input.path, options);
  const DefaultVersion version = DefaultVersionOf(language);
  std::string output;
  out.ok = shader.preprocess(GetDefaultResources(), version.version, version.profile, false, false,
                             messages, &output, includer);
  out.log = shader.getInfoLog();
  for (const std::string& name : includer.included())
    if (const std::string* content = includer.ContentOf(name)) out.files.emplace(name, *content);
  const size_t marker = output.find(kEndOfPreamble);
  if (!out.ok || marker == std::string::npos) return out;
  // The preamble's output lines, each after a mark naming where it came from.
  std::istringstream preamble_output(output.substr(0, marker));
  int line = 0;
  for (std::string l; std::getline(preamble_output, l);) {
    ++line;
    if (l.find_first_not_of(" \t") == std::string::npos) continue;
    const size_t index = static_cast<size_t>(line - 1);
    if (index < preamble_lines.size())
      out.text += "#line " + std::to_string(preamble_lines[index].second) + " \"" +
                  preamble_lines[index].first + "\"\n";
    out.text += l + "\n";
  }
  const size_t rest = output.find('\n', marker);
  out.text += "#line 1 \"" + input.path + "\"\n";
  if (rest != std::string::npos) out.text += output.substr(rest + 1);
  return out;
}

// The preamble glslang needs in front of a GLSL source: the include extension
// when it includes files (glslc turns it on implicitly and real shaders rely
// on that), the user's preamble, the -D defines.
bool NeedsIncludeExtension(const std::string& source) {
  return source.find("#include") != std::string::npos &&
         source.find("GL_GOOGLE_include_directive") == std::string::npos;
}
std::string GlslPreamble(const CompileInput& input, const CompileOptions& options,
                         const UserPreamble& user) {
  std::string preamble;
  if (NeedsIncludeExtension(input.source))
    preamble = "#extension GL_GOOGLE_include_directive : enable\n";
  return FullPreamble(preamble + user.text, options);
}

// ES 1.00/3.00 and GLSL < 3.30: what glslang says of the shader in its own
// language decides whether it compiles (the device compiler's verdict:
// reserved words, ES 1.00 scoping); then its preprocessed text is lifted
// (frontend/lifting.h) and compiled to SPIR-V.
GlslangAttempt CompileLifted(const CompileInput& input, const CompileOptions& options,
                             const std::string& text, const std::string& full_preamble,
                             const UserPreamble& user, bool include_line,
                             const LanguageInfo& language) {
  GlslangAttempt verdict = RunGlslang(input, options, text, full_preamble, Target::kNone, false,
                                      DefaultVersionOf(language));
  if (!verdict.ok) return verdict;
  std::optional<StageTimer> lifting_timer(RunStage::kLifting);
  std::vector<std::pair<std::string, int>> preamble_lines;
  if (include_line) preamble_lines.emplace_back("", 0);
  preamble_lines.insert(preamble_lines.end(), user.lines.begin(), user.lines.end());
  PreprocessedSource preprocessed =
      PreprocessInOwnLanguage(input, options, text, full_preamble, preamble_lines, language);
  if (!preprocessed.ok) {
    verdict.ok = false;
    ParseInfoLog(preprocessed.log, input.path, input.source, &verdict.diagnostics);
    if (!HasErrors(verdict.diagnostics))
      verdict.diagnostics.push_back(
          {Severity::kError, {input.path}, "glslang could not preprocess the shader"});
    return verdict;
  }
  const LiftedSource lifted =
      LiftPreprocessed(preprocessed.text, language, input.stage, input.path,
                       [&](const std::string& name) -> const std::string* {
                         if (name == input.path) return &input.source;
                         for (const auto& [path, preamble_text] : options.preamble)
                           if (name == path) return &preamble_text;
                         auto it = preprocessed.files.find(name);
                         return it == preprocessed.files.end() ? nullptr : &it->second;
                       });
  lifting_timer.reset();
  GlslangAttempt attempt =
      RunGlslang(input, options, lifted.text, "", Target::kOpenGl, false, DefaultVersion{});
  attempt.included = std::move(verdict.included);
  for (Diagnostic& d : attempt.diagnostics) d.message = InUserNames(d.message, lifted);
  if (!attempt.ok && HasErrors(attempt.diagnostics))
    attempt.diagnostics.back().notes.push_back(
        "glslang accepts the shader as " + std::string(language.es ? "GLSL ES " : "GLSL ") +
        std::to_string(language.version) +
        "; this error is in tierlint's rewrite of it for SPIR-V: please report it");
  if (attempt.ok) RestoreUserNames(lifted, &attempt.spirv);
  return attempt;
}

// Notes that say what to do about the errors users of engines meet first.
void AddHints(const std::string& source, std::vector<Diagnostic>* diagnostics) {
  static const std::regex kRawString(R"(\bR"[A-Za-z_]{0,16}\()");
  bool hinted_raw_string = false;
  for (Diagnostic& d : *diagnostics) {
    if (d.severity < Severity::kError) continue;
    static const std::string kUndefined = "undefined macro in expression";
    if (d.message.find(kUndefined) != std::string::npos)
      d.notes.push_back(
          "the application defines it when it compiles the shader: define it here with "
          "-D NAME=VALUE or the config's \"defines\"");
    if (!hinted_raw_string && std::regex_search(source, kRawString)) {
      d.notes.push_back(
          "this looks like C++ source with the shader in a raw string literal (R\"(...)\"): "
          "give tierlint the shader text itself, in a file of its own");
      hinted_raw_string = true;
    }
  }
}

}  // namespace

void InitializeFrontEnd() {
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });
}

bool BytesToWords(const std::string& bytes, std::vector<uint32_t>* words) {
  if (bytes.size() % 4 != 0) return false;
  words->resize(bytes.size() / 4);
  if (!bytes.empty()) std::memcpy(words->data(), bytes.data(), bytes.size());
  return true;
}

std::vector<Diagnostic> ValidateSpirv(const std::vector<uint32_t>& words, const std::string& path) {
  std::vector<Diagnostic> out;
  if (words.size() < 5) {
    out.push_back({Severity::kError, {path}, "invalid SPIR-V: shorter than the 5-word header"});
    return out;
  }
  spvtools::SpirvTools tools(EnvForVersion(words[1]));
  std::string messages;
  tools.SetMessageConsumer(
      [&](spv_message_level_t level, const char*, const spv_position_t& pos, const char* message) {
        if (level > SPV_MSG_ERROR) return;
        if (!messages.empty()) messages += "; ";
        messages += message;
        (void)pos;
      });
  spvtools::ValidatorOptions options;
  options.SetScalarBlockLayout(true);
  if (!tools.Validate(words.data(), words.size(), options)) {
    if (messages.empty()) messages = "rejected";
    out.push_back({Severity::kError, {path}, "invalid SPIR-V (spirv-val): " + ValidUtf8(messages)});
  }
  return out;
}

// What Preprocess() and Compile() both start from: the user's preamble, the
// full preamble glslang reads, the language, and the text glslang is given.
struct PreparedSource {
  UserPreamble user;
  std::string full_preamble;
  LanguageInfo language;
  std::string text;
};
PreparedSource PrepareSource(const CompileInput& input, const CompileOptions& options) {
  PreparedSource p;
  p.user = PrepareUserPreamble(options);
  if (input.kind == SourceKind::kHlsl) {
    p.language.kind = SourceKind::kHlsl;
    p.language.name = "hlsl";
    p.language.vulkan = true;
    p.full_preamble = FullPreamble(p.user.text, options);
    p.text = input.source;
  } else {
    p.language = DetectGlslLanguage(input.source, p.user.version);
    p.full_preamble = GlslPreamble(input, options, p.user);
    p.text = GlslangText(input.source, p.language);
  }
  return p;
}

namespace {

// The versions glslang has tables for (its MapVersionToIndex); any other
// fails in the compile, not in a warm-up.
bool GlslangKnowsVersion(int version, bool es) {
  static const int kDesktop[] = {110, 120, 130, 140, 150, 330, 400, 410, 420, 430, 440, 450, 460};
  if (es) return version == 100 || version == 300 || version == 310 || version == 320;
  return version == 100 ||
         std::find(std::begin(kDesktop), std::end(kDesktop), version) != std::end(kDesktop);
}

}  // namespace

std::vector<BuiltInTablesKey> BuiltInTablesFor(const CompileInput& input,
                                               const CompileOptions& options) {
  if (input.kind != SourceKind::kGlsl) return {};
  const PreparedSource prepared = PrepareSource(input, options);
  const LanguageInfo& language = prepared.language;
  const int version = language.version == 0 ? 100 : language.version;
  const bool es = language.version == 0 || language.version == 100 || language.es;
  if (!GlslangKnowsVersion(version, es)) return {};
  const auto client = [](Target target) { return static_cast<uint8_t>(target); };
  if (language.lifted)
    return {{version, es, client(Target::kNone)},
            {language.es ? 310 : 330, language.es, client(Target::kOpenGl)}};
  const bool vulkan = LooksLikeVulkanGlsl(input.source) || PortableToVulkan(input.source);
  return {{version, es, client(vulkan ? Target::kVulkan : Target::kOpenGl)}};
}

void BuildBuiltInTables(const std::vector<BuiltInTablesKey>& keys) {
  InitializeFrontEnd();
  for (const BuiltInTablesKey& key : keys) {
    if (!GlslangKnowsVersion(key.version, key.es) || key.client > 2) continue;
    CompileInput input;
    input.path = "<built-in tables>";
    input.stage = Stage::kFragment;
    input.source = "#version " + std::to_string(key.version) +
                   (key.es && key.version != 100 ? " es" : "") + "\nvoid main() {}\n";
    const auto target = static_cast<Target>(key.client);
    RunGlslang(input, CompileOptions{}, input.source, "", target, false, DefaultVersion{});
  }
}

Result<std::string> Preprocess(const CompileInput& input, const CompileOptions& options) {
  if (options.isolation) return options.isolation->Preprocess(input, options);
  const StageTimer timer(RunStage::kVariants);
  InitializeFrontEnd();
  if (input.kind == SourceKind::kSpirv) return Error{"SPIR-V has no preprocessor"};
  const bool hlsl = input.kind == SourceKind::kHlsl;
  const PreparedSource prepared = PrepareSource(input, options);
  const std::string& full_preamble = prepared.full_preamble;
  const std::string& text = prepared.text;
  if (auto oversized = CheckMacroExpansion(input, options, input.source, full_preamble))
    return Error{FormatDiagnostic(*oversized)};
  glslang::TShader shader(ToGlslang(input.stage));
  const ShaderStrings strings(text, input.path);
  // The client the compile tries first (below), so that both use the same
  // built-in tables; a language that is lifted checks in its own (kNone).
  Target target = Target::kNone;
  if (hlsl || LooksLikeVulkanGlsl(input.source))
    target = Target::kVulkan;
  else if (!prepared.language.lifted)
    target = PortableToVulkan(input.source) ? Target::kVulkan : Target::kOpenGl;
  const EShMessages messages =
      SetUpShader(shader, input, options, text, full_preamble, target, hlsl, strings);
  Includer includer(input.path, options);
  std::string output;
  const DefaultVersion version = DefaultVersionOf(prepared.language);
  if (!shader.preprocess(GetDefaultResources(), version.version, version.profile, false, false,
                         messages, &output, includer))
    return Error{shader.getInfoLog()};
  return output;
}

CompiledShader Compile(const CompileInput& input, const CompileOptions& options) {
  if (options.isolation) return options.isolation->Compile(input, options);
  InitializeFrontEnd();
  CompiledShader out;
  out.stage = input.stage;
  if (input.kind == SourceKind::kSpirv) {
    out.language.kind = SourceKind::kSpirv;
    out.language.name = "spirv";
    std::vector<uint32_t> words;
    if (!BytesToWords(input.source, &words)) {
      out.diagnostics.push_back({Severity::kError,
                                 {input.path},
                                 "invalid SPIR-V: the file size is not a multiple of 4 bytes"});
      return out;
    }
    out.diagnostics = ValidateSpirv(words, input.path);
    if (HasErrors(out.diagnostics)) return out;
    out.language.version =
        static_cast<int>(((words[1] >> 16) & 0xff) * 100 + ((words[1] >> 8) & 0xff) * 10);
    if (options.optimize && !Optimize(&words, false, input.path, &out.diagnostics)) return out;
    out.spirv = std::move(words);
    out.ok = true;
    return out;
  }

  const bool hlsl = input.kind == SourceKind::kHlsl;
  const PreparedSource prepared = PrepareSource(input, options);
  const UserPreamble& user = prepared.user;
  const std::string& full_preamble = prepared.full_preamble;
  const std::string& text = prepared.text;
  out.language = prepared.language;

  if (auto oversized = CheckMacroExpansion(input, options, input.source, full_preamble)) {
    out.diagnostics.push_back(std::move(*oversized));
    return out;
  }
  GlslangAttempt attempt;
  if (out.language.lifted) {
    attempt = CompileLifted(input, options, text, full_preamble, user,
                            NeedsIncludeExtension(input.source), out.language);
  } else {
    const bool vulkan_first =
        hlsl || LooksLikeVulkanGlsl(input.source) || PortableToVulkan(input.source);
    const DefaultVersion version = DefaultVersionOf(out.language);
    attempt = RunGlslang(input, options, text, full_preamble,
                         vulkan_first ? Target::kVulkan : Target::kOpenGl, hlsl, version);
    if (!attempt.ok && !hlsl) {
      // Vulkan GLSL without tell-tale syntax, or OpenGL GLSL with it: try the other.
      GlslangAttempt other =
          RunGlslang(input, options, text, full_preamble,
                     vulkan_first ? Target::kOpenGl : Target::kVulkan, false, version);
      if (other.ok) attempt = std::move(other);
    }
  }
  out.included_files = attempt.included;
  out.diagnostics = std::move(attempt.diagnostics);
  LocatePreambleDiagnostics(user, !hlsl && NeedsIncludeExtension(input.source), &out.diagnostics);
  if (!attempt.ok) {
    AddHints(input.source, &out.diagnostics);
    return out;
  }
  out.language.vulkan = hlsl || (!out.language.lifted && LooksLikeVulkanGlsl(input.source));
  std::vector<uint32_t> words = std::move(attempt.spirv);
  if (options.optimize && !Optimize(&words, hlsl, input.path, &out.diagnostics)) return out;
  out.spirv = std::move(words);
  out.ok = true;
  return out;
}

}  // namespace tierlint
