// unused-suppression: a `// tierlint: disable...` comment that suppresses
// nothing. Emitted by the lint driver after suppressions are applied (it has no
// check of its own), so stale suppressions do not hide future findings.
#include "rules/rules.h"

namespace tierlint {

Rule UnusedSuppressionRule() {
  Rule rule;
  rule.info.id = "unused-suppression";
  rule.info.summary = "a tierlint suppression comment that suppresses no finding";
  rule.info.default_severity = Severity::kWarning;
  rule.info.what_it_flags =
      "`// tierlint: disable-next-line RULE`, `disable-line` or file-level `disable` comments "
      "that match no finding in the run, and names in them that are not tierlint rule ids "
      "(`disable-line pow-gama-conversion`), reported at the name with the nearest rule id when "
      "it is a likely typo.";
  rule.info.why =
      "A suppression that no longer applies hides the next real finding of that rule on that "
      "line; like ESLint's --report-unused-disable-directives, tierlint reports them. A "
      "misspelled rule id suppresses nothing, while the comment reads as if it did.";
  rule.info.example = "// tierlint: disable-next-line pow-gamma-conversion\nvec3 c = a * a;";
  rule.info.instead = "Delete the comment, or name the rule that really fires there.";
  rule.info.models_affected = "Not model-specific.";
  return rule;
}

}  // namespace tierlint
