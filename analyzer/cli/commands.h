// The subcommands: each turns its parsed flags into a library call and prints
// what comes back (text or JSON to stdout or -o, diagnostics to stderr), and
// returns the exit status (driver/exit_status.h). main.cpp declares the flags.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "calibration/runner.h"
#include "reports/report_tools.h"

namespace tierlint {

// Options shared by the subcommands that analyze shaders.
struct CommonArgs {
  std::vector<std::string> paths;
  std::vector<std::string> excludes;
  std::vector<std::string> defines;
  std::vector<std::string> include_dirs;
  std::string include_root;
  std::string stage;
  std::vector<std::string> preambles;  // files
  std::string glsl_version;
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
  long long jobs = 0;   // 0 = the machine's cores; signed, so that -j -3 is refused
  double timeout = 20;  // seconds one input may spend in the compiler
  std::string cache_dir;
  bool no_cache = false;
  std::string shard;
  bool quiet = false;
  bool time_stages = false;  // --time-stages: where the time went, on stderr
};

struct LintArgs {
  std::string format = "text";
  std::string output;
  std::string fail_on;
  std::string color = "auto";
  std::string sarif_root;  // --sarif-root: the folder SARIF URIs are relative to
};

struct CalibrateArgs {
  CalibrateOptions options;
  std::string out;  // --out: the fitted model file
  std::string format = "text";
  size_t worst = 5;
  bool quiet = false;
};

// `analyze` and `compare`: the matrix of cycles per variant and GPU, or with
// --baseline the seed's table of % of the baseline; --format json: the report.
int RunAnalyze(const CommonArgs& args, const std::string& format, const std::string& output);

// One JSON file per GPU model (every variant scored on it) plus index.json.
int RunReport(const CommonArgs& args, const std::string& out_dir);

struct ReportHtmlArgs {
  std::string out_dir;      // --out: DIR/report.html
  std::string output;       // -o FILE: instead of --out, as `html -o`
  std::string source_root;  // --source-root ("" = the working directory)
};

// `report --format html`: the run linted, as one self-contained page (-o FILE,
// else DIR/report.html); warns about the sources it could not embed.
int RunReportHtml(const CommonArgs& args, const ReportHtmlArgs& html);

// `html REPORT.json`: the HTML report of a saved JSON report (e.g. a CI
// artifact), its sources read under `source_root` ("" = the working
// directory); warns about those it could not embed.
int RunHtml(const std::string& path, const std::string& output, const std::string& source_root);

// `lint`: findings like a compiler's (text), JSON or SARIF; exit 1 when one
// reaches --fail-on. --baseline REPORT.json keeps only findings it lacks.
int RunLint(CommonArgs args, const LintArgs& lint);

// `rules`: every rule with its default severity and summary.
int ListRules(const std::string& format);

// `explain RULE`: the rule's documentation.
int RunExplain(const std::string& id);

// `config --dump`: the effective configuration of a folder, as JSON.
int RunConfigDump(const std::string& config_path, const std::string& for_path);

// `merge`: the --shard reports of one run as the report the unsharded run prints.
int RunMerge(const std::vector<std::string>& paths, const std::string& output,
             const MergeOptions& options);

// `render`: a saved JSON report as text findings, the matrix or SARIF. The
// text's source lines are read under `source_root` ("" = the working
// directory), with a warning for the files not found there; with
// `sarif_root`, SARIF URIs are relative to it (the report's paths are taken
// relative to the working folder, as the run that saved it had them).
int RunRender(const std::string& path, const std::string& format, const std::string& output,
              const std::string& color, const std::string& source_root,
              const std::string& sarif_root);

struct DiffArgs {
  std::string old_path, new_path;
  std::string format = "text";  // text, markdown or json
  std::string output;           // "" = stdout
  double fail_above = -1;       // negative: no cost gate
  std::string fail_on;          // "" or "never": no findings gate
  std::string link_base;        // markdown: where the files are on the web
};

// `diff OLD NEW`: per shader, variant and GPU, the change in cycles, registers,
// bound unit and budget share, and the new, fixed and moved findings; exit 1 on
// a regression as DiffOptions says.
int RunDiff(const DiffArgs& args);

// `models`: the GPU models, as a table or JSON.
int RunModels(const std::string& models_dir, const std::string& format);

// `calibrate`: a model against a compiler's statistics; --fit proposes numbers.
int RunCalibrate(CalibrateArgs args);

// After a command that analyzed shaders with --time-stages: the time by
// stage (core/stage_times.h) on stderr.
void PrintStageTimesIfAsked();

}  // namespace tierlint
