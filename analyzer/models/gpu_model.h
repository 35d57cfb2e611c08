// GPU models: what tierlint knows about each GPU family, loaded from
// gpu_models/*.json (embedded in the binary, overridable with --models DIR).
// The code knows kinds of hardware behaviour; the data says which GPU has which.
// Every number carries its source and confidence.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "analyses/op_table.h"
#include "core/result.h"
#include "frontend/shader_source.h"

namespace tierlint {

struct Sourced {
  double value = 0;
  std::string source;
  std::string confidence;  // published | seed | derived | estimated | calibrated
  std::string note;
};

enum class AluOrganisation { kVec4, kScalar, kVliwScalar, kWideVector };
enum class ComplexIssue { kShared, kParallel };
enum class PrecisionMode { kFp32, kFp16Only, kFp16Star, kFp32Fp16, kFp20 };
enum class CubeLodSupport { kCore, kExtension, kUnavailable };
enum class Tier { kLow, kMid, kHigh };
// How a stage's architecture-neutral profile becomes the machine instructions
// one thread issues, as the family's compiler counts them (cost/instructions.h).
enum class InstructionTranslation {
  kIssueSlots,  // the arithmetic pipe's issue slots (Midgard bundles, ir3 slots, estimated units)
  kWords,       // one word holds the varying, texture and ALU stages together (lima PP / GP)
};

const char* AluOrganisationName(AluOrganisation organisation);
const char* PrecisionModeName(PrecisionMode mode);
const char* TierName(Tier tier);
const char* InstructionTranslationName(InstructionTranslation translation);
std::optional<Tier> ParseTier(const std::string& name);

struct OccupancyStep {
  int max_registers = 0;
  int threads = 0;
};

struct StageModel {
  struct Alu {
    AluOrganisation organisation = AluOrganisation::kScalar;
    Sourced lanes_per_core, vector_width, simple_per_cycle, fp16_simple_per_cycle,
        complex_per_cycle;
    ComplexIssue complex_issue = ComplexIssue::kShared;
    std::array<Sourced, kComplexOpCount> complex_cycles;
    bool fused_mad = true;
    bool removes_dead_lanes = false;
    // Issue slots per thread every run pays (ir3's preamble and end); 0 when
    // the file has none.
    Sourced per_shader_slots;
    // Slots an ALU result needs before an ALU / a complex op, fetch or branch
    // may read it, on a pipe without interlocks (ir3): what the scheduler
    // cannot fill on a dependent chain is nops (analyses/dependent_chains.h).
    // 0 when the file has none: the pipe interlocks, or the count excludes them.
    Sourced dependent_alu_slots, dependent_sync_slots;
    // Slots per uniform component read through a computed index, in the ALU
    // stream (ir3: the mova and the relative mov per component,
    // analyses/indexed_uniform_reads.h); 0 when the file has none.
    Sourced indexed_uniform_slots;
    // Slots each complex op takes in the ALU stream on a pipe that issues it
    // there (ir3's cat4 and the nops before it its operand's delay leaves),
    // added to the simple issue whatever complex_issue says of the complex
    // unit's own throughput; 0 when the file has none.
    Sourced complex_issue_slots;
    // VLIW words with scalar units beside the vector ones (Midgard): vector
    // instructions of one live component per cycle (AluWork::single_lane_vector);
    // 0 when the file has none: they issue at simple_per_cycle.
    Sourced single_lane_per_cycle;
    bool is_vector() const {
      return organisation == AluOrganisation::kVec4 || organisation == AluOrganisation::kWideVector;
    }
  } alu;
  struct Precision {
    PrecisionMode mode = PrecisionMode::kFp32;
    std::string lowp;
    std::string source, confidence;
  } precision;
  struct Texture {
    Sourced bilinear_per_cycle, trilinear_multiplier, cube_multiplier, cube_lod_multiplier,
        nonconstant_lod_multiplier, dependent_multiplier;
    // Issue slots per thread one fetch takes in the ALU stream; 0 when absent.
    Sourced alu_slots_per_fetch;
    CubeLodSupport cube_lod = CubeLodSupport::kCore;
  } texture;
  struct Varyings {
    Sourced components_per_cycle, max_vec4;
  } varyings;
  // How far the ALU, texture and varying pipes overlap in time (1 = fully).
  Sourced pipe_overlap;
  struct Registers {
    bool vec4_granularity = false;
    Sourced file_per_thread, full_occupancy, fp16_per_register;
    std::vector<OccupancyStep> occupancy_steps;
    Sourced occupancy_source;  // value unused; source/confidence of the steps
    std::string spill;
    // Issue slots per thread the spill code costs per register of the peak
    // above file_per_thread (stores and reloads); 0 when the file has none.
    Sourced spill_slots_per_register;
    // Registers every thread of the stage holds whatever it computes; the
    // peak is at least this (0 when the file has none).
    Sourced minimum;
  } registers;
  // What gpus[].instructions and gpus[].registers.peak count on this GPU
  // ("instructions" in the model file; estimated issue slots when absent).
  struct Instructions {
    InstructionTranslation translation = InstructionTranslation::kIssueSlots;
    std::string unit, registers_unit;
    std::string source, confidence, note;
  } instructions;
};

// A compiler target whose statistics `tierlint calibrate` compares this model
// with when no --target is given ("calibration.reference_targets" in the file).
// Only calibrate reads it: no analysis or report depends on it.
struct CalibrationTarget {
  std::string target;  // as the reference names it: "lima-pp", "midgard-t760", "ir3-a330"
  std::string why;     // why that target stands for this GPU
};

struct GpuModel {
  std::string id, name, vendor, architecture, performance_band;
  Tier tier = Tier::kHigh;
  Sourced market_share_percent;
  std::string gles;  // "2.0", "3.0", "3.1", "3.2"
  std::vector<std::string> extensions;
  // The Vulkan version its drivers offer, "none", or "" when the model file
  // does not say (api.vulkan): Vulkan GLSL is judged only where it is known.
  std::string vulkan;
  std::string device_example;
  Sourced cores, clock_mhz;
  Sourced seed_flops_per_tex;
  std::string seed_alu_label, seed_precision_label;
  StageModel fragment, vertex;
  std::optional<StageModel> compute;
  std::vector<std::string> notes;
  std::vector<CalibrationTarget> calibration_targets;  // in the file's order; often none
  std::string file;                                    // where it was loaded from

  const StageModel& stage(Stage stage) const;
  bool HasExtension(const std::string& name) const;
  bool SupportsEs3() const { return gles != "2.0"; }
};

struct TierBudget {
  Tier tier = Tier::kHigh;
  Sourced width, height, fps, overdraw;
  // The share of the screen the shader covers (per shader, not per tier: a
  // `tierlint: coverage(...)` comment or the config's "coverage" globs). The
  // whole screen unless `coverage_source` says where it was declared.
  double coverage = 1.0;
  std::string coverage_source;  // "" = not declared; else "file:line:col" or "config: GLOB"
};

struct ModelSet {
  std::vector<GpuModel> models;  // sorted by id
  std::array<TierBudget, 3> budgets;
  std::string fingerprint;  // hash of all model data, for caches
  const GpuModel* Find(const std::string& id) const;
  const TierBudget& budget(Tier tier) const { return budgets[static_cast<size_t>(tier)]; }
};

// The models built into the binary, then those of `models_dir` (same schema;
// a file with a built-in id replaces that model).
Result<ModelSet> LoadModels(const std::string& models_dir = "");

// Validates and parses one model document; errors name `file` and the key.
// kTrusted skips the schema for the built-in models, which the tests validate.
enum class SchemaCheck { kValidate, kTrusted };
Result<GpuModel> ParseModel(const std::string& text, const std::string& file,
                            SchemaCheck check = SchemaCheck::kValidate);

}  // namespace tierlint
