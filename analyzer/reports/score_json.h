// A variant's score on one GPU model, as JSON.
#pragma once

#include "core/json.h"
#include "cost/cost_engine.h"

namespace tierlint {

Json PipeCyclesToJson(const PipeCycles& cycles);
Json ScoreToJson(const GpuScore& score, const std::string& main_file);

// What `tierlint models` and the report's "models" list say of a model.
Json ModelSummaryJson(const GpuModel& model);

}  // namespace tierlint
