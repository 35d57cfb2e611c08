#include "calibration/runner.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <sstream>

#include "calibration/model_writer.h"
#include "driver/inputs.h"

namespace tierlint {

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

StageModel& StageOf(GpuModel& model, Stage stage) {
  return stage == Stage::kVertex ? model.vertex : model.fragment;
}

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
  // The complex ops the model issues (gpus[].instructions.complex).
  n.complex = ComplexOps(counts.alu, stage);
  n.texture = profile.family == "malioc" ? n.tex : counts.tex_total;
  return n;
}

// The rows of `targets` in `reference`; an error naming the file when a target
// has none. malioc's variants of one shader are merged into one row.
Result<std::vector<ReferenceRow>> RowsOfTargets(const ReferenceData& reference,
                                                const std::vector<CalibrationTarget>& targets) {
  std::vector<ReferenceRow> rows;
  for (const CalibrationTarget& t : targets) {
    bool found = false;
    for (const ReferenceRow& row : reference.rows)
      if (Lower(row.target) == Lower(t.target)) {
        rows.push_back(row);
        found = true;
      }
    if (!found) {
      std::string known;
      for (const std::string& k : reference.targets) known += (known.empty() ? "" : ", ") + k;
      return Error{reference.file + ": error: no rows for target '" + t.target +
                   "' (the reference has: " + known + ")"};
    }
  }
  if (reference.format == ReferenceFormat::kMaliocJson) rows = MergeVariants(rows);
  return rows;
}

// One factor per group, each the median of reference / quantity over the
// training shaders: the factor that minimizes the mean |ln(f * x / ref)|, the
// fit's own objective, so neither the model nor the baseline gets a better fit.
struct CountFactors {
  double baseline = kNaN, before = kNaN, after = kNaN;
};

CountFactors FitCountFactors(const std::vector<const ShaderResult*>& train) {
  std::vector<double> baseline, before, after;
  for (const ShaderResult* s : train) {
    if (!s->error.empty() || !std::isfinite(s->ref_cycles)) continue;
    if (s->op_count > 0) baseline.push_back(s->ref_cycles / s->op_count);
    if (s->before.cycles > 0) before.push_back(s->ref_cycles / s->before.cycles);
    if (s->after.cycles > 0) after.push_back(s->ref_cycles / s->after.cycles);
  }
  return {Median(baseline), Median(before), Median(after)};
}

QuantitySummary Summarize(const std::vector<const ShaderResult*>& shaders, bool after,
                          const CountFactors& factors) {
  QuantitySummary q;
  std::vector<double> m[5], r[5];
  std::vector<double> scaled, baseline, cycles_reference;
  const double model_factor = after ? factors.after : factors.before;
  for (const ShaderResult* s : shaders) {
    if (!s->error.empty()) continue;
    const ModelNumbers& n = after ? s->after : s->before;
    if (std::isfinite(s->ref_cycles) && std::isfinite(n.cycles) && std::isfinite(model_factor) &&
        std::isfinite(factors.baseline)) {
      scaled.push_back(n.cycles * model_factor);
      baseline.push_back(s->op_count * factors.baseline);
      cycles_reference.push_back(s->ref_cycles);
    }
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
  q.scaled_cycles = Compare(scaled, cycles_reference);
  q.baseline_cycles = Compare(baseline, cycles_reference);
  return q;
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
  std::vector<CalibrationTarget> targets;
  for (const std::string& t : options.targets) targets.push_back({t, "chosen with --target"});
  if (targets.empty() && reference->format == ReferenceFormat::kMaliocJson) {
    for (const std::string& t : reference->targets)
      if (Lower(t) == model->id || (reference->targets.size() == 1))
        targets.push_back({t, "the report's core"});
  } else if (targets.empty()) {
    targets = model->calibration_targets;
    // An override file (--models) without a "calibration" entry, such as one
    // an earlier --fit --out wrote, keeps the bundled model's targets.
    if (targets.empty() && !options.models_dir.empty())
      if (auto bundled = LoadModels(""))
        if (const GpuModel* same = bundled->Find(model->id)) targets = same->calibration_targets;
  }
  if (targets.empty()) {
    std::string known;
    for (const std::string& t : reference->targets) known += (known.empty() ? "" : ", ") + t;
    return Error{"no reference target is known to fit '" + model->id +
                 "'; pass --target (the reference has: " + known + ")"};
  }
  auto rows = RowsOfTargets(*reference, targets);
  if (!rows) return Error{rows.error()};
  // The --check-on references' rows follow the main reference's; `apart_from`
  // is where they start.
  const size_t apart_from = rows->size();
  std::vector<std::string> apart_sets;
  for (const std::string& file : options.check_on) {
    auto other = ReadReference(file);
    if (!other) return Error{other.error()};
    if (other->format != reference->format)
      return Error{file + ": error: --check-on wants a reference of the same format as --against " +
                   options.reference};
    auto other_rows = RowsOfTargets(*other, targets);
    if (!other_rows) return Error{other_rows.error()};
    for (const ReferenceRow& row : *other_rows) {
      const std::string set = row.set.empty() ? std::string("apart") : row.set;
      if (std::find(apart_sets.begin(), apart_sets.end(), set) == apart_sets.end())
        apart_sets.push_back(set);
    }
    rows->insert(rows->end(), other_rows->begin(), other_rows->end());
    report.apart_files.push_back(file);
  }
  for (const std::string& set : apart_sets)
    report.apart_label += (report.apart_label.empty() ? "" : "+") + set;
  report.label = options.label.empty()
                     ? (reference->format == ReferenceFormat::kMaliocJson ? "Mali Offline Compiler"
                                                                          : "shader-db statistics")
                     : options.label;

  // Analyze each distinct shader once.
  std::map<std::string, std::unique_ptr<AnalyzedInput>> analyzed;
  size_t done = 0;
  for (const ReferenceRow& row : *rows) {
    const std::string key = row.path + "\n" + StageName(row.stage) + "\n" + row.variant;
    if (analyzed.count(key)) continue;
    InputOptions input;
    input.stage = row.stage;
    // `#include <x.glsl>` searches only -I folders; a reference row has none,
    // and the oracle's runner (bench/reference-compilers/run.py) compiled the
    // corpus with the shader's own folder there (gltf-sample-viewer).
    input.compile.include_dirs.push_back(std::filesystem::path(row.path).parent_path().string());
    if (reference->format == ReferenceFormat::kShaderDbCsv && !row.variant.empty()) {
      std::istringstream words(row.variant);
      // NAME=VALUE as run.py writes a variant's -D list; NAME alone defines it empty.
      for (std::string w; words >> w;) {
        const size_t eq = w.find('=');
        input.compile.defines.push_back(
            {w.substr(0, eq), eq == std::string::npos ? "" : w.substr(eq + 1)});
      }
    }
    analyzed[key] = std::make_unique<AnalyzedInput>(AnalyzeInput(row.path, input));
    ++done;
    if (options.progress) options.progress(done, rows->size(), row.path);
  }

  // Groups: one per target and stage, in the order targets were given.
  std::map<std::string, ReferenceProfile> profiles;
  for (const CalibrationTarget& t : targets) {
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
      for (const ReferenceRow& row : *rows)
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
  for (const ReferenceRow& row : *rows)
    if (row.stage != Stage::kFragment && row.stage != Stage::kVertex)
      report.notes.push_back(row.shader + ": " + StageName(row.stage) +
                             " shaders are not calibrated (only fragment and vertex stages)");

  std::map<std::string, size_t> missing_cycles;
  std::map<std::string, std::string> first_missing;
  for (size_t index = 0; index < rows->size(); ++index) {
    const ReferenceRow& row = (*rows)[index];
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
    s.apart = index >= apart_from;
    s.held_out = !s.apart && holdout->HeldOut(row);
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
      s.op_count = sum.simple + sum.complex_total() + counts.tex_total;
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
        if (s.stage != stage || s.held_out || s.apart || !s.error.empty()) continue;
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
    std::vector<const ShaderResult*> train, held, apart;
    for (const ShaderResult& s : report.shaders) {
      if (s.target != g.target || s.stage != g.stage) continue;
      if (!s.error.empty()) ++g.failed;
      (s.apart ? apart : s.held_out ? held : train).push_back(&s);
    }
    g.train = train.size();
    g.held_out = held.size();
    g.apart = apart.size();
    const CountFactors factors = FitCountFactors(train);
    g.baseline_factor = factors.baseline;
    g.before_factor = factors.before;
    g.after_factor = factors.after;
    g.before_train = Summarize(train, false, factors);
    g.before_held_out = Summarize(held, false, factors);
    g.before_apart = Summarize(apart, false, factors);
    g.after_train = Summarize(train, true, factors);
    g.after_held_out = Summarize(held, true, factors);
    g.after_apart = Summarize(apart, true, factors);
  }

  if (report.fitted) {
    bool changed = false;
    for (const auto& [stage, fit] : report.fits)
      changed |= !fit.changed.empty() || !fit.derived.empty();
    if (changed) {
      auto document = FittedModelDocument(report, *model);
      if (!document) return Error{document.error()};
      report.model_document = *document;
    }
  }
  return report;
}

}  // namespace tierlint
