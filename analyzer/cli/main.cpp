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
#include "driver/exit_status.h"
#include "driver/interrupt.h"
#include "driver/output_file.h"
#include "driver/per_model_reports.h"
#include "driver/run_plan.h"
#include "reports/score_json.h"
#include "reports/findings_text.h"
#include "reports/html_report.h"
#include "reports/report_tools.h"
#include "reports/sarif.h"
#include "reports/text_report.h"
#include "rules/rule.h"

namespace tierlint {
namespace {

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
  std::string error;
  if (WriteOutputFile(path, text, &error)) return true;
  std::cerr << error << "\n";
  return false;
}

std::string Dump(const Json& json) {
  return json.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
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

// The shared flags as a RunRequest; prints the error and returns false for a
// value that does not parse.
bool ToRequest(const CommonArgs& args, bool lint, RunRequest* out) {
  RunRequest& r = *out;
  r.paths = args.paths;
  r.excludes = args.excludes;
  r.gpu_ids = args.gpus;
  if (!args.tier.empty()) r.tier = ParseTier(args.tier);
  r.models_dir = args.models_dir;
  r.config_file = args.config;
  r.baseline_file = args.baseline;
  r.variant_axes = args.variants;
  r.max_variants = args.max_variants;
  r.lint = lint;
  r.jobs = args.jobs;
  r.timeout_seconds = args.timeout;
  r.cache_dir =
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
    r.shard_index = k - 1;
    r.shard_count = n;
  }
  if (!args.quiet && isatty(fileno(stderr))) r.progress = ProgressBar();
  r.input.max_file_bytes = args.max_file_size;
  r.input.compile.include_dirs = args.include_dirs;
  r.input.compile.entry_point = args.entry;
  r.input.compile.max_macro_expansion = args.max_macro_expansion;
  for (const std::string& d : args.defines) {
    auto eq = d.find('=');
    r.input.compile.defines.push_back(eq == std::string::npos
                                          ? std::make_pair(d, std::string())
                                          : std::make_pair(d.substr(0, eq), d.substr(eq + 1)));
  }
  if (!args.stage.empty()) {
    r.input.stage = ParseStage(args.stage);
    if (!r.input.stage) {
      std::cerr << "tierlint: error: unknown stage '" << args.stage << "'\n";
      return false;
    }
  }
  return true;
}

// What every command that analyzes shaders starts with: the plan, the run,
// and its diagnostics printed. Null (after printing why) when the request
// cannot run, or when --baseline failed (no table without its 100%).
struct CommandRun {
  std::unique_ptr<RunPlan> plan;
  RunResult result;
};
std::optional<CommandRun> PlanAndRun(const CommonArgs& args, bool lint) {
  RunRequest request;
  if (!ToRequest(args, lint, &request)) return std::nullopt;
  auto plan = PlanRun(request);
  if (!plan) {
    std::cerr << plan.error() << "\n";
    return std::nullopt;
  }
  for (const std::string& warning : (*plan)->warnings) std::cerr << warning << "\n";
  CommandRun run{std::move(plan.value()), {}};
  run.result = Run(*run.plan);
  PrintDiagnostics(run.result.diagnostics);
  if (run.result.baseline_failed) return std::nullopt;
  return run;
}

int RunAnalyze(const CommonArgs& args, const std::string& format, const std::string& output) {
  auto run = PlanAndRun(args, /*lint=*/false);
  if (!run) return kExitBadInput;
  const Json& report = run->result.report;
  std::string text;
  if (format == "json")
    text = Dump(report);
  else
    text = report.contains("baseline") ? RenderBaselineTable(report) : RenderMatrix(report);
  if (!WriteOutput(output, text)) return kExitBadInput;
  return run->result.bad_input ? kExitBadInput : kExitOk;
}

bool CreateFolder(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) std::cerr << dir << ": error: cannot create the folder: " << ec.message() << "\n";
  return !ec;
}

// One JSON file per GPU model (every variant scored on it) plus index.json.
int RunReport(const CommonArgs& args, const std::string& out_dir) {
  auto run = PlanAndRun(args, /*lint=*/false);
  if (!run || !CreateFolder(out_dir)) return kExitBadInput;
  for (const ReportFile& file : PerModelReports(run->result.report))
    if (!WriteOutput(out_dir + "/" + file.name, file.text)) return kExitBadInput;
  // Said even with --quiet: the folder is made where the user may not expect it.
  std::cerr << "tierlint: wrote " << run->result.report["models"].size()
            << " model reports and index.json to " << out_dir << "/\n";
  return run->result.bad_input ? kExitBadInput : kExitOk;
}

// `report --format html`: the run linted, as one self-contained DIR/report.html.
int RunReportHtml(const CommonArgs& args, const std::string& out_dir) {
  auto run = PlanAndRun(args, /*lint=*/true);
  if (!run || !CreateFolder(out_dir)) return kExitBadInput;
  if (!WriteOutput(out_dir + "/report.html", RenderHtml(run->result.report))) return kExitBadInput;
  std::cerr << "tierlint: wrote " << out_dir << "/report.html\n";
  return run->result.bad_input ? kExitBadInput : kExitOk;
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
  auto run = PlanAndRun(args, /*lint=*/true);
  if (!run) return kExitBadInput;
  RunResult& result = run->result;
  if (findings_baseline) FilterBaselineFindings(&result.report, *findings_baseline);
  std::string text;
  if (lint.format == "json")
    text = Dump(result.report);
  else if (lint.format == "sarif")
    text = Dump(ToSarif(result.report));
  else
    text = RenderFindings(result.report, UseColor(lint.color));
  if (!WriteOutput(lint.output, text)) return kExitBadInput;
  if (result.bad_input) return kExitBadInput;
  return FindingsExitStatus(result.report, EffectiveFailOn(lint.fail_on, run->plan->fail_on));
}

int ListRules(const std::string& format) {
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
  if (*rules_cmd) return ListRules(rules_format);
  if (*explain_cmd) return RunExplain(explain_id);
  if (*config_cmd) return RunConfigDump(config_file, config_dir);
  return kExitBadInput;
}
