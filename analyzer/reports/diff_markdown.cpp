#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "core/format.h"
#include "reports/diff_formats.h"

namespace tierlint {
namespace {

// "42.75", "40", "3.1": at most two decimals, no trailing zeros.
std::string Short(double value, int decimals = 2) {
  std::string text = FormatFixed(value, decimals);
  if (text.find('.') == std::string::npos) return text;
  while (text.back() == '0') text.pop_back();
  if (text.back() == '.') text.pop_back();
  return text == "-0" ? "0" : text;
}

std::string SignedPercent(double percent) {
  return (percent > 0 ? "+" : "") + Short(percent, 1) + "%";
}

// Plain text in a table cell or list item: Markdown's punctuation and HTML
// taken literally (a finding's message may hold `*`, `_` or `<`).
std::string Text(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<') {
      out += "&lt;";
    } else if (c == '>') {
      out += "&gt;";
    } else if (c == '&') {
      out += "&amp;";
    } else {
      if (std::string("\\`*_[]|#~").find(c) != std::string::npos) out += '\\';
      out += c;
    }
  }
  return out;
}

// A code span; `|` escaped, as GitHub's tables need even inside one.
std::string Code(const std::string& text) {
  std::string escaped;
  for (char c : text) escaped += c == '|' ? std::string("\\|") : std::string(1, c);
  const bool ticks = text.find('`') != std::string::npos;
  return ticks ? "`` " + escaped + " ``" : "`" + escaped + "`";
}

// A repository path as a URL path: bytes other than unreserved ones and `/`
// percent-encoded.
std::string UrlPath(const std::string& path) {
  std::string out;
  for (unsigned char c : path) {
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~' || c == '/') {
      out += static_cast<char>(c);
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      out += hex;
    }
  }
  return out;
}

class Links {
 public:
  explicit Links(std::string base) : base_(std::move(base)) {
    while (!base_.empty() && base_.back() == '/') base_.pop_back();
  }
  // `shown` linked to the file (at `line` when above 0) under the link base;
  // plain when there is none or the file is outside the tree (absolute).
  std::string To(const std::string& shown, const std::string& file, int line) const {
    if (base_.empty() || file.empty() || file.front() == '/') return shown;
    return "[" + shown + "](" + base_ + "/" + UrlPath(file) +
           (line > 0 ? "#L" + std::to_string(line) : "") + ")";
  }
  std::string Location(const std::string& file, int line) const {
    return To(Code(file + ":" + std::to_string(line)), file, line);
  }

 private:
  std::string base_;
};

std::string Bound(const std::string& bound) {
  if (bound == "alu") return "ALU";
  if (bound == "tex") return "TEX";
  return bound.empty() ? "-" : bound;
}

std::string FromTo(const std::string& before, const std::string& after) {
  return before == after ? after : before + " → " + after;
}

std::string Share(const std::optional<double>& share) {
  if (!share) return "-";
  const std::string text = Short(*share * 100, 0) + "%";
  return *share > 1 ? "**" + text + "**" : text;  // over the budget
}

std::string TotalChange(double before, double after) {
  std::string text = Short(before) + " → " + Short(after);
  if (before > 0) text += " (" + SignedPercent(100.0 * (after - before) / before) + ")";
  return text;
}

std::string Joined(const std::vector<std::string>& items, const char* separator = ", ") {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : separator) + item;
  return out;
}

struct Row {
  const InputDiff* input;
  const CostChange* change;
};

std::string CostTable(const std::vector<Row>& rows, const Links& links) {
  std::string out =
      "| shader | GPU | cycles | change | registers | bound | budget share |\n"
      "|:--|:--|--:|--:|--:|:--|--:|\n";
  for (const Row& row : rows) {
    const CostChange& c = *row.change;
    out += "| " + links.To(Code(row.input->label), row.input->file, 0) + " | " + Code(c.model) +
           " | " + Short(c.cycles_before) + " → " + Short(c.cycles_after) + " | " +
           SignedPercent(c.percent) + (c.regressed ? " ❗" : "") + " | " +
           FromTo(Short(c.registers_before, 0), Short(c.registers_after, 0)) + " | " +
           FromTo(Bound(c.bound_before), Bound(c.bound_after)) + " | " +
           FromTo(Share(c.budget_share_before), Share(c.budget_share_after)) + " |\n";
  }
  return out;
}

std::string Details(const std::string& summary, const std::string& body) {
  // The blank lines let GitHub render the Markdown inside the HTML block.
  return "<details><summary>" + summary + "</summary>\n\n" + body + "\n</details>\n\n";
}

std::string FindingItem(const FindingDiff& f, const Links& links) {
  std::string where = f.kind == FindingDiff::Kind::kFixed
                          ? Code(f.file + ":" + std::to_string(f.line))
                          : links.Location(f.file, f.line);
  if (f.kind == FindingDiff::Kind::kMoved)
    where = Code(f.file + ":" + std::to_string(f.old_line)) + " → " + where;
  return "- " + where + ": " + f.severity + ": " + Text(f.message) + " " + Code(f.rule) +
         (f.models.empty() ? "" : " on " + Text(Joined(f.models))) + (f.regressed ? " ❗" : "") +
         "\n";
}

}  // namespace

std::string DiffMarkdown(const ReportDiff& diff, const MarkdownOptions& options) {
  using Kind = InputDiff::Kind;
  const Links links(options.link_base);
  const bool gated = diff.fail_above >= 0;
  std::vector<Row> slower, others;
  std::vector<const InputDiff*> over_budget, failing, added, removed;
  for (const InputDiff& input : diff.inputs) {
    for (const CostChange& c : input.changes)
      ((gated ? c.regressed : c.percent > 0) ? slower : others).push_back({&input, &c});
    if (!input.over_budget.empty()) over_budget.push_back(&input);
    if (input.kind == Kind::kFailsNow) failing.push_back(&input);
    if (input.kind == Kind::kAdded || input.kind == Kind::kCompilesNow) added.push_back(&input);
    if (input.kind == Kind::kRemoved) removed.push_back(&input);
  }
  // Worst first, as a reviewer reads them; ties in shader and model order.
  std::stable_sort(slower.begin(), slower.end(), [](const Row& a, const Row& b) {
    return a.change->percent > b.change->percent;
  });
  size_t over_budget_now = 0;
  for (const InputDiff& input : diff.inputs) over_budget_now += !input.over_budget_now.empty();
  size_t new_findings = 0, fixed_findings = 0, moved_findings = 0;
  for (const FindingDiff& f : diff.findings) {
    new_findings += f.kind == FindingDiff::Kind::kNew;
    fixed_findings += f.kind == FindingDiff::Kind::kFixed;
    moved_findings += f.kind == FindingDiff::Kind::kMoved;
  }

  std::string out = "## tierlint: shader cost diff\n\n";
  if (gated || !diff.fail_on.empty())
    out += diff.regressed == 0 ? "✅ **No regression**"
                               : "❌ **" + std::to_string(diff.regressed) + " regression(s)**";
  else
    out += "**" + std::to_string(slower.size()) + " slower** (variant × GPU)";
  out += " · " + std::to_string(diff.variants_compared) + " variant(s) of " +
         std::to_string(diff.files_compared) + " shader(s) compared on " +
         std::to_string(diff.models_compared) + " GPU model(s)";
  std::vector<std::string> gates;
  if (gated) gates.push_back("cycles up more than " + Short(diff.fail_above) + "%");
  if (!diff.fail_on.empty()) gates.push_back("new findings at " + diff.fail_on + " or above");
  if (!gates.empty()) out += " · gate: " + Joined(gates, ", ");
  out += "\n\n";
  out += "- over a tier budget now: " + std::to_string(over_budget.size()) +
         " new shader variant(s), " + std::to_string(over_budget_now) +
         " variant(s) on a GPU whose budget they met before\n";
  out += "- findings: " + std::to_string(new_findings) + " new, " + std::to_string(fixed_findings) +
         " fixed, " + std::to_string(moved_findings) + " moved\n";
  out += "- shaders: " + std::to_string(added.size()) + " added or compiling now, " +
         std::to_string(removed.size()) + " removed, " + std::to_string(failing.size()) +
         " failing now\n";
  if (!diff.models_only_in_old.empty())
    out +=
        "- not compared, only in the old report: " + Text(Joined(diff.models_only_in_old)) + "\n";
  if (!diff.models_only_in_new.empty())
    out +=
        "- not compared, only in the new report: " + Text(Joined(diff.models_only_in_new)) + "\n";
  out += "\n";

  if (!diff.tiers.empty()) {
    const std::string beyond = gated ? " (beyond " + Short(diff.fail_above) + "%)" : "";
    out += "| tier | GPU models | hurt" + beyond + " | helped" + beyond +
           " | cycles, all compared | cycles, affected only |\n"
           "|:--|--:|--:|--:|--:|--:|\n";
    for (const TierSummary& t : diff.tiers)
      out += "| " + t.tier + " | " + std::to_string(t.models) + " | " + std::to_string(t.hurt) +
             " | " + std::to_string(t.helped) + " | " + TotalChange(t.total_before, t.total_after) +
             " | " + TotalChange(t.affected_before, t.affected_after) + " |\n";
    out +=
        "\nCycles: the estimated longest path per fragment (or vertex, or invocation), "
        "summed over every shader variant × GPU model both reports cost.\n\n";
  }

  if (!slower.empty() || !over_budget.empty() || !failing.empty() || over_budget_now > 0) {
    out += gated ? "### Regressions\n\n" : "### Slower\n\n";
    if (!slower.empty()) out += CostTable(slower, links) + "\n";
    for (const InputDiff* input : over_budget)
      out += "- " + links.To(Code(input->label), input->file, 0) +
             (input->kind == Kind::kAdded ? " is new" : " compiles now") + " and over budget on " +
             Text(Joined(input->over_budget)) + (input->regressed ? " ❗" : "") + "\n";
    for (const InputDiff& input : diff.inputs)
      if (!input.over_budget_now.empty())
        out += "- " + links.To(Code(input.label), input.file, 0) + " is over budget now on " +
               Text(Joined(input.over_budget_now)) + " (it met the budget before)\n";
    for (const InputDiff* input : failing)
      out += "- " + links.To(Code(input->label), input->file, 0) +
             " compiled before and fails now" + (input->regressed ? " ❗" : "") + "\n";
    if (!over_budget.empty() || !failing.empty() || over_budget_now > 0) out += "\n";
  }
  if (!others.empty())
    out += Details(std::to_string(others.size()) + " other cost change(s)" +
                       (gated ? ", within the threshold or faster" : ": faster, or registers only"),
                   CostTable(others, links));
  std::string shaders;
  for (const InputDiff* input : added)
    if (input->over_budget.empty())
      shaders += "- " + links.To(Code(input->label), input->file, 0) +
                 (input->kind == Kind::kAdded ? " added" : " compiles now") +
                 ", within every budget\n";
  for (const InputDiff* input : removed) shaders += "- " + Code(input->label) + " removed\n";
  if (!shaders.empty())
    out += Details(std::to_string(added.size() - over_budget.size() + removed.size()) +
                       " shader variant(s) added or removed",
                   shaders);

  std::string appeared, fixed, moved;
  for (const FindingDiff& f : diff.findings) {
    std::string& list = f.kind == FindingDiff::Kind::kNew     ? appeared
                        : f.kind == FindingDiff::Kind::kFixed ? fixed
                                                              : moved;
    list += FindingItem(f, links);
  }
  if (!appeared.empty()) out += "### New findings\n\n" + appeared + "\n";
  if (!fixed.empty()) out += Details(std::to_string(fixed_findings) + " fixed finding(s)", fixed);
  if (!moved.empty()) out += Details(std::to_string(moved_findings) + " finding(s) moved", moved);
  while (out.size() > 1 && out[out.size() - 1] == '\n' && out[out.size() - 2] == '\n')
    out.pop_back();
  return out;
}

}  // namespace tierlint
