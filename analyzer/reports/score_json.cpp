#include "reports/score_json.h"

namespace tierlint {

Json PipeCyclesToJson(const PipeCycles& c) {
  return Json{{"alu", Number(c.alu)},
              {"alu_simple", Number(c.alu_simple)},
              {"alu_complex", Number(c.alu_complex)},
              {"tex", Number(c.tex)},
              {"varying", Number(c.varying)},
              {"bound_cycles", Number(c.bound_cycles())},
              {"total", Number(c.estimated())},
              {"bound", c.bound()}};
}

namespace {

// Per-line costs as rows [line, instructions, alu cycles, tex cycles] (compact:
// a report holds one table per model and variant); lines of another file than
// the input's own carry its name as a fifth column.
Json LineCostsToJson(const ModelLineCosts& costs, const std::string& main_file) {
  // Built in place and moved: a report holds thousands of these tables, and
  // copying each (an initializer list copies its elements) cost more than
  // computing it.
  Json rows = Json::array();
  rows.get_ref<Json::array_t&>().reserve(costs.lines.size());
  for (const ModelLineCost& l : costs.lines) {
    Json& row = rows.emplace_back(Json::array());
    Json::array_t& cells = row.get_ref<Json::array_t&>();
    cells.reserve(5);
    cells.emplace_back(l.line);
    cells.emplace_back(Number(l.instructions));
    cells.emplace_back(Number(l.alu));
    cells.emplace_back(Number(l.tex));
    if (!l.file.empty() && l.file != main_file) cells.emplace_back(l.file);
  }
  Json out = Json::object();
  out["columns"] = {"line", "instructions", "alu", "tex"};
  out["rows"] = std::move(rows);
  out["unattributed"] = {{"instructions", Number(costs.unattributed_instructions)},
                         {"alu", Number(costs.unattributed_alu)},
                         {"tex", Number(costs.unattributed_tex)}};
  return out;
}

}  // namespace

std::string CyclesUnit(Stage stage) {
  const char* thread = stage == Stage::kFragment ? "fragment"
                       : stage == Stage::kVertex ? "vertex"
                                                 : "invocation";
  return std::string("cycles per ") + thread + " per core";
}

Json ScoreToJson(const GpuScore& score, const std::string& main_file) {
  const GpuModel& m = *score.model;
  const StageModel& stage = m.stage(score.stage);
  Json j = ObjectWithRoom(18);
  j["id"] = m.id;
  j["name"] = m.name;
  j["tier"] = TierName(m.tier);
  const InstructionCounts& i = score.instructions;
  j["instructions"] = {{"longest", Number(i.longest)},
                       {"shortest", Number(i.shortest)},
                       {"total", Number(i.total)},
                       {"complex", Number(i.complex)},
                       {"fetches", Number(i.fetches)},
                       {"unit", stage.instructions.unit},
                       {"translation", InstructionTranslationName(stage.instructions.translation)},
                       {"confidence", stage.instructions.confidence}};
  j["cycles"] = {{"unit", CyclesUnit(score.stage)},
                 {"threads_per_clock", Number(ThreadsPerClock(stage))},
                 {"longest", PipeCyclesToJson(score.longest)},
                 {"shortest", PipeCyclesToJson(score.shortest)},
                 {"total", PipeCyclesToJson(score.total)}};
  j["longest_exact"] = score.longest_exact;
  j["bound"] = score.longest.bound();
  j["alu_tex_ratio"] = Number(score.alu_tex_ratio);
  j["balance_point"] = Number(score.balance_point);
  j["registers"] = {{"peak", Number(score.registers)},
                    {"unit", stage.registers.vec4_granularity ? "vec4" : "scalar"},
                    {"compiler_unit", stage.instructions.registers_unit},
                    {"file", Number(score.register_file)},
                    {"full_occupancy", Number(score.full_occupancy_registers)},
                    {"spills", score.spills},
                    {"peak_line", score.register_peak_line.line}};
  j["occupancy"] = {
      {"threads", score.occupancy_threads},
      {"max_threads", score.max_threads},
      {"fraction", score.max_threads
                       ? Number(static_cast<double>(score.occupancy_threads) / score.max_threads)
                       : Json(nullptr)}};
  if (score.budget.applies) {
    const BudgetCheck& b = score.budget;
    j["budget"] = {
        {"needed", Number(b.needed)},
        {"available", Number(b.available)},
        {"pass", b.pass},
        {"frame_share", Number(b.frame_share)},
        {"coverage", Number(b.coverage)},
        {"coverage_source", b.coverage_source.empty() ? Json(nullptr) : Json(b.coverage_source)},
        {"target",
         {{"width", Number(b.width)},
          {"height", Number(b.height)},
          {"fps", Number(b.fps)},
          {"overdraw", Number(b.overdraw)}}}};
  } else {
    j["budget"] = nullptr;
  }
  j["unsupported"] = score.unsupported.empty() ? Json(nullptr) : Json(score.unsupported);
  j["lines"] = LineCostsToJson(score.lines, main_file);
  return j;
}

Json ModelSummaryJson(const GpuModel& m) {
  return Json{{"id", m.id},
              {"name", m.name},
              {"vendor", m.vendor},
              {"architecture", m.architecture},
              {"tier", TierName(m.tier)},
              {"gles", m.gles},
              {"alu", AluOrganisationName(m.fragment.alu.organisation)},
              {"fragment_precision", PrecisionModeName(m.fragment.precision.mode)},
              {"market_share_percent", Number(m.market_share_percent.value)},
              {"seed_flops_per_tex", Number(m.seed_flops_per_tex.value)}};
}

}  // namespace tierlint
