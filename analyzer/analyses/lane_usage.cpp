#include "analyses/lane_usage.h"

#include <algorithm>
#include <bitset>
#include <cmath>

#include "analyses/op_table.h"
#include "ir/source_lines.h"

namespace tierlint {
namespace {

constexpr size_t kMaxPasses = 200;
// Blocks longer than this are not searched for packable pairs (quadratic bitsets).
constexpr size_t kMaxPackBlock = 4096;

uint32_t PopCount(uint64_t mask) { return static_cast<uint32_t>(std::bitset<64>(mask).count()); }

uint64_t LowBits(uint32_t n) { return n >= 64 ? ~0ull : ((1ull << n) - 1); }

bool HasSideEffects(spv::Op op) {
  return op == spv::OpFunctionCall || (op >= spv::OpAtomicLoad && op <= spv::OpAtomicXor) ||
         op == spv::OpAtomicFlagTestAndSet;
}

}  // namespace

LaneTotals& LaneTotals::operator+=(const LaneTotals& other) {
  computed += other.computed;
  used += other.used;
  wasted += other.wasted;
  return *this;
}

LaneUsage::LaneUsage(const ir::Module& module, const ir::Function& function)
    : module_(module), function_(function) {
  for (const ir::Block& block : function.blocks)
    for (const ir::Instruction& instruction : block.instructions)
      if (instruction.result) local_[instruction.result] = &instruction;
  // Masks only grow and are bounded, so the backward passes reach a fixed point;
  // loops need more than one pass (a phi's demand flows around the back edge).
  changed_ = true;
  for (size_t pass = 0; changed_ && pass < kMaxPasses; ++pass) {
    changed_ = false;
    for (size_t b = function.blocks.size(); b-- > 0;) {
      const auto& instructions = function.blocks[b].instructions;
      for (size_t i = instructions.size(); i-- > 0;) Propagate(instructions[i]);
    }
  }
  if (changed_)  // no fixed point (fuzzed input): claim no waste
    for (auto& [id, mask] : demand_) mask = AllOf(id);

  // Wasted lanes count on the lines the op counts put the work on.
  const std::vector<std::vector<ir::SourceLine>> lines = ir::AttributedLines(function);
  for (uint32_t b = 0; b < function.blocks.size(); ++b) {
    for (size_t i = 0; i < function.blocks[b].instructions.size(); ++i) {
      const ir::Instruction& instruction = function.blocks[b].instructions[i];
      const ir::SourceLine& line = lines[b][i];
      if (!instruction.result) continue;
      const OpCostEntry& entry = EntryFor(module_, instruction);
      if (entry.category != OpCategory::kArithmetic) continue;
      const ir::Type* type = module_.type(instruction.type);
      if (!type || (type->kind != ir::TypeKind::kVector && type->kind != ir::TypeKind::kMatrix))
        continue;
      const uint32_t n = std::min(module_.ComponentCount(instruction.type), 64u);
      if (n < 2) continue;
      LaneInstruction lane;
      lane.result = instruction.result;
      lane.opcode = instruction.opcode;
      lane.ext_opcode = instruction.ext_opcode;
      lane.name = entry.name;
      lane.block = b;
      lane.line = line;
      lane.computed = n;
      lane.used_mask = DemandedMask(instruction.result) & LowBits(n);
      lane.used = PopCount(lane.used_mask);
      lane.relaxed = module_.IsRelaxed(instruction);
      LaneTotals t;
      t.computed = lane.computed;
      t.used = lane.used;
      t.wasted = lane.wasted();
      totals_ += t;
      if (ir::HasLine(line)) {
        auto file = module_.strings.find(line.file);
        lines_[LineKey{file == module_.strings.end() ? std::string() : file->second, line.line}] +=
            t;
      }
      instructions_.push_back(lane);
    }
  }
  CountVec4();
}

uint32_t LaneUsage::Width(ir::Id id) const {
  auto it = local_.find(id);
  if (it == local_.end()) return 1;
  const ir::Type* type = module_.type(it->second->type);
  if (!type || (type->kind != ir::TypeKind::kVector && type->kind != ir::TypeKind::kMatrix))
    return 1;
  return std::max(1u, std::min(module_.ComponentCount(it->second->type), 64u));
}

uint64_t LaneUsage::AllOf(ir::Id id) const { return LowBits(Width(id)); }

uint64_t LaneUsage::DemandedMask(ir::Id id) const {
  auto it = demand_.find(id);
  return it == demand_.end() ? 0 : it->second;
}

void LaneUsage::Demand(ir::Id id, uint64_t mask) {
  if (!local_.count(id)) return;  // constants, globals, literals
  mask &= AllOf(id);
  if (!mask) return;
  uint64_t& current = demand_[id];
  if ((current | mask) != current) {
    current |= mask;
    changed_ = true;
  }
}

void LaneUsage::Propagate(const ir::Instruction& instruction) {
  const auto& ops = instruction.operands;
  const spv::Op op = instruction.opcode;
  if (op == spv::OpExtInst && !module_.IsGlslStd450(instruction)) return;  // debug info
  // Instructions that matter by themselves demand everything they read.
  if (!instruction.result || HasSideEffects(op)) {
    switch (op) {
      case spv::OpSwitch:
        if (!ops.empty()) DemandAll(ops[0]);  // the rest are literals and labels
        return;
      case spv::OpSelectionMerge:
      case spv::OpLoopMerge:
      case spv::OpBranch:
        return;
      case spv::OpBranchConditional:
        if (!ops.empty()) DemandAll(ops[0]);
        return;
      case spv::OpImageWrite:
        for (size_t i = 0; i < ops.size(); ++i)
          if (i != 3) DemandAll(ops[i]);  // operand 3 is the image-operands mask
        return;
      default:
        for (uint32_t operand : ops) DemandAll(operand);
        return;
    }
  }
  const uint64_t d = DemandedMask(instruction.result);
  if (!d) return;
  const uint32_t n = Width(instruction.result);

  // Component-wise: each operand of the result's width gets the same mask; a
  // scalar operand of a vector op is read whenever any component is.
  auto component_wise = [&](size_t first) {
    for (size_t i = first; i < ops.size(); ++i) {
      if (Width(ops[i]) == n)
        Demand(ops[i], d);
      else if (Width(ops[i]) == 1)
        Demand(ops[i], 1);
      else
        DemandAll(ops[i]);
    }
  };
  // Offset of an extract / insert index path within the flattened value.
  auto flat_offset = [&](ir::Id type_id, size_t first, size_t* offset) -> ir::Id {
    *offset = 0;
    for (size_t k = first; k < ops.size(); ++k) {
      const ir::Type* type = module_.type(type_id);
      if (!type || (type->kind != ir::TypeKind::kVector && type->kind != ir::TypeKind::kMatrix))
        return 0;
      *offset += static_cast<size_t>(ops[k]) * module_.ComponentCount(type->element);
      type_id = type->element;
    }
    return type_id;
  };
  auto type_of = [&](ir::Id id) -> ir::Id {
    auto it = local_.find(id);
    return it == local_.end() ? 0 : it->second->type;
  };

  switch (op) {
    case spv::OpPhi:
      for (size_t i = 0; i < ops.size(); i += 2) Demand(ops[i], d);
      return;
    case spv::OpVectorShuffle: {
      if (ops.size() < 2) return;
      const uint32_t na = Width(ops[0]) == 1 && !local_.count(ops[0])
                              ? module_.ComponentCount(
                                    module_.constant(ops[0]) ? module_.constant(ops[0])->type : 0)
                              : Width(ops[0]);
      uint64_t a = 0, b = 0;
      for (size_t i = 2; i < ops.size() && i - 2 < 64; ++i) {
        if (!(d & (1ull << (i - 2)))) continue;
        const uint32_t index = ops[i];
        if (index == 0xffffffffu) continue;
        if (index < na)
          a |= 1ull << std::min(index, 63u);
        else
          b |= 1ull << std::min(index - na, 63u);
      }
      Demand(ops[0], a);
      Demand(ops[1], b);
      return;
    }
    case spv::OpCompositeExtract: {
      if (ops.empty()) return;
      size_t offset = 0;
      if (!flat_offset(type_of(ops[0]), 1, &offset) || offset >= 64) {
        DemandAll(ops[0]);
        return;
      }
      Demand(ops[0], d << offset);
      return;
    }
    case spv::OpCompositeInsert: {
      if (ops.size() < 2) return;
      size_t offset = 0;
      const ir::Id part_type = flat_offset(instruction.type, 2, &offset);
      if (!part_type || offset >= 64) {
        DemandAll(ops[0]);
        DemandAll(ops[1]);
        return;
      }
      const uint64_t part = LowBits(module_.ComponentCount(part_type)) << offset;
      Demand(ops[0], (d & part) >> offset);
      Demand(ops[1], d & ~part);
      return;
    }
    case spv::OpCompositeConstruct: {
      const ir::Type* type = module_.type(instruction.type);
      if (!type || (type->kind != ir::TypeKind::kVector && type->kind != ir::TypeKind::kMatrix)) {
        for (uint32_t operand : ops) DemandAll(operand);  // structs and arrays
        return;
      }
      size_t offset = 0;
      for (uint32_t operand : ops) {
        const uint32_t w =
            local_.count(operand)
                ? Width(operand)
                : module_.ComponentCount(module_.constant(operand) ? module_.constant(operand)->type
                                                                   : 0);
        if (offset < 64) Demand(operand, (d >> offset) & LowBits(w));
        offset += w;
      }
      return;
    }
    case spv::OpSelect:
      if (ops.size() < 3) return;
      Demand(ops[0], Width(ops[0]) == n ? d : 1);
      Demand(ops[1], d);
      Demand(ops[2], d);
      return;
    case spv::OpMatrixTimesVector: {
      // Result row r reads row r of every column, and all of the vector.
      if (ops.size() < 2) return;
      const uint32_t columns = Width(ops[1]);
      uint64_t m = 0;
      for (uint32_t c = 0; c < columns; ++c)
        if (static_cast<uint64_t>(c) * n < 64) m |= (d & LowBits(n)) << (c * n);
      Demand(ops[0], m);
      DemandAll(ops[1]);
      return;
    }
    case spv::OpVectorTimesMatrix: {
      if (ops.size() < 2) return;
      const uint32_t rows = Width(ops[0]);
      uint64_t m = 0;
      for (uint32_t c = 0; c < n; ++c)
        if ((d & (1ull << c)) && static_cast<uint64_t>(c) * rows < 64)
          m |= LowBits(rows) << (c * rows);
      DemandAll(ops[0]);
      Demand(ops[1], m);
      return;
    }
    case spv::OpImageSampleImplicitLod:
    case spv::OpImageSampleExplicitLod:
    case spv::OpImageSampleProjImplicitLod:
    case spv::OpImageSampleProjExplicitLod:
    case spv::OpImageFetch:
    case spv::OpImageRead:
    case spv::OpImageSparseSampleImplicitLod:
    case spv::OpImageSparseSampleExplicitLod:
    case spv::OpImageSparseFetch:
    case spv::OpImageQueryLod:
      // image, coordinate, image-operands mask (a literal), then ids.
      for (size_t i = 0; i < ops.size(); ++i)
        if (i != 2) DemandAll(ops[i]);
      return;
    case spv::OpImageSampleDrefImplicitLod:
    case spv::OpImageSampleDrefExplicitLod:
    case spv::OpImageSampleProjDrefImplicitLod:
    case spv::OpImageSampleProjDrefExplicitLod:
    case spv::OpImageGather:
    case spv::OpImageDrefGather:
      // image, coordinate, dref / component, mask, then ids.
      for (size_t i = 0; i < ops.size(); ++i)
        if (i != 3) DemandAll(ops[i]);
      return;
    default:
      break;
  }
  if (EntryFor(module_, instruction).component_wise) {
    component_wise(0);
    return;
  }
  // Reductions (dot-like functions), matrices, loads, unknown ops.
  for (uint32_t operand : ops) DemandAll(operand);
}

void LaneUsage::CountVec4() {
  // Issue work per arithmetic instruction, expanded as op counting does.
  auto work_of = [&](const ir::Instruction& instruction, const OpCostEntry& entry) {
    const auto& ops = instruction.operands;
    auto width = [&](size_t i) -> uint32_t {
      if (i >= ops.size()) return 1;
      if (const ir::Instruction* d = module_.def(ops[i])) return module_.ComponentCount(d->type);
      if (const ir::Constant* c = module_.constant(ops[i])) return module_.ComponentCount(c->type);
      return 1;
    };
    const uint32_t n = module_.ComponentCount(instruction.type);
    AluWork w;
    switch (instruction.opcode) {
      case spv::OpMatrixTimesVector: {
        const uint32_t columns = width(1);
        w.simple = static_cast<double>(columns) * n;
        w.vector = columns * std::ceil(n / 4.0);
        return w;
      }
      case spv::OpVectorTimesMatrix: {
        const uint32_t rows = width(0);
        w.simple = static_cast<double>(rows) * n;
        w.vector = n * std::ceil(rows / 4.0);
        return w;
      }
      case spv::OpMatrixTimesMatrix: {
        const ir::Type* type = module_.type(instruction.type);
        const uint32_t columns = type && type->count ? type->count : 1;
        const uint32_t rows = n / columns;
        const uint32_t inner = rows ? width(0) / rows : 1;
        w.simple = static_cast<double>(columns) * rows * inner;
        w.vector = static_cast<double>(columns) * inner * std::ceil(rows / 4.0);
        return w;
      }
      default:
        break;
    }
    const uint32_t basis =
        entry.basis == OpCostEntry::Basis::kOperand && !ops.empty() ? width(0) : n;
    return ExpandWork(entry, basis);
  };

  std::unordered_map<ir::Id, uint32_t> index_in_block;
  for (const ir::Block& block : function_.blocks) {
    const auto& instructions = block.instructions;
    // Packing candidates: packable ops of 1-2 components with their in-block
    // transitive operands (bit j of deps[i]: instruction j feeds instruction i).
    const bool pack = instructions.size() <= kMaxPackBlock;
    const size_t words = (instructions.size() + 63) / 64;
    std::vector<std::vector<uint64_t>> deps(pack ? instructions.size() : 0);
    index_in_block.clear();
    struct Group {
      spv::Op opcode;
      uint32_t ext_opcode;
      bool relaxed;
      uint32_t lanes;
      std::vector<uint32_t> members;
    };
    std::vector<Group> groups;
    for (uint32_t i = 0; i < instructions.size(); ++i) {
      const ir::Instruction& instruction = instructions[i];
      if (pack) {
        deps[i].assign(words, 0);
        if (instruction.opcode != spv::OpPhi)
          for (uint32_t operand : instruction.operands) {
            auto j = index_in_block.find(operand);
            if (j == index_in_block.end()) continue;
            deps[i][j->second / 64] |= 1ull << (j->second % 64);
            for (size_t k = 0; k < words; ++k) deps[i][k] |= deps[j->second][k];
          }
        if (instruction.result) index_in_block[instruction.result] = i;
      }
      const OpCostEntry& entry = EntryFor(module_, instruction);
      if (entry.category != OpCategory::kArithmetic || !instruction.result) continue;
      AluWork w = work_of(instruction, entry);
      // A vec4 pipe needs at least one instruction per 4 scalar operations (the
      // op table counts some multi-op expansions, e.g. sign, fmod, in fewer).
      w.vector = std::max(w.vector, std::ceil(w.simple / 4.0));
      vec4_.issued_components += w.simple;
      vec4_.vector_instructions += w.vector;
      const uint32_t n = module_.ComponentCount(instruction.type);
      const bool per_component = entry.component_wise && n >= 1 && n <= 64;
      const uint64_t used = DemandedMask(instruction.result);
      if (per_component)
        vec4_.useful_components += w.simple * PopCount(used & LowBits(n)) / n;
      else if (used)
        vec4_.useful_components += w.simple;

      if (!pack || n > 2 || w.vector != 1 || !entry.lane_packable) continue;
      const bool relaxed = module_.IsRelaxed(instruction);
      bool placed = false;
      for (Group& g : groups) {
        if (g.opcode != instruction.opcode || g.ext_opcode != instruction.ext_opcode ||
            g.relaxed != relaxed || g.lanes + n > 4)
          continue;
        bool independent = true;
        for (uint32_t m : g.members)
          if (deps[i][m / 64] & (1ull << (m % 64))) independent = false;
        if (!independent) continue;
        g.lanes += n;
        g.members.push_back(i);
        placed = true;
        break;
      }
      if (!placed) groups.push_back({instruction.opcode, instruction.ext_opcode, relaxed, n, {i}});
    }
    for (const Group& g : groups) {
      if (g.members.size() < 2) continue;
      vec4_.pack_groups += 1;
      vec4_.packable_pairs += static_cast<uint32_t>(g.members.size() - 1);
    }
  }
  const double slots = vec4_.vector_instructions * 4;
  if (slots > 0) {
    vec4_.utilisation = vec4_.issued_components / slots;
    vec4_.useful_utilisation = vec4_.useful_components / slots;
    const double packed = (vec4_.vector_instructions - vec4_.packable_pairs) * 4;
    vec4_.packed_utilisation = packed > 0 ? vec4_.issued_components / packed : 0;
  }
}

}  // namespace tierlint
