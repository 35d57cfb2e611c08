// Terminal renderings of the JSON report: the variant x GPU matrix (cycles per
// fragment on the longest path and the bound unit), the model list, and the
// seed-style "% of baseline" table.
#pragma once

#include <string>

#include "core/json.h"

namespace tierlint {

std::string RenderMatrix(const Json& report);
std::string RenderModels(const Json& models);
std::string RenderBaselineTable(const Json& report);

}  // namespace tierlint
