// Which GPU models a run scores and which ones judge each input: --gpu and
// --tier choose for every input; otherwise each input's config ("models",
// "tiers") chooses its own, and the run scores the union.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/result.h"
#include "driver/config.h"
#include "models/gpu_model.h"

namespace tierlint {

// Models selected by ids (empty: every model) and tier; an unknown id is an
// error naming it and the known ones.
Result<std::vector<const GpuModel*>> SelectModels(const ModelSet& models,
                                                  const std::vector<std::string>& ids,
                                                  std::optional<Tier> tier);

// Whether a config's "models" and "tiers" (each empty = all) include `model`.
bool ConfigWantsModel(const LintConfig& config, const GpuModel& model);

// The union of what `configs` choose, in their order (a config lists its GPUs
// in the order it wants them shown). An error, as the line to print, when a
// config names an unknown model or chooses none.
Result<std::vector<const GpuModel*>> ModelsChosenByConfigs(const ModelSet& models,
                                                           const std::vector<LintConfig>& configs);

}  // namespace tierlint
