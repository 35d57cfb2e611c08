// The HTML report: one self-contained file (inline CSS, JavaScript and SVG; no
// network, no fonts, a Content-Security-Policy that forbids fetching anything)
// rendered from the JSON report alone, plus the source files it names, read
// from disk at generation time. The same report and sources give the same bytes.
//
// The page embeds a compact view of the report (HtmlData below) as a
// <script type="application/json" id="tierlint-data"> block and draws it with
// vanilla JavaScript: the variant x GPU matrix coloured by the tier budget, a
// per-shader source heat map switchable per GPU model, stacked pipe-cycle bars,
// ALU:TEX against each model's balance point, the "% of baseline" chart, the
// cost of each variant keyword, and the findings. docs/html-report.md has a tour.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/json.h"

namespace tierlint {

struct HtmlOptions {
  // The folder the report's relative source paths are relative to, and the
  // only tree whose files the page embeds ("" = the working directory); see
  // reports/source_root.h.
  std::string source_root;
  // Larger source files are not embedded; their per-line table still is.
  size_t max_source_bytes = 4u << 20;
};

// The data the page draws, computed from the report (schema
// tierlint-html-data, version 1). Besides a trimmed copy of the report it
// holds two things the report does not have in this form:
// - inputs[].scores[m].heat: per source line, the cycles of the model's
//   emitted code attributed to that line ({"alu": [...], "tex": [...]}, in the
//   order of inputs[].lines), read from the report's gpus[].lines (the cost
//   engine's per-line costs, cost/line_costs.h); the sums over the lines plus
//   heat.unattributed equal gpus[].cycles.total.{alu,tex}.
// - keyword_deltas: per file with variants, what each keyword costs per model.
// `warnings`, when given, gets the lines to print about the source files not
// embedded because they are missing or outside the source root.
Json HtmlData(const Json& report, const HtmlOptions& options = {},
              std::vector<std::string>* warnings = nullptr);

// The whole page. `report` is what `tierlint lint|analyze --format json` prints.
std::string RenderHtml(const Json& report);
std::string RenderHtml(const Json& report, const HtmlOptions& options,
                       std::vector<std::string>* warnings = nullptr);

// The JSON embedded in a page RenderHtml produced (for tests and tools); null
// when there is none.
Json ExtractHtmlData(const std::string& html);

}  // namespace tierlint
