// The HTML report's stylesheet and script, compiled into the binary from
// reports/html/report.css and reports/html/report.js by
// cmake/embed_text_files.cmake (an edit of either file rebuilds the binary).
//
// The script reads the JSON block with id tierlint-data (HtmlData in
// reports/html_report.h) and draws every section from it; it computes no costs
// itself: every number it shows is in that block.
#pragma once

namespace tierlint {

// The bytes of report.css and report.js, exactly as in the files.
extern const char kHtmlReportStyle[];
extern const char kHtmlReportScript[];

}  // namespace tierlint
