// Which source line each instruction of a function stands for, when SPIR-V
// gives it none: the one attribution every per-line analysis (op counts, lane
// usage, FP16 hazards) uses, so that a line's cycles, wasted lanes and hazards
// are the same line's.
#pragma once

#include <vector>

#include "ir/module.h"

namespace tierlint::ir {

// Whether the OpLine gave a line (file and line number).
inline bool HasLine(const SourceLine& line) { return line.file != 0 && line.line != 0; }

// The source line each instruction counts on: [block][instruction]. SPIR-V leaves
// some instructions with none: the selects, composites and copies spirv-opt
// makes when it flattens a branch or lifts a phi (after an OpNoLine, or at the
// head of a block), and code glslang emits for no statement. A per-line view
// (Mali Offline Compiler's, RGA's source/ISA correlation) is read by the
// lines a user can edit, so no work is left on a line 0 no editor opens; it
// goes where a debugger's line table would put it:
// - the nearest line before it in its block: a line covers the code after it
//   until the next one (DWARF rows, OpLine's own scope), and the optimizer
//   emits the flattened `if (c) x = K;` select right after the code of c;
// - else the nearest line after it in the block: a select or copy at a merge
//   block's head feeds the statement that follows;
// - else the last line of the nearest block before it in module order, which
//   structured SPIR-V places after the code that leads to it;
// - else the function's first line. In a function with no line at all (SPIR-V
//   without debug lines) every instruction keeps none (HasLine false).
std::vector<std::vector<SourceLine>> AttributedLines(const Function& function);

}  // namespace tierlint::ir
