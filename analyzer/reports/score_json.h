// A variant's score on one GPU model, as JSON.
#pragma once

#include "core/json.h"
#include "cost/cost_engine.h"

namespace tierlint {

Json PipeCyclesToJson(const PipeCycles& cycles);
// The score as gpus[] holds it: instructions per thread in the model's unit,
// cycles per core (their unit named), registers, occupancy, budget and the
// per-line costs (rows naming their file when it is not `main_file`).
Json ScoreToJson(const GpuScore& score, const std::string& main_file);
// The unit of gpus[].cycles: "cycles per fragment per core" (vertex, invocation).
std::string CyclesUnit(Stage stage);

// What `tierlint models` and the report's "models" list say of a model.
Json ModelSummaryJson(const GpuModel& model);

}  // namespace tierlint
