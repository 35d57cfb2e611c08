#include "analyses/op_counts.h"

#include "analyses/lane_usage.h"
#include "analyses/lane_values.h"
#include "ir/source_lines.h"

#include <algorithm>
#include <cmath>

#include <glslang/SPIRV/GLSL.std.450.h>

namespace tierlint {
namespace {

bool IsMultiply(spv::Op op) {
  return op == spv::OpFMul || op == spv::OpVectorTimesScalar || op == spv::OpMatrixTimesScalar;
}

TextureDim DimOf(spv::Dim dim) {
  switch (dim) {
    case spv::Dim1D:
      return TextureDim::k1D;
    case spv::Dim2D:
      return TextureDim::k2D;
    case spv::Dim3D:
      return TextureDim::k3D;
    case spv::DimCube:
      return TextureDim::kCube;
    case spv::DimRect:
      return TextureDim::kRect;
    case spv::DimBuffer:
      return TextureDim::kBuffer;
    case spv::DimSubpassData:
      return TextureDim::kSubpass;
    default:
      return TextureDim::kOther;
  }
}

}  // namespace

const char* PrecisionName(Precision p) {
  switch (p) {
    case Precision::kFp32:
      return "fp32";
    case Precision::kFp16:
      return "fp16";
    case Precision::kInt:
      return "int";
    case Precision::kCount:
      break;
  }
  return "fp32";
}

const char* TextureDimName(TextureDim dim) {
  switch (dim) {
    case TextureDim::k1D:
      return "1d";
    case TextureDim::k2D:
      return "2d";
    case TextureDim::k3D:
      return "3d";
    case TextureDim::kCube:
      return "cube";
    case TextureDim::kRect:
      return "rect";
    case TextureDim::kBuffer:
      return "buffer";
    case TextureDim::kSubpass:
      return "subpass";
    case TextureDim::kOther:
      break;
  }
  return "other";
}

const char* LodModeName(LodMode mode) {
  switch (mode) {
    case LodMode::kImplicit:
      return "implicit";
    case LodMode::kBias:
      return "bias";
    case LodMode::kConstantLod:
      return "constant_lod";
    case LodMode::kUniformLod:
      return "uniform_lod";
    case LodMode::kNonConstantLod:
      return "nonconstant_lod";
    case LodMode::kGrad:
      return "grad";
    case LodMode::kFetch:
      return "fetch";
    case LodMode::kGather:
      return "gather";
  }
  return "implicit";
}

AluWork AluByPrecision::Sum() const {
  AluWork sum;
  for (const AluWork& w : by_precision) sum += w;
  return sum;
}

AluByPrecision& AluByPrecision::operator+=(const AluByPrecision& other) {
  for (size_t i = 0; i < kPrecisionCount; ++i) by_precision[i] += other.by_precision[i];
  return *this;
}

AluByPrecision AluByPrecision::operator*(double factor) const {
  AluByPrecision out;
  for (size_t i = 0; i < kPrecisionCount; ++i) out.by_precision[i] = by_precision[i] * factor;
  return out;
}

OpCounts::OpCounts(const ir::Module& module, const ir::Function& function, const ControlFlow& cfg,
                   bool fragment_stage, const LaneUsage* lanes, const LaneValues* lane_values)
    : module_(module), fragment_stage_(fragment_stage), lanes_(lanes), lane_values_(lane_values) {
  (void)cfg;
  blocks_.resize(function.blocks.size());
  for (uint32_t b = 0; b < function.blocks.size(); ++b) {
    for (const ir::Instruction& instruction : function.blocks[b].instructions) {
      if (instruction.result) block_of_[instruction.result] = b;
      for (uint32_t operand : instruction.operands) uses_[operand].push_back(&instruction);
    }
  }
  const std::vector<std::vector<ir::SourceLine>> lines = ir::AttributedLines(function);
  for (uint32_t b = 0; b < function.blocks.size(); ++b)
    for (size_t i = 0; i < function.blocks[b].instructions.size(); ++i)
      CountInstruction(function.blocks[b].instructions[i], lines[b][i], b);
}

std::string OpCounts::FileName(ir::Id file) const {
  auto it = module_.strings.find(file);
  return it == module_.strings.end() ? std::string() : it->second;
}

Precision OpCounts::PrecisionOf(const ir::Instruction& instruction) const {
  const ir::Type* scalar = module_.ScalarType(instruction.type);
  ir::Id probe_type = instruction.type;
  bool relaxed = module_.IsRelaxed(instruction);
  if (scalar && scalar->kind == ir::TypeKind::kBool && !instruction.operands.empty()) {
    // Comparisons: the precision of what is compared.
    if (const ir::Instruction* lhs = module_.def(instruction.operands[0])) {
      probe_type = lhs->type;
      relaxed = module_.IsRelaxed(*lhs);
    } else if (const ir::Constant* c = module_.constant(instruction.operands[0])) {
      probe_type = c->type;
    }
    scalar = module_.ScalarType(probe_type);
  }
  if (scalar && scalar->kind == ir::TypeKind::kInt) return Precision::kInt;
  if (scalar && scalar->kind == ir::TypeKind::kBool) return Precision::kInt;
  return relaxed ? Precision::kFp16 : Precision::kFp32;
}

AluWork OpCounts::ArithmeticWork(const ir::Instruction& instruction,
                                 const OpCostEntry& entry) const {
  const uint32_t result_n = module_.ComponentCount(instruction.type);
  AluWork work = ComponentWork(instruction, entry, result_n);
  if (BasisComponents(instruction, entry) == 1) work.single_lane_vector = work.vector;
  const ir::Type* type = module_.type(instruction.type);
  if (!type || type->kind != ir::TypeKind::kVector || result_n > 64) return work;
  // Only what is component-wise in the result shrinks with it: reductions
  // (dot, length) have a scalar result, and matrix products refine by row.
  if (entry.basis == OpCostEntry::Basis::kOperand) return work;
  const uint64_t all = result_n == 64 ? ~0ull : (1ull << result_n) - 1;
  work.complex = LaneComplex(instruction, entry, all);
  if (!lanes_) return work;
  const uint64_t demanded = lanes_->DemandedMask(instruction.result) & all;
  const uint32_t used = static_cast<uint32_t>(__builtin_popcountll(demanded));
  // 0 = unknown or unused (dead code that spirv-opt left): no claim either way.
  if (used == 0 || used >= result_n) return work;
  const AluWork live = ComponentWork(instruction, entry, used);
  if (used == 1) work.single_lane_vector = live.vector;
  work.dead_simple = std::max(0.0, work.simple - live.simple);
  work.dead_fused_simple = std::max(0.0, work.fused_simple - live.fused_simple);
  const std::array<double, kComplexOpCount> live_complex =
      LaneComplex(instruction, entry, demanded);
  for (size_t k = 0; k < kComplexOpCount; ++k)
    work.dead_complex[k] = std::max(0.0, work.complex[k] - live_complex[k]);
  return work;
}

uint32_t OpCounts::BasisComponents(const ir::Instruction& instruction,
                                   const OpCostEntry& entry) const {
  if (entry.basis != OpCostEntry::Basis::kOperand || instruction.operands.empty())
    return module_.ComponentCount(instruction.type);
  const ir::Id basis = instruction.operands[0];
  if (const ir::Instruction* d = module_.def(basis)) return module_.ComponentCount(d->type);
  if (const ir::Constant* c = module_.constant(basis)) return module_.ComponentCount(c->type);
  return 1;
}

std::array<double, kComplexOpCount> OpCounts::LaneComplex(const ir::Instruction& instruction,
                                                          const OpCostEntry& entry,
                                                          uint64_t mask) const {
  const uint32_t lanes = static_cast<uint32_t>(__builtin_popcountll(mask));
  const uint32_t distinct = lane_values_ && entry.component_wise
                                ? lane_values_->DistinctLanes(instruction.result, mask)
                                : lanes;
  return ComponentWork(instruction, entry, std::min(lanes, distinct)).complex;
}

AluWork OpCounts::ComponentWork(const ir::Instruction& instruction, const OpCostEntry& entry,
                                uint32_t result_n) const {
  const auto& ops = instruction.operands;
  auto components_of = [&](ir::Id id) -> uint32_t {
    if (const ir::Instruction* d = module_.def(id)) return module_.ComponentCount(d->type);
    if (const ir::Constant* c = module_.constant(id)) return module_.ComponentCount(c->type);
    return 1u;  // a variable (a pointer), a literal or an unknown id
  };
  AluWork work;
  switch (instruction.opcode) {
    case spv::OpFAdd:
    case spv::OpFSub: {
      // A multiply whose only use is this add issues with it as one MAD.
      for (int side = 0; side < 2 && side < static_cast<int>(ops.size()); ++side) {
        const ir::Instruction* producer = module_.def(ops[side]);
        if (!producer || !IsMultiply(producer->opcode)) continue;
        auto uses = uses_.find(producer->result);
        auto block = block_of_.find(producer->result);
        auto here = block_of_.find(instruction.result);
        if (uses != uses_.end() && uses->second.size() == 1 && block != block_of_.end() &&
            here != block_of_.end() && block->second == here->second &&
            module_.ComponentCount(producer->type) == module_.ComponentCount(instruction.type)) {
          work.fused_simple = result_n;  // issues with the multiply as one MAD
          work.fused_vector = std::ceil(result_n / 4.0);
          return work;
        }
      }
      return ExpandWork(entry, result_n);
    }
    case spv::OpFDiv: {
      const ir::Id divisor = ops.size() > 1 ? ops[1] : 0;
      work.simple = result_n;
      work.vector = std::ceil(result_n / 4.0);
      if (const ir::Constant* c = module_.constant(divisor); c && !c->is_spec) return work;
      double reciprocals = result_n;
      if (const ir::Instruction* d = module_.def(divisor);
          d && d->opcode == spv::OpCompositeConstruct && !d->operands.empty() &&
          std::all_of(d->operands.begin(), d->operands.end(),
                      [&](uint32_t c) { return c == d->operands[0]; }))
        reciprocals = 1;  // a splat divisor shares one reciprocal
      // A divisor whose lanes repeat values (vec3(s) * k) shares their reciprocals.
      const ir::Instruction* divisor_def = module_.def(divisor);
      if (lane_values_ && divisor_def && module_.ComponentCount(divisor_def->type) == result_n)
        reciprocals = std::min<double>(
            reciprocals,
            lane_values_->DistinctLanes(divisor, (1ull << std::min(result_n, 63u)) - 1));
      work.complex[static_cast<size_t>(ComplexOp::kRcp)] = reciprocals;
      return work;
    }
    case spv::OpMatrixTimesVector: {
      // Column-major: one MAD per column and row; one vector MAD per column.
      const uint32_t rows = std::max(1u, module_.ComponentCount(instruction.type));
      const uint32_t columns = ops.empty() ? 1 : components_of(ops[0]) / rows;
      work.simple = static_cast<double>(columns) * result_n;
      work.vector = columns * std::ceil(result_n / 4.0);
      return work;
    }
    case spv::OpVectorTimesMatrix: {
      const uint32_t rows = ops.empty() ? 1 : components_of(ops[0]);
      work.simple = static_cast<double>(rows) * result_n;
      work.vector = result_n * std::ceil(rows / 4.0);  // one dot per result column
      return work;
    }
    case spv::OpMatrixTimesMatrix: {
      const ir::Type* result_type = module_.type(instruction.type);
      const uint32_t columns = result_type ? result_type->count : 1;
      const uint32_t rows = columns ? result_n / columns : result_n;
      const ir::Type* lhs = ops.empty() ? nullptr : module_.type([&] {
        const ir::Instruction* d = module_.def(ops[0]);
        return d ? d->type : 0u;
      }());
      const uint32_t inner = lhs ? lhs->count : rows;
      work.simple = static_cast<double>(columns) * rows * inner;
      work.vector = static_cast<double>(columns) * inner * std::ceil(rows / 4.0);
      return work;
    }
    default:
      break;
  }
  if (module_.IsGlslStd450(instruction) && instruction.ext_opcode == GLSLstd450Pow &&
      ops.size() >= 2) {
    // What the compiler keeps of a pow with a constant base or exponent.
    if (const ConstantPowFold* fold =
            FindConstantPowFold(SplatConstant(ops[0]), SplatConstant(ops[1]))) {
      work.simple = fold->simple_per_n * result_n;
      work.vector = fold->simple_per_n * std::ceil(result_n / 4.0);
      if (fold->complex != ComplexOp::kCount)
        work.complex[static_cast<size_t>(fold->complex)] = fold->complex_per_n * result_n;
      return work;
    }
  }
  if (module_.IsGlslStd450(instruction) && instruction.ext_opcode == GLSLstd450Fma) {
    // fma() is a MAD: one issue where MADs fuse, a multiply and an add elsewhere.
    work = ExpandWork(entry, result_n);
    work.fused_simple = result_n;
    work.fused_vector = std::ceil(result_n / 4.0);
    return work;
  }
  uint32_t n = result_n;
  if (entry.basis == OpCostEntry::Basis::kOperand && !ops.empty()) n = components_of(ops[0]);
  return ExpandWork(entry, n);
}

std::optional<double> OpCounts::SplatConstant(ir::Id value, int depth) const {
  const ir::Constant* c = module_.constant(value);
  if (!c || c->is_spec || depth > 3) return std::nullopt;
  if (!c->is_composite) return c->value;  // a scalar, or a null vector
  std::optional<double> common;
  for (ir::Id part : c->constituents) {
    const std::optional<double> v = SplatConstant(part, depth + 1);
    if (!v || (common && *common != *v)) return std::nullopt;
    common = v;
  }
  return common;
}

bool OpCounts::IsDirectVarying(ir::Id value) const {
  const ir::Instruction* d = module_.def(value);
  for (int depth = 0; d && depth < 8; ++depth) {
    if (d->opcode == spv::OpLoad && !d->operands.empty()) {
      const ir::PointerSource source = module_.SourceOfLoad(*d);
      return source.variable && source.storage == spv::StorageClassInput;
    }
    if (d->opcode == spv::OpCopyObject || d->opcode == spv::OpFConvert) {
      d = d->operands.empty() ? nullptr : module_.def(d->operands[0]);
      continue;
    }
    if (d->opcode == spv::OpCompositeConstruct && !d->operands.empty()) {
      // vec2(v.x, v.y): the varying's leading components in order, rebuilt
      // from extracts of one value, or from loads of the input's components.
      const ir::Instruction* whole = nullptr;
      ir::Id input = 0;
      for (size_t i = 0; i < d->operands.size(); ++i) {
        const ir::Instruction* part = module_.def(d->operands[i]);
        if (part && part->opcode == spv::OpCompositeExtract && part->operands.size() == 2 &&
            part->operands[1] == i && !input) {
          const ir::Instruction* from = module_.def(part->operands[0]);
          if (!from || (whole && from != whole)) return false;
          whole = from;
          continue;
        }
        if (!part || part->opcode != spv::OpLoad || part->operands.empty() || whole) return false;
        const ir::PointerSource source = module_.SourceOfLoad(*part);
        const ir::Constant* index = source.chain && source.chain->operands.size() == 2
                                        ? module_.constant(source.chain->operands[1])
                                        : nullptr;
        if (!source.variable || source.storage != spv::StorageClassInput || !index ||
            index->value != static_cast<double>(i) || (input && input != source.variable))
          return false;
        input = source.variable;
      }
      if (input) return true;
      d = whole;
      continue;
    }
    if (d->opcode == spv::OpVectorShuffle && d->operands.size() >= 3) {
      // .xy / .xyz of a varying keeps the fast path; .zw or reordering does not
      // (PowerVR counts swizzled varyings as dependent reads).
      for (size_t i = 2; i < d->operands.size(); ++i)
        if (d->operands[i] != i - 2) return false;
      d = module_.def(d->operands[0]);
      continue;
    }
    return false;
  }
  return false;
}

// Dynamically uniform: derived only from constants and uniform loads.
bool OpCounts::IsUniformValue(ir::Id value, int depth) const {
  if (module_.constant(value)) return true;
  if (depth > 16) return false;
  const ir::Instruction* d = module_.def(value);
  if (!d) return false;
  if (d->opcode == spv::OpLoad && !d->operands.empty()) {
    const ir::PointerSource source = module_.SourceOfLoad(*d);
    if (source.chain)
      for (size_t i = 1; i < source.chain->operands.size(); ++i)
        if (!IsUniformValue(source.chain->operands[i], depth + 1)) return false;
    return source.IsUniform();
  }
  const OpCostEntry& entry = EntryFor(module_, *d);
  if (entry.category != OpCategory::kArithmetic && entry.category != OpCategory::kFree)
    return false;
  if (d->opcode == spv::OpPhi || d->opcode == spv::OpFunctionCall) return false;
  for (uint32_t operand : d->operands) {
    if (d->opcode == spv::OpVectorShuffle || d->opcode == spv::OpCompositeExtract) {
      if (!module_.def(operand) && !module_.constant(operand)) continue;  // literals
    }
    if (!module_.def(operand) && !module_.constant(operand)) {
      if (module_.types.count(operand)) continue;
      return false;
    }
    if (!IsUniformValue(operand, depth + 1)) return false;
  }
  return true;
}

uint32_t OpCounts::ChannelsUsed(ir::Id value) const {
  const uint32_t n =
      std::min(4u, module_.ComponentCount(module_.def(value) ? module_.def(value)->type : 0));
  const uint32_t all = (1u << n) - 1;
  auto uses = uses_.find(value);
  if (uses == uses_.end()) return 0;
  uint32_t mask = 0;
  for (const ir::Instruction* use : uses->second) {
    if (use->opcode == spv::OpCompositeExtract && use->operands.size() >= 2 &&
        use->operands[0] == value) {
      mask |= 1u << std::min(use->operands[1], 31u);
    } else if (use->opcode == spv::OpVectorShuffle && use->operands.size() >= 2) {
      const uint32_t first_n = module_.def(use->operands[0])
                                   ? module_.ComponentCount(module_.def(use->operands[0])->type)
                                   : 4;
      for (size_t i = 2; i < use->operands.size(); ++i) {
        uint32_t c = use->operands[i];
        if (c == 0xffffffffu) continue;
        if (use->operands[0] == value && c < first_n) mask |= 1u << c;
        if (use->operands[1] == value && c >= first_n) mask |= 1u << (c - first_n);
      }
    } else {
      mask |= all;
    }
  }
  return mask & all;
}

TextureFetch OpCounts::AnalyzeFetch(const ir::Instruction& instruction, uint32_t block) const {
  TextureFetch fetch;
  fetch.block = block;
  fetch.result = instruction.result;
  fetch.line = instruction.line;
  fetch.relaxed = module_.IsRelaxed(instruction);
  const auto& ops = instruction.operands;
  if (ops.empty()) return fetch;
  // The image type behind the sampled image operand.
  if (const ir::Instruction* image = module_.def(ops[0])) {
    const ir::Type* t = module_.type(image->type);
    if (t && t->kind == ir::TypeKind::kSampledImage) t = module_.type(t->element);
    if (t && t->kind == ir::TypeKind::kImage) {
      fetch.dim = DimOf(t->dim);
      fetch.arrayed = t->arrayed;
      fetch.shadow = t->depth;
    }
    // The sampler's name, through OpLoad of the variable.
    if (image->opcode == spv::OpLoad && !image->operands.empty()) {
      auto name = module_.names.find(image->operands[0]);
      if (name != module_.names.end()) fetch.sampler = name->second;
    }
  }
  const spv::Op op = instruction.opcode;
  const bool dref = op == spv::OpImageSampleDrefImplicitLod ||
                    op == spv::OpImageSampleDrefExplicitLod ||
                    op == spv::OpImageSampleProjDrefImplicitLod ||
                    op == spv::OpImageSampleProjDrefExplicitLod || op == spv::OpImageDrefGather;
  fetch.shadow = fetch.shadow || dref;
  fetch.projective =
      op == spv::OpImageSampleProjImplicitLod || op == spv::OpImageSampleProjExplicitLod ||
      op == spv::OpImageSampleProjDrefImplicitLod || op == spv::OpImageSampleProjDrefExplicitLod;
  // Only a filtered sample has coordinates a GPU could fetch ahead from a
  // varying; texelFetch / imageLoad / subpassLoad address texels directly and
  // are no dependent reads in that sense.
  const bool fetches_texels =
      op == spv::OpImageFetch || op == spv::OpImageRead || op == spv::OpImageSparseFetch;
  if (ops.size() > 1 && !fetches_texels) fetch.dependent = !IsDirectVarying(ops[1]);
  if (fetches_texels) {
    fetch.lod = LodMode::kFetch;
  } else if (op == spv::OpImageGather || op == spv::OpImageDrefGather) {
    fetch.lod = LodMode::kGather;
  } else {
    size_t mask_index = (dref ? 3 : 2);
    if (ops.size() > mask_index) {
      const uint32_t mask = ops[mask_index];
      size_t next = mask_index + 1;
      if (mask & spv::ImageOperandsBiasMask) {
        fetch.lod = LodMode::kBias;
        ++next;
      }
      if ((mask & spv::ImageOperandsLodMask) && next < ops.size()) {
        const ir::Id lod = ops[next];
        const ir::Constant* c = module_.constant(lod);
        if (c && !c->is_spec)
          fetch.lod = LodMode::kConstantLod;
        else if (IsUniformValue(lod))
          fetch.lod = LodMode::kUniformLod;
        else
          fetch.lod = LodMode::kNonConstantLod;
        ++next;
      }
      if (mask & spv::ImageOperandsGradMask) fetch.lod = LodMode::kGrad;
    }
  }
  fetch.cube_lod = fetch.dim == TextureDim::kCube &&
                   (fetch.lod == LodMode::kConstantLod || fetch.lod == LodMode::kUniformLod ||
                    fetch.lod == LodMode::kNonConstantLod || fetch.lod == LodMode::kGrad);
  fetch.channels_used = ChannelsUsed(instruction.result);
  return fetch;
}

void OpCounts::CountInstruction(const ir::Instruction& instruction, const ir::SourceLine& line,
                                uint32_t block) {
  const OpCostEntry& entry = EntryFor(module_, instruction);
  BlockWork& work = blocks_[block];
  const LineKey key{FileName(line.file), line.line};
  const bool has_line = ir::HasLine(line);
  switch (entry.category) {
    case OpCategory::kArithmetic: {
      AluWork alu = ArithmeticWork(instruction, entry);
      if (alu.empty()) return;
      const Precision precision = PrecisionOf(instruction);
      work.alu[precision] += alu;
      if (has_line) lines_[key].alu[precision] += alu;
      return;
    }
    case OpCategory::kTexture: {
      fetches_.push_back(AnalyzeFetch(instruction, block));
      fetches_.back().line = line;
      work.fetches.push_back(static_cast<uint32_t>(fetches_.size() - 1));
      if (has_line) lines_[key].tex += 1;
      return;
    }
    case OpCategory::kLoad: {
      const ir::PointerSource source = module_.SourceOfLoad(instruction);
      if (!source.variable) return;
      const ir::Type* loaded = module_.type(instruction.type);
      const bool opaque = loaded && (loaded->kind == ir::TypeKind::kImage ||
                                     loaded->kind == ir::TypeKind::kSampledImage ||
                                     loaded->kind == ir::TypeKind::kSampler);
      if (source.storage == spv::StorageClassInput && fragment_stage_ &&
          !module_.builtins.count(source.variable)) {
        work.varying_components += module_.ComponentCount(instruction.type);
      } else if (!opaque && source.IsUniform()) {
        work.uniform_loads += 1;
      }
      return;
    }
    case OpCategory::kDiscard:
      work.discards += 1;
      return;
    case OpCategory::kControl:
      if (instruction.opcode == spv::OpBranchConditional || instruction.opcode == spv::OpSwitch)
        work.branches += 1;
      return;
    default:
      return;
  }
}

PathCounts OpCounts::Sum(const std::vector<double>& multiplicity) const {
  PathCounts sum;
  for (uint32_t b = 0; b < blocks_.size() && b < multiplicity.size(); ++b) {
    const double m = multiplicity[b];
    if (m == 0) continue;
    const BlockWork& work = blocks_[b];
    sum.alu += work.alu * m;
    sum.varying_components += work.varying_components * m;
    sum.uniform_loads += work.uniform_loads * m;
    sum.discards += work.discards * m;
    sum.branches += work.branches * m;
    for (uint32_t f : work.fetches) {
      const TextureFetch& fetch = fetches_[f];
      sum.tex_total += m;
      if (fetch.dim == TextureDim::kCube) sum.tex_cube += m;
      if (fetch.cube_lod) sum.tex_cube_lod += m;
      if (fetch.dependent) sum.tex_dependent += m;
      if (fetch.lod == LodMode::kNonConstantLod) sum.tex_nonconstant_lod += m;
      if (fetch.lod == LodMode::kConstantLod || fetch.lod == LodMode::kUniformLod ||
          fetch.lod == LodMode::kNonConstantLod)
        sum.tex_explicit_lod += m;
      if (fetch.dim == TextureDim::k3D) sum.tex_3d += m;
      if (fetch.arrayed) sum.tex_array += m;
      if (fetch.shadow) sum.tex_shadow += m;
      if (fetch.projective) sum.tex_proj += m;
      if (fetch.lod == LodMode::kFetch) sum.tex_fetch += m;
      if (fetch.lod == LodMode::kGather) sum.tex_gather += m;
      if (fetch.lod == LodMode::kGrad) sum.tex_grad += m;
      if (fetch.lod == LodMode::kBias) sum.tex_bias += m;
    }
  }
  return sum;
}

std::vector<double> OpCounts::NeutralWeights() const {
  std::vector<double> weights(blocks_.size(), 0.0);
  for (uint32_t b = 0; b < blocks_.size(); ++b) {
    const AluWork alu = blocks_[b].alu.Sum();
    weights[b] = alu.simple + alu.complex_total() + static_cast<double>(blocks_[b].fetches.size());
  }
  return weights;
}

}  // namespace tierlint
