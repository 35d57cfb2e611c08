// Inline suppressions: `// tierlint: disable-next-line RULE[,RULE]`,
// `disable-line` and a file-level `disable`, in line or block comments.
#pragma once

#include <string>
#include <vector>

#include "core/json.h"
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

  // Whether this comment silences `finding` (same file, rule and line).
  bool Covers(const Finding& finding) const;
};
std::vector<Suppression> ParseSuppressions(const std::string& source, const std::string& file);

// Cache entries keep a file's suppressions with its findings.
Json SuppressionToJson(const Suppression& suppression);
Suppression SuppressionFromJson(const Json& json);

// The rule id nearest to a name that is none, when it is a plausible typo (at
// most a third of its characters, and at least 2, away); "" otherwise.
std::string NearestRuleId(const std::string& name);

}  // namespace tierlint
