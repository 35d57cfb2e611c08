#include "calibration/json_report.h"

namespace tierlint {

namespace {

Json AgreementJson(const Agreement& a) {
  return {{"n", a.count},
          {"spearman", Number(a.spearman)},
          {"median_rel_error", Number(a.median_rel_error)},
          {"median_ratio", Number(a.median_ratio)},
          {"mean_abs_log_ratio", Number(a.mean_abs_log_ratio)}};
}

Json SummaryJson(const QuantitySummary& q) {
  Json j;
  j["cycles"] = AgreementJson(q.cycles);
  j["registers"] = AgreementJson(q.registers);
  j["complex"] = AgreementJson(q.complex);
  j["texture"] = AgreementJson(q.texture);
  j["occupancy"] = AgreementJson(q.occupancy);
  j["scaled_cycles"] = AgreementJson(q.scaled_cycles);
  j["baseline_cycles"] = AgreementJson(q.baseline_cycles);
  j["spills"] = {{"n", q.spill_pairs},
                 {"agree", q.spill_agree},
                 {"model_only", q.spill_model_only},
                 {"reference_only", q.spill_reference_only}};
  return j;
}

Json NumbersJson(const ModelNumbers& n) {
  return {{"cycles", Number(n.cycles)},
          {"alu", Number(n.alu)},
          {"tex", Number(n.tex)},
          {"varying", Number(n.varying)},
          {"registers", Number(n.registers)},
          {"registers_peak", Number(n.registers_peak)},
          {"complex", Number(n.complex)},
          {"texture", Number(n.texture)},
          {"occupancy", Number(n.occupancy)},
          {"spills", n.spills}};
}

// The emitted code's counts, for regressions of one's own.
Json CountsJson(const PathCounts& c) {
  const AluWork sum = c.alu.Sum();
  Json complex;
  for (size_t k = 0; k < kComplexOpCount; ++k)
    complex[ComplexOpName(static_cast<ComplexOp>(k))] = Number(sum.complex[k]);
  Json by_precision;
  for (size_t p = 0; p < kPrecisionCount; ++p)
    by_precision[PrecisionName(static_cast<Precision>(p))] = {
        {"simple", Number(c.alu.by_precision[p].simple)},
        {"vector", Number(c.alu.by_precision[p].vector)}};
  return {{"simple", Number(sum.simple)},
          {"vector", Number(sum.vector)},
          {"fused_simple", Number(sum.fused_simple)},
          {"by_precision", by_precision},
          {"complex", complex},
          {"fetches", Number(c.tex_total)},
          {"dependent_fetches", Number(c.tex_dependent)},
          {"cube_fetches", Number(c.tex_cube)},
          {"varying_components", Number(c.varying_components)},
          {"branches", Number(c.branches)}};
}

}  // namespace

Json CalibrationJson(const CalibrationReport& report, size_t worst) {
  Json j;
  j["schema"] = {{"name", "tierlint-calibration"}, {"version", 1}};
  j["reference"] = {
      {"file", report.reference_file},
      {"format", report.format == ReferenceFormat::kMaliocJson ? "malioc-json" : "shader-db-csv"},
      {"label", report.label},
      {"skipped_rows", report.skipped_rows}};
  j["model"] = {{"id", report.gpu_id}, {"name", report.gpu_name}};
  j["holdout"] = report.holdout;
  j["apart"] = {{"files", report.apart_files}, {"label", report.apart_label}};
  j["groups"] = Json::array();
  for (const GroupReport& g : report.groups) {
    Json group;
    group["target"] = g.target;
    group["stage"] = StageName(g.stage);
    group["why"] = g.why;
    Json proxies;
    proxies["cycles"] = {
        {"column", g.profile.cycles},
        {"compared_with", ComparedQuantityName(g.profile.measure, g.profile.units)},
        {"units", CycleUnitsName(g.profile.units)},
        {"why", g.profile.cycles_why}};
    Json regs = Json::array();
    for (const auto& [column, weight] : g.profile.registers)
      regs.push_back({{"column", column}, {"weight", Number(weight)}});
    proxies["registers"] = {{"columns", regs}, {"why", g.profile.registers_why}};
    proxies["complex"] = g.profile.complex.empty() ? Json(nullptr) : Json(g.profile.complex);
    proxies["texture"] = g.profile.texture.empty() ? Json(nullptr) : Json(g.profile.texture);
    proxies["occupancy"] = g.profile.occupancy.empty() ? Json(nullptr) : Json(g.profile.occupancy);
    proxies["spills"] = g.profile.spills.empty() ? Json(nullptr) : Json(g.profile.spills);
    proxies["not_printed"] = g.profile.not_printed;
    proxies["relaxed"] = {{"fp32_rate", g.profile.relaxed.fp32_rate},
                          {"full_registers", g.profile.relaxed.full_registers},
                          {"why", g.profile.relaxed.why}};
    group["proxies"] = proxies;
    group["shaders"] = {
        {"train", g.train}, {"held_out", g.held_out}, {"apart", g.apart}, {"failed", g.failed}};
    group["factors"] = {{"baseline", Number(g.baseline_factor)},
                        {"before", Number(g.before_factor)},
                        {"after", Number(g.after_factor)}};
    group["before"] = {{"train", SummaryJson(g.before_train)},
                       {"held_out", SummaryJson(g.before_held_out)},
                       {"apart", SummaryJson(g.before_apart)}};
    if (report.fitted)
      group["after"] = {{"train", SummaryJson(g.after_train)},
                        {"held_out", SummaryJson(g.after_held_out)},
                        {"apart", SummaryJson(g.after_apart)}};
    Json worst_list = Json::array();
    for (const ShaderResult* s : WorstShaders(report, g, worst)) {
      const ModelNumbers& n = report.fitted ? s->after : s->before;
      worst_list.push_back({{"shader", s->shader},
                            {"held_out", s->held_out},
                            {"apart", s->apart},
                            {"reference_cycles", Number(s->ref_cycles)},
                            {"model_cycles", Number(n.cycles)},
                            {"rel_error", Number(RelativeError(n.cycles, s->ref_cycles))},
                            {"hints", ShaderHints(*s)}});
    }
    group["worst"] = worst_list;
    j["groups"].push_back(group);
  }
  if (report.fitted) {
    Json fits = Json::array();
    for (const auto& [stage, fit] : report.fits) {
      Json f;
      f["stage"] = StageName(stage);
      f["samples"] = {{"cycles", fit.cycle_samples}, {"registers", fit.register_samples}};
      f["objective"] = {
          {"cycles", {Number(fit.cycles_objective_before), Number(fit.cycles_objective_after)}},
          {"registers",
           {Number(fit.registers_objective_before), Number(fit.registers_objective_after)}}};
      f["changed"] = Json::array();
      for (const FittedValue& v : fit.changed)
        f["changed"].push_back(
            {{"key", v.key},
             {"before", v.before_text.empty() ? Number(v.before) : Json(v.before_text)},
             {"after", v.after_text.empty() ? Number(v.after) : Json(v.after_text)},
             {"exercising", v.exercising},
             {"tied", v.tied}});
      f["derived"] = Json::array();
      for (const FittedValue& v : fit.derived)
        f["derived"].push_back(
            {{"key", v.key}, {"before", Number(v.before)}, {"after", Number(v.after)}});
      f["not_fitted"] = Json::array();
      for (const SkippedValue& v : fit.skipped)
        f["not_fitted"].push_back({{"key", v.key}, {"why", v.why}});
      fits.push_back(f);
    }
    j["fit"] = fits;
  }
  j["shaders"] = Json::array();
  for (const ShaderResult& s : report.shaders) {
    Json row;
    row["shader"] = s.shader;
    row["target"] = s.target;
    row["stage"] = StageName(s.stage);
    if (!s.set.empty()) row["set"] = s.set;
    row["held_out"] = s.held_out;
    row["apart"] = s.apart;
    if (!s.error.empty()) {
      row["error"] = s.error;
    } else {
      row["reference"] = {
          {"cycles", Number(s.ref_cycles)},       {"registers", Number(s.ref_registers)},
          {"complex", Number(s.ref_complex)},     {"texture", Number(s.ref_texture)},
          {"occupancy", Number(s.ref_occupancy)}, {"spills", Number(s.ref_spills)}};
      row["profile"] = CountsJson(s.counts);
      row["op_count"] = Number(s.op_count);
      row["before"] = NumbersJson(s.before);
      if (report.fitted) row["after"] = NumbersJson(s.after);
    }
    j["shaders"].push_back(row);
  }
  j["notes"] = report.notes;
  return j;
}

}  // namespace tierlint
