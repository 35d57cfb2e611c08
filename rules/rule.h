// The lint rule interface (clang-tidy's check / ruff's rule shape): a rule is one
// file under rules/ with its metadata — id named after the pattern it flags,
// summary, docs with fixed headings, default severity, options with defaults —
// and one check function that reads the shared analyses and the GPU scores.
// Adding a rule touches its file, one sorted line in registry.cpp, and its fixture
// (scripts/new-rule.py writes all three; docs/rules/<id>.md is then regenerated).
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analyses/analyzed_input.h"
#include "analyses/shader_analysis.h"
#include "core/diagnostic.h"
#include "core/json.h"
#include "cost/cost_engine.h"
#include "models/gpu_model.h"

namespace tierlint {

struct RuleOption {
  std::string name;
  double default_value = 0;
  std::string description;
};

struct RuleInfo {
  std::string id;       // kebab-case, the pattern flagged
  std::string summary;  // one line
  Severity default_severity = Severity::kWarning;
  // Docs, with the fixed headings of docs/rules/*.md.
  std::string what_it_flags;
  std::string why;      // why it costs on these GPUs, citing the seed
  std::string example;  // GLSL that triggers it
  std::string instead;  // what to write instead
  std::string models_affected;
  std::vector<RuleOption> options;
  // Rules that report why a GPU cannot run the shader see every model; the
  // others only the models that can run it (a cost on a GPU that cannot
  // compile the shader is noise next to that error).
  bool sees_unsupported_models = false;
};

// One finding on one model; the lint driver merges the same finding on
// several models (and variants) into one, listing them all.
struct Finding {
  std::string rule;
  Severity severity = Severity::kWarning;
  SourceLocation location;
  std::string message;         // model-independent, lower-case, one sentence
  std::string note;            // the numbers for this model ("14.1 cycles needed, 9.4 available")
  std::string model;           // model id ("" = not model-specific)
  Json data = Json::object();  // the numbers, for JSON/SARIF consumers
};

class RuleContext {
 public:
  RuleContext(ShaderAnalysis& analysis, const AnalyzedInput& input,
              const std::vector<const GpuModel*>& models, const std::vector<GpuScore>& scores,
              const std::map<std::string, double>& options, Severity severity,
              const std::string& rule_id, bool severity_configured = false);

  ShaderAnalysis& analysis() { return analysis_; }
  const AnalyzedInput& input() const { return input_; }
  const std::vector<const GpuModel*>& models() const { return models_; }
  const std::vector<GpuScore>& scores() const { return scores_; }
  double option(const std::string& name) const;
  // Whether the config set the rule's severity (a rule may then pick another
  // severity per finding only when it did not: tier-budget-exceeded).
  bool severity_configured() const { return severity_configured_; }

  // A location in the input for an IR source line. glslang gives no columns, so
  // the column is that of the call of `token` on the line when given (see
  // FindCallColumn: `pow` is pow(...), not `vec3 power`, never in a comment),
  // else the line's first code.
  SourceLocation Locate(const ir::SourceLine& line, const std::string& token = "") const;
  // The line with its comments blanked (BlankComments; columns unchanged).
  std::string CodeLineText(const std::string& file, int line) const;
  // Where whole-shader findings go: `void main(` in the input file itself
  // (not in an include, not in a comment), else its first line.
  SourceLocation EntryLocation() const;

  // `severity`, when given, replaces the rule's severity for this finding.
  void Report(SourceLocation location, std::string message, const GpuModel* model = nullptr,
              std::string note = "", Json data = Json::object(),
              std::optional<Severity> severity = std::nullopt);
  std::vector<Finding> TakeFindings() { return std::move(findings_); }

 private:
  std::string FileText(const std::string& file) const;

  ShaderAnalysis& analysis_;
  const AnalyzedInput& input_;
  const std::vector<const GpuModel*>& models_;
  const std::vector<GpuScore>& scores_;
  const std::map<std::string, double>& options_;
  Severity severity_;
  std::string rule_id_;
  bool severity_configured_;
  std::vector<Finding> findings_;
};

struct Rule {
  RuleInfo info;
  std::function<void(RuleContext&)> check;
};

// Every rule, sorted by id (rules/registry.cpp).
const std::vector<Rule>& AllRules();
const Rule* FindRule(const std::string& id);

// What tierlint reports about an input it could not analyze (`compile-error`:
// the front end's error at a line), sorted by id (rules/registry.cpp). Each is
// documented like a rule (`tierlint explain`, docs/rules/<id>.md, SARIF
// rules[] and results) but is no lint rule: it has no check and cannot be
// configured, suppressed or baselined, since a shader that does not compile is
// an error whatever the config says.
const std::vector<RuleInfo>& InputErrorRules();
const RuleInfo* FindInputErrorRule(const std::string& id);

// What a config says about one rule (.tierlint.json "rules": {"id": ...}).
struct RuleSetting {
  bool enabled = true;
  std::optional<Severity> severity;
  std::map<std::string, double> options;
};

// Runs every enabled rule on one analyzed variant with its settings (by rule
// id; a rule without one runs with its defaults). Rules that are not about
// whether a GPU can run the shader see only the models whose score has no
// `unsupported` reason (rules/rule_runner.cpp).
std::vector<Finding> RunRules(ShaderAnalysis& analysis, const AnalyzedInput& input,
                              const std::vector<const GpuModel*>& models,
                              const std::vector<GpuScore>& scores,
                              const std::map<std::string, RuleSetting>& settings);

// The rule's documentation as Markdown (docs/rules/<id>.md) and as plain text
// (`tierlint explain`).
std::string RuleMarkdown(const RuleInfo& info);

}  // namespace tierlint
