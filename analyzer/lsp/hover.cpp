#include <cmath>

#include "core/format.h"
#include "lsp/features.h"

namespace tierlint {
namespace {

// "4 simple ops", "1 complex op", "0.5 texture fetches" (a loop's average
// trip count makes counts fractional); "" for none.
std::string Count(double n, const std::string& one, const std::string& many) {
  if (n <= 0) return "";
  const bool whole = std::abs(n - std::round(n)) < 1e-9;
  return (whole ? FormatFixed(n, 0) : FormatCycles(n)) + " " + (whole && n == 1 ? one : many);
}

}  // namespace

Json LineCostHover(const DocumentAnalysis& analysis, const DocumentText& text, int line) {
  auto it = analysis.lines.find(line + 1);
  if (it == analysis.lines.end() || analysis.models.empty()) return nullptr;
  const LineCost& cost = it->second;
  const LineWork& w = cost.work;
  std::string md = "**tierlint** · line " + std::to_string(line + 1);
  if (analysis.variant_count > 1)
    md += " · variant " +
          (analysis.variant_name.empty() ? std::string("(default)")
                                         : "`" + analysis.variant_name + "`") +
          " of " + std::to_string(analysis.variant_count);
  std::string issues;
  for (const std::string& part :
       {Count(w.simple, "simple op", "simple ops"), Count(w.complex, "complex op", "complex ops"),
        Count(w.vector_instructions, "vector instruction", "vector instructions"),
        Count(w.tex, "texture fetch", "texture fetches")})
    if (!part.empty()) issues += (issues.empty() ? "" : ", ") + part;
  md += "\n\nIssues " + issues + " per fragment.\n\n";
  md += "| GPU | tier | ALU cyc | TEX cyc | share of shader |\n|---|---|---:|---:|---:|\n";
  for (size_t m = 0; m < analysis.models.size(); ++m) {
    const Json& total = analysis.models[m].score.at("cycles").at("total");
    const double shader = total.value("alu", 0.0) + total.value("tex", 0.0);
    const double here = cost.alu[m] + cost.tex[m];
    md += "| " + analysis.models[m].id + " | " + analysis.models[m].tier + " | " +
          FormatCycles(cost.alu[m]) + " | " + FormatCycles(cost.tex[m]) + " | " +
          (shader > 0 ? FormatFixed(100 * here / shader, 0) + "%" : std::string("–")) + " |\n";
  }
  md +=
      "\nCycles per fragment, the shader's totals shared out by what each line issues "
      "(docs/cost-model.md).";
  const size_t width = static_cast<size_t>(text.Utf16Length(static_cast<size_t>(line)));
  return {{"contents", {{"kind", "markdown"}, {"value", md}}},
          {"range",
           {{"start", {{"line", line}, {"character", 0}}},
            {"end", {{"line", line}, {"character", width}}}}}};
}

}  // namespace tierlint
