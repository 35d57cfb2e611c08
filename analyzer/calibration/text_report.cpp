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
  if (!report.apart_files.empty()) {
    out << "reported apart (" << report.apart_label << "), never fitted:";
    for (const std::string& file : report.apart_files) out << " " << file;
    out << "\n";
  }
  const bool apart = !report.apart_files.empty();
  auto block = [](const Agreement& a) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "    %4zu %7s %8s %7s", a.count,
                  FormatFixedOrNa(a.spearman, 3).c_str(), FormatPercent(a.median_rel_error).c_str(),
                  FormatFixedOrNa(a.median_ratio, 2).c_str());
    return std::string(buffer);
  };
  auto line = [&](const std::string& name, const Agreement& train, const Agreement& held,
                  const Agreement& other) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "  %-20s", name.c_str());
    out << buffer << block(train) << block(held) << (apart ? block(other) : "") << "\n";
  };
  for (const GroupReport& g : report.groups) {
    out << "\n"
        << g.target << ", " << StageName(g.stage) << ": " << g.train + g.held_out + g.apart
        << " shaders (" << g.train << " train, " << g.held_out << " held out";
    if (g.apart) out << ", " << g.apart << " " << report.apart_label;
    if (g.failed) out << ", " << g.failed << " not analyzed";
    out << ") - " << g.why << "\n";
    // A per-thread count is compared with the model's instructions directly
    // (gpus[].instructions.total); malioc's per-core cycles with the estimate.
    if (g.profile.units == CycleUnits::kPerThread)
      out << "  cycles    = " << g.profile.cycles
          << " vs tierlint's instructions per thread (gpus[].instructions.total, no factor): "
          << g.profile.cycles_why << "\n";
    else
      out << "  cycles    = " << g.profile.cycles << " vs tierlint's "
          << CyclesMeasureName(g.profile.measure) << " cycles per "
          << CycleUnitsName(g.profile.units) << ": " << g.profile.cycles_why << "\n";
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
    char header[160];
    std::snprintf(header, sizeof header, "  %-20s    %-28s    %-28s    %s\n", "", "train",
                  "held out", apart ? report.apart_label.c_str() : "");
    out << header;
    const std::string columns = "   n     rho  med.err   ratio";
    out << "  " << std::string(20, ' ') << "  " << columns << "  " << columns
        << (apart ? "  " + columns : "") << "\n";
    struct Row {
      const char* name;
      Agreement QuantitySummary::*field;
    };
    const Row rows[] = {{"cycles", &QuantitySummary::cycles},
                        {"cycles scaled", &QuantitySummary::scaled_cycles},
                        {"op count scaled", &QuantitySummary::baseline_cycles},
                        {"registers", &QuantitySummary::registers},
                        {"complex", &QuantitySummary::complex},
                        {"texture", &QuantitySummary::texture},
                        {"occupancy", &QuantitySummary::occupancy}};
    for (const Row& r : rows) {
      if ((g.before_train.*r.field).count + (g.before_held_out.*r.field).count +
              (g.before_apart.*r.field).count ==
          0)
        continue;
      const bool baseline = r.field == &QuantitySummary::baseline_cycles;
      const bool twice = report.fitted && !baseline;
      line(std::string(r.name) + (twice ? " before" : ""), g.before_train.*r.field,
           g.before_held_out.*r.field, g.before_apart.*r.field);
      if (twice)
        line(std::string(r.name) + " after", g.after_train.*r.field, g.after_held_out.*r.field,
             g.after_apart.*r.field);
    }
    out << "  scaled = times one factor fitted on the training shaders (reference / quantity, "
           "median): cycles x"
        << FormatFixedOrNa(report.fitted ? g.after_factor : g.before_factor, 3) << ", op count x"
        << FormatFixedOrNa(g.baseline_factor, 3)
        << "; the op count (simple + complex ALU ops + fetches) is the baseline to beat\n";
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
      out << "    " << s->shader << (s->held_out ? " (held out)" : "")
          << (s->apart ? " (" + report.apart_label + ")" : "") << ": reference "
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
