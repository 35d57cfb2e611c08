// DiffReports on tiny hand-made reports: the helped/hurt counts and totals
// per tier, the gates, the findings matched across lines; and the Markdown's
// escaping and links.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "reports/diff_formats.h"
#include "reports/report_diff.h"

namespace tierlint {
namespace {

Json Gpu(const std::string& id, double cycles, double registers, bool over_budget = false) {
  return {{"id", id},
          {"cycles", {{"longest", {{"total", cycles}}}}},
          {"registers", {{"peak", registers}}},
          {"bound", "alu"},
          {"budget", {{"pass", !over_budget}, {"frame_share", over_budget ? 1.5 : 0.5}}}};
}

// Vectors, not Json: a one-element braced list would be taken as that element.
Json Input(const std::string& file, const std::vector<Json>& gpus) {
  return {{"file", file}, {"variant", {{"name", ""}}}, {"status", "ok"}, {"gpus", gpus}};
}

// `findings` empty: an analyze run's report, which has none.
Json Report(const std::vector<Json>& inputs, const std::vector<Json>& findings = {}) {
  Json report = {{"schema", {{"name", "tierlint-report"}, {"version", 1}}},
                 {"models", {{{"id", "lo"}, {"tier", "low"}}, {{"id", "hi"}, {"tier", "high"}}}},
                 {"inputs", inputs}};
  if (!findings.empty()) report["findings"] = findings;
  return report;
}

Json Finding(const std::string& rule, const std::string& severity, int line,
             const std::string& fingerprint) {
  return {{"rule", rule},   {"severity", severity}, {"file", "a.frag"},          {"line", line},
          {"message", "m"}, {"models", {"lo"}},     {"fingerprint", fingerprint}};
}

TEST(ReportDiff, HelpedAndHurtPerTierCountBeyondTheThreshold) {
  const Json old_report = Report({Input("a.frag", {Gpu("lo", 10, 4), Gpu("hi", 10, 4)}),
                                  Input("b.frag", {Gpu("lo", 20, 4), Gpu("hi", 8, 4)})});
  // a: +30% on lo, +4% on hi; b: -50% on lo, unchanged on hi.
  const Json new_report = Report({Input("a.frag", {Gpu("lo", 13, 5), Gpu("hi", 10.4, 4)}),
                                  Input("b.frag", {Gpu("lo", 10, 4), Gpu("hi", 8, 4)})});
  DiffOptions options;
  options.fail_above = 5;
  const ReportDiff diff = DiffReports(old_report, new_report, options);
  ASSERT_EQ(diff.tiers.size(), 2u);
  EXPECT_EQ(diff.tiers[0].tier, "low");
  EXPECT_EQ(diff.tiers[0].hurt, 1u);
  EXPECT_EQ(diff.tiers[0].helped, 1u);
  EXPECT_EQ(diff.tiers[0].total_before, 30);
  EXPECT_EQ(diff.tiers[0].total_after, 23);
  EXPECT_EQ(diff.tiers[1].tier, "high");
  EXPECT_EQ(diff.tiers[1].hurt, 0u);  // +4% is within the 5% threshold
  EXPECT_DOUBLE_EQ(diff.tiers[1].affected_before, 10);
  EXPECT_DOUBLE_EQ(diff.tiers[1].affected_after, 10.4);
  EXPECT_EQ(diff.variants_compared, 2u);
  EXPECT_EQ(diff.regressed, 1u);  // a on lo
  EXPECT_DOUBLE_EQ(diff.worst_increase_percent, 30);
}

TEST(ReportDiff, FindingsMatchAcrossLinesAndGateOnSeverity) {
  const Json old_report =
      Report({Input("a.frag", {Gpu("lo", 10, 4)})},
             {Finding("r1", "warning", 3, "f1"), Finding("r2", "note", 9, "f2")});
  const Json new_report =
      Report({Input("a.frag", {Gpu("lo", 10, 4)})},
             {Finding("r1", "warning", 5, "f1"), Finding("r3", "error", 7, "f3")});
  DiffOptions options;
  options.fail_on = "warning";
  const ReportDiff diff = DiffReports(old_report, new_report, options);
  ASSERT_EQ(diff.findings.size(), 3u);  // by line: moved r1 (5), new r3 (7), fixed r2 (9)
  EXPECT_EQ(diff.findings[0].kind, FindingDiff::Kind::kMoved);
  EXPECT_EQ(diff.findings[0].old_line, 3);
  EXPECT_EQ(diff.findings[1].kind, FindingDiff::Kind::kNew);
  EXPECT_TRUE(diff.findings[1].regressed);
  EXPECT_EQ(diff.findings[2].kind, FindingDiff::Kind::kFixed);
  EXPECT_EQ(diff.regressed, 1u);
}

TEST(ReportDiff, ReportsWithoutFindingsHaveNoFindingChanges) {
  const Json analyzed = Report({Input("a.frag", {Gpu("lo", 10, 4)})});
  const Json linted = Report({Input("a.frag", {Gpu("lo", 10, 4)})}, {Finding("r", "note", 1, "f")});
  EXPECT_TRUE(DiffReports(analyzed, linted).findings.empty());
}

TEST(DiffMarkdown, LinksOnlyWithABaseAndEscapesTableCells) {
  const Json old_report = Report({Input("x|y.frag", {Gpu("lo", 10, 4)})});
  const Json new_report = Report({Input("x|y.frag", {Gpu("lo", 20, 4, true)})});
  const ReportDiff diff = DiffReports(old_report, new_report);
  const std::string plain = DiffMarkdown(diff);
  EXPECT_NE(plain.find("| `x\\|y.frag` | `lo` | 10 → 20 | +100% |"), std::string::npos) << plain;
  EXPECT_EQ(plain.find("]("), std::string::npos) << plain;
  MarkdownOptions options;
  options.link_base = "https://host/r/blob/abc/";
  const std::string linked = DiffMarkdown(diff, options);
  EXPECT_NE(linked.find("(https://host/r/blob/abc/x%7Cy.frag)"), std::string::npos) << linked;
  EXPECT_NE(linked.find("is over budget now on lo"), std::string::npos) << linked;
}

}  // namespace
}  // namespace tierlint
