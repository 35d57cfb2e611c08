// `report --out DIR`: a run's report split into one JSON file per GPU model
// (every variant's score on it) plus index.json, for CI steps and dashboards
// that read one GPU family at a time.
#pragma once

#include <string>
#include <vector>

#include "core/json.h"

namespace tierlint {

struct ReportFile {
  std::string name;  // relative to the output folder: "<model id>.json", "index.json"
  std::string text;
};

// The per-model files in the report's model order, then index.json.
std::vector<ReportFile> PerModelReports(const Json& report);

}  // namespace tierlint
