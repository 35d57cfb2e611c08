// The architecture-neutral part of the JSON report: an input's profile.
#pragma once

#include "analyses/shader_analysis.h"
#include "driver/inputs.h"
#include "models/gpu_model.h"
#include "reports/json_util.h"

namespace tierlint {

Json PathCountsToJson(const PathCounts& counts);
Json ProfileToJson(ShaderAnalysis& analysis);
Json LanguageToJson(const LanguageInfo& language);
// FP16 hazards with the models on which the value really runs at FP16.
Json HazardsToJson(ShaderAnalysis& analysis, const std::vector<const GpuModel*>& models);
Json DiagnosticToJson(const Diagnostic& diagnostic);
// The inverse of DiagnosticToJson (throws on a malformed object).
Diagnostic DiagnosticFromJson(const Json& json);

}  // namespace tierlint
