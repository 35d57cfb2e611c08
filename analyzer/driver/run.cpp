#include "driver/run.h"

#include <elf.h>
#include <link.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <thread>
#include <tuple>
#include <unordered_map>

#include "core/hash.h"
#include "cost/cost_engine.h"
#include "cost/support.h"
#include "driver/cache.h"
#include "driver/lint.h"
#include "driver/variants.h"
#include "reports/profile_json.h"
#include "reports/score_json.h"

namespace tierlint {

Diagnostic DiagnosticFromError(const std::string& file, const std::string& error) {
  // Loader errors read "file[:line:col]: error: message"; keep the location.
  Diagnostic d;
  d.severity = Severity::kError;
  d.location.file = file;
  d.message = error;
  static const std::regex kPrefixed(R"(^(.*?)(?::(\d+):(\d+))?: error: (.*)$)");
  std::smatch m;
  if (std::regex_match(error, m, kPrefixed) && m[1] == file) {
    if (m[2].matched) {
      d.location.line = std::stoi(m[2]);
      d.location.column = std::stoi(m[3]);
    }
    d.message = m[4];
  }
  return d;
}

Result<std::vector<const GpuModel*>> SelectModels(const ModelSet& models,
                                                  const std::vector<std::string>& ids,
                                                  std::optional<Tier> tier) {
  std::vector<const GpuModel*> selected;
  if (ids.empty()) {
    for (const GpuModel& m : models.models)
      if (!tier || m.tier == *tier) selected.push_back(&m);
  } else {
    for (const std::string& id : ids) {
      const GpuModel* m = models.Find(id);
      if (!m) {
        std::string known;
        for (const GpuModel& k : models.models) known += (known.empty() ? "" : ", ") + k.id;
        return Error{"unknown GPU model '" + id + "' (known: " + known + ")"};
      }
      if (!tier || m->tier == *tier) selected.push_back(m);
    }
  }
  if (selected.empty()) return Error{"no GPU model matches the --gpu / --tier selection"};
  return selected;
}

bool ConfigWantsModel(const LintConfig& config, const GpuModel& model) {
  const bool id_ok = config.models.empty() || std::find(config.models.begin(), config.models.end(),
                                                        model.id) != config.models.end();
  const bool tier_ok = config.tiers.empty() ||
                       std::find(config.tiers.begin(), config.tiers.end(), TierName(model.tier)) !=
                           config.tiers.end();
  return id_ok && tier_ok;
}

Json ModelSummaryJson(const GpuModel& m) {
  return Json{{"id", m.id},
              {"name", m.name},
              {"vendor", m.vendor},
              {"architecture", m.architecture},
              {"tier", TierName(m.tier)},
              {"gles", m.gles},
              {"alu", AluOrganisationName(m.fragment.alu.organisation)},
              {"fragment_precision", PrecisionModeName(m.fragment.precision.mode)},
              {"market_share_percent", Number(m.market_share_percent.value)},
              {"seed_flops_per_tex", Number(m.seed_flops_per_tex.value)}};
}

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
  auto variants = ExpandVariants(axes, options.max_variants);
  if (!variants) {
    failed.file = path;
    failed.stage = file.stage;
    failed.diagnostics.push_back({Severity::kError, {path}, variants.error()});
    out.push_back(std::move(failed));
    return out;
  }
  std::unordered_map<uint64_t, int> first_with_text;
  for (const Variant& variant : *variants) {
    CompileOptions compile = options.input.compile;
    for (const std::string& dir : config.include_dirs) compile.include_dirs.push_back(dir);
    for (const std::string& d : config.defines) {
      const auto eq = d.find('=');
      compile.defines.push_back({d.substr(0, eq), eq == std::string::npos ? "" : d.substr(eq + 1)});
    }
    for (const std::string& define : variant.defines) compile.defines.push_back({define, ""});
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

namespace {

// Everything one input file contributes to the report; computed on a worker
// thread (or read from the cache) and merged in file order.
struct FileResult {
  std::vector<Json> entries;
  std::vector<std::tuple<Finding, std::string, std::string>> findings;  // finding, file, variant
  std::vector<Suppression> suppressions;
  std::vector<Diagnostic> diagnostics;
  bool bad_input = false;
  std::vector<std::pair<std::string, std::string>> included;  // path, content hash
};

Json DiagnosticsJson(const std::vector<Diagnostic>& diagnostics) {
  Json out = Json::array();
  for (const Diagnostic& d : diagnostics) out.push_back(DiagnosticToJson(d));
  return out;
}

Json FileResultToJson(const FileResult& r) {
  Json j;
  j["entries"] = r.entries;
  Json findings = Json::array();
  for (const auto& [f, file, variant] : r.findings)
    findings.push_back({{"finding", FindingToJson(f)}, {"file", file}, {"variant", variant}});
  j["findings"] = findings;
  Json suppressions = Json::array();
  for (const Suppression& s : r.suppressions) suppressions.push_back(SuppressionToJson(s));
  j["suppressions"] = suppressions;
  j["diagnostics"] = DiagnosticsJson(r.diagnostics);
  j["bad_input"] = r.bad_input;
  Json included = Json::array();
  for (const auto& [path, hash] : r.included) included.push_back({path, hash});
  j["included"] = included;
  return j;
}

FileResult FileResultFromJson(const Json& j) {
  FileResult r;
  for (const Json& e : j.at("entries")) r.entries.push_back(e);
  for (const Json& f : j.at("findings"))
    r.findings.emplace_back(FindingFromJson(f.at("finding")), f.at("file").get<std::string>(),
                            f.at("variant").get<std::string>());
  for (const Json& s : j.at("suppressions")) r.suppressions.push_back(SuppressionFromJson(s));
  for (const Json& d : j.at("diagnostics")) r.diagnostics.push_back(DiagnosticFromJson(d));
  r.bad_input = j.at("bad_input").get<bool>();
  for (const Json& i : j.at("included"))
    r.included.emplace_back(i.at(0).get<std::string>(), i.at(1).get<std::string>());
  return r;
}

std::string ReadBytes(const std::string& path, bool* ok) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  *ok = static_cast<bool>(in) || in.eof();
  return ss.str();
}

// The linker's build ID of this executable (a hash of everything linked in),
// read from its own ELF notes; __DATE__/__TIME__ of this file would stay the
// same when only another source file changed.
std::string BuildIdentity() {
  static const std::string identity = [] {
    std::string id;
    dl_iterate_phdr(
        [](dl_phdr_info* info, size_t, void* out) {
          auto* result = static_cast<std::string*>(out);
          for (int i = 0; i < info->dlpi_phnum; ++i) {
            const ElfW(Phdr)& phdr = info->dlpi_phdr[i];
            if (phdr.p_type != PT_NOTE) continue;
            const char* at = reinterpret_cast<const char*>(info->dlpi_addr + phdr.p_vaddr);
            const char* end = at + phdr.p_memsz;
            while (at + sizeof(ElfW(Nhdr)) <= end) {
              const auto* note = reinterpret_cast<const ElfW(Nhdr)*>(at);
              const char* name = at + sizeof(ElfW(Nhdr));
              const char* desc = name + ((note->n_namesz + 3) & ~3u);
              if (note->n_type == NT_GNU_BUILD_ID && note->n_namesz == 4 &&
                  std::memcmp(name, "GNU", 4) == 0 && desc + note->n_descsz <= end)
                *result = HashHex(std::string(desc, note->n_descsz));
              at = desc + ((note->n_descsz + 3) & ~3u);
            }
          }
          return 1;  // the first object is the executable itself
        },
        &id);
    return id.empty() ? std::string(__DATE__ " " __TIME__) : id;
  }();
  return identity;
}

// What a file's result depends on, besides the file itself.
std::string RunFingerprint(const RunOptions& options, const ModelSet& models,
                           const std::vector<const GpuModel*>& selected) {
  Json j;
  j["version"] = TIERLINT_VERSION;
  // The build, so a rebuilt tierlint (new rules, new analyses) never serves
  // results an older build cached.
  j["build"] = BuildIdentity();
  j["models"] = models.fingerprint;
  Json ids = Json::array();
  for (const GpuModel* m : selected) ids.push_back(m->id);
  j["selected"] = ids;
  j["models_from_command_line"] = options.models_from_command_line;
  const CompileOptions& c = options.input.compile;
  j["include_dirs"] = c.include_dirs;
  Json defines = Json::array();
  for (const auto& [name, value] : c.defines) defines.push_back(name + "=" + value);
  j["defines"] = defines;
  j["entry"] = c.entry_point;
  j["max_macro_expansion"] = c.max_macro_expansion;
  j["stage"] = options.input.stage ? StageName(*options.input.stage) : "";
  j["max_file_bytes"] = options.input.max_file_bytes;
  j["variants"] = options.variant_axes;
  j["max_variants"] = options.max_variants;
  j["lint"] = options.lint;
  j["lines"] = options.include_lines;
  if (!options.baseline_file.empty()) {
    bool ok = false;
    j["baseline"] = HashHex(ReadBytes(options.baseline_file, &ok)) + options.baseline_file;
  }
  return j.dump();
}

FileResult ProcessFile(const std::string& file, size_t file_index, const RunOptions& options,
                       const ModelSet& models, const std::vector<const GpuModel*>& selected,
                       const std::vector<GpuScore>& baseline_scores, const LintConfig& config) {
  FileResult result;
  std::vector<AnalyzedInput> variants = AnalyzeFileVariants(file, options, config);
  std::vector<std::string> included;
  bool suppressions_read = false;
  // Each diagnostic with the variants it came from: printed once per file.
  std::vector<std::pair<Diagnostic, std::vector<std::string>>> printed;
  for (size_t v = 0; v < variants.size(); ++v) {
    AnalyzedInput& input = variants[v];
    for (const Diagnostic& d : input.diagnostics) {
      auto same = std::find_if(printed.begin(), printed.end(),
                               [&](const auto& p) { return SameDiagnostic(p.first, d); });
      if (same == printed.end())
        printed.push_back({d, {input.variant_name}});
      else if (same->second.back() != input.variant_name)
        same->second.push_back(input.variant_name);
    }
    if (input.status != InputStatus::kOk) result.bad_input = true;
    for (const std::string& inc : input.included_files)
      if (std::find(included.begin(), included.end(), inc) == included.end())
        included.push_back(inc);
    Json j;
    j["file"] = input.file;
    j["file_index"] = file_index;
    j["stage"] = StageName(input.stage);
    j["language"] = LanguageToJson(input.language);
    j["status"] = InputStatusName(input.status);
    j["variant"] = {{"name", input.variant_name}, {"index", v}, {"defines", input.variant_defines}};
    j["diagnostics"] = DiagnosticsJson(input.diagnostics);
    if (input.identical_to >= 0)
      j["identical_to"] = {{"file", input.file},
                           {"variant", variants[input.identical_to].variant_name}};
    if (input.analysis) {
      input.analysis->set_user_ranges(config.ranges);
      if (options.lint && !suppressions_read) {
        suppressions_read = true;
        for (Suppression& s : ParseSuppressions(input.source, input.file))
          result.suppressions.push_back(std::move(s));
      }
      j["profile"] = ProfileToJson(*input.analysis);
      if (!options.include_lines) j["profile"].erase("lines");
      Json gpus = Json::array();
      std::vector<GpuScore> scores;
      for (size_t i = 0; i < selected.size(); ++i) {
        const GpuModel& m = *selected[i];
        TierBudget budget = models.budget(m.tier);
        auto override_it = config.budgets.find(TierName(m.tier));
        if (override_it != config.budgets.end()) {
          const BudgetOverride& o = override_it->second;
          if (o.width) budget.width = {*o.width, config.path, "estimated", "user budget"};
          if (o.height) budget.height = {*o.height, config.path, "estimated", "user budget"};
          if (o.fps) budget.fps = {*o.fps, config.path, "estimated", "user budget"};
          if (o.overdraw) budget.overdraw = {*o.overdraw, config.path, "estimated", "user budget"};
        }
        GpuScore score = ScoreOnModel(*input.analysis, m, budget);
        score.unsupported = UnsupportedReason(m, input.language, *input.analysis);
        Json s = ScoreToJson(score, input.file);
        if (!baseline_scores.empty() && baseline_scores[i].stage == score.stage)
          s["percent_of_baseline"] = Number(PercentOfBaseline(score, baseline_scores[i]));
        gpus.push_back(s);
        scores.push_back(score);
      }
      j["gpus"] = gpus;
      j["hazards"] = HazardsToJson(*input.analysis, selected);
      if (options.lint) {
        // The rules judge the GPUs this input's config chose (the run scores
        // the union of every input's choice), unless --gpu / --tier chose.
        std::vector<const GpuModel*> judged;
        std::vector<GpuScore> judged_scores;
        for (size_t i = 0; i < selected.size(); ++i)
          if (options.models_from_command_line || ConfigWantsModel(config, *selected[i])) {
            judged.push_back(selected[i]);
            judged_scores.push_back(scores[i]);
          }
        for (Finding& f : RunRules(*input.analysis, input, judged, judged_scores, config))
          result.findings.emplace_back(std::move(f), input.file, input.variant_name);
      }
      // The analysis is dropped here: only the JSON entry is kept (memory stays
      // flat however many variants a file has).
      input.analysis.reset();
    }
    result.entries.push_back(std::move(j));
  }
  for (auto& [diagnostic, in_variants] : printed) {
    if (in_variants.size() < variants.size())
      diagnostic.notes.push_back(VariantsNote(in_variants, variants.size()));
    result.diagnostics.push_back(std::move(diagnostic));
  }
  for (const std::string& path : included) {
    bool ok = false;
    const std::string bytes = ReadBytes(path, &ok);
    result.included.emplace_back(path, ok ? HashHex(bytes) : "");
  }
  return result;
}

}  // namespace

RunResult Run(const RunOptions& options, const ModelSet& models,
              const std::vector<const GpuModel*>& selected) {
  RunResult result;
  std::vector<std::string> files =
      CollectInputs(options.paths, &result.diagnostics, options.excludes);
  result.bad_input = HasErrors(result.diagnostics);

  // The baseline's score per model, for "% of baseline" (the seed's table).
  std::vector<GpuScore> baseline_scores;
  AnalyzedInput baseline;
  if (!options.baseline_file.empty()) {
    baseline = AnalyzeInput(options.baseline_file, options.input);
    for (const Diagnostic& d : baseline.diagnostics) result.diagnostics.push_back(d);
    if (!baseline.analysis) {
      // Every "% of baseline" would be blank: analyzing the inputs is wasted.
      result.diagnostics.push_back(
          {Severity::kError,
           {options.baseline_file},
           "the --baseline shader cannot be analyzed; no input was scored"});
      result.bad_input = true;
      result.baseline_failed = true;
      return result;
    }
    for (const GpuModel* m : selected)
      baseline_scores.push_back(ScoreOnModel(*baseline.analysis, *m, models.budget(m->tier)));
  }

  // Each file's config: --config, else the nearest .tierlint.json above it.
  std::map<std::string, Result<LintConfig>> configs;
  const LintConfig defaults;
  std::vector<const LintConfig*> file_configs(files.size(), &defaults);
  std::vector<std::string> config_text(files.size());
  for (size_t i = 0; i < files.size(); ++i) {
    if (options.config) {
      file_configs[i] = &*options.config;
    } else if (auto path = FindConfigFor(files[i])) {
      auto it = configs.find(*path);
      if (it == configs.end()) {
        it = configs.emplace(*path, LoadConfig(*path)).first;
        if (!it->second) {
          result.diagnostics.push_back(DiagnosticFromError(*path, it->second.error()));
          result.bad_input = true;
        }
      }
      if (it->second) file_configs[i] = &it->second.value();
    }
    config_text[i] = ConfigToJson(*file_configs[i]).dump();
  }

  // Shards split the files deterministically by a hash of their path.
  std::vector<size_t> work;
  for (size_t i = 0; i < files.size(); ++i)
    if (options.shard_count <= 1 || Hash64(files[i]) % options.shard_count == options.shard_index)
      work.push_back(i);

  const std::string fingerprint = RunFingerprint(options, models, selected);
  ResultCache cache(options.cache_dir);
  std::vector<FileResult> results(files.size());
  std::atomic<size_t> next{0}, done{0};
  auto worker = [&] {
    for (size_t w = next++; w < work.size(); w = next++) {
      const size_t i = work[w];
      bool ok = false;
      const std::string bytes = ReadBytes(files[i], &ok);
      const std::string key = HashHex(fingerprint + "\n" + config_text[i] + "\n" + files[i] + "\n" +
                                      std::to_string(i) + "\n" + (ok ? bytes : std::string()));
      bool hit = false;
      if (ok && cache.enabled()) {
        if (auto cached = cache.Load(key)) {
          try {
            FileResult r = FileResultFromJson(*cached);
            // An included file that changed invalidates the entry.
            bool fresh = true;
            for (const auto& [path, hash] : r.included) {
              bool read = false;
              const std::string now = ReadBytes(path, &read);
              if (!read || HashHex(now) != hash) fresh = false;
            }
            if (fresh) {
              results[i] = std::move(r);
              hit = true;
            }
          } catch (const std::exception&) {
            // A corrupt entry is recomputed.
          }
        }
      }
      if (!hit) {
        results[i] =
            ProcessFile(files[i], i, options, models, selected, baseline_scores, *file_configs[i]);
        // A crash or a timeout depends on --timeout and the machine's load: not cached.
        const bool faulted =
            std::any_of(results[i].entries.begin(), results[i].entries.end(), [](const Json& e) {
              return e.value("status", "") == "crashed" || e.value("status", "") == "timeout";
            });
        if (ok && cache.enabled() && !faulted) cache.Store(key, FileResultToJson(results[i]));
      }
      const size_t finished = ++done;
      if (options.progress) options.progress(finished, work.size(), files[i]);
    }
  };
  const size_t jobs = std::max<size_t>(1, std::min<size_t>(options.jobs, work.size()));
  if (jobs <= 1) {
    worker();
  } else {
    std::vector<std::thread> threads;
    for (size_t t = 0; t < jobs; ++t) threads.emplace_back(worker);
    for (std::thread& t : threads) t.join();
  }

  Json report;
  report["schema"] = {{"name", "tierlint-report"}, {"version", 1}};
  report["tool"] = {{"name", "tierlint"}, {"version", TIERLINT_VERSION}};
  Json model_list = Json::array();
  std::vector<std::string> model_order;
  for (const GpuModel* m : selected) {
    model_list.push_back(ModelSummaryJson(*m));
    model_order.push_back(m->id);
  }
  report["models"] = model_list;
  if (!options.baseline_file.empty()) report["baseline"] = options.baseline_file;
  if (options.shard_count > 1) {
    // What makes shards parts of one run: the options and the inputs (not the
    // build, which may differ between CI machines). merge refuses mixed runs.
    Json run_key = Json::parse(fingerprint);
    run_key.erase("build");
    run_key["files"] = files;
    run_key["configs"] = config_text;
    report["shard"] = {{"index", options.shard_index + 1},
                       {"count", options.shard_count},
                       {"run", HashHex(run_key.dump())}};
  }
  // What the run itself said (a missing input, a bad config, a bad baseline): a
  // saved report must tell a later `render` or SARIF consumer that it failed.
  if (!result.diagnostics.empty()) report["diagnostics"] = DiagnosticsJson(result.diagnostics);
  Json inputs = Json::array();
  FindingSet findings;
  std::vector<Suppression> suppressions;
  for (size_t i : work) {
    FileResult& r = results[i];
    for (const Diagnostic& d : r.diagnostics) result.diagnostics.push_back(d);
    result.bad_input |= r.bad_input;
    for (Json& e : r.entries) inputs.push_back(std::move(e));
    for (const auto& [f, file, variant] : r.findings) findings.Add(f, file, variant);
    for (Suppression& s : r.suppressions) suppressions.push_back(std::move(s));
  }
  report["inputs"] = inputs;
  if (options.lint) {
    findings.ApplySuppressions(suppressions);
    report["findings"] = findings.ToJson(model_order);
  }
  result.report = std::move(report);
  return result;
}

}  // namespace tierlint
