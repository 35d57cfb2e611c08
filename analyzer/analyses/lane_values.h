// Lane values: which components of each vector value hold the same scalar
// value, as a compiler that splits vector ops into scalar ones and then
// merges identical scalar ops (common-subexpression elimination) sees them.
//
// Why: Mesa's back ends scalarize every transcendental op (ir3's
// lower_to_scalar; lima's lima_alu_to_scalar_filter_cb for frcp, frsq, flog2,
// fexp2, fsqrt, fsin, fcos) and nir_opt_cse then merges the copies, so
// pow(vec3(x), vec3(y)) issues one log2 and one exp2, not three of each: ir3
// prints 2 `cat4` for it. Counting complex ops per component had them 1.2x to
// 3x high on synthetic shaders that splat a scalar into a vector (shared/
// calibration: sin(vec4(s) * k) is one sin there).
//
// Lane rules: a constant's components are keyed by their values; a
// composite, a shuffle and an extract move keys; a component-wise op's lane i
// is keyed by the op and its operands' lanes i (a scalar operand's one lane
// for every i); any other value gets a key of its own per component.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "ir/module.h"

namespace tierlint {

class LaneValues {
 public:
  LaneValues(const ir::Module& module, const ir::Function& function);

  // How many different scalar values the components in `mask` (bit i =
  // component i) of `id` hold; the number of set bits for values the
  // analysis knows nothing about.
  uint32_t DistinctLanes(ir::Id id, uint64_t mask) const;

 private:
  using Key = uint64_t;
  void Visit(const ir::Instruction& instruction);
  // The keys of a value's components (a constant's computed on demand; a
  // value not yet visited, such as a phi's back-edge operand, gets fresh keys).
  std::vector<Key> KeysOf(ir::Id id) const;
  std::vector<Key> FreshKeys(ir::Id id, uint32_t count) const;

  const ir::Module& module_;
  std::unordered_map<ir::Id, std::vector<Key>> keys_;
};

}  // namespace tierlint
