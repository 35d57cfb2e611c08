// tierlint's command line: parses options, calls the library, prints. Nothing
// here knows about GPUs or shaders beyond what the library tells it.
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <thread>

#include "calibration/json_report.h"
#include "calibration/runner.h"
#include "calibration/text_report.h"
#include "driver/cache.h"
#include "driver/interrupt.h"
#include "driver/run.h"
#include "frontend/isolated_compiler.h"
#include "reports/findings_text.h"
#include "reports/html_report.h"
#include "reports/report_tools.h"
#include "reports/sarif.h"
#include "reports/text_report.h"
#include "rules/rule.h"

namespace tierlint {
namespace {

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;

// Options shared by the subcommands that analyze shaders.
struct CommonArgs {
  std::vector<std::string> paths;
  std::vector<std::string> excludes;
  std::vector<std::string> defines;
  std::vector<std::string> include_dirs;
  std::string stage;
  std::string entry = "main";
  std::vector<std::string> gpus;
  std::string tier;
  std::string models_dir;
  std::string baseline;
  size_t max_file_size = 4u << 20;
  std::vector<std::string> variants;
  size_t max_variants = 256;
  uint64_t max_macro_expansion = 262144;
  std::string config;
  size_t jobs = 0;      // 0 = the machine's cores
  double timeout = 20;  // seconds one input may spend in the compiler
  std::string cache_dir;
  bool no_cache = false;
  std::string shard;
  bool quiet = false;
};

// A list option takes one value per occurrence (repeat it, or separate with
// commas where it has a delimiter), as a compiler's -D and -I do: CLI11's
// default would let `--gpu mali-400-mp shader.frag` swallow the shader path.
CLI::Option* OneValueEach(CLI::Option* option) { return option->allow_extra_args(false); }

void AddCommonOptions(CLI::App* cmd, CommonArgs* args) {
  cmd->add_option("paths", args->paths, "Shader files or directories")->required();
  OneValueEach(
      cmd->add_option("--exclude", args->excludes,
                      "Leave out files whose path or folder matches this glob; repeatable"));
  OneValueEach(cmd->add_option("-D,--define", args->defines, "NAME[=VALUE] for every input"));
  OneValueEach(
      cmd->add_option("-I,--include-dir", args->include_dirs, "Folder searched by #include"));
  cmd->add_option("--stage", args->stage, "Stage of .glsl/.hlsl inputs: vert, frag, comp");
  cmd->add_option("--entry", args->entry, "Entry point of HLSL inputs");
  OneValueEach(cmd->add_option("--gpu", args->gpus, "GPU model ids (comma-separated; default: all)")
                   ->delimiter(','));
  cmd->add_option("--tier", args->tier, "Only models of this tier")
      ->check(CLI::IsMember({"low", "mid", "high"}));
  cmd->add_option("--models", args->models_dir, "Folder of extra or overriding model files");
  cmd->add_option("--baseline", args->baseline, "Shader that costs 100% (the seed's table)");
  cmd->add_option("--max-file-size", args->max_file_size, "Largest input in bytes");
  cmd->add_option("--timeout", args->timeout,
                  "Seconds one input may spend compiling before it is stopped (default 20)")
      ->check(CLI::PositiveNumber);
  OneValueEach(cmd->add_option("--variant", args->variants,
                               "A variant axis: 'A,B' (_ = no keyword); repeatable"));
  cmd->add_option("--max-variants", args->max_variants, "Most variants per file (default 256)");
  cmd->add_option("--max-macro-expansion", args->max_macro_expansion,
                  "Most tokens one macro use may expand to (default 262144; 0: no limit)");
  cmd->add_option("--config", args->config,
                  "Config file for every input (else .tierlint.json found upward)");
  cmd->add_option("-j,--jobs", args->jobs, "Worker threads (default: the machine's cores)");
  cmd->add_option("--cache-dir", args->cache_dir,
                  "Result cache folder (default: $XDG_CACHE_HOME/tierlint)");
  cmd->add_flag("--no-cache", args->no_cache, "Do not read or write the result cache");
  cmd->add_option("--shard", args->shard, "K/N: analyze the K-th of N deterministic shards");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress bar");
}

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool WriteOutput(const std::string& path, const std::string& text) {
  if (path.empty() || path == "-") {
    std::fwrite(text.data(), 1, text.size(), stdout);
    std::fflush(stdout);
    return true;
  }
  // The common cause first, in words: a folder that does not exist (the
  // system's "No such file or directory" would not say which part is missing).
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!folder.empty() && !std::filesystem::exists(folder, ec) && !ec) {
    std::cerr << "tierlint: error: cannot write " << path << ": the folder " << folder.string()
              << " does not exist\n";
    return false;
  }
  // Written to a temporary file and renamed: a report is never half-written.
  const std::string temp = path + ".tmp";
  SetOutputInProgress(temp);  // removed if SIGINT/SIGTERM arrives meanwhile
  bool written;
  errno = 0;
  {
    std::ofstream out(temp, std::ios::binary);
    out << text;
    out.flush();
    written = static_cast<bool>(out);
  }
  written = written && std::rename(temp.c_str(), path.c_str()) == 0;
  const int error = errno;
  if (!written) std::remove(temp.c_str());
  ClearOutputInProgress();
  if (!written)
    std::cerr << "tierlint: error: cannot write " << path << ": "
              << (error ? std::strerror(error) : "write failed") << "\n";
  return written;
}

void PrintDiagnostics(const std::vector<Diagnostic>& diagnostics) {
  for (const Diagnostic& d : diagnostics) std::cerr << FormatDiagnostic(d) << "\n";
}

// A progress bar on stderr, shown only once the work has taken a second.
std::function<void(size_t, size_t, const std::string&)> ProgressBar() {
  auto start =
      std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
  auto mutex = std::make_shared<std::mutex>();
  return [start, mutex](size_t done, size_t total, const std::string& file) {
    std::lock_guard<std::mutex> lock(*mutex);
    if (std::chrono::steady_clock::now() - *start < std::chrono::seconds(1)) return;
    const int width = 30;
    const int filled = total ? static_cast<int>(width * done / total) : width;
    std::string name = file.size() > 40 ? "..." + file.substr(file.size() - 37) : file;
    std::fprintf(stderr, "\r[%s%s] %zu/%zu %-40s", std::string(filled, '#').c_str(),
                 std::string(width - filled, ' ').c_str(), done, total, name.c_str());
    if (done == total) std::fprintf(stderr, "\r%*s\r", width + 60, "");
    std::fflush(stderr);
  };
}

struct Prepared {
  ModelSet models;
  std::vector<const GpuModel*> selected;
  RunOptions options;
  std::string fail_on;                          // from the config
  std::unique_ptr<CompilerPool> compiler_pool;  // the isolated compile workers
};

// Loads the models and turns the shared options into RunOptions; prints the
// error and returns false on bad usage.
bool Prepare(const CommonArgs& args, Prepared* out) {
  auto models = LoadModels(args.models_dir);
  if (!models) {
    std::cerr << models.error() << "\n";
    return false;
  }
  out->models = std::move(models.value());
  // --config: one config for every input.
  if (!args.config.empty()) {
    auto config = LoadConfig(args.config);
    if (!config) {
      std::cerr << config.error() << "\n";
      return false;
    }
    out->options.config = config.value();
  }
  // Which GPUs: --gpu / --tier on the command line choose for every input.
  // Otherwise each input's config (--config, or the nearest .tierlint.json)
  // chooses its own; the run scores the union, and the rules judge each input
  // only on the GPUs its config chose (driver/run.cpp).
  std::optional<Tier> tier;
  if (!args.tier.empty()) tier = ParseTier(args.tier);
  const bool from_command_line = !args.gpus.empty() || tier;
  out->options.models_from_command_line = from_command_line;
  std::vector<LintConfig> input_configs;
  if (out->options.config) {
    input_configs.push_back(*out->options.config);
  } else {
    std::vector<Diagnostic> ignored;  // Run() reports missing paths
    std::vector<std::string> seen;    // config paths; "" = an input without one
    for (const std::string& file : CollectInputs(args.paths, &ignored, args.excludes)) {
      const std::string path = FindConfigFor(file).value_or("");
      if (std::find(seen.begin(), seen.end(), path) != seen.end()) continue;
      seen.push_back(path);
      if (path.empty()) {
        input_configs.emplace_back();
      } else {
        auto config = LoadConfig(path);
        if (!config) {
          std::cerr << config.error() << "\n";
          return false;
        }
        input_configs.push_back(config.value());
      }
    }
    if (input_configs.empty()) input_configs.emplace_back();
  }
  // fail_on: the first input's config says it (a run has one exit status).
  out->fail_on = input_configs.front().fail_on;
  Result<std::vector<const GpuModel*>> selected = Error{""};
  if (from_command_line) {
    // "a, b": the spaces after commas are not part of the ids.
    std::vector<std::string> ids;
    for (std::string id : args.gpus) {
      id.erase(0, id.find_first_not_of(" \t"));
      id.erase(id.find_last_not_of(" \t") + 1);
      if (!id.empty()) ids.push_back(id);
    }
    selected = SelectModels(out->models, ids, tier);
  } else {
    // In the configs' order (a config lists its GPUs in the order it wants them shown).
    std::vector<const GpuModel*> in_order;
    for (const LintConfig& config : input_configs) {
      auto chosen = SelectModels(out->models, config.models, std::nullopt);
      if (!chosen) {
        std::cerr << (config.path.empty() ? "tierlint" : config.path)
                  << ": error: " << chosen.error() << "\n";
        return false;
      }
      size_t kept = 0;
      for (const GpuModel* m : *chosen) {
        if (!ConfigWantsModel(config, *m)) continue;
        ++kept;
        if (std::find(in_order.begin(), in_order.end(), m) == in_order.end()) in_order.push_back(m);
      }
      if (kept == 0) {
        std::cerr << config.path << ": error: the config's models and tiers select no GPU model\n";
        return false;
      }
    }
    selected = in_order;
  }
  if (!selected) {
    std::cerr << "tierlint: error: " << selected.error() << "\n";
    return false;
  }
  out->selected = std::move(selected.value());
  RunOptions& o = out->options;
  o.paths = args.paths;
  o.excludes = args.excludes;
  o.jobs = args.jobs ? args.jobs : std::max(1u, std::thread::hardware_concurrency());
  // Created before Run() starts threads; compile crashes and hangs stay in it.
  IsolationOptions isolation;
  isolation.max_workers = o.jobs;
  isolation.timeout_seconds = args.timeout;
  if (auto pool = CompilerPool::Create(isolation)) {
    out->compiler_pool = std::move(pool.value());
    o.input.compile.isolation = out->compiler_pool.get();
  } else {
    std::cerr << "tierlint: warning: " << pool.error() << "; compiling in-process\n";
  }
  o.cache_dir =
      args.no_cache ? "" : (args.cache_dir.empty() ? ResultCache::DefaultDir() : args.cache_dir);
  if (!args.shard.empty()) {
    unsigned k = 0, n = 0;
    char extra = 0;
    if (std::sscanf(args.shard.c_str(), "%u/%u%c", &k, &n, &extra) != 2 || n == 0 || k == 0 ||
        k > n) {
      std::cerr << "tierlint: error: --shard wants K/N with 1 <= K <= N, not '" << args.shard
                << "'\n";
      return false;
    }
    o.shard_index = k - 1;
    o.shard_count = n;
  }
  if (!args.quiet && isatty(fileno(stderr))) o.progress = ProgressBar();
  o.variant_axes = args.variants;
  o.max_variants = args.max_variants;
  if (!args.baseline.empty() && (EndsWith(args.baseline, ".json") || ReadReport(args.baseline))) {
    // A report has many shaders and none of them is "the" 100%: say so before
    // any work, rather than failing on it as a shader after the table.
    std::cerr << args.baseline << ": error: --baseline here is the shader that costs 100%; this "
              << "is a JSON report (to compare two reports: tierlint diff OLD.json NEW.json; "
              << "to drop known findings: tierlint lint --baseline REPORT.json)\n";
    return false;
  }
  o.baseline_file = args.baseline;
  o.input.max_file_bytes = args.max_file_size;
  o.input.compile.include_dirs = args.include_dirs;
  o.input.compile.entry_point = args.entry;
  o.input.compile.max_macro_expansion = args.max_macro_expansion;
  for (const std::string& d : args.defines) {
    auto eq = d.find('=');
    o.input.compile.defines.push_back(eq == std::string::npos
                                          ? std::make_pair(d, std::string())
                                          : std::make_pair(d.substr(0, eq), d.substr(eq + 1)));
  }
  if (!args.stage.empty()) {
    o.input.stage = ParseStage(args.stage);
    if (!o.input.stage) {
      std::cerr << "tierlint: error: unknown stage '" << args.stage << "'\n";
      return false;
    }
  }
  return true;
}

int RunAnalyze(const CommonArgs& args, const std::string& format, const std::string& output) {
  Prepared p;
  if (!Prepare(args, &p)) return kExitBadInput;
  RunResult result = Run(p.options, p.models, p.selected);
  PrintDiagnostics(result.diagnostics);
  if (result.baseline_failed) return kExitBadInput;  // no table without its 100%
  std::string text;
  if (format == "json") {
    text = result.report.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
  } else {
    text = result.report.contains("baseline") ? RenderBaselineTable(result.report)
                                              : RenderMatrix(result.report);
  }
  if (!WriteOutput(output, text)) return kExitBadInput;
  return result.bad_input ? kExitBadInput : kExitOk;
}

// One JSON file per GPU model (every variant scored on it) plus index.json.
int RunReport(const CommonArgs& args, const std::string& out_dir) {
  Prepared p;
  if (!Prepare(args, &p)) return kExitBadInput;
  RunResult result = Run(p.options, p.models, p.selected);
  PrintDiagnostics(result.diagnostics);
  if (result.baseline_failed) return kExitBadInput;  // no table without its 100%
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    std::cerr << out_dir << ": error: cannot create the folder: " << ec.message() << "\n";
    return kExitBadInput;
  }
  const Json& report = result.report;
  Json index;
  index["schema"] = {{"name", "tierlint-report-index"}, {"version", 1}};
  index["tool"] = report["tool"];
  index["models"] = Json::array();
  for (size_t m = 0; m < report["models"].size(); ++m) {
    const Json& model = report["models"][m];
    const std::string id = model["id"].get<std::string>();
    Json per_model;
    per_model["schema"] = {{"name", "tierlint-model-report"}, {"version", 1}};
    per_model["tool"] = report["tool"];
    per_model["model"] = model;
    per_model["inputs"] = Json::array();
    for (const Json& input : report["inputs"]) {
      Json entry;
      for (const char* key : {"file", "stage", "variant", "status"}) entry[key] = input[key];
      entry["score"] = input.contains("gpus") ? input["gpus"][m] : Json(nullptr);
      per_model["inputs"].push_back(entry);
    }
    if (!WriteOutput(out_dir + "/" + id + ".json",
                     per_model.dump(2, ' ', false, Json::error_handler_t::replace) + "\n"))
      return kExitBadInput;
    index["models"].push_back({{"id", id}, {"file", id + ".json"}, {"tier", model["tier"]}});
  }
  index["inputs"] = Json::array();
  for (const Json& input : report["inputs"])
    index["inputs"].push_back(
        {{"file", input["file"]}, {"variant", input["variant"]}, {"status", input["status"]}});
  if (!WriteOutput(out_dir + "/index.json",
                   index.dump(2, ' ', false, Json::error_handler_t::replace) + "\n"))
    return kExitBadInput;
  // Said even with --quiet: the folder is made where the user may not expect it.
  std::cerr << "tierlint: wrote " << report["models"].size() << " model reports and index.json to "
            << out_dir << "/\n";
  return result.bad_input ? kExitBadInput : kExitOk;
}

// `report --format html`: the run linted, as one self-contained DIR/report.html.
int RunReportHtml(const CommonArgs& args, const std::string& out_dir) {
  Prepared p;
  if (!Prepare(args, &p)) return kExitBadInput;
  p.options.lint = true;
  RunResult result = Run(p.options, p.models, p.selected);
  PrintDiagnostics(result.diagnostics);
  if (result.baseline_failed) return kExitBadInput;  // no table without its 100%
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    std::cerr << out_dir << ": error: cannot create the folder: " << ec.message() << "\n";
    return kExitBadInput;
  }
  if (!WriteOutput(out_dir + "/report.html", RenderHtml(result.report))) return kExitBadInput;
  std::cerr << "tierlint: wrote " << out_dir << "/report.html\n";
  return result.bad_input ? kExitBadInput : kExitOk;
}

// `html REPORT.json`: the HTML report of a saved JSON report (e.g. a CI artifact).
int RunHtml(const std::string& path, const std::string& output, const std::string& source_root) {
  auto report = ReadReport(path);
  if (!report) {
    std::cerr << report.error() << "\n";
    return kExitBadInput;
  }
  HtmlOptions options;
  options.source_root = source_root;
  if (!WriteOutput(output, RenderHtml(*report, options))) return kExitBadInput;
  // The page is written either way (it shows the failed inputs); the status and
  // stderr say what the run said, as `render` does.
  PrintDiagnostics(ReportDiagnostics(*report));
  return ReportHasFailures(*report) ? kExitBadInput : kExitOk;
}

bool UseColor(const std::string& mode) {
  if (mode == "always") return true;
  if (mode == "never") return false;
  const char* no_color = std::getenv("NO_COLOR");
  if (no_color && *no_color) return false;
  return isatty(fileno(stdout)) != 0;
}

int SeverityRank(const std::string& s) { return s == "error" ? 3 : s == "warning" ? 2 : 1; }

struct LintArgs {
  std::string format = "text";
  std::string output;
  std::string fail_on;
  std::string color = "auto";
};

int RunLint(CommonArgs args, const LintArgs& lint) {
  // For lint, --baseline REPORT.json is a previous report: only new findings
  // count. A shader there (compare's meaning) only adds percent_of_baseline to
  // the JSON report (for the HTML report's chart): in text or SARIF it would
  // change nothing, and a user who meant a findings baseline would not know.
  std::optional<Json> findings_baseline;
  if (!args.baseline.empty()) {
    auto baseline = ReadReport(args.baseline);
    if (baseline) {
      findings_baseline = baseline.value();
      args.baseline.clear();
    } else if (EndsWith(args.baseline, ".json")) {
      std::cerr << baseline.error() << "\n";
      return kExitBadInput;
    } else if (lint.format != "json") {
      std::cerr
          << args.baseline << ": error: lint --baseline takes the JSON report of an "
          << "earlier run (tierlint lint --format json -o known.json) and reports only the "
          << "findings it does not have; a shader as the cost that is 100% changes no "
          << "finding (it adds percent_of_baseline to --format json; the table is compare's)\n";
      return kExitBadInput;
    }
  }
  Prepared p;
  if (!Prepare(args, &p)) return kExitBadInput;
  p.options.lint = true;
  RunResult result = Run(p.options, p.models, p.selected);
  PrintDiagnostics(result.diagnostics);
  if (result.baseline_failed) return kExitBadInput;  // no table without its 100%
  if (findings_baseline) FilterBaselineFindings(&result.report, *findings_baseline);
  std::string text;
  if (lint.format == "json")
    text = result.report.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
  else if (lint.format == "sarif")
    text = ToSarif(result.report).dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
  else
    text = RenderFindings(result.report, UseColor(lint.color));
  if (!WriteOutput(lint.output, text)) return kExitBadInput;
  if (result.bad_input) return kExitBadInput;
  const std::string fail_on =
      !lint.fail_on.empty() ? lint.fail_on : (!p.fail_on.empty() ? p.fail_on : "error");
  if (fail_on == "never") return kExitOk;
  for (const Json& f : result.report["findings"])
    if (SeverityRank(f["severity"].get<std::string>()) >= SeverityRank(fail_on)) return 1;
  return kExitOk;
}

int RunRules(const std::string& format) {
  Json list = Json::array();
  std::string text;
  for (const Rule& rule : AllRules()) {
    list.push_back({{"id", rule.info.id},
                    {"severity", SeverityName(rule.info.default_severity)},
                    {"summary", rule.info.summary}});
    char line[512];
    std::snprintf(line, sizeof line, "%-28s %-8s %s\n", rule.info.id.c_str(),
                  SeverityName(rule.info.default_severity), rule.info.summary.c_str());
    text += line;
  }
  WriteOutput("", format == "json" ? list.dump(2) + "\n" : text);
  return kExitOk;
}

int RunExplain(const std::string& id) {
  const Rule* rule = FindRule(id);
  if (!rule) {
    std::cerr << "tierlint: error: unknown rule '" << id << "' (see `tierlint rules`)\n";
    return kExitBadInput;
  }
  WriteOutput("", RuleMarkdown(rule->info));
  return kExitOk;
}

int RunConfigDump(const std::string& config_path, const std::string& for_path) {
  LintConfig config;
  std::optional<std::string> path = config_path.empty() ? FindConfigFor(for_path + "/x")
                                                        : std::optional<std::string>(config_path);
  if (path) {
    auto loaded = LoadConfig(*path);
    if (!loaded) {
      std::cerr << loaded.error() << "\n";
      return kExitBadInput;
    }
    config = loaded.value();
  }
  WriteOutput("", ConfigToJson(config).dump(2) + "\n");
  return kExitOk;
}

int RunMerge(const std::vector<std::string>& paths, const std::string& output,
             const MergeOptions& options) {
  std::vector<Json> reports;
  for (const std::string& path : paths) {
    auto report = ReadReport(path);
    if (!report) {
      std::cerr << report.error() << "\n";
      return kExitBadInput;
    }
    reports.push_back(std::move(report.value()));
  }
  std::vector<std::string> warnings;
  auto merged = MergeReports(reports, paths, options, &warnings);
  if (!merged) {
    std::cerr << "tierlint: error: " << merged.error() << "\n";
    return kExitBadInput;
  }
  for (const std::string& w : warnings) std::cerr << "tierlint: warning: " << w << "\n";
  return WriteOutput(output, merged->dump(2, ' ', false, Json::error_handler_t::replace) + "\n")
             ? kExitOk
             : kExitBadInput;
}

int RunRender(const std::string& path, const std::string& format, const std::string& output,
              const std::string& color) {
  auto report = ReadReport(path);
  if (!report) {
    std::cerr << report.error() << "\n";
    return kExitBadInput;
  }
  // As the run that saved the report: its diagnostics on stderr, exit 2 when an
  // input failed (a CI step that renders the artifact fails as the run did).
  PrintDiagnostics(ReportDiagnostics(*report));
  std::string text;
  if (format == "sarif")
    text = ToSarif(*report).dump(2) + "\n";
  else if (format == "matrix")
    text = RenderMatrix(*report);
  else
    text = RenderFindings(*report, UseColor(color));
  if (!WriteOutput(output, text)) return kExitBadInput;
  return ReportHasFailures(*report) ? kExitBadInput : kExitOk;
}

int RunDiff(const std::string& old_path, const std::string& new_path, const std::string& format,
            double fail_above) {
  auto old_report = ReadReport(old_path);
  auto new_report = ReadReport(new_path);
  for (const auto* r : {&old_report, &new_report})
    if (!*r) {
      std::cerr << r->error() << "\n";
      return kExitBadInput;
    }
  ReportDiff diff = DiffReports(*old_report, *new_report);
  WriteOutput("", format == "json"
                      ? diff.json.dump(2, ' ', false, Json::error_handler_t::replace) + "\n"
                      : diff.text);
  return fail_above >= 0 && diff.worst_increase_percent > fail_above ? 1 : kExitOk;
}

int RunModels(const std::string& models_dir, const std::string& format) {
  auto models = LoadModels(models_dir);
  if (!models) {
    std::cerr << models.error() << "\n";
    return kExitBadInput;
  }
  Json list = Json::array();
  for (const GpuModel& m : models->models) list.push_back(ModelSummaryJson(m));
  WriteOutput("", format == "json" ? list.dump(2) + "\n" : RenderModels(list));
  return kExitOk;
}

struct CalibrateArgs {
  CalibrateOptions options;
  std::string out;  // --out: the fitted model file
  std::string format = "text";
  size_t worst = 5;
  bool quiet = false;
};

int RunCalibrate(CalibrateArgs args) {
  if (!args.out.empty() && !args.options.fit) {
    std::cerr << "tierlint: error: --out writes the fitted model; it needs --fit\n";
    return kExitBadInput;
  }
  if (!args.quiet && isatty(fileno(stderr))) args.options.progress = ProgressBar();
  auto report = Calibrate(args.options);
  if (!report) {
    const std::string& e = report.error();
    std::cerr << (e.find(": error: ") == std::string::npos ? "tierlint: error: " : "") << e << "\n";
    return kExitBadInput;
  }
  if (!args.out.empty()) {
    if (report->model_document.empty()) {
      std::cerr << "tierlint: note: the fit changed no number; " << args.out << " not written\n";
    } else if (!WriteOutput(args.out, report->model_document)) {
      return kExitBadInput;
    } else {
      std::cerr << "tierlint: wrote " << args.out << "; review it, then put it in a --models "
                << "folder as " << report->gpu_id << ".json\n";
    }
  }
  WriteOutput("", args.format == "json"
                      ? CalibrationJson(*report, args.worst)
                                .dump(2, ' ', false, Json::error_handler_t::replace) +
                            "\n"
                      : CalibrationText(*report, args.worst));
  return kExitOk;
}

}  // namespace
}  // namespace tierlint

int main(int argc, char** argv) {
  using namespace tierlint;
  InstallInterruptHandlers();
  CLI::App app{"tierlint: shader cost analyzer and tier-budget linter for mobile GPUs"};
  app.set_version_flag("--version", TIERLINT_VERSION);
  app.require_subcommand(1);

  CommonArgs analyze;
  std::string analyze_format = "text", analyze_output;
  CLI::App* analyze_cmd =
      app.add_subcommand("analyze", "Profile shaders and score them on every GPU model");
  AddCommonOptions(analyze_cmd, &analyze);
  analyze_cmd->get_option("--baseline")
      ->description("Shader that costs 100%: the table gives every cost as % of it (as compare)");
  analyze_cmd->add_option("--format", analyze_format, "text or json")
      ->check(CLI::IsMember({"text", "json"}));
  analyze_cmd->add_option("-o,--output", analyze_output, "Write the report to FILE");

  CommonArgs compare;
  std::string compare_format = "text", compare_output;
  CLI::App* compare_cmd = app.add_subcommand(
      "compare", "The seed's table: every variant's cost as % of --baseline on every GPU model");
  AddCommonOptions(compare_cmd, &compare);
  compare_cmd->get_option("--baseline")
      ->description("Shader that costs 100% (the seed's table); required");
  compare_cmd->add_option("--format", compare_format, "text or json")
      ->check(CLI::IsMember({"text", "json"}));
  compare_cmd->add_option("-o,--output", compare_output, "Write the table to FILE");

  CommonArgs report;
  std::string report_out = "tierlint-report";
  CLI::App* report_cmd =
      app.add_subcommand("report", "Write one JSON report per GPU model, plus index.json");
  AddCommonOptions(report_cmd, &report);
  report_cmd->get_option("--baseline")
      ->description("Shader that costs 100%: each score gets percent_of_baseline");
  report_cmd->add_option("--out", report_out, "Output folder (default: tierlint-report)");
  std::string report_format = "json";
  report_cmd
      ->add_option("--format", report_format,
                   "json (one file per GPU model + index.json) or html (DIR/report.html, linted)")
      ->check(CLI::IsMember({"json", "html"}));

  std::string models_dir, models_format = "text";
  CLI::App* models_cmd = app.add_subcommand("models", "List the GPU models");
  models_cmd->add_option("--models", models_dir, "Folder of extra or overriding model files");
  models_cmd->add_option("--format", models_format, "text or json")
      ->check(CLI::IsMember({"text", "json"}));

  CommonArgs lint;
  LintArgs lint_args;
  CLI::App* lint_cmd = app.add_subcommand(
      "lint", "Report findings like a compiler (the default when the first argument is a path)");
  AddCommonOptions(lint_cmd, &lint);
  lint_cmd->get_option("--baseline")
      ->description(
          "JSON report of an earlier lint run: only findings it does not have count (a shader: "
          "percent_of_baseline in --format json)");
  lint_cmd->add_option("--format", lint_args.format, "text, json or sarif")
      ->check(CLI::IsMember({"text", "json", "sarif"}));
  lint_cmd->add_option("-o,--output", lint_args.output, "Write the report to FILE");
  lint_cmd
      ->add_option("--fail-on", lint_args.fail_on,
                   "Exit 1 when a finding reaches this severity (default: error)")
      ->check(CLI::IsMember({"error", "warning", "note", "never"}));
  lint_cmd->add_option("--color", lint_args.color, "auto, always or never (NO_COLOR is honoured)")
      ->check(CLI::IsMember({"auto", "always", "never"}));

  std::string rules_format = "text";
  CLI::App* rules_cmd = app.add_subcommand("rules", "List the lint rules");
  rules_cmd->add_option("--format", rules_format, "text or json")
      ->check(CLI::IsMember({"text", "json"}));

  std::string explain_id;
  CLI::App* explain_cmd = app.add_subcommand("explain", "Print a rule's documentation");
  explain_cmd->add_option("rule", explain_id, "Rule id")->required();

  std::string config_file, config_dir = ".";
  bool config_dump = false;
  CLI::App* config_cmd = app.add_subcommand("config", "Show the effective configuration");
  config_cmd->add_flag("--dump", config_dump, "Print the effective config as JSON");
  config_cmd->add_option("--config", config_file, "Config file (else .tierlint.json found upward)");
  config_cmd->add_option("path", config_dir, "Folder whose config to show (default: .)");

  std::vector<std::string> merge_paths;
  std::string merge_output;
  CLI::App* merge_cmd = app.add_subcommand("merge", "Combine --shard reports into one report");
  merge_cmd->add_option("reports", merge_paths, "JSON reports of the shards")->required();
  merge_cmd->add_option("-o,--output", merge_output, "Write the merged report to FILE");
  MergeOptions merge_options;
  merge_cmd->add_flag("--allow-missing-shards", merge_options.allow_missing_shards,
                      "Merge the shards given even when some of the N are missing (a warning)");

  std::string render_path, render_format = "text", render_output, render_color = "auto";
  CLI::App* render_cmd = app.add_subcommand(
      "render", "Turn a JSON report (e.g. a CI artifact) into text findings, a matrix or SARIF");
  render_cmd->add_option("report", render_path, "A JSON report")->required();
  render_cmd->add_option("--format", render_format, "text, matrix or sarif")
      ->check(CLI::IsMember({"text", "matrix", "sarif"}));
  render_cmd->add_option("-o,--output", render_output, "Write to FILE");
  render_cmd->add_option("--color", render_color, "auto, always or never")
      ->check(CLI::IsMember({"auto", "always", "never"}));

  std::string diff_old, diff_new, diff_format = "text";
  double diff_fail_above = -1;
  CLI::App* diff_cmd =
      app.add_subcommand("diff", "Per shader, variant and GPU: the change in cycles and registers");
  diff_cmd->add_option("old", diff_old, "The earlier JSON report")->required();
  diff_cmd->add_option("new", diff_new, "The later JSON report")->required();
  diff_cmd->add_option("--format", diff_format, "text or json")
      ->check(CLI::IsMember({"text", "json"}));
  diff_cmd->add_option("--fail-above", diff_fail_above,
                       "Exit 1 when a cost grows by more than PCT percent");

  std::string html_report_path, html_output, html_source_root;
  CLI::App* html_cmd = app.add_subcommand(
      "html", "Turn a JSON report (e.g. a CI artifact) into one self-contained HTML page");
  html_cmd->add_option("report", html_report_path, "A JSON report")->required();
  html_cmd->add_option("-o,--output", html_output, "Write the page to FILE (default: stdout)");
  html_cmd->add_option("--source-root", html_source_root,
                       "Folder the report's relative source paths are under (default: .)");

  CalibrateArgs calibrate;
  CLI::App* calibrate_cmd = app.add_subcommand(
      "calibrate", "Check a GPU model against a compiler's statistics; --fit proposes numbers");
  calibrate_cmd
      ->add_option("--against", calibrate.options.reference,
                   "Reference: a shader-db CSV or a malioc --format json report")
      ->required();
  calibrate_cmd->add_option("--gpu", calibrate.options.gpu, "GPU model id")->required();
  OneValueEach(calibrate_cmd
                   ->add_option("--target", calibrate.options.targets,
                                "Reference targets (default: the model's, e.g. lima-pp,lima-gp)")
                   ->delimiter(','));
  calibrate_cmd->add_flag("--fit", calibrate.options.fit,
                          "Fit the model's numbers on the training shaders");
  calibrate_cmd->add_option("--out", calibrate.out, "With --fit: write the fitted model file");
  calibrate_cmd->add_option("--format", calibrate.format, "text or json")
      ->check(CLI::IsMember({"text", "json"}));
  calibrate_cmd->add_option("--holdout", calibrate.options.holdout,
                            "Held-out shaders: fraction:F (default 0.25), set:NAME or none");
  calibrate_cmd->add_option("--proxy", calibrate.options.proxy,
                            "Reference column used as cycles instead of the default");
  OneValueEach(calibrate_cmd
                   ->add_option("--fit-params", calibrate.options.fit_only,
                                "Fit only these numbers (e.g. alu.simple_per_cycle,pipe_overlap)")
                   ->delimiter(','));
  calibrate_cmd->add_option("--label", calibrate.options.label,
                            "The reference's name in fitted sources (e.g. 'Mesa 22.3.6 lima')");
  calibrate_cmd->add_option("--models", calibrate.options.models_dir,
                            "Folder of extra or overriding model files");
  calibrate_cmd->add_option("--worst", calibrate.worst, "Worst shaders listed per target");
  calibrate_cmd
      ->add_option("--relaxed", calibrate.options.relaxed,
                   "Relaxed precision: auto (per target), fp32 (as highp) or model")
      ->check(CLI::IsMember({"auto", "fp32", "model"}));
  calibrate_cmd->add_option("--min-shaders", calibrate.options.min_shaders,
                            "Training shaders a number must move to be fitted (default 5)");
  calibrate_cmd->add_flag("--fit-spilling", calibrate.options.fit_spilling,
                          "Keep shaders the compiler spilled in the cycle fit");
  calibrate_cmd->add_flag("-q,--quiet", calibrate.quiet, "No progress bar");

  // A repeated option's last value wins (wrapper scripts append to a command
  // line), as with compilers; list options keep every value.
  for (CLI::App* sub : app.get_subcommands({}))
    for (CLI::Option* option : sub->get_options())
      if (option->get_type_size() == 1 && option->get_expected_max() == 1 &&
          option->get_multi_option_policy() == CLI::MultiOptionPolicy::Throw)
        option->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);

  // `tierlint [OPTIONS] PATH...` (no subcommand named) means `tierlint lint ...`.
  std::vector<std::string> arguments(argv, argv + argc);
  if (arguments.size() > 1 && arguments[1] != "-h" && arguments[1] != "--help" &&
      arguments[1] != "--version") {
    bool names_command = false;
    for (const CLI::App* sub : app.get_subcommands({}))
      for (size_t i = 1; i < arguments.size(); ++i) names_command |= sub->check_name(arguments[i]);
    if (!names_command) arguments.insert(arguments.begin() + 1, "lint");
  }
  std::vector<const char*> raw;
  for (const std::string& a : arguments) raw.push_back(a.c_str());
  argc = static_cast<int>(raw.size());
  argv = const_cast<char**>(raw.data());

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }
  if (*analyze_cmd) return RunAnalyze(analyze, analyze_format, analyze_output);
  if (*report_cmd)
    return report_format == "html" ? RunReportHtml(report, report_out)
                                   : RunReport(report, report_out);
  if (*html_cmd) return RunHtml(html_report_path, html_output, html_source_root);
  if (*compare_cmd) {
    if (compare.baseline.empty()) {
      std::cerr << "tierlint: error: compare needs --baseline FILE\n";
      return kExitBadInput;
    }
    return RunAnalyze(compare, compare_format, compare_output);
  }
  if (*models_cmd) return RunModels(models_dir, models_format);
  if (*lint_cmd) return RunLint(lint, lint_args);
  if (*merge_cmd) return RunMerge(merge_paths, merge_output, merge_options);
  if (*render_cmd) return RunRender(render_path, render_format, render_output, render_color);
  if (*diff_cmd) return RunDiff(diff_old, diff_new, diff_format, diff_fail_above);
  if (*calibrate_cmd) return RunCalibrate(calibrate);
  if (*rules_cmd) return RunRules(rules_format);
  if (*explain_cmd) return RunExplain(explain_id);
  if (*config_cmd) return RunConfigDump(config_file, config_dir);
  return kExitBadInput;
}
