// `tierlint diff`'s formats: each renders the one ReportDiff (reports/report_diff.h)
// and computes nothing of its own.
#pragma once

#include <string>

#include "core/json.h"
#include "reports/report_diff.h"

namespace tierlint {

// The models only one report has, one line per change (those over the
// threshold marked `!`), the added and removed shaders, then a closing line.
std::string DiffText(const ReportDiff& diff);

// The diff as docs/schema/diff.schema.json describes it.
Json DiffJson(const ReportDiff& diff);

struct MarkdownOptions {
  // Where the later report's files are on the web: a finding's location links
  // to LINK_BASE/PATH#LLINE (e.g. https://github.com/OWNER/REPO/blob/SHA).
  // Empty: plain `path:line` text (a relative link in a pull-request comment
  // leads nowhere).
  std::string link_base;
};

// GitHub-flavoured Markdown for a pull-request comment or the job summary: a
// headline, the helped/hurt counts and totals per tier, a table of the
// regressions per shader and GPU, and the rest in collapsed <details>.
std::string DiffMarkdown(const ReportDiff& diff, const MarkdownOptions& options = {});

}  // namespace tierlint
