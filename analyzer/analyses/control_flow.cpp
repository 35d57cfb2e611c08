#include "analyses/control_flow.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace tierlint {

ControlFlow::ControlFlow(const ir::Module& module, const ir::Function& function)
    : module_(module), function_(function) {
  const size_t n = function.blocks.size();
  for (uint32_t i = 0; i < n; ++i) index_of_label_[function.blocks[i].label] = i;
  successors_.assign(n, {});
  removed_exit_edges_.assign(n, {});
  loop_multiplier_.assign(n, 1.0);
  FindLoops();

  // Path edges: back edges (to a loop's header from inside it) are redirected to
  // the loop's merge block, so a path through a loop leaves it after the body.
  std::vector<uint32_t> header_of_back_edge_target(n, UINT32_MAX);
  for (const LoopInfo& loop : loops_) header_of_back_edge_target[loop.header] = loop.header;
  for (uint32_t b = 0; b < n; ++b) {
    for (ir::Id label : function.blocks[b].successors) {
      auto target = BlockIndex(label);
      if (!target) continue;
      uint32_t t = *target;
      const LoopInfo* back_edge_loop = nullptr;
      for (const LoopInfo& loop : loops_) {
        if (loop.header == t &&
            std::find(loop.blocks.begin(), loop.blocks.end(), b) != loop.blocks.end()) {
          back_edge_loop = &loop;
          break;
        }
      }
      if (back_edge_loop) {
        if (back_edge_loop->merge < n) successors_[b].push_back(back_edge_loop->merge);
        continue;
      }
      successors_[b].push_back(t);
    }
  }
  // A loop that surely runs (known trip count >= 1) cannot be skipped: drop the
  // edge from its exit test straight to the merge block.
  for (const LoopInfo& loop : loops_) {
    if (!loop.trip_count || *loop.trip_count == 0) continue;
    auto& edges = successors_[loop.exit_test_block];
    auto it = std::find(edges.begin(), edges.end(), loop.merge);
    if (it != edges.end() && edges.size() > 1) {
      edges.erase(it);
      removed_exit_edges_[loop.exit_test_block].push_back(loop.merge);
    }
  }
  // Topological order of the (now acyclic) graph; unreachable blocks follow.
  std::vector<int> state(n, 0);
  std::vector<uint32_t> post;
  std::vector<std::pair<uint32_t, size_t>> stack;
  auto visit = [&](uint32_t root) {
    if (state[root]) return;
    stack.push_back({root, 0});
    state[root] = 1;
    while (!stack.empty()) {
      auto& [block, next] = stack.back();
      if (next < successors_[block].size()) {
        uint32_t s = successors_[block][next++];
        if (!state[s]) {
          state[s] = 1;
          stack.push_back({s, 0});
        }
      } else {
        post.push_back(block);
        state[block] = 2;
        stack.pop_back();
      }
    }
  };
  if (n) visit(0);
  for (uint32_t b = 0; b < n; ++b) visit(b);
  topological_order_.assign(post.rbegin(), post.rend());
  // Cycles that survived (unstructured control flow) are broken by ignoring any
  // edge that goes backwards in this order during the path search.
}

std::optional<uint32_t> ControlFlow::BlockIndex(ir::Id label) const {
  auto it = index_of_label_.find(label);
  if (it == index_of_label_.end()) return std::nullopt;
  return it->second;
}

size_t ControlFlow::unknown_trip_loops() const {
  return std::count_if(loops_.begin(), loops_.end(),
                       [](const LoopInfo& l) { return !l.trip_count.has_value(); });
}

void ControlFlow::FindLoops() {
  loops_ = tierlint::FindLoops(module_, function_);
  for (const LoopInfo& loop : loops_) {
    // Unknown trip counts count one iteration on the longest path.
    const double trips = loop.trip_count ? static_cast<double>(*loop.trip_count) : 1.0;
    for (uint32_t b : loop.blocks) loop_multiplier_[b] *= trips;
  }
}

PathResult ControlFlow::Longest(const std::vector<double>& weights) const {
  return Solve(weights, true);
}

PathResult ControlFlow::Shortest(const std::vector<double>& weights) const {
  return Solve(weights, false);
}

PathResult ControlFlow::Solve(const std::vector<double>& weights, bool longest) const {
  const size_t n = function_.blocks.size();
  PathResult result;
  result.multiplicity.assign(n, 0.0);
  if (n == 0) return result;
  std::vector<uint32_t> position(n, 0);
  for (uint32_t i = 0; i < topological_order_.size(); ++i) position[topological_order_[i]] = i;
  auto weight = [&](uint32_t b) {
    return (b < weights.size() ? weights[b] : 0.0) * loop_multiplier_[b];
  };

  // best[b]: best cost of a path from b to a function exit, including b.
  const double worst =
      longest ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  std::vector<double> best(n, worst);
  std::vector<int64_t> choice(n, -1);
  for (auto it = topological_order_.rbegin(); it != topological_order_.rend(); ++it) {
    uint32_t b = *it;
    double tail = 0;
    bool any = false;
    for (uint32_t s : successors_[b]) {
      if (position[s] <= position[b]) continue;  // residual cycle edge
      if (best[s] == worst) continue;
      if (!any || (longest ? best[s] > tail : best[s] < tail)) {
        tail = best[s];
        choice[b] = s;
        any = true;
      }
    }
    best[b] = weight(b) + (any ? tail : 0.0);
  }
  result.value = best[0];
  // Unknown-trip loops are skipped by the shortest path; known ones run fully.
  for (int64_t b = 0; b >= 0; b = choice[b]) result.multiplicity[b] = loop_multiplier_[b];
  return result;
}

}  // namespace tierlint
