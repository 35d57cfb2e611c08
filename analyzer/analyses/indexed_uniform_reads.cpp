#include "analyses/indexed_uniform_reads.h"

namespace tierlint {
namespace {

// A chain's index operands (after its base) that are not constants: after the
// front end's folding and unrolling, what is left is computed per thread.
bool HasComputedIndex(const ir::Module& module, const ir::Instruction& chain) {
  for (size_t i = 1; i < chain.operands.size(); ++i)
    if (!module.constants.count(chain.operands[i])) return true;
  return false;
}

}  // namespace

double IndexedUniformComponents(const ir::Module& module, const ir::Instruction& instruction) {
  if (instruction.opcode != spv::OpLoad) return 0;
  const ir::PointerSource source = module.SourceOfLoad(instruction);
  if (!source.IsUniform() || !source.chain || !HasComputedIndex(module, *source.chain)) return 0;
  return module.ComponentCount(instruction.type);
}

double IndexedUniformComponents(const ir::Module& module, const ir::Block& block) {
  double components = 0;
  for (const ir::Instruction& instruction : block.instructions)
    components += IndexedUniformComponents(module, instruction);
  return components;
}

}  // namespace tierlint
