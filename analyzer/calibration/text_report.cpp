#include "calibration/text_report.h"

#include <cstdio>
#include <sstream>

namespace tierlint {

std::string CalibrationText(const CalibrationReport& report, size_t worst) {
  std::ostringstream out;
  out << "calibrating " << report.gpu_id << " (" << report.gpu_name << ") against "
      << report.reference_file << " [" << report.label << "]\n";
  out << "held out: " << report.holdout << "\n";
  if (report.skipped_rows) out << "skipped: " << report.skipped_rows << " rows not ok\n";
  auto line = [&](const std::string& name, const Agreement& train, const Agreement& held) {
    char buffer[256];
    std::snprintf(buffer, sizeof buffer, "  %-18s %4zu %7s %8s %7s    %4zu %7s %8s %7s\n",
                  name.c_str(), train.count, FormatFixedOrNa(train.spearman, 3).c_str(),
                  FormatPercent(train.median_rel_error).c_str(),
                  FormatFixedOrNa(train.median_ratio, 2).c_str(), held.count,
                  FormatFixedOrNa(held.spearman, 3).c_str(),
                  FormatPercent(held.median_rel_error).c_str(),
                  FormatFixedOrNa(held.median_ratio, 2).c_str());
    out << buffer;
  };
  for (const GroupReport& g : report.groups) {
    out << "\n"
        << g.target << ", " << StageName(g.stage) << ": " << g.train + g.held_out << " shaders ("
        << g.train << " train, " << g.held_out << " held out";
    if (g.failed) out << ", " << g.failed << " not analyzed";
    out << ") - " << g.why << "\n";
    out << "  cycles    = " << g.profile.cycles << " vs tierlint's "
        << CyclesMeasureName(g.profile.measure) << " cycles per " << CycleUnitsName(g.profile.units)
        << ": " << g.profile.cycles_why << "\n";
    if (!g.profile.registers.empty()) {
      out << "  registers =";
      for (const auto& [column, weight] : g.profile.registers)
        out << " " << (weight == 1 ? "" : FormatShort(weight) + "*") << column;
      out << ": " << g.profile.registers_why << "\n";
    }
    if (!g.profile.complex.empty()) out << "  complex   = " << g.profile.complex << "\n";
    if (!g.profile.texture.empty()) out << "  texture   = " << g.profile.texture << "\n";
    if (g.profile.relaxed.any())
      out << "  relaxed precision compared as the compiler runs it ("
          << (g.profile.relaxed.fp32_rate ? "FP32 rate" : "")
          << (g.profile.relaxed.fp32_rate && g.profile.relaxed.full_registers ? ", " : "")
          << (g.profile.relaxed.full_registers ? "full registers" : "")
          << "): " << g.profile.relaxed.why << "\n";
    if (!g.profile.not_printed.empty()) {
      out << "  not printed by this compiler:";
      for (size_t i = 0; i < g.profile.not_printed.size(); ++i)
        out << (i ? ", " : " ") << g.profile.not_printed[i];
      out << "\n";
    }
    out << "                        train                           held out\n";
    out << "                        n     rho  med.err   ratio       n     rho  med.err   ratio\n";
    struct Row {
      const char* name;
      Agreement QuantitySummary::*field;
    };
    const Row rows[] = {{"cycles", &QuantitySummary::cycles},
                        {"registers", &QuantitySummary::registers},
                        {"complex", &QuantitySummary::complex},
                        {"texture", &QuantitySummary::texture},
                        {"occupancy", &QuantitySummary::occupancy}};
    for (const Row& r : rows) {
      if ((g.before_train.*r.field).count + (g.before_held_out.*r.field).count == 0) continue;
      line(std::string(r.name) + (report.fitted ? " before" : ""), g.before_train.*r.field,
           g.before_held_out.*r.field);
      if (report.fitted)
        line(std::string(r.name) + " after", g.after_train.*r.field, g.after_held_out.*r.field);
    }
    const QuantitySummary& q = report.fitted ? g.after_train : g.before_train;
    const QuantitySummary& qh = report.fitted ? g.after_held_out : g.before_held_out;
    if (q.spill_pairs + qh.spill_pairs) {
      out << "  spills: model and compiler agree on " << q.spill_agree + qh.spill_agree << " of "
          << q.spill_pairs + qh.spill_pairs << " (model only "
          << q.spill_model_only + qh.spill_model_only << ", compiler only "
          << q.spill_reference_only + qh.spill_reference_only << ")\n";
    }
    out << "  worst cycles" << (report.fitted ? " after the fit" : "") << ":\n";
    for (const ShaderResult* s : WorstShaders(report, g, worst)) {
      const ModelNumbers& n = report.fitted ? s->after : s->before;
      out << "    " << s->shader << (s->held_out ? " (held out)" : "") << ": reference "
          << FormatShort(s->ref_cycles) << ", tierlint " << FormatFixedOrNa(n.cycles, 1) << " ("
          << FormatPercent(RelativeError(n.cycles, s->ref_cycles)) << " off; alu "
          << FormatFixedOrNa(n.alu, 1) << ", tex " << FormatFixedOrNa(n.tex, 1) << ")";
      const std::vector<std::string> hints = ShaderHints(*s);
      for (size_t i = 0; i < hints.size(); ++i) out << (i ? "; " : " - ") << hints[i];
      out << "\n";
    }
  }
  for (const auto& [stage, fit] : report.fits) {
    out << "\nfit, " << StageName(stage) << " stage: mean |ln(model/reference)| of cycles "
        << FormatFixedOrNa(fit.cycles_objective_before, 3) << " -> "
        << FormatFixedOrNa(fit.cycles_objective_after, 3) << " on " << fit.cycle_samples
        << " training shaders";
    if (fit.register_samples)
      out << ", of registers " << FormatFixedOrNa(fit.registers_objective_before, 3) << " -> "
          << FormatFixedOrNa(fit.registers_objective_after, 3);
    out << "\n";
    if (fit.changed.empty()) out << "  nothing changed\n";
    for (const FittedValue& v : fit.derived)
      out << "  " << v.key << ": " << FormatShort(v.before) << " -> " << FormatShort(v.after)
          << " (derived: not observable, keeps its ratio to simple_per_cycle)\n";
    for (const FittedValue& v : fit.changed) {
      out << "  " << v.key << ": "
          << (v.after_text.empty() ? FormatShort(v.before) + " -> " + FormatShort(v.after)
                                   : v.before_text + " -> " + v.after_text)
          << " (" << v.exercising << " shaders move with it";
      for (const std::string& t : v.tied) out << "; also sets " << t;
      out << ")\n";
    }
    for (const SkippedValue& v : fit.skipped)
      out << "  not fitted: " << v.key << " - " << v.why << "\n";
  }
  if (report.fitted && report.model_document.empty())
    out << "\nno model number changed; no model file to write\n";
  for (const std::string& note : report.notes) out << "note: " << note << "\n";
  return out.str();
}

}  // namespace tierlint
