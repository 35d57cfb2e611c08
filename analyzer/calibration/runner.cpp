#include "calibration/runner.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>

#include "driver/inputs.h"
#include "models/embedded.h"

namespace tierlint {
namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// FNV-1a of the shader path as the reference writes it: the same shaders are
// held out on every run, every machine and every target.
uint64_t StableHash(const std::string& text) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

struct Holdout {
  enum class Kind { kNone, kFraction, kSet } kind = Kind::kNone;
  double fraction = 0;
  std::string set;
  bool HeldOut(const ReferenceRow& row) const {
    if (kind == Kind::kSet) return row.set == set;
    if (kind == Kind::kFraction) return (StableHash(row.shader) % 10000) < fraction * 10000;
    return false;
  }
};

Result<Holdout> ParseHoldout(const std::string& spec) {
  Holdout h;
  if (spec == "none" || spec.empty()) return h;
  if (spec.rfind("set:", 0) == 0 && spec.size() > 4) {
    h.kind = Holdout::Kind::kSet;
    h.set = spec.substr(4);
    return h;
  }
  if (spec.rfind("fraction:", 0) == 0) {
    char* end = nullptr;
    const double f = std::strtod(spec.c_str() + 9, &end);
    if (end && *end == '\0' && f > 0 && f < 1) {
      h.kind = Holdout::Kind::kFraction;
      h.fraction = f;
      return h;
    }
  }
  return Error{"--holdout wants fraction:F (0 < F < 1), set:NAME or none, not '" + spec + "'"};
}

const char* StageKey(Stage stage) { return stage == Stage::kVertex ? "vertex" : "fragment"; }

StageModel& StageOf(GpuModel& model, Stage stage) {
  return stage == Stage::kVertex ? model.vertex : model.fragment;
}

// The model file's text: the embedded copy, or the file --models loaded.
Result<std::string> ModelText(const GpuModel& model) {
  const std::string prefix = "gpu_models/";
  if (model.file.rfind(prefix, 0) == 0) {
    const std::string name = model.file.substr(prefix.size());
    for (size_t i = 0; i < kEmbeddedModelFileCount; ++i)
      if (name == kEmbeddedModelFiles[i].name) return std::string(kEmbeddedModelFiles[i].text);
  }
  std::ifstream in(model.file, std::ios::binary);
  if (!in) return Error{model.file + ": error: cannot read the model file"};
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A reference's name in a source string: its last three path components.
std::string ShortReferenceName(const std::string& path) {
  std::vector<std::string> parts;
  for (const auto& part : fs::path(path).lexically_normal()) parts.push_back(part.string());
  std::string out;
  for (size_t i = parts.size() > 3 ? parts.size() - 3 : 0; i < parts.size(); ++i)
    out += (out.empty() ? "" : "/") + parts[i];
  return out;
}

std::string Percent(double fraction) {
  if (!std::isfinite(fraction)) return "n/a";
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(fraction < 0.1 ? 1 : 0);
  s << fraction * 100 << "%";
  return s.str();
}

std::string Fixed(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

std::string Short(double v) {
  if (!std::isfinite(v)) return "n/a";
  std::ostringstream s;
  s << Number(v).dump();
  return s.str();
}

// Statistics of the rows of one reference target combined per shader: malioc
// reports a vertex shader as Position and Varying variants that both run, so
// cycles add up and the other statistics take the larger value.
std::vector<ReferenceRow> MergeVariants(const std::vector<ReferenceRow>& rows) {
  std::vector<ReferenceRow> out;
  std::map<std::string, size_t> index;
  for (const ReferenceRow& row : rows) {
    const std::string key = row.target + "\n" + row.path;
    auto it = index.find(key);
    if (it == index.end()) {
      index[key] = out.size();
      out.push_back(row);
      out.back().variant.clear();
      continue;
    }
    ReferenceRow& merged = out[it->second];
    for (const auto& [name, value] : row.stats) {
      auto existing = merged.stats.find(name);
      if (existing == merged.stats.end())
        merged.stats[name] = value;
      else if (name.find("cycles") != std::string::npos)
        existing->second += value;
      else
        existing->second = std::max(existing->second, value);
    }
  }
  return out;
}

double StatOr(const ReferenceRow& row, const std::string& name) {
  if (name.empty()) return kNaN;
  auto v = row.Stat(name);
  return v ? *v : kNaN;
}

ModelNumbers Measure(ShaderAnalysis& analysis, const GpuModel& model, const TierBudget& budget,
                     const ReferenceProfile& profile) {
  ModelNumbers n;
  const StageModel& stage = model.stage(analysis.stage());
  const PipeCycles pipes = StaticPipeCycles(analysis, stage);
  const double lanes = stage.alu.lanes_per_core.value > 0 ? stage.alu.lanes_per_core.value : 1.0;
  const double scale = profile.units == CycleUnits::kPerThread ? lanes : 1.0;
  n.cycles = PredictCycles(analysis, stage, profile.measure, profile.units);
  n.alu = pipes.alu * scale;
  n.tex = pipes.tex * scale;
  n.varying = pipes.varying * scale;
  const GpuScore score = ScoreOnModel(analysis, model, budget);
  n.registers_peak = score.registers;
  n.registers = std::min(score.registers, score.register_file);
  n.spills = score.spills;
  n.occupancy =
      score.max_threads ? static_cast<double>(score.occupancy_threads) / score.max_threads : kNaN;
  const PathCounts counts = StaticCounts(analysis);
  // The complex ops the model issues: without the dead components' where the
  // compiler drops them (as ComplexCycles counts them).
  const AluWork sum = counts.alu.Sum();
  n.complex = sum.complex_total();
  if (stage.alu.removes_dead_lanes)
    for (double dead : sum.dead_complex) n.complex -= dead;
  n.texture = profile.family == "malioc" ? n.tex : counts.tex_total;
  return n;
}

QuantitySummary Summarize(const std::vector<const ShaderResult*>& shaders, bool after) {
  QuantitySummary q;
  std::vector<double> m[5], r[5];
  for (const ShaderResult* s : shaders) {
    if (!s->error.empty()) continue;
    const ModelNumbers& n = after ? s->after : s->before;
    const double model[5] = {n.cycles, n.registers, n.complex, n.texture, n.occupancy};
    const double ref[5] = {s->ref_cycles, s->ref_registers, s->ref_complex, s->ref_texture,
                           s->ref_occupancy};
    for (int k = 0; k < 5; ++k) {
      if (!std::isfinite(ref[k]) || !std::isfinite(model[k])) continue;
      m[k].push_back(model[k]);
      r[k].push_back(ref[k]);
    }
    if (std::isfinite(s->ref_spills)) {
      const bool ref_spills = s->ref_spills > 0;
      ++q.spill_pairs;
      if (ref_spills == n.spills) ++q.spill_agree;
      if (n.spills && !ref_spills) ++q.spill_model_only;
      if (!n.spills && ref_spills) ++q.spill_reference_only;
    }
  }
  q.cycles = Compare(m[0], r[0]);
  q.registers = Compare(m[1], r[1]);
  q.complex = Compare(m[2], r[2]);
  q.texture = Compare(m[3], r[3]);
  q.occupancy = Compare(m[4], r[4]);
  return q;
}

// What a shader has that the model may miss, for the worst-shader list.
std::vector<std::string> Hints(const ShaderResult& s) {
  std::vector<std::string> hints;
  const ModelNumbers& n = s.after;
  if (std::isfinite(s.ref_spills) && s.ref_spills > 0)
    hints.push_back("the compiler spilled (" + Short(s.ref_spills) +
                    "); spill code is not in the model's cycles");
  if (n.registers_peak > n.registers)
    hints.push_back("model register peak " + Short(n.registers_peak) + " over the file " +
                    Short(n.registers));
  if (s.dependent_fetches > 0) hints.push_back(Short(s.dependent_fetches) + " dependent fetches");
  if (s.cube_fetches > 0) hints.push_back(Short(s.cube_fetches) + " cube fetches");
  if (n.complex >= 8) hints.push_back(Short(n.complex) + " complex ops");
  if (s.fp16_share > 0 && s.fp16_share < 1)
    hints.push_back(Percent(s.fp16_share) + " of the ALU work relaxed (fp16)");
  if (n.tex > n.alu && n.tex > 0) hints.push_back("texture-bound in the model");
  return hints;
}

std::vector<const ShaderResult*> Worst(const CalibrationReport& report, const GroupReport& group,
                                       size_t count) {
  std::vector<const ShaderResult*> rows;
  for (const ShaderResult& s : report.shaders)
    if (s.target == group.target && s.stage == group.stage && s.error.empty() &&
        std::isfinite(s.ref_cycles))
      rows.push_back(&s);
  auto error = [&](const ShaderResult* s) {
    return RelativeError(report.fitted ? s->after.cycles : s->before.cycles, s->ref_cycles);
  };
  std::stable_sort(rows.begin(), rows.end(), [&](const ShaderResult* a, const ShaderResult* b) {
    return error(a) > error(b);
  });
  if (rows.size() > count) rows.resize(count);
  return rows;
}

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

// The sourced-number text of one fitted value.
std::string FitSource(const CalibrationReport& report, const GroupReport& group, bool registers) {
  const Agreement& tb = registers ? group.before_train.registers : group.before_train.cycles;
  const Agreement& ta = registers ? group.after_train.registers : group.after_train.cycles;
  const Agreement& ha = registers ? group.after_held_out.registers : group.after_held_out.cycles;
  std::ostringstream s;
  s << "calibrated against " << report.label << " on " << ShortReferenceName(report.reference_file)
    << " (" << group.target << ", " << StageName(group.stage) << ", "
    << (registers ? "registers" : "cycles") << "), rho=" << Fixed(ta.spearman, 2)
    << ", median rel. error " << Percent(ta.median_rel_error) << " on " << ta.count
    << " training shaders; held out: rho=" << Fixed(ha.spearman, 2) << ", "
    << Percent(ha.median_rel_error) << " on " << ha.count
    << " (before: rho=" << Fixed(tb.spearman, 2) << ", " << Percent(tb.median_rel_error) << ")";
  return s.str();
}

std::string FitNote(const CalibrationReport& report, const GroupReport& group, const StageFit& fit,
                    const FittedValue& v, const Sourced& previous) {
  const bool registers = v.key.rfind("registers.", 0) == 0;
  const bool choice = !v.after_text.empty();
  std::ostringstream s;
  s << "fitted " << v.key << ": ";
  if (choice)
    s << "the numbers were fitted under each value of the choice and '" << v.after_text
      << "' gave the lower";
  else if (v.key == "pipe_overlap")
    s << "grid search (0 to 1 in steps of 0.05) with the other numbers (coordinate descent) for "
         "the lowest";
  else if (registers)
    s << "tried 1, 2 and 4 for the lowest";
  else
    s << "coordinate-descent grid search (factors 2^(k/4) of the current value, within 4x of the "
         "documented one, rounded to two significant digits) for the lowest";
  s << " mean |ln(model/reference)| of ";
  if (registers)
    s << "the register estimate against the reference's registers";
  else
    s << "tierlint's " << CyclesMeasureName(group.profile.measure) << " cycles (per "
      << CycleUnitsName(group.profile.units) << ") against " << group.profile.cycles;
  s << " over " << (registers ? fit.register_samples : fit.cycle_samples) << " training shaders";
  if (!registers && fit.cycle_samples_spilled)
    s << " (" << fit.cycle_samples_spilled << " more that the compiler spilled left out)";
  s << "; " << v.exercising << " of them move by 2% or more with it; held out: " << report.holdout
    << "; objective "
    << Fixed(registers ? fit.registers_objective_before : fit.cycles_objective_before, 3) << " -> "
    << Fixed(registers ? fit.registers_objective_after : fit.cycles_objective_after, 3);
  if (!v.tied.empty()) {
    s << "; also sets";
    for (const std::string& t : v.tied) s << " " << t;
  }
  if (choice)
    s << ". complex_issue was '" << v.before_text << "', now '" << v.after_text << "'"
      << (v.after_text == "shared"
              ? ": complex ops add to the simple-op issue instead of running beside it"
              : ": complex ops run beside the simple ops")
      << "; this number's value is unchanged, its meaning follows complex_issue ("
      << previous.confidence << ": " << previous.source;
  else
    s << ". Was " << Short(v.before) << " (" << previous.confidence << ": " << previous.source;
  if (!previous.note.empty()) s << "; " << previous.note;
  s << ").";
  return s.str();
}

Result<std::string> BuildModelDocument(const CalibrationReport& report, const GpuModel& original) {
  auto text = ModelText(original);
  if (!text) return Error{text.error()};
  Json doc;
  try {
    doc = Json::parse(*text);
  } catch (const std::exception& e) {
    return Error{original.file + ": error: " + e.what()};
  }
  for (const auto& [stage, fit] : report.fits) {
    const GroupReport* group = nullptr;
    for (const GroupReport& g : report.groups)
      if (g.stage == stage && !group) group = &g;
    if (!group) continue;
    for (const FittedValue& v : fit.changed) {
      if (!v.after_text.empty()) {
        // A documented choice has no source of its own: it is recorded on the
        // number it changes the meaning of, and in the notes.
        const std::string stage_path = "/stages/" + std::string(StageKey(stage));
        doc[Json::json_pointer(stage_path + v.pointer)] = v.after_text;
        const Json::json_pointer rate(stage_path + "/alu/complex_per_cycle");
        Sourced previous;
        previous.source = doc[rate].value("source", "");
        previous.confidence = doc[rate].value("confidence", "");
        previous.note = doc[rate].value("note", "");
        doc[rate]["source"] = FitSource(report, *group, false);
        doc[rate]["confidence"] = "calibrated";
        doc[rate]["note"] = FitNote(report, *group, fit, v, previous);
        doc["notes"].push_back("Calibration: stages." + std::string(StageKey(stage)) +
                               ".alu.complex_issue changed from '" + v.before_text + "' to '" +
                               v.after_text + "' by tierlint calibrate against " + report.label +
                               " (see complex_per_cycle.note).");
        continue;
      }
      std::vector<std::string> pointers = {v.pointer};
      for (const std::string& t : v.tied) {
        std::string p = "/" + t;
        std::replace(p.begin(), p.end(), '.', '/');
        pointers.push_back(p);
      }
      for (const std::string& pointer : pointers) {
        const Json::json_pointer at("/stages/" + std::string(StageKey(stage)) + pointer);
        if (!doc.contains(at)) return Error{"internal error: the model has no " + at.to_string()};
        Sourced previous;
        previous.source = doc[at].value("source", "");
        previous.confidence = doc[at].value("confidence", "");
        previous.note = doc[at].value("note", "");
        const bool registers = v.key.rfind("registers.", 0) == 0;
        Json leaf;
        leaf["value"] = Number(v.after);
        leaf["source"] = FitSource(report, *group, registers);
        leaf["confidence"] = "calibrated";
        leaf["note"] = FitNote(report, *group, fit, v, previous);
        doc[at] = leaf;
      }
    }
    for (const FittedValue& v : fit.derived) {
      const Json::json_pointer at("/stages/" + std::string(StageKey(stage)) + v.pointer);
      if (!doc.contains(at)) return Error{"internal error: the model has no " + at.to_string()};
      std::ostringstream note;
      note << "not observable in the reference (" << group->profile.relaxed.why
           << "): scaled by the same factor as the calibrated simple_per_cycle to keep its "
              "documented ratio to it. Was "
           << Short(v.before) << " (" << doc[at].value("confidence", "") << ": "
           << doc[at].value("source", "");
      const std::string old_note = doc[at].value("note", "");
      if (!old_note.empty()) note << "; " << old_note;
      note << ").";
      Json leaf;
      leaf["value"] = Number(v.after);
      leaf["source"] = "derived from the calibrated simple_per_cycle (" + report.label + " on " +
                       ShortReferenceName(report.reference_file) + ")";
      leaf["confidence"] = "derived";
      leaf["note"] = note.str();
      doc[at] = leaf;
    }
  }
  const std::string out = doc.dump(2) + "\n";
  // The file must load as it is written (named <id>.json in a --models folder).
  auto check = ParseModel(out, original.id + ".json");
  if (!check) return Error{"internal error: the fitted model does not validate: " + check.error()};
  return out;
}

}  // namespace

Result<CalibrationReport> Calibrate(const CalibrateOptions& options) {
  auto holdout = ParseHoldout(options.holdout);
  if (!holdout) return Error{holdout.error()};
  auto models = LoadModels(options.models_dir);
  if (!models) return Error{models.error()};
  const GpuModel* model = models->Find(options.gpu);
  if (!model) return Error{"unknown GPU model '" + options.gpu + "' (see `tierlint models`)"};
  const TierBudget& budget = models->budget(model->tier);
  auto reference = ReadReference(options.reference);
  if (!reference) return Error{reference.error()};

  CalibrationReport report;
  report.reference_file = options.reference;
  report.format = reference->format;
  report.gpu_id = model->id;
  report.gpu_name = model->name;
  report.holdout = options.holdout.empty() ? "none" : options.holdout;
  report.skipped_rows = reference->skipped;
  const std::vector<std::string> keys = FitParameterKeys();
  for (const std::string& key : options.fit_only)
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
      std::string known;
      for (const std::string& k : keys) known += (known.empty() ? "" : ", ") + k;
      return Error{"--fit-params: unknown number '" + key + "' (known: " + known + ")"};
    }

  // Targets: as asked, else the model's defaults, else (malioc) the core named like the model.
  std::vector<DefaultTarget> targets;
  for (const std::string& t : options.targets) targets.push_back({t, "chosen with --target"});
  if (targets.empty() && reference->format == ReferenceFormat::kMaliocJson) {
    for (const std::string& t : reference->targets)
      if (Lower(t) == model->id || (reference->targets.size() == 1))
        targets.push_back({t, "the report's core"});
  } else if (targets.empty()) {
    targets = DefaultTargetsFor(model->id);
  }
  if (targets.empty()) {
    std::string known;
    for (const std::string& t : reference->targets) known += (known.empty() ? "" : ", ") + t;
    return Error{"no reference target is known to fit '" + model->id +
                 "'; pass --target (the reference has: " + known + ")"};
  }
  std::vector<ReferenceRow> rows;
  for (const DefaultTarget& t : targets) {
    bool found = false;
    for (const ReferenceRow& row : reference->rows)
      if (Lower(row.target) == Lower(t.target)) {
        rows.push_back(row);
        found = true;
      }
    if (!found) {
      std::string known;
      for (const std::string& k : reference->targets) known += (known.empty() ? "" : ", ") + k;
      return Error{options.reference + ": error: no rows for target '" + t.target +
                   "' (the reference has: " + known + ")"};
    }
  }
  if (reference->format == ReferenceFormat::kMaliocJson) rows = MergeVariants(rows);
  report.label = options.label.empty()
                     ? (reference->format == ReferenceFormat::kMaliocJson ? "Mali Offline Compiler"
                                                                          : "shader-db statistics")
                     : options.label;

  // Analyze each distinct shader once.
  std::map<std::string, std::unique_ptr<AnalyzedInput>> analyzed;
  size_t done = 0;
  for (const ReferenceRow& row : rows) {
    const std::string key = row.path + "\n" + StageName(row.stage) + "\n" + row.variant;
    if (analyzed.count(key)) continue;
    InputOptions input;
    input.stage = row.stage;
    if (reference->format == ReferenceFormat::kShaderDbCsv && !row.variant.empty()) {
      std::istringstream words(row.variant);
      for (std::string w; words >> w;) input.compile.defines.push_back({w, ""});
    }
    analyzed[key] = std::make_unique<AnalyzedInput>(AnalyzeInput(row.path, input));
    ++done;
    if (options.progress) options.progress(done, rows.size(), row.path);
  }

  // Groups: one per target and stage, in the order targets were given.
  std::map<std::string, ReferenceProfile> profiles;
  for (const DefaultTarget& t : targets) {
    auto profile = ProfileForTarget(t.target, reference->format, options.proxy);
    if (!profile) return Error{profile.error()};
    if (options.relaxed == "fp32") {
      profile->relaxed = {true, true, "chosen with --relaxed fp32"};
    } else if (options.relaxed == "model") {
      profile->relaxed = {};
    } else if (options.relaxed != "auto") {
      return Error{"--relaxed wants auto, fp32 or model, not '" + options.relaxed + "'"};
    }
    profiles[Lower(t.target)] = *profile;
    for (Stage stage : {Stage::kFragment, Stage::kVertex}) {
      bool any = false;
      for (const ReferenceRow& row : rows)
        any |= Lower(row.target) == Lower(t.target) && row.stage == stage;
      if (!any) continue;
      GroupReport g;
      g.target = t.target;
      g.stage = stage;
      g.why = t.why;
      g.profile = *profile;
      report.groups.push_back(g);
    }
  }
  for (const ReferenceRow& row : rows)
    if (row.stage != Stage::kFragment && row.stage != Stage::kVertex)
      report.notes.push_back(row.shader + ": " + StageName(row.stage) +
                             " shaders are not calibrated (only fragment and vertex stages)");

  std::map<std::string, size_t> missing_cycles;
  std::map<std::string, std::string> first_missing;
  for (const ReferenceRow& row : rows) {
    if (row.stage != Stage::kFragment && row.stage != Stage::kVertex) continue;
    const ReferenceProfile& profile = profiles[Lower(row.target)];
    ShaderResult s;
    s.shader = row.shader;
    s.path = row.path;
    s.set = row.set;
    s.variant = row.variant;
    s.target = row.target;
    for (const GroupReport& g : report.groups)
      if (Lower(g.target) == Lower(row.target)) s.target = g.target;
    s.stage = row.stage;
    s.line = row.line;
    s.held_out = holdout->HeldOut(row);
    s.ref_cycles = StatOr(row, profile.cycles);
    if (std::isfinite(s.ref_cycles) && s.ref_cycles <= 0) s.ref_cycles = kNaN;
    s.ref_registers = kNaN;
    if (!profile.registers.empty() && row.Stat(profile.registers.front().first)) {
      s.ref_registers = 0;
      for (const auto& [column, weight] : profile.registers)
        if (auto v = row.Stat(column)) s.ref_registers += weight * *v;
    }
    s.ref_complex = StatOr(row, profile.complex);
    s.ref_texture = StatOr(row, profile.texture);
    s.ref_occupancy = StatOr(row, profile.occupancy);
    if (std::isfinite(s.ref_occupancy)) s.ref_occupancy /= profile.occupancy_max;
    s.ref_spills = StatOr(row, profile.spills);
    const std::string key = row.path + "\n" + StageName(row.stage) + "\n" + row.variant;
    AnalyzedInput& input = *analyzed[key];
    if (input.status != InputStatus::kOk || !input.analysis) {
      s.error = input.diagnostics.empty() ? std::string("does not compile")
                                          : FormatDiagnostic(input.diagnostics.front());
    } else {
      ShaderAnalysis& a = *input.analysis;
      s.before = Measure(a, AsCompiled(*model, profile.relaxed), budget, profile);
      s.counts = StaticCounts(a);
      const PathCounts& counts = s.counts;
      const AluWork sum = counts.alu.Sum();
      s.simple_ops = sum.simple;
      s.fp16_share = sum.simple > 0 ? counts.alu[Precision::kFp16].simple / sum.simple : 0;
      s.dependent_fetches = counts.tex_dependent;
      s.cube_fetches = counts.tex_cube;
    }
    if (!std::isfinite(s.ref_cycles) && s.error.empty()) {
      ++missing_cycles[s.target];
      if (!first_missing.count(s.target))
        first_missing[s.target] = row.file + ":" + std::to_string(row.line);
    }
    report.shaders.push_back(s);
  }
  for (const auto& [target, count] : missing_cycles) {
    const ReferenceProfile& profile = profiles[Lower(target)];
    size_t rows_of_target = 0;
    for (const ShaderResult& s : report.shaders) rows_of_target += s.target == target;
    if (count == rows_of_target)
      return Error{first_missing[target] + ": error: no row of target '" + target +
                   "' has a positive '" + profile.cycles + "' value to compare cycles with"};
    report.notes.push_back(std::to_string(count) + " rows of " + target + " have no positive '" +
                           profile.cycles + "' value (first: " + first_missing[target] +
                           "); they are left out of the cycles");
  }

  // The fit, one stage at a time, on the training shaders only.
  GpuModel fitted = *model;
  if (options.fit) {
    for (Stage stage : {Stage::kFragment, Stage::kVertex}) {
      std::vector<FitSample> samples;
      const ReferenceProfile* profile = nullptr;
      size_t spilled = 0;
      for (const ShaderResult& s : report.shaders) {
        if (s.stage != stage || s.held_out || !s.error.empty()) continue;
        const ReferenceProfile& p = profiles[Lower(s.target)];
        if (profile && (p.measure != profile->measure || p.units != profile->units ||
                        p.relaxed.fp32_rate != profile->relaxed.fp32_rate ||
                        p.relaxed.full_registers != profile->relaxed.full_registers))
          return Error{"the targets of the " + std::string(StageName(stage)) +
                       " stage compare different quantities; calibrate them one at a time"};
        profile = &p;
        const std::string key = s.path + "\n" + StageName(s.stage) + "\n" + s.variant;
        FitSample sample;
        sample.analysis = analyzed[key]->analysis.get();
        sample.reference_cycles = std::isfinite(s.ref_cycles) ? s.ref_cycles : 0;
        if (!options.fit_spilling && std::isfinite(s.ref_spills) && s.ref_spills > 0 &&
            sample.reference_cycles > 0) {
          sample.reference_cycles = 0;
          ++spilled;
        }
        if (std::isfinite(s.ref_registers)) sample.reference_registers = s.ref_registers;
        samples.push_back(sample);
      }
      if (samples.empty() || !profile) continue;
      FitOptions fo;
      fo.measure = profile->measure;
      fo.units = profile->units;
      fo.only = options.fit_only;
      fo.relaxed = profile->relaxed;
      fo.min_exercising = options.min_shaders;
      if (spilled)
        report.notes.push_back(
            "fit, " + std::string(StageName(stage)) + " stage: " + std::to_string(spilled) +
            " training shaders the compiler spilled are left out of the cycle fit (the model has "
            "no spill cost; --fit-spilling keeps them)");
      StageFit fit = FitStage(fitted, stage, budget, samples, fo);
      fit.cycle_samples_spilled = spilled;
      StageOf(fitted, stage) = fit.stage;
      report.fits.push_back({stage, fit});
    }
    report.fitted = true;
  }
  for (ShaderResult& s : report.shaders) {
    if (!s.error.empty()) continue;
    const std::string key = s.path + "\n" + StageName(s.stage) + "\n" + s.variant;
    const ReferenceProfile& profile = profiles[Lower(s.target)];
    s.after = report.fitted ? Measure(*analyzed[key]->analysis, AsCompiled(fitted, profile.relaxed),
                                      budget, profile)
                            : s.before;
  }

  for (GroupReport& g : report.groups) {
    std::vector<const ShaderResult*> train, held;
    for (const ShaderResult& s : report.shaders) {
      if (s.target != g.target || s.stage != g.stage) continue;
      if (!s.error.empty()) ++g.failed;
      (s.held_out ? held : train).push_back(&s);
    }
    g.train = train.size();
    g.held_out = held.size();
    g.before_train = Summarize(train, false);
    g.before_held_out = Summarize(held, false);
    g.after_train = Summarize(train, true);
    g.after_held_out = Summarize(held, true);
  }

  if (report.fitted) {
    bool changed = false;
    for (const auto& [stage, fit] : report.fits)
      changed |= !fit.changed.empty() || !fit.derived.empty();
    if (changed) {
      auto document = BuildModelDocument(report, *model);
      if (!document) return Error{document.error()};
      report.model_document = *document;
    }
  }
  return report;
}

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
  j["groups"] = Json::array();
  for (const GroupReport& g : report.groups) {
    Json group;
    group["target"] = g.target;
    group["stage"] = StageName(g.stage);
    group["why"] = g.why;
    Json proxies;
    proxies["cycles"] = {{"column", g.profile.cycles},
                         {"compared_with", CyclesMeasureName(g.profile.measure)},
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
    group["shaders"] = {{"train", g.train}, {"held_out", g.held_out}, {"failed", g.failed}};
    group["before"] = {{"train", SummaryJson(g.before_train)},
                       {"held_out", SummaryJson(g.before_held_out)}};
    if (report.fitted)
      group["after"] = {{"train", SummaryJson(g.after_train)},
                        {"held_out", SummaryJson(g.after_held_out)}};
    Json worst_list = Json::array();
    for (const ShaderResult* s : Worst(report, g, worst)) {
      const ModelNumbers& n = report.fitted ? s->after : s->before;
      worst_list.push_back({{"shader", s->shader},
                            {"held_out", s->held_out},
                            {"reference_cycles", Number(s->ref_cycles)},
                            {"model_cycles", Number(n.cycles)},
                            {"rel_error", Number(RelativeError(n.cycles, s->ref_cycles))},
                            {"hints", Hints(*s)}});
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
    if (!s.error.empty()) {
      row["error"] = s.error;
    } else {
      row["reference"] = {
          {"cycles", Number(s.ref_cycles)},       {"registers", Number(s.ref_registers)},
          {"complex", Number(s.ref_complex)},     {"texture", Number(s.ref_texture)},
          {"occupancy", Number(s.ref_occupancy)}, {"spills", Number(s.ref_spills)}};
      row["profile"] = CountsJson(s.counts);
      row["before"] = NumbersJson(s.before);
      if (report.fitted) row["after"] = NumbersJson(s.after);
    }
    j["shaders"].push_back(row);
  }
  j["notes"] = report.notes;
  return j;
}

std::string CalibrationText(const CalibrationReport& report, size_t worst) {
  std::ostringstream out;
  out << "calibrating " << report.gpu_id << " (" << report.gpu_name << ") against "
      << report.reference_file << " [" << report.label << "]\n";
  out << "held out: " << report.holdout << "\n";
  if (report.skipped_rows) out << "skipped: " << report.skipped_rows << " rows not ok\n";
  auto line = [&](const std::string& name, const Agreement& train, const Agreement& held) {
    char buffer[256];
    std::snprintf(buffer, sizeof buffer, "  %-18s %4zu %7s %8s %7s    %4zu %7s %8s %7s\n",
                  name.c_str(), train.count, Fixed(train.spearman, 3).c_str(),
                  Percent(train.median_rel_error).c_str(), Fixed(train.median_ratio, 2).c_str(),
                  held.count, Fixed(held.spearman, 3).c_str(),
                  Percent(held.median_rel_error).c_str(), Fixed(held.median_ratio, 2).c_str());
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
        out << " " << (weight == 1 ? "" : Short(weight) + "*") << column;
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
    for (const ShaderResult* s : Worst(report, g, worst)) {
      const ModelNumbers& n = report.fitted ? s->after : s->before;
      out << "    " << s->shader << (s->held_out ? " (held out)" : "") << ": reference "
          << Short(s->ref_cycles) << ", tierlint " << Fixed(n.cycles, 1) << " ("
          << Percent(RelativeError(n.cycles, s->ref_cycles)) << " off; alu " << Fixed(n.alu, 1)
          << ", tex " << Fixed(n.tex, 1) << ")";
      const std::vector<std::string> hints = Hints(*s);
      for (size_t i = 0; i < hints.size(); ++i) out << (i ? "; " : " - ") << hints[i];
      out << "\n";
    }
  }
  for (const auto& [stage, fit] : report.fits) {
    out << "\nfit, " << StageName(stage) << " stage: mean |ln(model/reference)| of cycles "
        << Fixed(fit.cycles_objective_before, 3) << " -> " << Fixed(fit.cycles_objective_after, 3)
        << " on " << fit.cycle_samples << " training shaders";
    if (fit.register_samples)
      out << ", of registers " << Fixed(fit.registers_objective_before, 3) << " -> "
          << Fixed(fit.registers_objective_after, 3);
    out << "\n";
    if (fit.changed.empty()) out << "  nothing changed\n";
    for (const FittedValue& v : fit.derived)
      out << "  " << v.key << ": " << Short(v.before) << " -> " << Short(v.after)
          << " (derived: not observable, keeps its ratio to simple_per_cycle)\n";
    for (const FittedValue& v : fit.changed) {
      out << "  " << v.key << ": "
          << (v.after_text.empty() ? Short(v.before) + " -> " + Short(v.after)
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
