// Linting one analyzed variant: runs the enabled rules, applies inline
// suppressions, and merges findings that are the same on several models (and
// variants) into one finding that lists them all.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "driver/config.h"
#include "rules/rule.h"

namespace tierlint {

// `// tierlint: disable-next-line RULE[,RULE]`, `disable-line`, and a file-level
// `disable`; no rule list means every rule.
struct Suppression {
  enum class Scope { kNextLine, kLine, kFile };
  Scope scope = Scope::kLine;
  std::vector<std::string> rules;  // empty = all
  std::string file;
  int line = 0;  // where the comment is
  // 1-based column of the `//` and of each name in `rules` (same order), for
  // findings about the comment itself.
  int column = 1;
  std::vector<int> rule_columns;
  mutable bool used = false;
};
std::vector<Suppression> ParseSuppressions(const std::string& source, const std::string& file);

std::vector<Finding> RunRules(ShaderAnalysis& analysis, const AnalyzedInput& input,
                              const std::vector<const GpuModel*>& models,
                              const std::vector<GpuScore>& scores, const LintConfig& config);

// Collects findings of a whole run and renders them merged, in a stable order.
class FindingSet {
 public:
  void Add(const Finding& finding, const std::string& input_file, const std::string& variant);
  // Adds a finding as ToJson printed it (merging shard reports).
  void AddRendered(const Json& finding);
  // Drops suppressed findings and adds `unused-suppression` findings.
  void ApplySuppressions(std::vector<Suppression>& suppressions);
  // Models are listed in `model_order` (the report's order); variants and
  // inputs sorted, so the output does not depend on processing order. When a
  // note's numbers do not hold in every variant the finding lists, the note
  // names the variants they came from ("; in variant GAMMA_MODE"), so text,
  // JSON and SARIF attribute each number to the variants that gave it.
  Json ToJson(const std::vector<std::string>& model_order) const;
  size_t size() const { return merged_.size(); }

 private:
  struct Merged {
    Finding first;
    std::vector<std::string> models;
    std::vector<std::string> variants;
    std::vector<std::string> inputs;  // input files whose variants raised it
    // Per model ("" = not model-specific): its note, numbers, and the
    // (input, variant) they came from.
    std::map<std::string, std::string> notes;
    std::map<std::string, Json> data;
    std::map<std::string, std::pair<std::string, std::string>> note_source;
    // Per model: every variant it fires in there, with the (input, note) of
    // the first input in sorted order, so that each note can name the variants
    // its numbers came from (a budget exceeded on one GPU in one variant only).
    std::map<std::string, std::map<std::string, std::pair<std::string, std::string>>> variant_notes;
  };
  Merged* Find(const Finding& finding);
  void AddLists(Merged* m, const std::string& input_file, const std::string& variant);
  std::vector<Merged> merged_;
};

Json FindingToJson(const Finding& finding);
Finding FindingFromJson(const Json& json);
Json SuppressionToJson(const Suppression& suppression);
Suppression SuppressionFromJson(const Json& json);

// Stable identity of a finding for baselines and SARIF partialFingerprints: the
// rule, the file, the message and the text of the line and its neighbours (not
// the line number), so unrelated edits above it do not change it, and two
// findings of one rule at one place (fetch-bound here, math-bound there) differ.
std::string FindingFingerprint(const std::string& rule, const std::string& file, int line,
                               const std::string& message);

}  // namespace tierlint
