#include <string>
#include <vector>

#include "core/format.h"
#include "reports/diff_formats.h"

namespace tierlint {
namespace {

std::string Joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

// "10" for 10, "2.5" for 2.5: a threshold as the user typed it.
std::string Percent(double value) {
  std::string text = FormatFixed(value, 2);
  while (text.back() == '0') text.pop_back();
  if (text.back() == '.') text.pop_back();
  return text;
}

}  // namespace

std::string DiffText(const ReportDiff& diff) {
  const bool gated = diff.fail_above >= 0;
  // The mark of a row that counts for --fail-above; the closing line says what.
  const std::string mark = "  !";
  std::string text;
  if (!diff.models_only_in_old.empty())
    text +=
        "models only in the old report (not compared): " + Joined(diff.models_only_in_old) + "\n";
  if (!diff.models_only_in_new.empty())
    text +=
        "models only in the new report (not compared): " + Joined(diff.models_only_in_new) + "\n";
  size_t changes = 0, slower = 0, faster = 0, added = 0, removed = 0, failing_now = 0;
  size_t differences = 0;
  for (const InputDiff& input : diff.inputs) {
    using Kind = InputDiff::Kind;
    if (input.kind == Kind::kAdded || input.kind == Kind::kCompilesNow) {
      ++differences;
      added += input.kind == Kind::kAdded;
      std::string line = (input.kind == Kind::kAdded ? "added: " : "compiles now: ") + input.label;
      if (!input.over_budget.empty())
        line += " (over budget on " + Joined(input.over_budget) + ")" + (gated ? mark : "");
      text += line + "\n";
    } else if (input.kind == Kind::kFailsNow) {
      ++differences;
      ++failing_now;
      text += "fails now: " + input.label + (gated ? mark : "") + "\n";
    } else if (input.kind == Kind::kRemoved) {
      ++differences;
      ++removed;
      text += "removed: " + input.label + "\n";
    }
    for (const CostChange& c : input.changes) {
      ++differences;
      ++changes;
      slower += c.cycles_after > c.cycles_before;
      faster += c.cycles_after < c.cycles_before;
      text += input.label + " on " + c.model + ": " + FormatFixed(c.cycles_before, 2) + " -> " +
              FormatFixed(c.cycles_after, 2) + " cycles (" + (c.percent >= 0 ? "+" : "") +
              FormatFixed(c.percent, 1) + "%), registers " + FormatFixed(c.registers_before, 0) +
              " -> " + FormatFixed(c.registers_after, 0) + (c.regressed ? mark : "") + "\n";
    }
  }
  size_t new_findings = 0, fixed_findings = 0;
  for (const FindingDiff& f : diff.findings) {
    if (f.kind == FindingDiff::Kind::kMoved) continue;
    const bool is_new = f.kind == FindingDiff::Kind::kNew;
    (is_new ? new_findings : fixed_findings)++;
    text += std::string(is_new ? "new finding: " : "fixed finding: ") + f.file + ":" +
            std::to_string(f.line) + ": " + f.severity + ": " + f.message + " [" + f.rule + "]" +
            (f.regressed ? mark : "") + "\n";
  }
  std::string closing = "no cost changes";
  if (differences > 0)
    closing = std::to_string(changes) + " cost change(s) (" + std::to_string(slower) + " slower, " +
              std::to_string(faster) + " faster), " + std::to_string(added) + " added, " +
              std::to_string(removed) + " removed";
  if (failing_now > 0) closing += ", " + std::to_string(failing_now) + " failing now";
  if (new_findings + fixed_findings > 0)
    closing += ", " + std::to_string(new_findings) + " new finding(s), " +
               std::to_string(fixed_findings) + " fixed";
  if (gated || !diff.fail_on.empty()) {
    std::vector<std::string> what;
    if (gated) {
      what.push_back("cycles up more than " + Percent(diff.fail_above) + "%");
      what.push_back("new and over budget");
      what.push_back("failing now");
    }
    if (!diff.fail_on.empty()) what.push_back("a new finding at " + diff.fail_on + " or above");
    std::string reasons;
    for (size_t i = 0; i < what.size(); ++i)
      reasons += (i == 0 ? "" : i + 1 == what.size() ? ", or " : ", ") + what[i];
    closing += "; " + std::to_string(diff.regressed) + " regressed (marked !: " + reasons + ")";
  }
  text += closing + "\n";
  return text;
}

}  // namespace tierlint
