#include "cli/commands.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>

#include "calibration/json_report.h"
#include "calibration/text_report.h"
#include "core/file_io.h"
#include "core/hash.h"
#include "core/paths.h"
#include "core/stage_times.h"
#include "driver/answer_cache.h"
#include "driver/cache.h"
#include "driver/exit_status.h"
#include "driver/output_file.h"
#include "driver/per_model_reports.h"
#include "driver/run_plan.h"
#include "reports/diff_formats.h"
#include "reports/findings_text.h"
#include "reports/html_report.h"
#include "reports/sarif.h"
#include "reports/score_json.h"
#include "reports/source_root.h"
#include "reports/text_report.h"
#include "rules/rule.h"

namespace tierlint {
namespace {

bool WriteOutput(const std::string& path, const std::string& text) {
  std::string error;
  if (WriteOutputFile(path, text, &error)) return true;
  std::cerr << error << "\n";
  return false;
}

std::string Dump(const Json& json) { return DumpReadable(json); }
std::string DumpReport(const Json& report) { return DumpReadable(report, ReportSizeHint(report)); }

// --sarif-root DIR: the folder %SRCROOT% stands for, through symlinks as the
// working folder is; nullopt after an error on stderr.
std::optional<SarifOptions> SarifOptionsFor(const std::string& root, const std::string& format) {
  SarifOptions options;
  if (root.empty()) return options;
  if (format != "sarif") {
    std::cerr << "tierlint: error: --sarif-root is for --format sarif\n";
    return std::nullopt;
  }
  std::error_code ec;
  const std::filesystem::path folder = std::filesystem::canonical(root, ec);
  if (ec || !std::filesystem::is_directory(folder)) {
    std::cerr << root << ": error: --sarif-root takes an existing folder (the repository root)\n";
    return std::nullopt;
  }
  options.source_root = folder.string();
  return options;
}

std::string DiagnosticsText(const std::vector<Diagnostic>& diagnostics) {
  std::string text;
  for (const Diagnostic& d : diagnostics) text += FormatDiagnostic(d) + "\n";
  return text;
}

void PrintDiagnostics(const std::vector<Diagnostic>& diagnostics) {
  std::cerr << DiagnosticsText(diagnostics);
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
  if (args.jobs < 0) {
    std::cerr << "tierlint: error: -j/--jobs wants a number of worker threads (0: the machine's "
                 "cores), not "
              << args.jobs << "\n";
    return false;
  }
  r.jobs = static_cast<size_t>(args.jobs);
  if (!(args.timeout > 0)) {  // NaN too
    std::cerr << "tierlint: error: --timeout wants a positive number of seconds, not "
              << args.timeout << "\n";
    return false;
  }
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
  r.input.include_root = args.include_root;
  r.input.compile.entry_point = args.entry;
  r.input.compile.max_macro_expansion = args.max_macro_expansion;
  for (const std::string& d : args.defines) {
    auto eq = d.find('=');
    r.input.compile.defines.push_back(eq == std::string::npos
                                          ? std::make_pair(d, std::string())
                                          : std::make_pair(d.substr(0, eq), d.substr(eq + 1)));
  }
  for (const std::string& preamble_file : args.preambles) {
    std::optional<std::string> text = ReadFile(preamble_file);
    if (!text) {
      std::cerr << "tierlint: error: cannot read the --preamble file '" << preamble_file << "'\n";
      return false;
    }
    r.input.compile.preamble.push_back({preamble_file, std::move(*text)});
  }
  if (!args.glsl_version.empty()) {
    r.input.compile.glsl_version = ParseGlslVersion(args.glsl_version);
    if (!r.input.compile.glsl_version) {
      std::cerr << "tierlint: error: --glsl-version wants 100, 300es, 310es, 320es, 110 ... 460, "
                   "not '"
                << args.glsl_version << "'\n";
      return false;
    }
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
bool g_time_stages = false;  // a run asked for --time-stages

// The plan of a command's run, its warnings printed; null (after printing
// why) when the request cannot run.
std::unique_ptr<RunPlan> PlanFor(const CommonArgs& args, bool lint) {
  g_time_stages |= args.time_stages;
  RunRequest request;
  if (!ToRequest(args, lint, &request)) return nullptr;
  auto plan = PlanRun(request);
  if (!plan) {
    std::cerr << plan.error() << "\n";
    return nullptr;
  }
  for (const std::string& warning : (*plan)->warnings) std::cerr << warning << "\n";
  return std::move(plan.value());
}

std::optional<CommandRun> PlanAndRun(const CommonArgs& args, bool lint) {
  std::unique_ptr<RunPlan> plan = PlanFor(args, lint);
  if (!plan) return std::nullopt;
  CommandRun run{std::move(plan), {}};
  run.result = Run(*run.plan);
  PrintDiagnostics(run.result.diagnostics);
  if (run.result.baseline_failed) return std::nullopt;
  return run;
}

// What a command renders from its run: the text to write and the exit status.
struct Rendered {
  std::string text;
  int exit_status = kExitOk;
};
using Renderer = std::function<Rendered(RunResult&, const RunPlan&)>;

// The plan, the run, the rendering and the writing of an `analyze` or `lint`, with
// the whole answer cached (driver/answer_cache.h): a re-run of unchanged
// inputs with the same options writes and prints what the last one did, its
// exit status too, without analyzing or rendering anything. `rendering` names
// what the output depends on beyond the run (format, colour, SARIF root...).
int RunAnswered(const CommonArgs& args, bool lint, const std::string& rendering,
                const std::string& output, const Renderer& render) {
  const std::unique_ptr<RunPlan> plan = PlanFor(args, lint);
  if (!plan) return kExitBadInput;
  // Relative paths in the report (and SARIF's URIs) are read from here.
  std::error_code ec;
  const std::string where = rendering + "\ncwd " + std::filesystem::current_path(ec).string();
  const AnswerCache answers(plan->options.cache_dir);
  if (answers.enabled()) {
    if (const auto key = RunAnswerKey(*plan)) {
      std::optional<Answer> hit;
      {
        const StageTimer timer(RunStage::kCacheLoad);
        hit = answers.Load(*key, where);
      }
      if (hit) {
        std::cerr << hit->diagnostics;
        const StageTimer timer(RunStage::kOutput);
        if (!WriteOutput(output, hit->output)) return kExitBadInput;
        return hit->exit_status;
      }
    }
  }
  RunResult result = Run(*plan);
  const std::string diagnostics = DiagnosticsText(result.diagnostics);
  std::cerr << diagnostics;
  if (result.baseline_failed) return kExitBadInput;
  std::optional<StageTimer> output_timer(RunStage::kOutput);
  const Rendered rendered = render(result, *plan);
  if (!WriteOutput(output, rendered.text)) return kExitBadInput;
  output_timer.reset();
  if (result.answer_key) {
    const StageTimer timer(RunStage::kCacheStore);
    answers.Store(*result.answer_key, where,
                  {rendered.text, diagnostics, rendered.exit_status, result.included});
  }
  return rendered.exit_status;
}

bool CreateFolder(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) std::cerr << dir << ": error: cannot create the folder: " << ec.message() << "\n";
  return !ec;
}

bool UseColor(const std::string& mode) {
  if (mode == "always") return true;
  if (mode == "never") return false;
  const char* no_color = std::getenv("NO_COLOR");
  if (no_color && *no_color) return false;
  // A terminal that says it has no escape sequences (Emacs' shell, some CI
  // logs) would show them as text.
  const char* term = std::getenv("TERM");
  if (term && std::string(term) == "dumb") return false;
  return isatty(fileno(stdout)) != 0;
}

}  // namespace

int RunAnalyze(const CommonArgs& args, const std::string& format, const std::string& output) {
  return RunAnswered(args, /*lint=*/false, "analyze\nformat " + format, output,
                     [&](RunResult& result, const RunPlan&) -> Rendered {
                       const Json& report = result.report;
                       Rendered out;
                       if (format == "json")
                         out.text = DumpReport(report);
                       else
                         out.text = report.contains("baseline") ? RenderBaselineTable(report)
                                                                : RenderMatrix(report);
                       out.exit_status = result.bad_input ? kExitBadInput : kExitOk;
                       return out;
                     });
}

// One JSON file per GPU model (every variant scored on it, its findings there)
// plus index.json; linted, so that each model's file has its findings.
int RunReport(const CommonArgs& args, const std::string& out_dir) {
  auto run = PlanAndRun(args, /*lint=*/true);
  if (!run) return kExitBadInput;
  auto written = WriteReportFolder(out_dir, PerModelReports(run->result.report));
  if (!written) {
    std::cerr << written.error() << "\n";
    return kExitBadInput;
  }
  // Said even with --quiet: the folder is made where the user may not expect it,
  // and files in it are removed.
  std::cerr << "tierlint: wrote " << run->result.report["models"].size()
            << " model reports and index.json to " << out_dir << "/\n";
  if (!written->removed.empty()) {
    std::cerr << "tierlint: removed " << written->removed.size()
              << " stale model report(s) an earlier run wrote there:";
    for (const std::string& name : written->removed) std::cerr << " " << name;
    std::cerr << "\n";
  }
  return run->result.bad_input ? kExitBadInput : kExitOk;
}

// The page of `report` written to `output`, and the warnings about the
// sources it could not embed; false when it cannot be written.
bool WriteHtml(const Json& report, const std::string& output, const std::string& source_root) {
  HtmlOptions options;
  options.source_root = source_root;
  std::vector<std::string> warnings;
  const std::string page = RenderHtml(report, options, &warnings);
  for (const std::string& warning : warnings) std::cerr << warning << "\n";
  return WriteOutput(output, page);
}

// `report --format html`: the run linted, as one self-contained page: FILE
// with -o (as `html -o`), else DIR/report.html.
int RunReportHtml(const CommonArgs& args, const ReportHtmlArgs& html) {
  auto run = PlanAndRun(args, /*lint=*/true);
  if (!run) return kExitBadInput;
  if (!html.output.empty()) {
    if (!WriteHtml(run->result.report, html.output, html.source_root)) return kExitBadInput;
  } else {
    if (!CreateFolder(html.out_dir) ||
        !WriteHtml(run->result.report, html.out_dir + "/report.html", html.source_root))
      return kExitBadInput;
    std::cerr << "tierlint: wrote " << html.out_dir << "/report.html\n";
  }
  return run->result.bad_input ? kExitBadInput : kExitOk;
}

// `html REPORT.json`: the HTML report of a saved JSON report (e.g. a CI artifact).
int RunHtml(const std::string& path, const std::string& output, const std::string& source_root) {
  auto report = ReadReport(path);
  if (!report) {
    std::cerr << report.error() << "\n";
    return kExitBadInput;
  }
  // The page is written either way (it shows the failed inputs); the status and
  // stderr say what the run said, as `render` does.
  PrintDiagnostics(ReportDiagnostics(*report));
  if (!WriteHtml(*report, output, source_root)) return kExitBadInput;
  return ReportHasFailures(*report) ? kExitBadInput : kExitOk;
}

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
    } else if (PathEndsWith(args.baseline, ".json")) {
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
  const std::optional<SarifOptions> sarif = SarifOptionsFor(lint.sarif_root, lint.format);
  if (!sarif) return kExitBadInput;
  const bool color = UseColor(lint.color);
  std::string rendering = "lint\nformat " + lint.format + "\ncolor " + (color ? "1" : "0") +
                          "\nsarif root " + sarif->source_root + "\nfail-on " + lint.fail_on;
  if (findings_baseline) rendering += "\nbaseline " + HashHex(findings_baseline->dump());
  return RunAnswered(args, /*lint=*/true, rendering, lint.output,
                     [&](RunResult& result, const RunPlan& plan) -> Rendered {
                       if (findings_baseline)
                         FilterBaselineFindings(&result.report, *findings_baseline);
                       Rendered out;
                       if (lint.format == "json")
                         out.text = DumpReport(result.report);
                       else if (lint.format == "sarif")
                         out.text = Dump(ToSarif(result.report, *sarif));
                       else
                         out.text = RenderFindings(result.report, color);
                       out.exit_status =
                           result.bad_input
                               ? kExitBadInput
                               : FindingsExitStatus(result.report,
                                                    EffectiveFailOn(lint.fail_on, plan.fail_on));
                       return out;
                     });
}

void PrintStageTimesIfAsked() {
  if (g_time_stages) std::cerr << "tierlint: " << FormatStageTimes(CurrentStageTotals());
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
  WriteOutput("", format == "json" ? Dump(list) : text);
  return kExitOk;
}

int RunExplain(const std::string& id) {
  const Rule* rule = FindRule(id);
  const RuleInfo* info = rule ? &rule->info : FindInputErrorRule(id);
  if (!info) {
    std::cerr << "tierlint: error: unknown rule '" << id << "' (see `tierlint rules`)\n";
    return kExitBadInput;
  }
  WriteOutput("", RuleMarkdown(*info));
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
  WriteOutput("", Dump(ConfigToJson(config)));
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
  return WriteOutput(output, DumpReport(*merged)) ? kExitOk : kExitBadInput;
}

int RunRender(const std::string& path, const std::string& format, const std::string& output,
              const std::string& color, const std::string& source_root,
              const std::string& sarif_root) {
  const std::optional<SarifOptions> sarif = SarifOptionsFor(sarif_root, format);
  if (!sarif) return kExitBadInput;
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
    text = Dump(ToSarif(*report, *sarif));
  else if (format == "matrix")
    text = RenderMatrix(*report);
  else {
    SourceRoot sources(source_root);
    text = RenderFindings(*report, UseColor(color), &sources);
    for (const std::string& warning :
         sources.Warnings("their findings are shown without the source line"))
      std::cerr << warning << "\n";
  }
  if (!WriteOutput(output, text)) return kExitBadInput;
  return ReportHasFailures(*report) ? kExitBadInput : kExitOk;
}

int RunDiff(const DiffArgs& args) {
  auto old_report = ReadReport(args.old_path);
  auto new_report = ReadReport(args.new_path);
  for (const auto* r : {&old_report, &new_report})
    if (!*r) {
      std::cerr << r->error() << "\n";
      return kExitBadInput;
    }
  DiffOptions options;
  options.fail_above = args.fail_above;
  options.fail_on = args.fail_on;
  const ReportDiff diff = DiffReports(*old_report, *new_report, options);
  std::string text;
  if (args.format == "json") {
    text = Dump(DiffJson(diff));
  } else if (args.format == "markdown") {
    MarkdownOptions markdown;
    markdown.link_base = args.link_base;
    text = DiffMarkdown(diff, markdown);
  } else {
    text = DiffText(diff);
  }
  if (!WriteOutput(args.output, text)) return kExitBadInput;
  return diff.regressed > 0 ? 1 : kExitOk;
}

int RunModels(const std::string& models_dir, const std::string& format) {
  auto models = LoadModels(models_dir);
  if (!models) {
    std::cerr << models.error() << "\n";
    return kExitBadInput;
  }
  Json list = Json::array();
  for (const GpuModel& m : models->models) list.push_back(ModelSummaryJson(m));
  WriteOutput("", format == "json" ? Dump(list) : RenderModels(list));
  return kExitOk;
}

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
  WriteOutput("", args.format == "json" ? Dump(CalibrationJson(*report, args.worst))
                                        : CalibrationText(*report, args.worst));
  return kExitOk;
}

}  // namespace tierlint
