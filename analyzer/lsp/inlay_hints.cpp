#include <algorithm>

#include "lsp/features.h"

namespace tierlint {
namespace {

// What the shader's own lines take on each chosen GPU: what a line's share is
// a share of.
std::vector<double> DocumentCycles(const DocumentAnalysis& analysis) {
  std::vector<double> sums(analysis.models.size(), 0);
  for (const auto& [line, cost] : analysis.lines)
    for (size_t m = 0; m < sums.size(); ++m) sums[m] += cost.alu[m] + cost.tex[m];
  return sums;
}

}  // namespace

Json InlayHints(const DocumentAnalysis& analysis, const DocumentText& text,
                const LspSettings& settings, int first_line, int last_line) {
  Json hints = Json::array();
  const std::vector<double> sums = DocumentCycles(analysis);
  for (const auto& [line, cost] : analysis.lines) {
    const int l = line - 1;
    if (l < first_line || l > last_line || static_cast<size_t>(l) >= text.line_count()) continue;
    bool costly = false;
    for (size_t m = 0; m < sums.size(); ++m)
      costly |= sums[m] > 0 && cost.alu[m] + cost.tex[m] >= settings.inlay_min_share * sums[m];
    if (!costly) continue;
    std::string label = "≈";
    const size_t shown = std::min(settings.inlay_max_gpus, analysis.models.size());
    for (size_t m = 0; m < shown; ++m) {
      if (m > 0) label += " · ";
      label += FormatCycles(cost.alu[m] + cost.tex[m]) + (m == 0 ? " cyc " : " ") +
               analysis.models[m].id;
    }
    if (analysis.models.size() > shown)
      label += " · +" + std::to_string(analysis.models.size() - shown) + " GPUs";
    hints.push_back(
        {{"position", {{"line", l}, {"character", text.Utf16Length(static_cast<size_t>(l))}}},
         {"label", label},
         {"paddingLeft", true},
         {"tooltip",
          "tierlint: this line's estimated cycles per fragment (ALU + texture), shared out of "
          "the shader's totals; hover for the details"}});
  }
  return hints;
}

}  // namespace tierlint
