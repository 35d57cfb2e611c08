#include "calibration/fit.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace tierlint {

PipeCycles StaticPipeCycles(ShaderAnalysis& analysis, const StageModel& stage) {
  const ControlFlow& cfg = analysis.control_flow();
  PipeCycles sum;
  sum.overlap = stage.pipe_overlap.value;
  // Every block once, a loop the front end left rolled too: the compiler's
  // static count has its body once, whatever its trip count (multiplying it
  // out made raylib's 20,000-iteration Mandelbrot loop 18,000x high).
  for (uint32_t b = 0; b < cfg.block_count(); ++b) {
    const PipeCycles c = BlockCycles(analysis, b, stage);
    sum.alu += c.alu;
    sum.alu_simple += c.alu_simple;
    sum.alu_complex += c.alu_complex;
    sum.tex += c.tex;
    sum.varying += c.varying;
  }
  return sum;
}

double PredictCycles(ShaderAnalysis& analysis, const StageModel& stage, CyclesMeasure measure,
                     CycleUnits units) {
  // A per-thread count (shader-db) is compared with the model's instructions
  // directly, in the unit the model's translation gives them; a per-core one
  // (malioc) with its cycles.
  if (units == CycleUnits::kPerThread) return StaticInstructions(analysis, stage);
  const PipeCycles c = StaticPipeCycles(analysis, stage);
  return measure == CyclesMeasure::kEstimate ? c.estimated() : c.alu;
}

PathCounts StaticCounts(ShaderAnalysis& analysis) {
  return analysis.op_counts().Sum(std::vector<double>(analysis.control_flow().block_count(), 1.0));
}

StageModel AsCompiled(const StageModel& stage, const RelaxedPrecision& relaxed) {
  StageModel s = stage;
  if (relaxed.fp32_rate) s.alu.fp16_simple_per_cycle.value = s.alu.simple_per_cycle.value;
  if (relaxed.full_registers) s.registers.fp16_per_register.value = 1;
  return s;
}

GpuModel AsCompiled(const GpuModel& model, const RelaxedPrecision& relaxed) {
  GpuModel m = model;
  m.fragment = AsCompiled(m.fragment, relaxed);
  m.vertex = AsCompiled(m.vertex, relaxed);
  if (m.compute) m.compute = AsCompiled(*m.compute, relaxed);
  return m;
}

double PredictRegisters(ShaderAnalysis& analysis, const GpuModel& model, const TierBudget& budget) {
  const GpuScore score = ScoreOnModel(analysis, model, budget);
  return std::min(score.registers, score.register_file);
}

namespace {

enum class Kind { kChoice, kRate, kCycles, kMultiplier, kFraction, kCount, kSlots };

// One number (or, for complex_issue, one documented choice) the fit may move.
struct Param {
  std::string key, pointer;
  Kind kind;
  bool registers = false;  // judged on the register objective
  std::function<double(const StageModel&)> read;
  std::function<void(StageModel&, double)> write;
};

Param SourcedParam(const std::string& key, Kind kind, bool registers,
                   const std::function<Sourced&(StageModel&)>& get) {
  std::string pointer = "/" + key;
  std::replace(pointer.begin(), pointer.end(), '.', '/');
  return {key,
          pointer,
          kind,
          registers,
          [get](const StageModel& s) { return get(const_cast<StageModel&>(s)).value; },
          [get](StageModel& s, double v) { get(s).value = v; }};
}

std::vector<Param> Params() {
  std::vector<Param> p;
  // The structure first, so that the numbers adapt to it: 1 = shared, 0 = parallel.
  p.push_back(
      {"alu.complex_issue", "/alu/complex_issue", Kind::kChoice, false,
       [](const StageModel& s) { return s.alu.complex_issue == ComplexIssue::kShared ? 1.0 : 0.0; },
       [](StageModel& s, double v) {
         s.alu.complex_issue = v > 0.5 ? ComplexIssue::kShared : ComplexIssue::kParallel;
       }});
  p.push_back(SourcedParam("alu.simple_per_cycle", Kind::kRate, false,
                           [](StageModel& s) -> Sourced& { return s.alu.simple_per_cycle; }));
  p.push_back(SourcedParam("alu.fp16_simple_per_cycle", Kind::kRate, false,
                           [](StageModel& s) -> Sourced& { return s.alu.fp16_simple_per_cycle; }));
  for (size_t k = 0; k < kComplexOpCount; ++k)
    p.push_back(SourcedParam(
        std::string("alu.complex_cycles.") + ComplexOpName(static_cast<ComplexOp>(k)),
        Kind::kCycles, false, [k](StageModel& s) -> Sourced& { return s.alu.complex_cycles[k]; }));
  p.push_back(
      SourcedParam("texture.dependent_multiplier", Kind::kMultiplier, false,
                   [](StageModel& s) -> Sourced& { return s.texture.dependent_multiplier; }));
  p.push_back(SourcedParam("texture.cube_multiplier", Kind::kMultiplier, false,
                           [](StageModel& s) -> Sourced& { return s.texture.cube_multiplier; }));
  p.push_back(
      SourcedParam("texture.trilinear_multiplier", Kind::kMultiplier, false,
                   [](StageModel& s) -> Sourced& { return s.texture.trilinear_multiplier; }));
  p.push_back(
      SourcedParam("texture.nonconstant_lod_multiplier", Kind::kMultiplier, false,
                   [](StageModel& s) -> Sourced& { return s.texture.nonconstant_lod_multiplier; }));
  p.push_back(
      SourcedParam("texture.cube_lod_multiplier", Kind::kMultiplier, false,
                   [](StageModel& s) -> Sourced& { return s.texture.cube_lod_multiplier; }));
  // Additive issue slots, from 0: fitted on a grid of their own (Candidates).
  p.push_back(SourcedParam("alu.per_shader_slots", Kind::kSlots, false,
                           [](StageModel& s) -> Sourced& { return s.alu.per_shader_slots; }));
  p.push_back(SourcedParam("alu.indexed_uniform_slots", Kind::kSlots, false,
                           [](StageModel& s) -> Sourced& { return s.alu.indexed_uniform_slots; }));
  p.push_back(SourcedParam("alu.complex_issue_slots", Kind::kSlots, false,
                           [](StageModel& s) -> Sourced& { return s.alu.complex_issue_slots; }));
  p.push_back(
      SourcedParam("texture.alu_slots_per_fetch", Kind::kSlots, false,
                   [](StageModel& s) -> Sourced& { return s.texture.alu_slots_per_fetch; }));
  p.push_back(SourcedParam("alu.single_lane_per_cycle", Kind::kRate, false,
                           [](StageModel& s) -> Sourced& { return s.alu.single_lane_per_cycle; }));
  p.push_back(SourcedParam("pipe_overlap", Kind::kFraction, false,
                           [](StageModel& s) -> Sourced& { return s.pipe_overlap; }));
  p.push_back(
      SourcedParam("registers.fp16_per_register", Kind::kCount, true,
                   [](StageModel& s) -> Sourced& { return s.registers.fp16_per_register; }));
  return p;
}

// Bounds within the schema's, narrowed to physically meaningful values (a
// dependent fetch is not cheaper than a direct one).
std::pair<double, double> Bounds(Kind kind) {
  switch (kind) {
    case Kind::kChoice:
      return {0, 1};
    case Kind::kRate:
      return {1.0 / 64, 4096};
    case Kind::kCycles:
      return {0.1, 256};
    case Kind::kMultiplier:
      return {1, 64};
    case Kind::kFraction:
      return {0, 1};
    case Kind::kCount:
      return {1, 4};
    case Kind::kSlots:
      return {0, 64};
  }
  return {0, 1};
}

// Where a number may go: the schema's bounds, `max_factor` around the
// documented value, and FP16 never slower than FP32 on pipes that have both
// (fp16_star / fp32_fp16 say FP16 is at least as fast).
std::pair<double, double> Limits(const Param& p, const StageModel& current, double start,
                                 double max_factor, bool relaxed_fp32_rate) {
  auto [lo, hi] = Bounds(p.kind);
  if (p.kind != Kind::kFraction && p.kind != Kind::kCount && p.kind != Kind::kChoice &&
      p.kind != Kind::kSlots && start > 0) {
    lo = std::max(lo, start / max_factor);
    hi = std::min(hi, start * max_factor);
  }
  const PrecisionMode mode = current.precision.mode;
  if (!relaxed_fp32_rate &&
      (mode == PrecisionMode::kFp16Star || mode == PrecisionMode::kFp32Fp16)) {
    if (p.key == "alu.fp16_simple_per_cycle") lo = std::max(lo, current.alu.simple_per_cycle.value);
    if (p.key == "alu.simple_per_cycle") hi = std::min(hi, current.alu.fp16_simple_per_cycle.value);
  }
  return {lo, std::max(lo, hi)};
}

std::vector<double> Candidates(const Param& p, const StageModel& current, double start,
                               double max_factor, bool relaxed_fp32_rate) {
  std::vector<double> out;
  if (p.kind == Kind::kChoice) return {0, 1};
  if (p.kind == Kind::kFraction) {
    for (int i = 0; i <= 20; ++i) out.push_back(i * 0.05);
    return out;
  }
  if (p.kind == Kind::kCount) return {1, 2, 4};
  // Slots add to every shader rather than scale its cost: half slots up to 4
  // (a fetch's share of a bundle), whole ones beyond, up to the schema's 64.
  if (p.kind == Kind::kSlots) {
    for (int half = 0; half <= 8; ++half) out.push_back(half * 0.5);
    for (int slots = 5; slots <= 16; ++slots) out.push_back(slots);
    for (int slots = 18; slots <= 64; slots += 2) out.push_back(slots);
    return out;
  }
  const auto [lo, hi] = Limits(p, current, start, max_factor, relaxed_fp32_rate);
  const double value = p.read(current);
  for (int k = -8; k <= 8; ++k) out.push_back(std::clamp(value * std::pow(2.0, k / 4.0), lo, hi));
  return out;
}

double RoundForHumans(Kind kind, double v) {
  if (kind == Kind::kChoice || kind == Kind::kCount) return std::round(v);
  if (kind == Kind::kFraction) return std::round(v * 20) / 20;
  if (v <= 0) return v;
  const double magnitude = std::pow(10.0, std::floor(std::log10(v)) - 1);  // two digits
  return std::round(v / magnitude) * magnitude;
}

double LogError(double model, double reference) {
  return std::fabs(std::log(std::max(model, 1e-6) / reference));
}

class Objective {
 public:
  Objective(const GpuModel& model, Stage stage, const TierBudget& budget,
            const std::vector<FitSample>& samples, const FitOptions& options)
      : model_(model), stage_(stage), budget_(budget), samples_(samples), options_(options) {}

  bool HasReference(size_t i, bool registers) const {
    const FitSample& s = samples_[i];
    return registers ? s.reference_registers && *s.reference_registers > 0 : s.reference_cycles > 0;
  }
  double Predict(size_t i, bool registers, const StageModel& candidate) {
    const StageModel s = AsCompiled(candidate, options_.relaxed);
    if (!registers)
      return PredictCycles(*samples_[i].analysis, s, options_.measure, options_.units);
    (stage_ == Stage::kVertex ? model_.vertex : model_.fragment) = s;
    return PredictRegisters(*samples_[i].analysis, model_, budget_);
  }
  double Of(bool registers, const StageModel& s) {
    double sum = 0;
    size_t n = 0;
    for (size_t i = 0; i < samples_.size(); ++i) {
      if (!HasReference(i, registers)) continue;
      const FitSample& sample = samples_[i];
      sum += LogError(Predict(i, registers, s),
                      registers ? *sample.reference_registers : sample.reference_cycles);
      ++n;
    }
    return n ? sum / n : 0;
  }
  double Of(const Param& p, const StageModel& s) { return Of(p.registers, s); }
  size_t Count(bool registers) const {
    size_t n = 0;
    for (size_t i = 0; i < samples_.size(); ++i) n += HasReference(i, registers);
    return n;
  }
  size_t size() const { return samples_.size(); }

 private:
  GpuModel model_;  // a copy whose stage is replaced by the candidate
  Stage stage_;
  const TierBudget& budget_;
  const std::vector<FitSample>& samples_;
  const FitOptions& options_;
};

}  // namespace

std::vector<std::string> FitParameterKeys() {
  std::vector<std::string> keys;
  for (const Param& p : Params()) keys.push_back(p.key);
  return keys;
}

StageFit FitStage(const GpuModel& model, Stage stage, const TierBudget& budget,
                  const std::vector<FitSample>& samples, const FitOptions& options) {
  StageFit fit;
  const StageModel& start = model.stage(stage);
  fit.stage = start;
  Objective objective(model, stage, budget, samples, options);
  fit.cycle_samples = objective.Count(false);
  fit.register_samples = objective.Count(true);
  fit.cycles_objective_before = objective.Of(false, start);
  fit.registers_objective_before = objective.Of(true, start);

  const std::vector<Param> all = Params();
  auto find = [&](const std::string& key) -> const Param& {
    for (const Param& p : all)
      if (p.key == key) return p;
    return all.front();
  };
  // Ties: a rate the precision mode gives no work of its own follows the one
  // it does, when the two were equal to begin with (the files say "equal to
  // simple_per_cycle" there).
  std::map<std::string, std::vector<std::string>> ties;
  const bool rates_equal =
      start.alu.simple_per_cycle.value == start.alu.fp16_simple_per_cycle.value;
  const PrecisionMode mode = start.precision.mode;
  if (rates_equal && (mode == PrecisionMode::kFp32 || mode == PrecisionMode::kFp20))
    ties["alu.simple_per_cycle"] = {"alu.fp16_simple_per_cycle"};
  if (rates_equal && mode == PrecisionMode::kFp16Only)
    ties["alu.fp16_simple_per_cycle"] = {"alu.simple_per_cycle"};
  auto set = [&](StageModel& s, const Param& p, double v) {
    p.write(s, v);
    for (const std::string& t : ties[p.key]) find(t).write(s, v);
  };

  // A number is fitted when enough training shaders exercise it: their
  // compared quantity moves by 2% or more when the number is doubled or
  // halved (a choice: flipped; a fraction: moved by 0.25; slots: by 2).
  auto exercising = [&](const Param& p) {
    std::vector<StageModel> probes;
    const double v = p.read(start);
    if (p.kind == Kind::kChoice) {
      probes.push_back(start);
      set(probes.back(), p, 1 - v);
    } else if (p.kind == Kind::kFraction) {
      for (double d : {-0.25, 0.25}) {
        probes.push_back(start);
        set(probes.back(), p, std::clamp(v + d, 0.0, 1.0));
      }
    } else if (p.kind == Kind::kSlots) {
      for (double d : {-2.0, 2.0}) {
        probes.push_back(start);
        set(probes.back(), p, std::max(v + d, 0.0));
      }
    } else {
      for (double f : {0.5, 2.0}) {
        probes.push_back(start);
        set(probes.back(), p, v * f);
      }
    }
    size_t n = 0;
    for (size_t i = 0; i < samples.size(); ++i) {
      if (!objective.HasReference(i, p.registers)) continue;
      const double base = objective.Predict(i, p.registers, start);
      double moved = 0;
      for (const StageModel& probe : probes)
        moved = std::max(moved, std::fabs(objective.Predict(i, p.registers, probe) - base) /
                                    std::max(base, 1e-9));
      if (moved >= 0.02) ++n;
    }
    return n;
  };

  std::vector<const Param*> active;
  std::map<std::string, size_t> exercised;
  for (const Param& p : all) {
    if (!options.only.empty() &&
        std::find(options.only.begin(), options.only.end(), p.key) == options.only.end())
      continue;
    std::string leader;
    for (const auto& [l, followers] : ties)
      if (std::find(followers.begin(), followers.end(), p.key) != followers.end()) leader = l;
    if (!leader.empty()) {
      fit.skipped.push_back({p.key, "follows " + leader + " (equal before, and the precision " +
                                        "mode gives it no work of its own)"});
      continue;
    }
    if ((options.relaxed.fp32_rate && p.key == "alu.fp16_simple_per_cycle") ||
        (options.relaxed.full_registers && p.key == "registers.fp16_per_register")) {
      fit.skipped.push_back({p.key,
                             "not observable: the reference compiler runs relaxed "
                             "precision as highp on this target"});
      continue;
    }
    const size_t n = exercising(p);
    const size_t available = objective.Count(p.registers);
    const size_t needed = std::max(options.min_exercising, (available + 9) / 10);
    if (n < needed) {
      std::ostringstream why;
      if (n == 0 && available > 0)
        why << "does not change the compared quantity ("
            << (p.registers ? "registers" : ComparedQuantityName(options.measure, options.units))
            << ") on any training shader";
      else
        why << n << " training shader" << (n == 1 ? " exercises" : "s exercise") << " it ("
            << needed
            << " needed: a shader exercises a number when doubling or halving it moves the "
            << "compared quantity by 2% or more)";
      fit.skipped.push_back({p.key, why.str()});
      continue;
    }
    exercised[p.key] = n;
    active.push_back(&p);
  }

  // Coordinate descent on the grid over the numbers, from `from`; then
  // rounding, and undoing changes that do not pay for themselves.
  std::vector<const Param*> numbers;
  const Param* choice = nullptr;
  for (const Param* p : active) {
    if (p->kind == Kind::kChoice)
      choice = p;
    else
      numbers.push_back(p);
  }
  auto descend = [&](StageModel current) {
    for (int sweep = 0; sweep < 8; ++sweep) {
      bool moved = false;
      for (const Param* p : numbers) {
        const double value = p->read(current);
        double best_value = value, best = objective.Of(*p, current);
        for (double candidate : Candidates(*p, current, p->read(start), options.max_factor,
                                           options.relaxed.fp32_rate)) {
          StageModel trial = current;
          set(trial, *p, candidate);
          const double o = objective.Of(*p, trial);
          if (o < best - 1e-12) {
            best = o;
            best_value = candidate;
          }
        }
        if (best_value != value) {
          set(current, *p, best_value);
          moved = true;
        }
      }
      if (!moved) break;
    }
    for (const Param* p : numbers) set(current, *p, RoundForHumans(p->kind, p->read(current)));
    for (auto it = numbers.rbegin(); it != numbers.rend(); ++it) {
      const Param* p = *it;
      const double original = p->read(start);
      if (p->read(current) == original) continue;
      const double with = objective.Of(*p, current);
      StageModel reverted = current;
      set(reverted, *p, original);
      if (objective.Of(*p, reverted) <= with * (1 + options.min_gain) + 1e-12) current = reverted;
    }
    return current;
  };
  StageModel current = descend(start);
  // A documented choice is decided by fitting the numbers under each of its
  // values (a greedy flip first would strand the numbers); the other value
  // wins only by min_gain.
  if (choice) {
    StageModel flipped = start;
    set(flipped, *choice, 1 - choice->read(start));
    flipped = descend(flipped);
    if (objective.Of(*choice, flipped) <
        objective.Of(*choice, current) * (1 - options.min_gain) - 1e-12)
      current = flipped;
  }
  for (const Param* p : active) {
    const double after = p->read(current), before = p->read(start);
    if (after == before) continue;
    FittedValue v;
    v.key = p->key;
    v.pointer = p->pointer;
    v.before = before;
    v.after = after;
    if (p->kind == Kind::kChoice) {
      v.before_text = before > 0.5 ? "shared" : "parallel";
      v.after_text = after > 0.5 ? "shared" : "parallel";
    }
    v.tied = ties[p->key];
    v.exercising = exercised[p->key];
    fit.changed.push_back(v);
  }
  // An FP16 rate the reference cannot see keeps its documented ratio to the
  // FP32 rate.
  const double simple_before = start.alu.simple_per_cycle.value;
  const double simple_after = current.alu.simple_per_cycle.value;
  if (options.relaxed.fp32_rate && simple_after != simple_before && simple_before > 0 &&
      (mode == PrecisionMode::kFp16Star || mode == PrecisionMode::kFp32Fp16)) {
    FittedValue v;
    v.key = "alu.fp16_simple_per_cycle";
    v.pointer = "/alu/fp16_simple_per_cycle";
    v.before = start.alu.fp16_simple_per_cycle.value;
    v.after = RoundForHumans(Kind::kRate, v.before * simple_after / simple_before);
    current.alu.fp16_simple_per_cycle.value = v.after;
    fit.derived.push_back(v);
  }
  fit.stage = current;
  fit.cycles_objective_after = objective.Of(false, current);
  fit.registers_objective_after = objective.Of(true, current);
  return fit;
}

}  // namespace tierlint
