#include "ir/loops.h"

#include <algorithm>
#include <unordered_map>

namespace tierlint {
namespace {

constexpr uint64_t kMaxSimulatedTrips = 1u << 20;

bool EvaluateCompare(spv::Op op, double a, double b, bool* ok) {
  *ok = true;
  switch (op) {
    case spv::OpSLessThan:
    case spv::OpULessThan:
    case spv::OpFOrdLessThan:
    case spv::OpFUnordLessThan:
      return a < b;
    case spv::OpSLessThanEqual:
    case spv::OpULessThanEqual:
    case spv::OpFOrdLessThanEqual:
    case spv::OpFUnordLessThanEqual:
      return a <= b;
    case spv::OpSGreaterThan:
    case spv::OpUGreaterThan:
    case spv::OpFOrdGreaterThan:
    case spv::OpFUnordGreaterThan:
      return a > b;
    case spv::OpSGreaterThanEqual:
    case spv::OpUGreaterThanEqual:
    case spv::OpFOrdGreaterThanEqual:
    case spv::OpFUnordGreaterThanEqual:
      return a >= b;
    case spv::OpIEqual:
    case spv::OpFOrdEqual:
      return a == b;
    case spv::OpINotEqual:
    case spv::OpFOrdNotEqual:
    case spv::OpFUnordNotEqual:
      return a != b;
    default:
      *ok = false;
      return false;
  }
}

// Block indices of one function by label.
class BlockIndexer {
 public:
  explicit BlockIndexer(const ir::Function& function) {
    for (uint32_t i = 0; i < function.blocks.size(); ++i) index_[function.blocks[i].label] = i;
  }
  std::optional<uint32_t> operator()(ir::Id label) const {
    auto it = index_.find(label);
    if (it == index_.end()) return std::nullopt;
    return it->second;
  }

 private:
  std::unordered_map<ir::Id, uint32_t> index_;
};

// Recognises the counted loop glslang and spirv-opt emit:
//   header: %i = OpPhi %init %preheader %next %latch; %c = OpXLessThan %i %limit;
//           OpLoopMerge; OpBranchConditional %c %body %merge
//   latch:  %next = OpIAdd %i %step
// and counts its iterations by running the induction variable.
void ComputeTripCount(const ir::Module& module, const ir::Function& function,
                      const BlockIndexer& block_index, LoopInfo& loop) {
  const ir::Block* test = &function.blocks[loop.header];
  uint32_t test_index = loop.header;
  if (test->terminator().opcode == spv::OpBranch && test->successors.size() == 1) {
    auto next = block_index(test->successors[0]);
    if (!next) return;
    test_index = *next;
    test = &function.blocks[test_index];
  }
  const ir::Instruction& branch = test->terminator();
  if (branch.opcode != spv::OpBranchConditional || branch.operands.size() < 3) return;
  auto true_target = block_index(branch.operands[1]);
  auto false_target = block_index(branch.operands[2]);
  if (!true_target || !false_target) return;
  bool continue_when_true;
  if (*false_target == loop.merge)
    continue_when_true = true;
  else if (*true_target == loop.merge)
    continue_when_true = false;
  else
    return;
  const ir::Instruction* compare = module.def(branch.operands[0]);
  if (!compare || compare->operands.size() < 2) return;

  // One side is the induction phi of the header, the other a constant.
  const ir::Instruction* phi = nullptr;
  const ir::Constant* limit = nullptr;
  bool phi_on_left = true;
  for (int side = 0; side < 2; ++side) {
    const ir::Instruction* candidate = module.def(compare->operands[side]);
    const ir::Constant* other = module.constant(compare->operands[1 - side]);
    if (candidate && candidate->opcode == spv::OpPhi && other && !other->is_spec &&
        !other->is_composite) {
      phi = candidate;
      limit = other;
      phi_on_left = side == 0;
      break;
    }
  }
  if (!phi || phi->operands.size() != 4) return;
  auto in_loop = [&](ir::Id label) {
    auto b = block_index(label);
    return b && std::binary_search(loop.blocks.begin(), loop.blocks.end(), *b);
  };
  const ir::Constant* init = nullptr;
  const ir::Instruction* step_instruction = nullptr;
  for (size_t pair = 0; pair < 2; ++pair) {
    ir::Id value = phi->operands[2 * pair];
    ir::Id from = phi->operands[2 * pair + 1];
    if (in_loop(from))
      step_instruction = module.def(value);
    else
      init = module.constant(value);
  }
  if (!init || init->is_spec || !step_instruction || step_instruction->operands.size() < 2) return;
  const ir::Constant* step = nullptr;
  if (step_instruction->operands[0] == phi->result)
    step = module.constant(step_instruction->operands[1]);
  else if (step_instruction->operands[1] == phi->result)
    step = module.constant(step_instruction->operands[0]);
  if (!step || step->is_spec) return;
  double delta = step->value;
  switch (step_instruction->opcode) {
    case spv::OpIAdd:
    case spv::OpFAdd:
      break;
    case spv::OpISub:
    case spv::OpFSub:
      if (step_instruction->operands[0] != phi->result) return;
      delta = -delta;
      break;
    default:
      return;
  }
  double i = init->value;
  uint64_t trips = 0;
  while (trips <= kMaxSimulatedTrips) {
    bool ok = false;
    bool result = phi_on_left ? EvaluateCompare(compare->opcode, i, limit->value, &ok)
                              : EvaluateCompare(compare->opcode, limit->value, i, &ok);
    if (!ok) return;
    if (result != continue_when_true) break;
    ++trips;
    i += delta;
  }
  if (trips > kMaxSimulatedTrips) return;
  loop.trip_count = trips;
  loop.exit_test_block = test_index;
}

}  // namespace

std::vector<LoopInfo> FindLoops(const ir::Module& module, const ir::Function& function) {
  const BlockIndexer block_index(function);
  std::vector<LoopInfo> loops;
  const size_t n = function.blocks.size();
  for (uint32_t h = 0; h < n; ++h) {
    const ir::Block& header = function.blocks[h];
    if (!header.is_loop_header) continue;
    LoopInfo loop;
    loop.header = h;
    loop.merge = block_index(header.merge_block).value_or(static_cast<uint32_t>(n));
    loop.continue_target = block_index(header.continue_target).value_or(h);
    loop.exit_test_block = h;
    if (!header.instructions.empty()) loop.line = header.instructions.front().line;
    // Blocks reachable from the header without passing the merge block.
    std::vector<bool> seen(n, false);
    std::vector<uint32_t> work{h};
    seen[h] = true;
    while (!work.empty()) {
      uint32_t b = work.back();
      work.pop_back();
      loop.blocks.push_back(b);
      for (ir::Id label : function.blocks[b].successors) {
        auto s = block_index(label);
        if (!s || *s == loop.merge || seen[*s]) continue;
        seen[*s] = true;
        work.push_back(*s);
      }
    }
    std::sort(loop.blocks.begin(), loop.blocks.end());
    ComputeTripCount(module, function, block_index, loop);
    loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace tierlint
