#include "driver/per_model_reports.h"

namespace tierlint {
namespace {

std::string Dump(const Json& json) {
  return json.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace

std::vector<ReportFile> PerModelReports(const Json& report) {
  std::vector<ReportFile> files;
  Json index;
  index["schema"] = {{"name", "tierlint-report-index"}, {"version", 1}};
  index["tool"] = report["tool"];
  index["models"] = Json::array();
  for (size_t m = 0; m < report["models"].size(); ++m) {
    const Json& model = report["models"][m];
    const std::string id = model["id"].get<std::string>();
    Json per_model;
    per_model["schema"] = {{"name", "tierlint-model-report"}, {"version", 1}};
    per_model["tool"] = report["tool"];
    per_model["model"] = model;
    per_model["inputs"] = Json::array();
    for (const Json& input : report["inputs"]) {
      Json entry;
      for (const char* key : {"file", "stage", "variant", "status"}) entry[key] = input[key];
      entry["score"] = input.contains("gpus") ? input["gpus"][m] : Json(nullptr);
      per_model["inputs"].push_back(entry);
    }
    files.push_back({id + ".json", Dump(per_model)});
    index["models"].push_back({{"id", id}, {"file", id + ".json"}, {"tier", model["tier"]}});
  }
  index["inputs"] = Json::array();
  for (const Json& input : report["inputs"])
    index["inputs"].push_back(
        {{"file", input["file"]}, {"variant", input["variant"]}, {"status", input["status"]}});
  files.push_back({"index.json", Dump(index)});
  return files;
}

}  // namespace tierlint
