#include "analyses/dependent_chains.h"

#include <algorithm>
#include <unordered_map>

#include "analyses/op_table.h"

namespace tierlint {
namespace {

enum class Issue { kNone, kAlu, kSync };

struct Node {
  double done = 0;  // slot after the node's last lane issued
  double lanes = 0;
  bool alu = false;  // its result comes from the ALU (needs delay slots)
};

uint32_t OperandComponents(const ir::Module& module, const ir::Instruction& instruction) {
  if (instruction.operands.empty()) return 1;
  const ir::Id id = instruction.operands[0];
  if (const ir::Instruction* def = module.def(id)) return module.ComponentCount(def->type);
  if (const ir::Constant* c = module.constant(id)) return module.ComponentCount(c->type);
  return 1;
}

// Slots from an expansion's first issue to its last: each ALU step waits for
// the one before (the delay less the lanes it issues itself), a complex op
// waits for its ALU operand and its result reports through a sync flag.
// Steps of a reduction (the dot inside length, normalize, reflect) are
// scalar: one lane each.
double ExpansionSlots(const OpCostEntry& entry, double steps_before, double steps_after,
                      bool reduction, double lanes, const ChainDelays& delays) {
  const auto wait = [&](double delay, double issued) {
    return std::max(0.0, delay - (issued - 1));
  };
  const double before_lanes = reduction ? 1 : lanes;
  double slots = 0;
  for (int step = 0; step < static_cast<int>(steps_before); ++step) {
    if (step > 0) slots += wait(delays.alu_to_alu, before_lanes);
    slots += before_lanes;
  }
  if (entry.complex_a != ComplexOp::kCount && entry.chain_waits_for_complex) {
    if (steps_before > 0) slots += wait(delays.alu_to_sync, before_lanes);
    slots += 1;
  }
  for (int step = 0; step < static_cast<int>(steps_after); ++step) {
    if (step > 0) slots += wait(delays.alu_to_alu, lanes);
    slots += lanes;
  }
  return slots;
}

}  // namespace

double LongestDependentChain(const ir::Module& module, const ir::Block& block,
                             const ChainDelays& delays, bool fragment_stage) {
  std::unordered_map<ir::Id, Node> nodes;
  double longest = 0;
  for (const ir::Instruction& instruction : block.instructions) {
    const OpCostEntry& entry = EntryFor(module, instruction);
    Issue issue = Issue::kNone;
    double lanes = std::max(1u, module.ComponentCount(instruction.type));
    bool alu_result = false;
    // Multi-step expansions (dot, normalize, mix ...): their own dependent
    // ALU steps before and after the complex op, beyond the first slot.
    double steps_before = 0, steps_after = 0;
    bool reduction = false;
    switch (entry.category) {
      case OpCategory::kArithmetic: {
        const double n = entry.basis == OpCostEntry::Basis::kOperand
                             ? OperandComponents(module, instruction)
                             : lanes;
        steps_before = ChainStepsBefore(entry, static_cast<uint32_t>(n));
        steps_after = entry.chain_steps_after_complex;
        reduction = entry.chain_steps_per_n > 0;
        if (entry.complex_a != ComplexOp::kCount && entry.chain_waits_for_complex) {
          issue = steps_before > 0 ? Issue::kAlu : Issue::kSync;
          alu_result = steps_after > 0;
        } else {
          issue = Issue::kAlu;
          alu_result = true;
        }
        break;
      }
      case OpCategory::kTexture:
        issue = Issue::kSync;
        lanes = 1;
        break;
      case OpCategory::kLoad: {
        const ir::PointerSource source = module.SourceOfLoad(instruction);
        if (fragment_stage && source.variable && source.storage == spv::StorageClassInput &&
            !module.builtins.count(source.variable)) {
          issue = Issue::kAlu;  // bary.f, one per component
          alu_result = true;
        }
        break;
      }
      case OpCategory::kControl:
        if (instruction.opcode == spv::OpBranchConditional) {
          issue = Issue::kSync;
          lanes = 1;
        }
        break;
      default:
        break;
    }
    // When the operands are ready: a moved value (extract, construct,
    // shuffle) is ready when its parts are, and costs no slot.
    double ready = 0;
    bool from_alu = false;
    for (uint32_t operand : instruction.operands) {
      auto it = nodes.find(operand);
      if (it == nodes.end()) continue;
      const Node& n = it->second;
      double at = n.done;
      if (n.alu && issue != Issue::kNone) {
        const double delay = issue == Issue::kSync ? delays.alu_to_sync : delays.alu_to_alu;
        at += std::max(0.0, delay - (n.lanes - 1));
      }
      if (at > ready) {
        ready = at;
        from_alu = n.alu;
      }
    }
    if (!instruction.result) {
      longest = std::max(longest, ready + (issue == Issue::kNone ? 0 : lanes));
      // A variable written here and read back later in the block (an output
      // the shader reuses) is a register to the compiler: the load is ready
      // when the stored value is.
      if (instruction.opcode == spv::OpStore && instruction.operands.size() >= 2) {
        auto stored = nodes.find(instruction.operands[1]);
        if (stored != nodes.end()) nodes[instruction.operands[0]] = stored->second;
      }
      continue;
    }
    Node node;
    if (issue == Issue::kNone) {
      node.done = ready;
      node.alu = from_alu;
      node.lanes = 1;
    } else if (steps_before > 0 || steps_after > 0) {
      node.done =
          ready + ExpansionSlots(entry, steps_before, steps_after, reduction, lanes, delays);
      node.alu = alu_result;
      node.lanes = alu_result && steps_after == 0 && reduction ? 1 : lanes;
    } else {
      node.done = ready + lanes;
      node.alu = alu_result;
      node.lanes = lanes;
    }
    longest = std::max(longest, node.done);
    nodes[instruction.result] = node;
  }
  return longest;
}

}  // namespace tierlint
