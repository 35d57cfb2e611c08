// tierlint's command line: declares the subcommands and their flags, and
// dispatches to cli/commands.h. Nothing here knows about GPUs or shaders
// beyond what the library tells it.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/usage_errors.h"
#include "core/allocator.h"
#include "driver/exit_status.h"
#include "driver/interrupt.h"
#include "lsp/lsp_server.h"

namespace tierlint {
namespace {

// A list option takes one value per occurrence (repeat it, or separate with
// commas where it has a delimiter), as a compiler's -D and -I do: CLI11's
// default would let `--gpu mali-400-mp shader.frag` swallow the shader path.
CLI::Option* OneValueEach(CLI::Option* option) { return option->allow_extra_args(false); }

// CLI11 reads "-3" into an unsigned option as a huge number, so a limit the
// user meant to set would be off; its NonNegativeNumber would spell DBL_MAX out.
const CLI::Validator kCount(
    [](const std::string& text) {
      const bool digits = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c));
      });
      return digits ? std::string() : "wants a whole number, 0 or more, not '" + text + "'";
    },
    "COUNT");

void AddCommonOptions(CLI::App* cmd, CommonArgs* args) {
  cmd->add_option("paths", args->paths, "Shader files or directories")->required();
  OneValueEach(
      cmd->add_option("--exclude", args->excludes,
                      "Leave out files whose path or folder matches this glob; repeatable"));
  OneValueEach(cmd->add_option("-D,--define", args->defines, "NAME[=VALUE] for every input"));
  OneValueEach(
      cmd->add_option("-I,--include-dir", args->include_dirs, "Folder searched by #include"));
  cmd->add_option("--include-root", args->include_root,
                  "Folder #include may read from, besides the shader's folder and the -I "
                  "folders (default: the shader's repository, else the working folder)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--stage", args->stage, "Stage of .glsl/.hlsl inputs: vert, frag, comp");
  OneValueEach(cmd->add_option("--preamble", args->preambles,
                               "File whose text goes after each shader's #version line (what "
                               "the engine prepends); repeatable"));
  cmd->add_option("--glsl-version", args->glsl_version,
                  "Version of shaders without #version: 100, 300es, 310es, 110, 330, 450...");
  cmd->add_option("--entry", args->entry, "Entry point of HLSL inputs");
  OneValueEach(cmd->add_option("--gpu", args->gpus, "GPU model ids (comma-separated; default: all)")
                   ->delimiter(','));
  cmd->add_option("--tier", args->tier, "Only models of this tier")
      ->check(CLI::IsMember({"low", "mid", "high"}));
  cmd->add_option("--models", args->models_dir, "Folder of extra or overriding model files");
  cmd->add_option("--baseline", args->baseline, "Shader that costs 100% (the seed's table)");
  cmd->add_option("--max-file-size", args->max_file_size, "Largest input in bytes")->check(kCount);
  // --timeout and -j are checked with the other values (ToRequest), in words:
  // CLI11's range check would spell DBL_MAX out.
  cmd->add_option("--timeout", args->timeout,
                  "Seconds one input may spend compiling before it is stopped (default 20)");
  OneValueEach(cmd->add_option("--variant", args->variants,
                               "A variant axis: 'A,B' (_ = no keyword); repeatable"));
  cmd->add_option("--max-variants", args->max_variants, "Most variants per file (default 256)")
      ->check(kCount);
  cmd->add_option("--max-macro-expansion", args->max_macro_expansion,
                  "Most tokens one macro use may expand to (default 262144; 0: no limit)")
      ->check(kCount);
  cmd->add_option("--config", args->config,
                  "Config file for every input (else .tierlint.json found upward)");
  cmd->add_option("-j,--jobs", args->jobs, "Worker threads (default: the machine's cores)");
  cmd->add_option("--cache-dir", args->cache_dir,
                  "Result cache folder (default: $XDG_CACHE_HOME/tierlint)");
  cmd->add_flag("--no-cache", args->no_cache, "Do not read or write the result cache");
  cmd->add_option("--shard", args->shard, "K/N: analyze the K-th of N deterministic shards");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress bar");
  cmd->add_flag("--time-stages", args->time_stages,
                "Print the CPU time of each stage of the run on stderr");
}

}  // namespace
}  // namespace tierlint

// An exception other than CLI11's parse errors is an internal error: it ends the
// process loudly (a signal exit CI cannot miss) rather than as a normal status.
int main(int argc, char** argv) {  // NOLINT(bugprone-exception-escape)
  using namespace tierlint;
  TuneAllocator();
  InstallInterruptHandlers();
  CLI::App app{"tierlint: shader cost analyzer and tier-budget linter for mobile GPUs"};
  app.set_version_flag("--version", TIERLINT_VERSION);
  app.require_subcommand(1);
  app.failure_message(UsageErrorMessage);  // before the subcommands: they copy it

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
  ReportHtmlArgs report_html;
  report_cmd->add_option("-o,--output", report_html.output,
                         "With --format html: write the page to FILE instead (as html -o)");
  report_cmd->add_option("--source-root", report_html.source_root,
                         "With --format html: the folder whose sources the page embeds "
                         "(default: .)");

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
  const char* sarif_root_help =
      "With --format sarif: file URIs relative to DIR (the repository root) as %SRCROOT% "
      "(default: the working folder)";
  lint_cmd->add_option("--sarif-root", lint_args.sarif_root, sarif_root_help);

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
  std::string render_source_root;
  render_cmd->add_option("--source-root", render_source_root,
                         "Folder the report's relative source paths are under, the only one "
                         "read (default: .)");
  std::string render_sarif_root;
  render_cmd->add_option("--sarif-root", render_sarif_root, sarif_root_help);

  DiffArgs diff_args;
  CLI::App* diff_cmd =
      app.add_subcommand("diff", "Per shader, variant and GPU: the change in cycles and registers");
  diff_cmd->add_option("old", diff_args.old_path, "The earlier JSON report")->required();
  diff_cmd->add_option("new", diff_args.new_path, "The later JSON report")->required();
  diff_cmd
      ->add_option("--format", diff_args.format,
                   "text, markdown (a pull-request comment or job summary) or json")
      ->check(CLI::IsMember({"text", "markdown", "json"}));
  diff_cmd->add_option("-o,--output", diff_args.output, "Write the diff to FILE");
  diff_cmd->add_option("--fail-above", diff_args.fail_above,
                       "Exit 1 when a cost grows by more than PCT percent, a new shader is "
                       "over a tier budget or a shader fails now (rows marked !)");
  diff_cmd
      ->add_option("--fail-on", diff_args.fail_on,
                   "Exit 1 when a finding the new report has and the old one does not reaches "
                   "this severity (default: never)")
      ->check(CLI::IsMember({"error", "warning", "note", "never"}));
  diff_cmd->add_option("--link-base", diff_args.link_base,
                       "With --format markdown: link findings and shaders to URL/PATH#LLINE "
                       "(e.g. https://github.com/OWNER/REPO/blob/SHA); plain paths without it");

  std::string html_report_path, html_output, html_source_root;
  CLI::App* html_cmd = app.add_subcommand(
      "html", "Turn a JSON report (e.g. a CI artifact) into one self-contained HTML page");
  html_cmd->add_option("report", html_report_path, "A JSON report")->required();
  html_cmd->add_option("-o,--output", html_output, "Write the page to FILE (default: stdout)");
  html_cmd->add_option("--source-root", html_source_root,
                       "Folder the report's relative source paths are under, the only one "
                       "embedded (default: .)");

  LspServerOptions lsp_options;
  CLI::App* lsp_cmd =
      app.add_subcommand("lsp", "Serve the Language Server Protocol on stdin/stdout (docs/lsp.md)");
  lsp_cmd->add_option("--models", lsp_options.models_dir,
                      "Folder of extra or overriding model files");
  lsp_cmd
      ->add_option("--timeout", lsp_options.timeout_seconds,
                   "Seconds one compile may take in the isolated compiler (default 20)")
      ->check(CLI::PositiveNumber);
  // vscode-languageclient's stdio transport passes --stdio; stdio is the only one.
  lsp_cmd->add_flag("--stdio", "Talk over stdin/stdout (the default)");

  CalibrateArgs calibrate;
  CLI::App* calibrate_cmd = app.add_subcommand(
      "calibrate", "Check a GPU model against a compiler's statistics; --fit proposes numbers");
  calibrate_cmd
      ->add_option("--against", calibrate.options.reference,
                   "Reference: a shader-db CSV or a malioc --format json report")
      ->required();
  OneValueEach(calibrate_cmd->add_option(
      "--check-on", calibrate.options.check_on,
      "Another reference (e.g. real shaders), never fitted, reported apart; repeatable"));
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
    if (!names_command) {
      if (auto error = UnknownCommandError(app, arguments[1])) {
        std::cerr << *error << "\n";
        return kExitBadInput;
      }
      arguments.insert(arguments.begin() + 1, "lint");
    }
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
  // Printed when the command returns, whichever it was.
  struct StageTimesAtEnd {
    ~StageTimesAtEnd() { PrintStageTimesIfAsked(); }
  } stage_times_at_end;
  if (*analyze_cmd) return RunAnalyze(analyze, analyze_format, analyze_output);
  if (*report_cmd) {
    if (report_format == "html") {
      if (!report_html.output.empty() && report_cmd->count("--out")) {
        std::cerr << "tierlint: error: report --format html writes -o FILE or --out "
                     "DIR/report.html, not both\n";
        return kExitBadInput;
      }
      report_html.out_dir = report_out;
      return RunReportHtml(report, report_html);
    }
    if (!report_html.output.empty() || !report_html.source_root.empty()) {
      std::cerr << "tierlint: error: report "
                << (report_html.output.empty() ? "--source-root" : "-o")
                << " is for --format html; --format json writes a folder (--out DIR)\n";
      return kExitBadInput;
    }
    return RunReport(report, report_out);
  }
  if (*lsp_cmd) return ServeLanguageServer(lsp_options);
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
  if (*render_cmd)
    return RunRender(render_path, render_format, render_output, render_color, render_source_root,
                     render_sarif_root);
  if (*diff_cmd) return RunDiff(diff_args);
  if (*calibrate_cmd) return RunCalibrate(calibrate);
  if (*rules_cmd) return ListRules(rules_format);
  if (*explain_cmd) return RunExplain(explain_id);
  if (*config_cmd) return RunConfigDump(config_file, config_dir);
  return kExitBadInput;
}
