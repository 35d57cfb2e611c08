#include "driver/run.h"

#include <algorithm>
#include <atomic>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "core/diagnostic_json.h"
#include "core/file_io.h"
#include "core/hash.h"
#include "core/stage_times.h"
#include "cost/cost_engine.h"
#include "driver/cache.h"
#include "driver/file_result.h"
#include "findings/finding_set.h"
#include "frontend/isolated_compiler.h"
#include "reports/report_tools.h"
#include "reports/score_json.h"

namespace tierlint {

ResolvedInputs ResolveInputs(const std::vector<std::string>& paths,
                             const std::vector<std::string>& excludes,
                             const std::optional<LintConfig>& config, bool stage_given) {
  const StageTimer timer(RunStage::kCollectInputs);
  ResolvedInputs out;
  out.files = CollectInputs(paths, &out.diagnostics, excludes, stage_given);
  out.config_of_file.assign(out.files.size(), 0);
  if (config) {
    out.configs.push_back(*config);
    return out;
  }
  // The nearest .tierlint.json above each file, each loaded once; "" stands
  // for the files that have none.
  std::vector<std::string> config_paths;
  for (size_t i = 0; i < out.files.size(); ++i) {
    const std::string path = FindConfigFor(out.files[i]).value_or("");
    auto seen = std::find(config_paths.begin(), config_paths.end(), path);
    if (seen != config_paths.end()) {
      out.config_of_file[i] = static_cast<size_t>(seen - config_paths.begin());
      continue;
    }
    out.config_of_file[i] = config_paths.size();
    config_paths.push_back(path);
    if (path.empty()) {
      out.configs.emplace_back();
      continue;
    }
    auto loaded = LoadConfig(path);
    if (!loaded) {
      // The file is judged with the defaults; the run fails (exit status 2).
      out.config_errors.emplace_back(path, loaded.error());
      out.configs.emplace_back();
      continue;
    }
    out.configs.push_back(std::move(loaded.value()));
  }
  if (out.configs.empty()) out.configs.emplace_back();
  return out;
}

namespace {

std::string RunFingerprint(const RunOptions& options, const ModelSet& models,
                           const std::vector<const GpuModel*>& selected) {
  Json j;
  j["version"] = TIERLINT_VERSION;
  // The build, so a rebuilt tierlint (new rules, new analyses) never serves
  // results an older build cached.
  j["build"] = ExecutableBuildId();
  j["models"] = models.fingerprint;
  Json ids = Json::array();
  for (const GpuModel* m : selected) ids.push_back(m->id);
  j["selected"] = ids;
  j["models_from_command_line"] = options.models_from_command_line;
  const CompileOptions& c = options.input.compile;
  j["include_dirs"] = c.include_dirs;
  j["include_root"] = options.input.include_root;
  Json defines = Json::array();
  for (const auto& [name, value] : c.defines) defines.push_back(name + "=" + value);
  j["defines"] = defines;
  j["entry"] = c.entry_point;
  Json preamble = Json::array();
  for (const auto& [path, text] : c.preamble) preamble.push_back(path + ":" + HashHex(text));
  j["preamble"] = preamble;
  j["glsl_version"] =
      c.glsl_version ? std::to_string(c.glsl_version->version) + (c.glsl_version->es ? "es" : "")
                     : "";
  j["max_macro_expansion"] = c.max_macro_expansion;
  j["stage"] = options.input.stage ? StageName(*options.input.stage) : "";
  j["max_file_bytes"] = options.input.max_file_bytes;
  j["variants"] = options.variant_axes;
  j["max_variants"] = options.max_variants;
  j["lint"] = options.lint;
  if (!options.baseline_file.empty()) {
    j["baseline"] = HashHex(ReadFile(options.baseline_file).value_or("")) + options.baseline_file;
  }
  return j.dump();
}

// Runs `drain` on min(jobs, count) threads, or on this one when that is one,
// and waits for them.
void RunOnThreads(size_t count, size_t jobs, const std::function<void()>& drain) {
  const size_t threads_wanted = std::max<size_t>(1, std::min(jobs, count));
  if (threads_wanted <= 1) {
    drain();
    return;
  }
  std::vector<std::thread> threads;
  for (size_t t = 0; t < threads_wanted; ++t) threads.emplace_back(drain);
  for (std::thread& t : threads) t.join();
}

// Runs body(0) ... body(count - 1) on up to `jobs` threads (the calling one
// alone for one job), each index once.
void ParallelFor(size_t count, size_t jobs, const std::function<void(size_t)>& body) {
  std::atomic<size_t> next{0};
  const auto drain = [&] {
    for (size_t k = next++; k < count; k = next++) body(k);
  };
  RunOnThreads(count, jobs, drain);
}

// ParallelFor over groups of items that share a cost of switching to them:
// each thread starts on a group of its own and, when that runs out, moves to
// the group nobody works on with the most items left (or, when every group has
// a thread, to the one with the most left), so that the threads switch groups
// as few times as there are groups. A group's items go in their order.
void ParallelForGroups(const std::vector<std::vector<size_t>>& groups, size_t jobs,
                       const std::function<void(size_t)>& body) {
  size_t count = 0;
  for (const auto& group : groups) count += group.size();
  std::mutex mutex;
  std::vector<size_t> next(groups.size(), 0), workers(groups.size(), 0);
  // The group to take from next, or groups.size() when every item is taken.
  const auto choose = [&](size_t current) {
    if (current < groups.size() && next[current] < groups[current].size()) return current;
    if (current < groups.size()) --workers[current];
    size_t best = groups.size();
    for (size_t g = 0; g < groups.size(); ++g) {
      const size_t left = groups[g].size() - next[g];
      if (left == 0) continue;
      if (best == groups.size() || workers[g] < workers[best] ||
          (workers[g] == workers[best] && left > groups[best].size() - next[best]))
        best = g;
    }
    if (best < groups.size()) ++workers[best];
    return best;
  };
  const auto drain = [&] {
    size_t group = groups.size();
    for (;;) {
      size_t item;
      {
        const std::lock_guard<std::mutex> lock(mutex);
        group = choose(group);
        if (group == groups.size()) return;
        item = groups[group][next[group]++];
      }
      body(item);
    }
  };
  RunOnThreads(count, jobs, drain);
}

// Each compile worker would build glslang's built-in tables for the languages
// of the inputs it gets (60-150 ms each): a spawner per language builds them
// once, all languages at once, and forks the workers, which share them
// (frontend/isolated_compiler.h WarmUp). Returns `work` grouped by language
// (ParallelForGroups: a thread that stays in one language keeps a worker its
// tables serve), the most common language first, and in a language the
// longest sources first, so that the last inputs of the run are short ones
// and no thread waits long at the end for another. A cached input is read
// here too: reading is cheap beside one table.
std::vector<std::vector<size_t>> WarmUpWorkers(CompilerPool& pool, const std::vector<size_t>& work,
                                               const std::vector<std::string>& files,
                                               const std::vector<const LintConfig*>& file_configs,
                                               const InputOptions& input) {
  const StageTimer timer(RunStage::kWarmUp);
  struct Sized {
    size_t bytes, index;
    bool operator<(const Sized& o) const {
      return bytes != o.bytes ? bytes > o.bytes : index < o.index;
    }
  };
  std::map<CompilerPool::Language, std::vector<Sized>> by_language;
  for (size_t i : work) {
    LoadedFile file;
    AnalyzedInput failed;
    CompilerPool::Language language;
    if (LoadInput(files[i], input, &file, &failed)) {
      CompileOptions compile = input.compile;
      if (!compile.glsl_version) compile.glsl_version = file_configs[i]->glsl_version;
      language = BuiltInTablesFor({files[i], file.source, file.stage, file.kind}, compile);
    }
    by_language[language].push_back({file.source.size(), i});
  }
  std::vector<std::pair<CompilerPool::Language, std::vector<Sized>>> groups(by_language.begin(),
                                                                            by_language.end());
  std::stable_sort(groups.begin(), groups.end(),
                   [](const auto& a, const auto& b) { return a.second.size() > b.second.size(); });
  std::vector<CompilerPool::Language> languages;
  std::vector<std::vector<size_t>> order;
  for (auto& [language, inputs] : groups) {
    languages.push_back(language);
    std::sort(inputs.begin(), inputs.end());
    order.emplace_back();
    for (const Sized& s : inputs) order.back().push_back(s.index);
  }
  pool.WarmUp(languages);
  return order;
}

// The inputs of a run as its cache keys see them: each file's config (and
// that config rendered, once per distinct config) and the files of this shard.
struct KeyedInputs {
  std::vector<const LintConfig*> file_configs;
  std::vector<std::string> config_text;
  std::vector<size_t> work;
};

KeyedInputs KeyInputs(const RunOptions& options, const ResolvedInputs& resolved) {
  KeyedInputs out;
  const std::vector<std::string>& files = resolved.files;
  std::vector<std::string> distinct_config_text;
  for (const LintConfig& config : resolved.configs)
    distinct_config_text.push_back(ConfigToJson(config).dump());
  out.file_configs.resize(files.size());
  out.config_text.resize(files.size());
  for (size_t i = 0; i < files.size(); ++i) {
    out.file_configs[i] = &resolved.configs[resolved.config_of_file[i]];
    out.config_text[i] = distinct_config_text[resolved.config_of_file[i]];
  }
  // Shards split the files deterministically by a hash of their path.
  for (size_t i = 0; i < files.size(); ++i)
    if (options.shard_count <= 1 || Hash64(files[i]) % options.shard_count == options.shard_index)
      out.work.push_back(i);
  return out;
}

// The cache key of the `index`-th input's result: everything it depends on.
std::string FileKey(const std::string& fingerprint, const std::string& config_text,
                    const std::string& file, size_t index, const std::string& bytes) {
  return HashHex(fingerprint + "\n" + config_text + "\n" + file + "\n" + std::to_string(index) +
                 "\n" + bytes);
}

// The key of a whole run's answer, from its inputs' paths and keys in order.
AnswerKey AnswerKeyOf(const std::string& fingerprint, const std::vector<size_t>& work,
                      const std::vector<std::string>& files,
                      const std::vector<std::string>& file_keys, const RunOptions& options) {
  std::string run = "answer\n" + fingerprint + "\nshard " + std::to_string(options.shard_index) +
                    "/" + std::to_string(options.shard_count) + "\n";
  std::string inputs;
  for (size_t i : work) {
    run += files[i] + "\n";
    inputs += file_keys[i] + "\n";
  }
  return {HashHex(run), HashHex(run + inputs)};
}

}  // namespace

std::optional<AnswerKey> RunAnswerKey(const RunOptions& options, const ModelSet& models,
                                      const std::vector<const GpuModel*>& selected) {
  if (options.cache_dir.empty() || !options.inputs) return std::nullopt;
  const ResolvedInputs& resolved = *options.inputs;
  // What the run says of itself (a missing path, a bad config) is not keyed.
  if (!resolved.diagnostics.empty() || !resolved.config_errors.empty()) return std::nullopt;
  if (!options.baseline_file.empty()) return std::nullopt;
  const StageTimer timer(RunStage::kReadInputs);
  const KeyedInputs keyed = KeyInputs(options, resolved);
  const std::string fingerprint = RunFingerprint(options, models, selected);
  std::vector<std::string> file_keys(resolved.files.size());
  std::atomic<bool> all_read{true};
  ParallelFor(keyed.work.size(), options.jobs, [&](size_t w) {
    const size_t i = keyed.work[w];
    const std::optional<std::string> bytes = ReadFile(resolved.files[i]);
    if (!bytes) all_read = false;
    file_keys[i] =
        FileKey(fingerprint, keyed.config_text[i], resolved.files[i], i, bytes.value_or(""));
  });
  if (!all_read) return std::nullopt;
  return AnswerKeyOf(fingerprint, keyed.work, resolved.files, file_keys, options);
}

RunResult Run(const RunOptions& options, const ModelSet& models,
              const std::vector<const GpuModel*>& selected) {
  RunResult result;
  // The caller's resolution when it made one (driver/run_plan.cpp), else ours.
  std::optional<ResolvedInputs> resolved_here;
  if (!options.inputs)
    resolved_here = ResolveInputs(options.paths, options.excludes, options.config,
                                  options.input.stage.has_value());
  const ResolvedInputs& resolved = options.inputs ? *options.inputs : *resolved_here;
  const std::vector<std::string>& files = resolved.files;
  result.diagnostics = resolved.diagnostics;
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

  const KeyedInputs keyed = KeyInputs(options, resolved);
  const std::vector<const LintConfig*>& file_configs = keyed.file_configs;
  const std::vector<std::string>& config_text = keyed.config_text;
  const std::vector<size_t>& work = keyed.work;
  for (const auto& [path, error] : resolved.config_errors) {
    result.diagnostics.push_back(DiagnosticFromError(path, error));
    result.bad_input = true;
  }

  const std::string fingerprint = RunFingerprint(options, models, selected);
  ResultCache cache(options.cache_dir);
  std::vector<FileResult> results(files.size());
  // Two passes: the cache first (every file read and hashed, its entry
  // loaded), then the analysis of the files it did not have. The compile
  // workers are warmed for those only, and a re-run of an unchanged tree
  // starts no worker at all.
  std::vector<std::string> keys(files.size());
  // Not vector<bool>: threads write their own slots, which must not share bytes.
  std::vector<uint8_t> readable(files.size(), 0);
  std::vector<size_t> misses;
  std::mutex misses_mutex;
  std::atomic<size_t> done{0};
  std::atomic<bool> any_faulted{false};
  const auto finished = [&](size_t i) {
    const size_t count = ++done;
    if (options.progress) options.progress(count, work.size(), files[i]);
  };
  ParallelFor(work.size(), options.jobs, [&](size_t w) {
    const size_t i = work[w];
    std::optional<StageTimer> reading(RunStage::kReadInputs);
    const std::optional<std::string> bytes = ReadFile(files[i]);
    readable[i] = bytes.has_value() ? 1 : 0;
    keys[i] = FileKey(fingerprint, config_text[i], files[i], i, bytes.value_or(""));
    reading.reset();
    if (readable[i] && cache.enabled()) {
      const StageTimer timer(RunStage::kCacheLoad);
      if (auto cached = cache.Load(keys[i])) {
        try {
          FileResult r = FileResultFromJson(std::move(*cached));
          // An included file that changed invalidates the entry.
          if (IncludesUnchanged(r.included)) {
            results[i] = std::move(r);
            finished(i);
            return;
          }
        } catch (const std::exception&) {
          // A corrupt entry is recomputed.
        }
      }
    }
    const std::lock_guard<std::mutex> lock(misses_mutex);
    misses.push_back(i);
  });
  std::sort(misses.begin(), misses.end());

  std::vector<std::vector<size_t>> miss_groups = {misses};
  if (options.jobs > 1 && misses.size() > 1 && options.input.compile.isolation)
    miss_groups =
        WarmUpWorkers(*options.input.compile.isolation, misses, files, file_configs, options.input);
  ParallelForGroups(miss_groups, options.jobs, [&](size_t i) {
    {
      const StageTimer timer(RunStage::kAnalysisAndScore);
      results[i] =
          ProcessFile(files[i], i, options, models, selected, baseline_scores, *file_configs[i]);
    }
    // A crash or a timeout depends on --timeout and the machine's load: not cached.
    const bool faulted =
        std::any_of(results[i].entries.begin(), results[i].entries.end(), [](const Json& e) {
          return e.value("status", "") == "crashed" || e.value("status", "") == "timeout";
        });
    if (faulted) any_faulted = true;
    if (readable[i] && cache.enabled() && !faulted) {
      const StageTimer timer(RunStage::kCacheStore);
      Json stored = FileResultToJson(results[i]);
      cache.Store(keys[i], stored);
      TakeBackEntries(stored, results[i]);
    }
    finished(i);
  });

  const StageTimer timer(RunStage::kReport);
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
  // The run's answer may be cached whole when every input's result could be.
  const bool all_read =
      std::all_of(work.begin(), work.end(), [&](size_t i) { return readable[i]; });
  if (cache.enabled() && all_read && !any_faulted && resolved.diagnostics.empty() &&
      resolved.config_errors.empty() && options.baseline_file.empty())
    result.answer_key = AnswerKeyOf(fingerprint, work, files, keys, options);
  for (size_t i : work) {
    FileResult& r = results[i];
    result.bad_input |= r.bad_input;
    for (const auto& included : r.included) result.included.push_back(included);
    for (Json& e : r.entries) inputs.push_back(std::move(e));
    for (const auto& [f, file, variant] : r.findings) findings.Add(f, file, variant);
    for (Suppression& s : r.suppressions) suppressions.push_back(std::move(s));
  }
  report["inputs"] = std::move(inputs);
  if (options.lint) {
    findings.ApplySuppressions(suppressions);
    report["findings"] = findings.ToJson(model_order);
  }
  // Printed as a saved report's `render` prints them: one grouping for both.
  result.diagnostics = ReportDiagnostics(report);
  result.report = std::move(report);
  return result;
}

}  // namespace tierlint
