// Control flow of one function: block order, structured loops with their trip
// counts, and the shortest / longest path through the function for any per-block
// weight. Loops with a constant trip count are multiplied out; loops whose trip
// count is unknown count one iteration on the longest path and none on the
// shortest (and are reported, like malioc reports an unknowable longest path).
#pragma once

#include <optional>
#include <unordered_map>
#include <vector>

#include "ir/loops.h"
#include "ir/module.h"

namespace tierlint {

struct PathResult {
  double value = 0;
  std::vector<double> multiplicity;  // per block: how often the path executes it
};

class ControlFlow {
 public:
  ControlFlow(const ir::Module& module, const ir::Function& function);

  size_t block_count() const { return function_.blocks.size(); }
  const ir::Function& function() const { return function_; }
  const std::vector<LoopInfo>& loops() const { return loops_; }
  // Product of the known trip counts of the loops around a block.
  double LoopMultiplier(uint32_t block) const { return loop_multiplier_[block]; }
  size_t unknown_trip_loops() const;
  std::optional<uint32_t> BlockIndex(ir::Id label) const;

  PathResult Longest(const std::vector<double>& weights) const;
  PathResult Shortest(const std::vector<double>& weights) const;

 private:
  void FindLoops();
  PathResult Solve(const std::vector<double>& weights, bool longest) const;

  const ir::Module& module_;
  const ir::Function& function_;
  std::unordered_map<ir::Id, uint32_t> index_of_label_;
  std::vector<std::vector<uint32_t>> successors_;  // DAG edges used for path search
  std::vector<uint32_t> topological_order_;
  std::vector<LoopInfo> loops_;
  std::vector<double> loop_multiplier_;
  std::vector<std::vector<uint32_t>> removed_exit_edges_;  // per block, for known-trip loops
};

}  // namespace tierlint
