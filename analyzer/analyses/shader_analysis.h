// One per analyzed variant: the module and every analysis of it, each built
// lazily on first use and shared by the cost engine, the rules and the reports
// (SPIRV-Tools' IRContext pattern).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "analyses/control_flow.h"
#include "analyses/fp16_hazards.h"
#include "analyses/lane_usage.h"
#include "analyses/lane_values.h"
#include "analyses/op_counts.h"
#include "analyses/register_pressure.h"
#include "analyses/value_ranges.h"
#include "core/result.h"
#include "frontend/shader_source.h"
#include "ir/module.h"

namespace tierlint {

// The architecture-neutral profile: counts on the shortest path, the longest
// path and over all emitted code.
struct Profile {
  PathCounts shortest, longest, total;
  size_t loops = 0;
  size_t unknown_trip_loops = 0;  // longest path counts one iteration of these
  bool longest_exact() const { return unknown_trip_loops == 0; }
};

class ShaderAnalysis {
 public:
  static Result<std::unique_ptr<ShaderAnalysis>> Create(std::vector<uint32_t> spirv, Stage stage);

  Stage stage() const { return stage_; }
  const ir::Module& module() const { return module_; }
  const ir::Function& entry() const { return *entry_; }
  const std::vector<uint32_t>& spirv() const { return spirv_; }

  const ControlFlow& control_flow();
  const OpCounts& op_counts();
  const Profile& profile();
  const RegisterPressure& register_pressure();
  const LaneUsage& lane_usage();
  const LaneValues& lane_values();

  // Inputs of the range analyses. Each call drops the ranges and hazards built
  // so far (references to them become invalid): call these before first use.
  // The source text is read for `// tierlint: range(NAME, LO, HI)` comments
  // and searched for hazard columns on lines of `file` (any file when empty);
  // AnalyzeSource sets it. set_user_ranges (variable or uniform block member
  // name -> [lo, hi]) wins over a comment for the same name.
  void set_source_text(std::string text, std::string file = "");
  void set_user_ranges(std::map<std::string, std::pair<double, double>> ranges);

  // Value ranges with exact (FP32) arithmetic, and as FP16 evaluates them
  // (subnormals may flush to 0, beyond 65504 is infinite); the FP16 hazards
  // read the latter.
  const ValueRanges& value_ranges();
  const ValueRanges& value_ranges_fp16();
  const Fp16Hazards& fp16_hazards();

 private:
  ValueRangesOptions RangeOptions(bool fp16) const;

  ShaderAnalysis() = default;

  Stage stage_ = Stage::kFragment;
  std::vector<uint32_t> spirv_;
  ir::Module module_;
  const ir::Function* entry_ = nullptr;
  std::unique_ptr<ControlFlow> control_flow_;
  std::unique_ptr<OpCounts> op_counts_;
  std::unique_ptr<Profile> profile_;
  std::unique_ptr<RegisterPressure> register_pressure_;
  std::unique_ptr<LaneUsage> lane_usage_;
  std::unique_ptr<LaneValues> lane_values_;
  std::string source_text_;
  std::string source_file_;
  UserRanges user_ranges_;
  std::unique_ptr<ValueRanges> value_ranges_;
  std::unique_ptr<ValueRanges> value_ranges_fp16_;
  std::unique_ptr<Fp16Hazards> fp16_hazards_;
};

}  // namespace tierlint
