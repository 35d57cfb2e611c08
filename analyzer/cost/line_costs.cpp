#include "cost/line_costs.h"

#include <algorithm>
#include <map>

#include "analyses/indexed_uniform_reads.h"
#include "cost/cost_engine.h"
#include "cost/instructions.h"
#include "ir/source_lines.h"

namespace tierlint {

ModelLineCosts LineCostsOnModel(ShaderAnalysis& analysis, const StageModel& stage,
                                const PipeCycles& total, double total_instructions) {
  const OpCounts& counts = analysis.op_counts();
  const double threads = ThreadsPerClock(stage);
  // The fetches of each line: their cycles and their slots in the ALU stream
  // (with the line's other non-arithmetic slots).
  std::map<LineKey, double> fetch_cycles, stream_slots;
  for (const TextureFetch& fetch : counts.fetches()) {
    if (!ir::HasLine(fetch.line)) continue;
    auto name = analysis.module().strings.find(fetch.line.file);
    const LineKey key{name == analysis.module().strings.end() ? "" : name->second, fetch.line.line};
    fetch_cycles[key] += FetchCycles(fetch, stage);
    stream_slots[key] += stage.texture.alu_slots_per_fetch.value;
  }
  // The indexed uniform moves belong to the line of their load.
  if (stage.alu.indexed_uniform_slots.value > 0) {
    for (const ir::Block& block : analysis.entry().blocks)
      for (const ir::Instruction& instruction : block.instructions) {
        const double components = IndexedUniformComponents(analysis.module(), instruction);
        if (components <= 0 || !ir::HasLine(instruction.line)) continue;
        auto name = analysis.module().strings.find(instruction.line.file);
        const LineKey key{name == analysis.module().strings.end() ? "" : name->second,
                          instruction.line.line};
        stream_slots[key] += components * stage.alu.indexed_uniform_slots.value;
      }
  }
  const double issued = total.alu_simple + total.alu_complex;
  const double alu_scale = issued > 0 ? total.alu / issued : 0;
  const double all_pipes = total.alu + total.tex + total.varying;
  const bool words = stage.instructions.translation == InstructionTranslation::kWords;
  auto line_issue = [&](const LineKey& key, const LineCounts& line) {
    auto slots = stream_slots.find(key);
    return SimpleInstructions(line.alu, stage) + ComplexInstructions(line.alu, stage) +
           ComplexOps(line.alu, stage) * stage.alu.complex_issue_slots.value +
           (slots == stream_slots.end() ? 0 : slots->second);
  };
  // The nops of dependent chains belong to no one line: spread over the
  // lines by their issue, as the delays they wait sit between their ops.
  double lines_issue = 0;
  for (const auto& [key, line] : counts.lines()) lines_issue += line_issue(key, line);
  const double latency_per_issue = lines_issue > 0 ? total.alu_latency * threads / lines_issue : 0;
  ModelLineCosts out;
  double instructions_taken = 0, alu_taken = 0, tex_taken = 0;
  for (const auto& [key, line] : counts.lines()) {
    ModelLineCost cost;
    cost.file = key.file;
    cost.line = key.line;
    const double issue = line_issue(key, line) * (1 + latency_per_issue);
    cost.alu = issue / threads * alu_scale;
    auto tex = fetch_cycles.find(key);
    cost.tex = tex == fetch_cycles.end() ? 0 : tex->second;
    cost.instructions =
        words ? (all_pipes > 0 ? (cost.alu + cost.tex) * total_instructions / all_pipes : 0)
              : cost.alu * threads;
    if (cost.instructions <= 0 && cost.alu <= 0 && cost.tex <= 0) continue;
    instructions_taken += cost.instructions;
    alu_taken += cost.alu;
    tex_taken += cost.tex;
    out.lines.push_back(cost);
  }
  out.unattributed_instructions = std::max(0.0, total_instructions - instructions_taken);
  out.unattributed_alu = std::max(0.0, total.alu - alu_taken);
  out.unattributed_tex = std::max(0.0, total.tex - tex_taken);
  return out;
}

}  // namespace tierlint
