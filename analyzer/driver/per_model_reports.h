// `report --out DIR`: a run's report split into one JSON file per GPU model
// (every variant's score, diagnostics and findings on it) plus index.json (the
// models with a summary each), for CI steps and dashboards that read one GPU
// family at a time. docs/schema/model-report.schema.json and
// docs/schema/report-index.schema.json describe the two kinds of file.
#pragma once

#include <string>
#include <vector>

#include "core/json.h"
#include "core/result.h"

namespace tierlint {

struct ReportFile {
  std::string name;  // relative to the output folder: "<model id>.json", "index.json"
  std::string text;
};

// The per-model files in the report's model order, then index.json.
std::vector<ReportFile> PerModelReports(const Json& report);

// What WriteReportFolder did besides writing the files.
struct ReportFolderWrite {
  std::vector<std::string> removed;  // names of stale files removed, sorted
};

// Writes `files` into `dir` (made if missing) so that the folder then holds
// this run's files only, as far as tierlint's own files go: a per-model file
// an earlier run wrote for a model this run does not have is removed (a CI
// glob over DIR/*.json would read its old numbers), index.json last so that a
// reader never sees an index naming files not yet written. A file tierlint did
// not write is never removed or replaced (tierlint's files are known by their
// schema.name, tierlint-model-report or tierlint-report-index, which every such
// file has carried since version 1): when one has the name of a file to
// write, nothing is written and the error names it. Other files are left alone.
Result<ReportFolderWrite> WriteReportFolder(const std::string& dir,
                                            const std::vector<ReportFile>& files);

}  // namespace tierlint
