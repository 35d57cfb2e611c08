#include "driver/inputs.h"

#include <fnmatch.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/file_io.h"
#include "core/paths.h"

namespace tierlint {
namespace fs = std::filesystem;

// As in .gitignore: a pattern with no '/' matches any one name in the path
// ("third_party", "*.spv"); one with a '/' matches the path or one of its
// leading folders ("shaders/gen", "*/generated/*").
bool Excluded(const std::string& file, const std::vector<std::string>& excludes) {
  for (const std::string& pattern : excludes) {
    const bool by_name = pattern.find('/') == std::string::npos;
    for (std::string part = file; !part.empty();) {
      const auto slash = part.find_last_of('/');
      const std::string candidate =
          by_name && slash != std::string::npos ? part.substr(slash + 1) : part;
      if (fnmatch(pattern.c_str(), candidate.c_str(), 0) == 0) return true;
      if (slash == std::string::npos || slash == 0) break;
      part.resize(slash);
    }
  }
  return false;
}

std::vector<std::string> CollectInputs(const std::vector<std::string>& paths,
                                       std::vector<Diagnostic>* diagnostics,
                                       const std::vector<std::string>& excludes, bool stage_given) {
  std::vector<std::string> out;
  for (const std::string& path : paths) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
      std::vector<std::string> found;
      size_t stageless = 0;  // NAME.glsl files left out
      for (auto it = fs::recursive_directory_iterator(
               path, fs::directory_options::skip_permission_denied, ec);
           !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
        if (!it->is_regular_file(ec)) continue;
        const std::string file = it->path().string();
        if (IsShaderPath(file)) {
          found.push_back(ReportPath(it->path()));
        } else if (PathEndsWith(file, ".glsl") && !Excluded(ReportPath(it->path()), excludes)) {
          if (stage_given)
            found.push_back(ReportPath(it->path()));
          else
            ++stageless;
        }
      }
      if (stageless > 0)
        diagnostics->push_back(
            {Severity::kNote,
             {path},
             std::to_string(stageless) +
                 " .glsl file(s) left out: their names do not say a stage (includes, usually)",
             {"to analyze them as shaders, pass --stage vert|frag|comp or name them "
              "NAME.frag.glsl / NAME.vert.glsl"}});
      // A folder with no shaders is a wrong path in CI more often than not: an
      // error, not a green run over nothing.
      const size_t shaders = found.size();
      found.erase(std::remove_if(found.begin(), found.end(),
                                 [&](const std::string& f) { return Excluded(f, excludes); }),
                  found.end());
      if (found.empty() && shaders > 0)
        diagnostics->push_back({Severity::kWarning,
                                {path},
                                "--exclude leaves out all " + std::to_string(shaders) +
                                    " shader files of this folder"});
      else if (found.empty())
        diagnostics->push_back(
            {Severity::kError,
             {path},
             "no shader files in this folder (.vert .frag .comp .geom .tesc .tese, .vs .fs .cs "
             ".gs .vsh .fsh .csh, NAME.STAGE.glsl, .hlsl, .spv)"});
      std::sort(found.begin(), found.end());
      out.insert(out.end(), found.begin(), found.end());
    } else if (fs::exists(path, ec)) {
      if (!Excluded(ReportPath(path), excludes)) out.push_back(ReportPath(path));
    } else {
      diagnostics->push_back({Severity::kError, {path}, "no such file or directory"});
    }
  }
  // A file named twice (or in two folder arguments) is analyzed once.
  std::vector<std::string> unique;
  for (std::string& file : out)
    if (std::find(unique.begin(), unique.end(), file) == unique.end())
      unique.push_back(std::move(file));
  return unique;
}

AnalyzedInput AnalyzeSource(const std::string& path, const std::string& source, Stage stage,
                            SourceKind kind, const CompileOptions& options) {
  AnalyzedInput input;
  input.file = path;
  input.stage = stage;
  if (kind != SourceKind::kSpirv) input.source = source;
  CompiledShader compiled = Compile({path, source, stage, kind}, options);
  input.language = compiled.language;
  input.diagnostics = std::move(compiled.diagnostics);
  input.included_files = std::move(compiled.included_files);
  if (compiled.fault == CompileFault::kCrashed) input.status = InputStatus::kCrashed;
  if (compiled.fault == CompileFault::kTimeout) input.status = InputStatus::kTimeout;
  if (!compiled.ok) return input;
  auto analysis = ShaderAnalysis::Create(std::move(compiled.spirv), stage);
  if (!analysis) {
    input.diagnostics.push_back({Severity::kError, {path}, analysis.error()});
    return input;
  }
  input.analysis = std::move(analysis.value());
  if (kind != SourceKind::kSpirv) input.analysis->set_source_text(source, path);
  input.status = InputStatus::kOk;
  return input;
}

bool LoadInput(const std::string& path, const InputOptions& options, LoadedFile* file,
               AnalyzedInput* out_failed) {
  AnalyzedInput& failed = *out_failed;
  failed.file = path;
  const SourceKind kind = SourceKindFromPath(path);
  const auto unsaved = options.unsaved_sources.find(path);
  std::error_code ec;
  const auto size =
      unsaved != options.unsaved_sources.end() ? unsaved->second.size() : fs::file_size(path, ec);
  if (ec) {
    failed.diagnostics.push_back(
        {Severity::kError, {path}, "cannot read the file: " + ec.message()});
    return false;
  }
  if (size > options.max_file_bytes) {
    failed.diagnostics.push_back({Severity::kError,
                                  {path},
                                  "the file is " + std::to_string(size) + " bytes, over the " +
                                      std::to_string(options.max_file_bytes) +
                                      "-byte input limit (--max-file-size)"});
    return false;
  }
  const std::optional<std::string> bytes =
      unsaved != options.unsaved_sources.end() ? unsaved->second : ReadFile(path);
  if (!bytes) {
    failed.diagnostics.push_back({Severity::kError, {path}, "cannot read the file"});
    return false;
  }
  const std::string& source = *bytes;
  // The file name's stage wins: --stage is for names that do not say (.glsl,
  // .hlsl), so `--stage frag` over a folder never compiles a .vert as a fragment shader.
  std::optional<Stage> stage = StageFromPath(path) ? StageFromPath(path) : options.stage;
  if (kind == SourceKind::kSpirv && !stage) {
    // A binary says its stage in its entry point.
    std::vector<uint32_t> words;
    if (BytesToWords(source, &words) && words.size() > 5) {
      for (size_t i = 5; i < words.size();) {
        uint32_t length = words[i] >> 16;
        if (length == 0 || i + length > words.size()) break;
        if ((words[i] & 0xffff) == spv::OpEntryPoint && length > 1) {
          switch (words[i + 1]) {
            case spv::ExecutionModelVertex:
              stage = Stage::kVertex;
              break;
            case spv::ExecutionModelGLCompute:
              stage = Stage::kCompute;
              break;
            case spv::ExecutionModelGeometry:
              stage = Stage::kGeometry;
              break;
            default:
              stage = Stage::kFragment;
          }
          break;
        }
        i += length;
      }
    }
    if (!stage) stage = Stage::kFragment;  // validation reports what is wrong
  }
  if (!stage) {
    failed.source = source;
    failed.diagnostics.push_back(
        {Severity::kError,
         {path},
         "cannot tell the shader stage from the file name; pass --stage vert|frag|comp"});
    return false;
  }
  if (kind != SourceKind::kSpirv && source.find('\0') != std::string::npos) {
    failed.stage = *stage;
    failed.diagnostics.push_back(
        {Severity::kError, {path}, "the file contains NUL bytes; it is not shader source text"});
    return false;
  }
  if (kind != SourceKind::kSpirv && source.rfind("\xef\xbb\xbf", 0) == 0) {
    // glslang, and the GL drivers that compile the shader on the device, read
    // a byte-order mark as stray characters.
    failed.stage = *stage;
    failed.diagnostics.push_back({Severity::kError,
                                  {path, 1, 1},
                                  "the file starts with a UTF-8 byte-order mark, which GLSL "
                                  "compilers reject; save it without one"});
    return false;
  }
  file->path = path;
  file->source = source;
  file->stage = *stage;
  file->kind = kind;
  return true;
}

std::string IncludeRootFor(const std::string& input_path, const InputOptions& options) {
  if (!options.include_root.empty()) return options.include_root;
  std::error_code ec;
  for (fs::path dir = fs::absolute(input_path, ec).parent_path(); !ec && !dir.empty();
       dir = dir.parent_path()) {
    if (fs::exists(dir / ".git", ec)) return ReportPath(dir);
    if (dir == dir.root_path()) break;
  }
  return ".";
}

AnalyzedInput AnalyzeInput(const std::string& path, const InputOptions& options) {
  LoadedFile file;
  AnalyzedInput failed;
  if (!LoadInput(path, options, &file, &failed)) return failed;
  CompileOptions compile = options.compile;
  compile.include_roots = {IncludeRootFor(path, options)};
  return AnalyzeSource(path, file.source, file.stage, file.kind, compile);
}

}  // namespace tierlint
