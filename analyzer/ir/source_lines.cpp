#include "ir/source_lines.h"

namespace tierlint::ir {

std::vector<std::vector<SourceLine>> AttributedLines(const Function& function) {
  std::vector<std::vector<SourceLine>> lines(function.blocks.size());
  SourceLine first_in_function, last_before;
  for (const Block& block : function.blocks)
    for (const Instruction& instruction : block.instructions)
      if (!HasLine(first_in_function) && HasLine(instruction.line))
        first_in_function = instruction.line;
  for (size_t b = 0; b < function.blocks.size(); ++b) {
    const auto& instructions = function.blocks[b].instructions;
    std::vector<SourceLine>& out = lines[b];
    out.resize(instructions.size());
    SourceLine previous;
    for (size_t i = 0; i < instructions.size(); ++i) {
      if (HasLine(instructions[i].line)) previous = instructions[i].line;
      out[i] = previous;
    }
    SourceLine next;
    for (size_t i = instructions.size(); i-- > 0;) {
      if (HasLine(instructions[i].line)) next = instructions[i].line;
      if (!HasLine(out[i])) out[i] = next;
      if (!HasLine(out[i])) out[i] = HasLine(last_before) ? last_before : first_in_function;
    }
    if (HasLine(previous)) last_before = previous;
  }
  return lines;
}

}  // namespace tierlint::ir
