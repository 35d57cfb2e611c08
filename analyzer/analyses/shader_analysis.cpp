#include "analyses/shader_analysis.h"

#include "ir/spirv_reader.h"

namespace tierlint {

Result<std::unique_ptr<ShaderAnalysis>> ShaderAnalysis::Create(std::vector<uint32_t> spirv,
                                                               Stage stage) {
  Result<ir::Module> module = ir::ReadSpirv(spirv);
  if (!module) return Error{module.error()};
  std::unique_ptr<ShaderAnalysis> analysis(new ShaderAnalysis());
  analysis->stage_ = stage;
  analysis->spirv_ = std::move(spirv);
  analysis->module_ = std::move(module.value());
  const ir::Module& m = analysis->module_;
  if (m.entry_points.empty()) return Error{"the SPIR-V module has no entry point"};
  analysis->entry_ = m.function(m.entry_points.front().function);
  if (!analysis->entry_ || analysis->entry_->blocks.empty())
    return Error{"the SPIR-V entry point has no body"};
  return analysis;
}

const ControlFlow& ShaderAnalysis::control_flow() {
  if (!control_flow_) control_flow_ = std::make_unique<ControlFlow>(module_, *entry_);
  return *control_flow_;
}

const OpCounts& ShaderAnalysis::op_counts() {
  if (!op_counts_)
    op_counts_ =
        std::make_unique<OpCounts>(module_, *entry_, control_flow(), stage_ == Stage::kFragment,
                                   &lane_usage(), &lane_values());
  return *op_counts_;
}

const Profile& ShaderAnalysis::profile() {
  if (profile_) return *profile_;
  const ControlFlow& cfg = control_flow();
  const OpCounts& counts = op_counts();
  auto profile = std::make_unique<Profile>();
  const std::vector<double> weights = counts.NeutralWeights();
  profile->longest = counts.Sum(cfg.Longest(weights).multiplicity);
  profile->shortest = counts.Sum(cfg.Shortest(weights).multiplicity);
  profile->total = counts.Sum(std::vector<double>(cfg.block_count(), 1.0));
  profile->loops = cfg.loops().size();
  profile->unknown_trip_loops = cfg.unknown_trip_loops();
  profile_ = std::move(profile);
  return *profile_;
}

}  // namespace tierlint

namespace tierlint {

const RegisterPressure& ShaderAnalysis::register_pressure() {
  if (!register_pressure_)
    register_pressure_ = std::make_unique<RegisterPressure>(module_, *entry_);
  return *register_pressure_;
}

}  // namespace tierlint

namespace tierlint {

const LaneUsage& ShaderAnalysis::lane_usage() {
  if (!lane_usage_) lane_usage_ = std::make_unique<LaneUsage>(module_, *entry_);
  return *lane_usage_;
}

const LaneValues& ShaderAnalysis::lane_values() {
  if (!lane_values_) lane_values_ = std::make_unique<LaneValues>(module_, *entry_);
  return *lane_values_;
}

void ShaderAnalysis::set_source_text(std::string text, std::string file) {
  source_text_ = std::move(text);
  source_file_ = std::move(file);
  value_ranges_.reset();
  value_ranges_fp16_.reset();
  fp16_hazards_.reset();
}

void ShaderAnalysis::set_user_ranges(std::map<std::string, std::pair<double, double>> ranges) {
  user_ranges_ = std::move(ranges);
  value_ranges_.reset();
  value_ranges_fp16_.reset();
  fp16_hazards_.reset();
}

ValueRangesOptions ShaderAnalysis::RangeOptions(bool fp16) const {
  ValueRangesOptions options;
  options.fp16 = fp16;
  options.user_ranges = ParseRangeComments(source_text_);
  for (const auto& [name, range] : user_ranges_) options.user_ranges[name] = range;
  return options;
}

const ValueRanges& ShaderAnalysis::value_ranges() {
  if (!value_ranges_)
    value_ranges_ = std::make_unique<ValueRanges>(module_, *entry_, RangeOptions(false), &spirv_);
  return *value_ranges_;
}

const ValueRanges& ShaderAnalysis::value_ranges_fp16() {
  if (!value_ranges_fp16_)
    value_ranges_fp16_ =
        std::make_unique<ValueRanges>(module_, *entry_, RangeOptions(true), &spirv_);
  return *value_ranges_fp16_;
}

const Fp16Hazards& ShaderAnalysis::fp16_hazards() {
  if (!fp16_hazards_)
    fp16_hazards_ = std::make_unique<Fp16Hazards>(module_, *entry_, value_ranges_fp16(),
                                                  value_ranges(), source_text_, source_file_);
  return *fp16_hazards_;
}

}  // namespace tierlint
