#include <algorithm>
#include <regex>

#include "core/format.h"
#include "lsp/features.h"

namespace tierlint {
namespace {

// The 0-based line of the entry point's definition, or -1.
int MainLine(const DocumentText& text) {
  static const std::regex kMain(R"(\bvoid\s+main\s*\()");
  for (size_t l = 0; l < text.line_count(); ++l)
    if (std::regex_search(text.Line(l), kMain)) return static_cast<int>(l);
  return -1;
}

}  // namespace

Json ShaderTotalsLenses(const DocumentAnalysis& analysis, const DocumentText& text) {
  Json lenses = Json::array();
  const int line = MainLine(text);
  if (line < 0 || analysis.models.empty()) return lenses;
  // Tiers in the order the chosen GPUs first name them.
  std::vector<std::string> tiers;
  for (const ChosenModel& m : analysis.models)
    if (std::find(tiers.begin(), tiers.end(), m.tier) == tiers.end()) tiers.push_back(m.tier);
  for (const std::string& tier : tiers) {
    std::string title = tier + ":";
    bool first = true;
    for (const ChosenModel& m : analysis.models) {
      if (m.tier != tier) continue;
      const Json& longest = m.score.at("cycles").at("longest");
      title += std::string(first ? " " : " · ") + m.id + " " +
               FormatCycles(longest.value("total", 0.0)) + " cyc";
      const Json& budget = m.score.value("budget", Json());
      if (budget.is_object())
        title += " (" + FormatFixed(100 * budget.value("frame_share", 0.0), 0) + "% of budget" +
                 (budget.value("pass", true) ? "" : ", over") + ")";
      first = false;
    }
    // A lens with no command is "unresolved" to most clients: the title is
    // shown through a command that does nothing.
    lenses.push_back({{"range",
                       {{"start", {{"line", line}, {"character", 0}}},
                        {"end", {{"line", line}, {"character", 0}}}}},
                      {"command", {{"title", title}, {"command", ""}}}});
  }
  return lenses;
}

}  // namespace tierlint
