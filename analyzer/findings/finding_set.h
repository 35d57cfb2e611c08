// The findings of a whole run: the same finding on several models, variants
// and inputs merged into one that lists them all, suppressions applied, and
// rendered in a stable order whatever order the inputs were processed in.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/json.h"
#include "findings/suppressions.h"
#include "rules/rule.h"

namespace tierlint {

// Collects findings of a whole run and renders them merged, in a stable order.
class FindingSet {
 public:
  void Add(const Finding& finding, const std::string& input_file, const std::string& variant);
  // Adds a finding as ToJson printed it (merging shard reports).
  void AddRendered(const Json& j);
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

// One rule's finding on one model, as cache entries keep it.
Json FindingToJson(const Finding& finding);
Finding FindingFromJson(const Json& json);

}  // namespace tierlint
