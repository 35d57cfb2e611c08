// The architecture-neutral part of the JSON report: an input's profile.
#pragma once

#include "analyses/shader_analysis.h"
#include "core/json.h"
#include "frontend/shader_source.h"
#include "models/gpu_model.h"

namespace tierlint {

Json PathCountsToJson(const PathCounts& counts);
Json ProfileToJson(ShaderAnalysis& analysis);
Json LanguageToJson(const LanguageInfo& language);
// FP16 hazards with the models on which the value really runs at FP16.
Json HazardsToJson(ShaderAnalysis& analysis, const std::vector<const GpuModel*>& models);

}  // namespace tierlint
