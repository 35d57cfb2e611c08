// Indexed uniform reads: uniform components a block loads through an index
// that is not a constant (`uBones[int(aJoints.x)]`).
//
// Why: a constant-indexed uniform is an operand the ALU reads in place (ir3's
// c[n] source), so it costs no instruction of its own; a computed index goes
// through the address register first. Mesa 22.3's ir3 writes a0.x (mova) and
// then copies each component with a relative mov from c[a0.x + n] into a
// general register before any ALU op can use it: the calibration's skinning
// vertex shaders, four mat4 bones read with attribute indices, issue 76-87
// cat1 instructions each (4 x 16 components plus the index moves), against
// 0-15 on every shader without indexing. An issue count without them is low
// on skinning by a third (raylib `skinning.vs`: 185 ir3 slots, 119 modelled).
#pragma once

#include "ir/module.h"

namespace tierlint {

// The uniform components `block` loads through an access chain with at least
// one index that is not a constant (counted per loaded component, the whole
// loaded value: a mat4 element is 16).
double IndexedUniformComponents(const ir::Module& module, const ir::Block& block);
// The same for one instruction: its loaded components, or 0.
double IndexedUniformComponents(const ir::Module& module, const ir::Instruction& instruction);

}  // namespace tierlint
