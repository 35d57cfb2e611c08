// What the server answers, one editor feature per file, each a function from
// a document's analysis (lsp/document_analysis.h) and its text to the LSP
// result (JSON as the protocol spells it). Positions are converted here:
// tierlint's 1-based lines and byte columns to LSP's 0-based lines and UTF-16
// columns (lsp/document_text.h).
#pragma once

#include <string>

#include "core/json.h"
#include "lsp/document_analysis.h"
#include "lsp/document_text.h"

namespace tierlint {

// textDocument/publishDiagnostics' params (lsp/diagnostics.cpp): the lint
// findings (rule id as `code`, its docs page as `codeDescription.href`, the
// per-GPU notes as `relatedInformation`), then what the front end said
// (compile errors, a crashed or timed-out compile) that no finding repeats.
// Findings and errors in an included file are shown on line 1, naming it.
Json PublishDiagnosticsParams(const DocumentAnalysis& analysis, const DocumentText& text,
                              const std::string& uri, int version);

// textDocument/inlayHint (lsp/inlay_hints.cpp): at the end of each line of
// [first_line, last_line] (0-based) that takes at least
// settings.inlay_min_share of the shader's line cycles on a chosen GPU,
// "≈3.1 cyc mali-400-mp · 0.4 g6x30" for the first settings.inlay_max_gpus GPUs.
Json InlayHints(const DocumentAnalysis& analysis, const DocumentText& text,
                const LspSettings& settings, int first_line, int last_line);

// textDocument/hover (lsp/hover.cpp) on 0-based `line`: its cycles on every
// chosen GPU (ALU, texture, share of the shader) and what it issues; null
// for a line that issues nothing.
Json LineCostHover(const DocumentAnalysis& analysis, const DocumentText& text, int line);

// textDocument/codeLens (lsp/code_lens.cpp): on the line of `void main(`,
// one lens per tier with each chosen GPU's total cycles and budget share.
Json ShaderTotalsLenses(const DocumentAnalysis& analysis, const DocumentText& text);

// textDocument/codeAction (lsp/code_actions.cpp): for each tierlint
// diagnostic in `diagnostics` (the request's context.diagnostics), a
// `// tierlint: disable-next-line RULE` above its line; for an
// fp16-divisor-underflow finding also the floor: its too-small constant
// raised to 1e-4, or the divisor wrapped in max(..., 1e-4).
Json CodeActions(const DocumentText& text, const std::string& uri, const Json& diagnostics);

}  // namespace tierlint
