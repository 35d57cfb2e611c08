#include "driver/file_variants.h"

#include <filesystem>
#include <unordered_map>

#include "core/file_io.h"
#include "core/hash.h"
#include "core/paths.h"
#include "frontend/compiler.h"
#include "frontend/variants.h"

namespace tierlint {

std::vector<AnalyzedInput> AnalyzeFileVariants(const std::string& path, const RunOptions& options,
                                               const LintConfig& config) {
  std::vector<AnalyzedInput> out;
  LoadedFile file;
  AnalyzedInput failed;
  if (!LoadInput(path, options.input, &file, &failed)) {
    out.push_back(std::move(failed));
    return out;
  }
  std::vector<VariantAxis> axes;
  if (file.kind != SourceKind::kSpirv) axes = FindPragmaAxes(file.source);
  for (const std::vector<std::string>& keywords : config.variants) {
    VariantAxis axis;
    axis.origin = "config";
    axis.keywords = keywords;
    AddUserAxis(std::move(axis), &axes);
  }
  for (const std::string& text : options.variant_axes)
    AddUserAxis(ParseVariantAxis(text, "command line"), &axes);
  // The file fails as a whole: one entry with the error, no variants.
  const auto fail = [&](const std::string& where, const std::string& message) {
    failed.file = path;
    failed.stage = file.stage;
    failed.diagnostics.push_back({Severity::kError, {where}, message});
    out.push_back(std::move(failed));
    return std::move(out);
  };
  auto variants = ExpandVariants(axes, options.max_variants);
  if (!variants) return fail(path, variants.error());
  // A config is part of the tree under review (a pull request can change it):
  // the files it names must lie under the include root or the config's own
  // folder, like an #include. What the command line names is the workflow's
  // choice and is not checked.
  const std::string include_root = IncludeRootFor(path, options.input);
  const std::string config_folder = std::filesystem::path(config.path).parent_path().string();
  const auto inside_tree = [&](const std::string& named) {
    return IsWithinFolder(named, include_root) ||
           IsWithinFolder(named, config_folder.empty() ? "." : config_folder);
  };
  const auto outside_message = [&](const std::string& named, const std::string& key) {
    return "its \"" + key + "\" names '" + named + "', outside the include root '" + include_root +
           "' and the config's folder (--include-root sets the root)";
  };
  for (const std::string& dir : config.include_dirs)
    if (!inside_tree(dir)) return fail(config.path, outside_message(dir, "include_dirs"));
  // The config's preamble files go before the command line's (project-wide
  // first, then what this run adds).
  std::vector<CompileOptions::PreambleFile> config_preamble;
  for (const std::string& preamble_file : config.preamble_files) {
    if (!inside_tree(preamble_file))
      return fail(config.path, outside_message(preamble_file, "preamble"));
    std::optional<std::string> text = ReadFile(preamble_file);
    if (!text)
      return fail(config.path, "cannot read the preamble file '" + preamble_file +
                                   "' named in its \"preamble\"");
    config_preamble.push_back({preamble_file, std::move(*text)});
  }
  std::unordered_map<uint64_t, int> first_with_text;
  for (const Variant& variant : *variants) {
    CompileOptions compile = options.input.compile;
    compile.preamble.insert(compile.preamble.begin(), config_preamble.begin(),
                            config_preamble.end());
    if (!compile.glsl_version) compile.glsl_version = config.glsl_version;
    compile.include_roots = {include_root};
    for (const std::string& dir : config.include_dirs) compile.include_dirs.push_back(dir);
    // A name defined on the command line wins over the config's and the
    // variant's definition of it (glslang would say "Macro redefined").
    const auto add_define = [&compile](const std::string& name, const std::string& value) {
      for (const auto& [existing, ignored] : compile.defines)
        if (existing == name) return;
      compile.defines.emplace_back(name, value);
    };
    for (const std::string& d : config.defines) {
      const auto eq = d.find('=');
      add_define(d.substr(0, eq), eq == std::string::npos ? "" : d.substr(eq + 1));
    }
    for (const std::string& define : variant.defines) add_define(define, "");
    // Variants whose preprocessed text is the same compile to the same code.
    int duplicate_of = -1;
    if (variants->size() > 1) {
      auto text = Preprocess({path, file.source, file.stage, file.kind}, compile);
      if (text) {
        auto [it, inserted] = first_with_text.emplace(Hash64(*text), static_cast<int>(out.size()));
        if (!inserted) duplicate_of = it->second;
      }
    }
    AnalyzedInput input;
    if (duplicate_of >= 0) {
      input.file = path;
      input.stage = file.stage;
      input.language = out[duplicate_of].language;
      input.status = out[duplicate_of].status;
      input.identical_to = duplicate_of;
    } else {
      input = AnalyzeSource(path, file.source, file.stage, file.kind, compile);
    }
    input.variant_name = variant.name;
    input.variant_defines = variant.defines;
    out.push_back(std::move(input));
  }
  return out;
}

}  // namespace tierlint
