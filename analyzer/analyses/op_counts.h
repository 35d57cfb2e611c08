// Op counting: classifies every instruction of the entry point once, through the
// op table, into per-block work (ALU by precision, texture fetches by kind,
// varyings, uniforms, discards), attributes it to source lines, and sums it
// along the shortest path, the longest path and over all emitted code.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analyses/control_flow.h"
#include "analyses/op_table.h"
#include "ir/module.h"

namespace tierlint {

class LaneUsage;   // analyses/lane_usage.h
class LaneValues;  // analyses/lane_values.h

enum class Precision : uint8_t { kFp32, kFp16, kInt, kCount };
constexpr size_t kPrecisionCount = static_cast<size_t>(Precision::kCount);
const char* PrecisionName(Precision p);  // "fp32", "fp16", "int"

struct AluByPrecision {
  std::array<AluWork, kPrecisionCount> by_precision{};
  AluWork& operator[](Precision p) { return by_precision[static_cast<size_t>(p)]; }
  const AluWork& operator[](Precision p) const { return by_precision[static_cast<size_t>(p)]; }
  AluWork Sum() const;
  AluByPrecision& operator+=(const AluByPrecision& other);
  AluByPrecision operator*(double factor) const;
};

enum class TextureDim : uint8_t { k1D, k2D, k3D, kCube, kRect, kBuffer, kSubpass, kOther };
const char* TextureDimName(TextureDim dim);

enum class LodMode : uint8_t {
  kImplicit,        // hardware-selected LOD (texture2D / texture)
  kBias,            // implicit plus a bias
  kConstantLod,     // explicit literal LOD
  kUniformLod,      // explicit LOD, the same for every pixel of a draw
  kNonConstantLod,  // explicit LOD that varies per pixel
  kGrad,            // explicit gradients
  kFetch,           // texelFetch / image load: no filtering
  kGather,
};
const char* LodModeName(LodMode mode);

struct TextureFetch {
  uint32_t block = 0;
  ir::Id result = 0;
  ir::SourceLine line;
  TextureDim dim = TextureDim::k2D;
  LodMode lod = LodMode::kImplicit;
  bool arrayed = false;
  bool shadow = false;
  bool projective = false;
  bool dependent = false;      // coordinates computed in the shader, not an unmodified varying
  bool cube_lod = false;       // explicit LOD or gradients on a cube map (texCUBElod)
  bool relaxed = false;        // result at reduced precision
  uint32_t channels_used = 0;  // bit mask of the result components read downstream
  std::string sampler;         // variable name, when known
};

struct BlockWork {
  AluByPrecision alu;
  std::vector<uint32_t> fetches;  // indices into OpCounts::fetches()
  double varying_components = 0;  // interpolated scalar components loaded
  double uniform_loads = 0;
  double discards = 0;
  double branches = 0;
};

// What one path (or all code) adds up to.
struct PathCounts {
  AluByPrecision alu;
  double tex_total = 0, tex_cube = 0, tex_cube_lod = 0, tex_dependent = 0;
  double tex_nonconstant_lod = 0, tex_3d = 0, tex_array = 0, tex_shadow = 0, tex_proj = 0;
  double tex_fetch = 0, tex_gather = 0, tex_grad = 0, tex_bias = 0, tex_explicit_lod = 0;
  double varying_components = 0, uniform_loads = 0, discards = 0, branches = 0;
};

struct LineKey {
  std::string file;
  uint32_t line = 0;
  bool operator<(const LineKey& other) const {
    return file != other.file ? file < other.file : line < other.line;
  }
};

struct LineCounts {
  AluByPrecision alu;
  double tex = 0;
};

class OpCounts {
 public:
  // `lanes`, when given, marks the work on result components nothing reads
  // (AluWork::dead_*). `lane_values`, when given, counts the complex ops of a
  // component-wise op once per distinct lane value (pow(vec3(x), vec3(y)) is
  // one log2 and one exp2 after scalarization and CSE: lane_values.h).
  OpCounts(const ir::Module& module, const ir::Function& function, const ControlFlow& cfg,
           bool fragment_stage, const LaneUsage* lanes = nullptr,
           const LaneValues* lane_values = nullptr);

  const std::vector<BlockWork>& blocks() const { return blocks_; }
  const std::vector<TextureFetch>& fetches() const { return fetches_; }
  // Per source line, the work of the instructions on it; an instruction with
  // no line of its own counts on the nearest one (before it in its block, else
  // after, else the block before's, else the function's first), so no entry
  // has line 0. Only a function with no line at all has no entry.
  const std::map<LineKey, LineCounts>& lines() const { return lines_; }

  // Sums the block work with a multiplicity per block (a path, or 1 for all code).
  PathCounts Sum(const std::vector<double>& multiplicity) const;
  // The architecture-neutral weight of each block used to pick the neutral paths:
  // simple + complex ALU ops + texture fetches.
  std::vector<double> NeutralWeights() const;

 private:
  // `line`: the source line its work counts on (AttributedLines in the .cpp).
  void CountInstruction(const ir::Instruction& instruction, const ir::SourceLine& line,
                        uint32_t block);
  Precision PrecisionOf(const ir::Instruction& instruction) const;
  AluWork ArithmeticWork(const ir::Instruction& instruction, const OpCostEntry& entry) const;
  // The component count the entry's n is taken from (the result's, or the
  // first operand's for kOperand rows): 1 = a scalar op.
  uint32_t BasisComponents(const ir::Instruction& instruction, const OpCostEntry& entry) const;
  // The work of the instruction computing `result_n` components of its result.
  AluWork ComponentWork(const ir::Instruction& instruction, const OpCostEntry& entry,
                        uint32_t result_n) const;
  // The complex ops of the instruction's components in `mask`: one per
  // distinct lane value where the op is component-wise.
  std::array<double, kComplexOpCount> LaneComplex(const ir::Instruction& instruction,
                                                  const OpCostEntry& entry, uint64_t mask) const;
  TextureFetch AnalyzeFetch(const ir::Instruction& instruction, uint32_t block) const;
  bool IsDirectVarying(ir::Id value) const;
  // The value of a constant whose components are all equal (vec3(2.0), 2.0).
  std::optional<double> SplatConstant(ir::Id value, int depth = 0) const;
  bool IsUniformValue(ir::Id value, int depth = 0) const;
  uint32_t ChannelsUsed(ir::Id value) const;
  std::string FileName(ir::Id file) const;

  const ir::Module& module_;
  bool fragment_stage_;
  const LaneUsage* lanes_;
  const LaneValues* lane_values_;
  std::vector<BlockWork> blocks_;
  std::vector<TextureFetch> fetches_;
  std::map<LineKey, LineCounts> lines_;
  std::unordered_map<ir::Id, std::vector<const ir::Instruction*>> uses_;
  std::unordered_map<ir::Id, uint32_t> block_of_;
};

}  // namespace tierlint
