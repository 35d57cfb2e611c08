#include "driver/model_selection.h"

#include <algorithm>

namespace tierlint {

Result<std::vector<const GpuModel*>> SelectModels(const ModelSet& models,
                                                  const std::vector<std::string>& ids,
                                                  std::optional<Tier> tier) {
  std::vector<const GpuModel*> selected;
  if (ids.empty()) {
    for (const GpuModel& m : models.models)
      if (!tier || m.tier == *tier) selected.push_back(&m);
  } else {
    for (const std::string& id : ids) {
      const GpuModel* m = models.Find(id);
      if (!m) {
        std::string known;
        for (const GpuModel& k : models.models) known += (known.empty() ? "" : ", ") + k.id;
        return Error{"unknown GPU model '" + id + "' (known: " + known + ")"};
      }
      if (!tier || m->tier == *tier) selected.push_back(m);
    }
  }
  if (selected.empty()) return Error{"no GPU model matches the --gpu / --tier selection"};
  return selected;
}

bool ConfigWantsModel(const LintConfig& config, const GpuModel& model) {
  const bool id_ok = config.models.empty() || std::find(config.models.begin(), config.models.end(),
                                                        model.id) != config.models.end();
  const bool tier_ok = config.tiers.empty() ||
                       std::find(config.tiers.begin(), config.tiers.end(), TierName(model.tier)) !=
                           config.tiers.end();
  return id_ok && tier_ok;
}

Result<std::vector<const GpuModel*>> ModelsChosenByConfigs(const ModelSet& models,
                                                           const std::vector<LintConfig>& configs) {
  std::vector<const GpuModel*> in_order;
  for (const LintConfig& config : configs) {
    auto chosen = SelectModels(models, config.models, std::nullopt);
    if (!chosen)
      return Error{(config.path.empty() ? "tierlint" : config.path) + ": error: " + chosen.error()};
    size_t kept = 0;
    for (const GpuModel* m : *chosen) {
      if (!ConfigWantsModel(config, *m)) continue;
      ++kept;
      if (std::find(in_order.begin(), in_order.end(), m) == in_order.end()) in_order.push_back(m);
    }
    if (kept == 0)
      return Error{config.path + ": error: the config's models and tiers select no GPU model"};
  }
  return in_order;
}

}  // namespace tierlint
