#include "models/model_docs.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>
#include <vector>

#include "core/json.h"

namespace tierlint {

namespace {

// The hand-written parts of the page, by section.
struct Prose {
  std::string header, overview;
  struct Model {
    std::string heading_suffix;  // "design card"
    std::string text;
  };
  std::map<std::string, Model> models;
};

std::string TrimBlankLines(const std::string& text) {
  const size_t begin = text.find_first_not_of('\n');
  if (begin == std::string::npos) return "";
  const size_t end = text.find_last_not_of('\n');
  return text.substr(begin, end - begin + 1) + "\n";
}

Result<Prose> ParseProse(const std::string& text, const std::string& file, const ModelSet& models) {
  static const std::string kOpen = "<!-- section: ", kClose = " -->";
  Prose prose;
  std::string* current = nullptr;   // nullptr: the editors' preamble
  std::map<std::string, int> seen;  // section -> line of its marker
  std::istringstream lines(text);
  int number = 0;
  for (std::string line; std::getline(lines, line);) {
    ++number;
    const bool marker = line.rfind(kOpen, 0) == 0 && line.size() >= kOpen.size() + kClose.size() &&
                        line.compare(line.size() - kClose.size(), kClose.size(), kClose) == 0;
    if (!marker) {
      if (current) *current += line + "\n";
      continue;
    }
    const std::string where = file + ":" + std::to_string(number) + ": error: ";
    std::string name = line.substr(kOpen.size(), line.size() - kOpen.size() - kClose.size());
    std::string suffix;
    if (const size_t open = name.find(" ("); open != std::string::npos && name.back() == ')') {
      suffix = name.substr(open + 2, name.size() - open - 3);
      name = name.substr(0, open);
    }
    if (seen.count(name))
      return Error{where + "section '" + name + "' is given twice (first at line " +
                   std::to_string(seen[name]) + ")"};
    seen[name] = number;
    if (name == "header" && suffix.empty()) {
      current = &prose.header;
    } else if (name == "overview" && suffix.empty()) {
      current = &prose.overview;
    } else if (name.rfind("model ", 0) == 0) {
      const std::string id = name.substr(6);
      if (!models.Find(id))
        return Error{where + "section for the unknown model '" + id + "' (no gpu_models/" + id +
                     ".json)"};
      prose.models[id].heading_suffix = suffix;
      current = &prose.models[id].text;
    } else {
      return Error{where + "unknown section '" + name +
                   "' (known: header, overview, model ID, model ID (SUFFIX))"};
    }
  }
  return prose;
}

std::string Num(double value) { return Number(value).dump(); }

// One decimal, without a trailing ".0" when `trim` ("22.4", "8").
std::string OneDecimal(double value, bool trim) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.1f", value);
  std::string text = buffer;
  if (trim && text.size() > 2 && text.compare(text.size() - 2, 2, ".0") == 0)
    text.resize(text.size() - 2);
  return text;
}

// A table cell: one line, no column breaks.
std::string Cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '\n')
      out += ' ';
    else if (c == '|')
      out += "\\|";
    else
      out += c;
  }
  return out.empty() ? "-" : out;
}

// One row of a model's key-number table. `key` identifies the number across
// stages (the label can name a stage's organisation).
struct Row {
  std::string key, label, value, confidence, source;
  bool operator==(const Row& other) const {
    return label == other.label && value == other.value && confidence == other.confidence &&
           source == other.source;
  }
};

Row SourcedRow(const std::string& key, const std::string& label, const Sourced& s) {
  return {key, label, Num(s.value), s.confidence, s.source};
}

// Sourced numbers shown as one row when they share their source and
// confidence ("1/1/2/1/1/4"), else one row each.
void AddJoined(std::vector<Row>* rows, const std::string& key, const std::string& joined_label,
               const std::string& separator,
               const std::vector<std::pair<std::string, const Sourced*>>& parts) {
  bool same = true;
  for (const auto& [name, s] : parts)
    same &= s->source == parts.front().second->source &&
            s->confidence == parts.front().second->confidence;
  if (!same) {
    for (const auto& [name, s] : parts) rows->push_back(SourcedRow(key + name, name, *s));
    return;
  }
  std::string values;
  for (const auto& [name, s] : parts) values += (values.empty() ? "" : separator) + Num(s->value);
  rows->push_back(
      {key, joined_label, values, parts.front().second->confidence, parts.front().second->source});
}

const char* SpillName(const std::string& spill) { return spill.empty() ? "memory" : spill.c_str(); }

const char* CubeLodName(CubeLodSupport support) {
  switch (support) {
    case CubeLodSupport::kCore:
      return "core";
    case CubeLodSupport::kExtension:
      return "extension";
    case CubeLodSupport::kUnavailable:
      return "unavailable";
  }
  return "core";
}

std::vector<Row> StageRows(const StageModel& stage) {
  std::vector<Row> rows;
  const StageModel::Alu& alu = stage.alu;
  rows.push_back({"precision", "precision (lowp)",
                  std::string(PrecisionModeName(stage.precision.mode)) + " (" +
                      (stage.precision.lowp.empty() ? "-" : stage.precision.lowp) + ")",
                  stage.precision.confidence, stage.precision.source});
  rows.push_back(SourcedRow(
      "lanes", "alu.lanes_per_core (" + std::string(AluOrganisationName(alu.organisation)) + ")",
      alu.lanes_per_core));
  rows.push_back(SourcedRow("vector_width", "alu.vector_width", alu.vector_width));
  rows.push_back(SourcedRow("simple", "alu.simple_per_cycle (FP32)", alu.simple_per_cycle));
  rows.push_back(SourcedRow("fp16_simple", "alu.fp16_simple_per_cycle", alu.fp16_simple_per_cycle));
  rows.push_back(
      SourcedRow("complex",
                 std::string("alu.complex_per_cycle (") +
                     (alu.complex_issue == ComplexIssue::kShared ? "shared" : "parallel") + ")",
                 alu.complex_per_cycle));
  std::vector<std::pair<std::string, const Sourced*>> complex;
  std::string complex_label = "complex_cycles ";
  for (size_t k = 0; k < kComplexOpCount; ++k) {
    const std::string name = ComplexOpName(static_cast<ComplexOp>(k));
    complex.push_back({"alu.complex_cycles." + name, &alu.complex_cycles[k]});
    complex_label += (k ? "/" : "") + name;
  }
  AddJoined(&rows, "complex_cycles", complex_label, "/", complex);
  // Choices of the compiler the model assumes; the file gives their reasons in
  // its notes, not as sourced numbers.
  rows.push_back({"alu_flags", "alu.fused_mad / removes_dead_lanes",
                  std::string(alu.fused_mad ? "true" : "false") + " / " +
                      (alu.removes_dead_lanes ? "true" : "false"),
                  "", "see the notes"});
  // The optional numbers, listed where the file sets them (absent = 0).
  const auto add_if_set = [&rows](const char* key, const std::string& field, const Sourced& v) {
    if (v.value > 0) rows.push_back(SourcedRow(key, field, v));
  };
  add_if_set("per_shader_slots", "alu.per_shader_slots", alu.per_shader_slots);
  if (alu.dependent_alu_slots.value > 0 || alu.dependent_sync_slots.value > 0) {
    rows.push_back(
        SourcedRow("dependent_alu_slots", "alu.dependent_alu_slots", alu.dependent_alu_slots));
    rows.push_back(
        SourcedRow("dependent_sync_slots", "alu.dependent_sync_slots", alu.dependent_sync_slots));
  }
  add_if_set("indexed_uniform_slots", "alu.indexed_uniform_slots", alu.indexed_uniform_slots);
  add_if_set("complex_issue_slots", "alu.complex_issue_slots", alu.complex_issue_slots);
  add_if_set("single_lane_per_cycle", "alu.single_lane_per_cycle", alu.single_lane_per_cycle);
  add_if_set("alu_slots_per_fetch", "texture.alu_slots_per_fetch",
             stage.texture.alu_slots_per_fetch);
  const StageModel::Texture& tex = stage.texture;
  rows.push_back(SourcedRow("bilinear", "texture.bilinear_per_cycle", tex.bilinear_per_cycle));
  AddJoined(&rows, "trilinear_cube", "trilinear / cube multiplier", " / ",
            {{"texture.trilinear_multiplier", &tex.trilinear_multiplier},
             {"texture.cube_multiplier", &tex.cube_multiplier}});
  rows.push_back(SourcedRow(
      "cube_lod",
      "texture.cube_lod_multiplier (cube_lod: " + std::string(CubeLodName(tex.cube_lod)) + ")",
      tex.cube_lod_multiplier));
  rows.push_back(SourcedRow("nonconstant_lod", "texture.nonconstant_lod_multiplier",
                            tex.nonconstant_lod_multiplier));
  rows.push_back(SourcedRow("dependent", "texture.dependent_multiplier", tex.dependent_multiplier));
  rows.push_back(SourcedRow("varyings_rate", "varyings.components_per_cycle",
                            stage.varyings.components_per_cycle));
  rows.push_back(SourcedRow("varyings_max", "varyings.max_vec4", stage.varyings.max_vec4));
  rows.push_back(SourcedRow("pipe_overlap", "pipe_overlap", stage.pipe_overlap));
  const StageModel::Registers& regs = stage.registers;
  std::string steps;
  for (const OccupancyStep& step : regs.occupancy_steps)
    steps += (steps.empty() ? "<=" : ", <=") + std::to_string(step.max_registers) + ": " +
             std::to_string(step.threads);
  rows.push_back({"steps",
                  std::string("registers.occupancy_steps (") +
                      (regs.vec4_granularity ? "vec4" : "scalar") + ")",
                  steps, regs.occupancy_source.confidence, regs.occupancy_source.source});
  rows.push_back(SourcedRow(
      "file", "registers.file_per_thread (spill: " + std::string(SpillName(regs.spill)) + ")",
      regs.file_per_thread));
  rows.push_back(SourcedRow("full_occupancy", "registers.full_occupancy", regs.full_occupancy));
  rows.push_back(
      SourcedRow("fp16_per_register", "registers.fp16_per_register", regs.fp16_per_register));
  add_if_set("spill_slots_per_register", "registers.spill_slots_per_register",
             regs.spill_slots_per_register);
  add_if_set("registers_minimum", "registers.minimum", regs.minimum);
  return rows;
}

// Vector ops a core issues per clock at FP32 (or FP16) times its lanes and
// width: the model's peak scalar ops per clock and core, a MAD counted once.
double OpsPerClock(const StageModel& stage, bool fp16) {
  const StageModel::Alu& alu = stage.alu;
  return alu.lanes_per_core.value *
         (fp16 ? alu.fp16_simple_per_cycle.value : alu.simple_per_cycle.value) *
         alu.vector_width.value;
}

// Fragment cycles per core available for one fragment at the tier's default
// resolution, frame rate and overdraw (docs/model-format.md, tier budgets).
double BudgetCycles(const GpuModel& model, const TierBudget& budget) {
  const double fragments =
      budget.width.value * budget.height.value * budget.fps.value * budget.overdraw.value;
  return fragments > 0 ? model.cores.value * model.clock_mhz.value * 1e6 / fragments : 0;
}

void Overview(std::ostringstream& md, const std::vector<const GpuModel*>& models,
              const ModelSet& set, const Prose& prose) {
  md << "## Overview: implied balance and budget\n\n"
     << "FLOPs/TEX from the model (FP32 / FP16) against the seed's slide; GFLOPS at FP32 from "
        "the model's MAD rate; budget = fragment core-cycles at the tier default.\n\n"
     << "| id | tier | cores x MHz | model FLOPs/TEX FP32 / FP16 | seed FLOPs/TEX | model GFLOPS "
        "FP32 | budget cycles/frag/core |\n"
     << "|---|---|---|---|---|---|---|\n";
  for (const GpuModel* m : models) {
    const StageModel& f = m->fragment;
    const double tex = f.texture.bilinear_per_cycle.value;
    auto flops_per_tex = [&](bool fp16) {
      return tex > 0 ? OneDecimal(OpsPerClock(f, fp16) * 2 / tex, true) : std::string("-");
    };
    auto it = prose.models.find(m->id);
    const std::string tag =
        it != prose.models.end() && it->second.heading_suffix == "design card" ? " (card)" : "";
    md << "| " << m->id << tag << " | " << TierName(m->tier) << " | " << Num(m->cores.value)
       << " x " << Num(m->clock_mhz.value) << " | " << flops_per_tex(false) << " / "
       << flops_per_tex(true) << " | " << Num(m->seed_flops_per_tex.value) << " ("
       << m->seed_flops_per_tex.confidence << ") | "
       << OneDecimal(m->cores.value * m->clock_mhz.value * OpsPerClock(f, false) * 2 / 1000, false)
       << " | " << OneDecimal(BudgetCycles(*m, set.budget(m->tier)), false) << " |\n";
  }
  if (!prose.overview.empty()) md << "\n" << TrimBlankLines(prose.overview);
}

void ModelSection(std::ostringstream& md, const GpuModel& m, const Prose& prose) {
  auto it = prose.models.find(m.id);
  const Prose::Model* written = it == prose.models.end() ? nullptr : &it->second;
  md << "\n### `" << m.id << "` - " << m.name;
  if (written && !written->heading_suffix.empty()) md << " (" << written->heading_suffix << ")";
  md << "\n\n"
     << m.architecture << "; tier `" << TierName(m.tier) << "`; band " << m.performance_band
     << "; example: " << m.device_example << "; ES " << m.gles << ". Precision `"
     << PrecisionModeName(m.fragment.precision.mode) << "`, lowp `" << m.fragment.precision.lowp
     << "` (" << m.fragment.precision.confidence << ").\n\n";

  std::vector<Row> rows = {
      SourcedRow("cores", "device.cores", m.cores),
      SourcedRow("clock", "device.clock_mhz", m.clock_mhz),
      SourcedRow("share", "market share %", m.market_share_percent),
      SourcedRow("seed", "seed FLOPs/TEX", m.seed_flops_per_tex),
  };
  const std::vector<Row> fragment = StageRows(m.fragment);
  rows.insert(rows.end(), fragment.begin(), fragment.end());
  // The other stages' numbers where they differ from the fragment stage's.
  std::vector<std::pair<const char*, const StageModel*>> others = {{"vertex", &m.vertex}};
  if (m.compute) others.push_back({"compute", &*m.compute});
  for (const auto& [name, stage] : others)
    for (const Row& row : StageRows(*stage)) {
      auto same = std::find_if(fragment.begin(), fragment.end(),
                               [&](const Row& f) { return f.key == row.key; });
      if (same != fragment.end() && *same == row) continue;
      Row shown = row;
      shown.label = "*(" + std::string(name) + ")* " + row.label;
      rows.push_back(shown);
    }
  md << "| key number | value | confidence | source |\n|---|---|---|---|\n";
  for (const Row& r : rows)
    md << "| " << Cell(r.label) << " | " << Cell(r.value) << " | " << Cell(r.confidence) << " | "
       << Cell(r.source) << " |\n";

  // What gpus[].instructions and registers.peak count on this GPU, per stage.
  md << "\nInstructions per thread (`gpus[].instructions`):";
  for (Stage s : {Stage::kFragment, Stage::kVertex}) {
    const StageModel::Instructions& i = m.stage(s).instructions;
    md << (s == Stage::kFragment ? " fragment: " : "; vertex: ") << i.unit << " ("
       << InstructionTranslationName(i.translation) << ", " << i.confidence << "), registers in "
       << i.registers_unit;
  }
  md << ".\n";
  if (!m.calibration_targets.empty()) {
    md << "\nCalibrated by default (`tierlint calibrate --gpu " << m.id << "`) against";
    for (size_t i = 0; i < m.calibration_targets.size(); ++i)
      md << (i ? "; " : " ") << "`" << m.calibration_targets[i].target << "` ("
         << m.calibration_targets[i].why << ")";
    md << ".\n";
  }
  if (!m.notes.empty()) {
    md << "\nNotes (from the file):\n";
    for (const std::string& note : m.notes) md << "- " << note << "\n";
  }
  if (written && !TrimBlankLines(written->text).empty())
    md << "\n" << TrimBlankLines(written->text);
}

}  // namespace

Result<std::string> GpuModelsMarkdown(const ModelSet& models, const std::string& prose_text,
                                      const std::string& prose_file) {
  auto prose = ParseProse(prose_text, prose_file, models);
  if (!prose) return Error{prose.error()};
  // Grouped by vendor, then by id: a family's generations stay together.
  std::vector<const GpuModel*> order;
  for (const GpuModel& m : models.models) order.push_back(&m);
  std::stable_sort(order.begin(), order.end(), [](const GpuModel* a, const GpuModel* b) {
    return a->vendor != b->vendor ? a->vendor < b->vendor : a->id < b->id;
  });

  std::ostringstream md;
  md << "<!-- Generated from gpu_models/*.json and " << prose_file
     << " by tests/unit/gpu_models_doc_test.cpp; edit those, not this file. -->\n";
  md << TrimBlankLines(prose->header) << "\n";
  Overview(md, order, models, *prose);
  md << "\n## Per model\n\n"
     << "Fragment-stage values, then the other stages' where they differ (marked *(vertex)*). "
        "Every value's note (how it was estimated, derived or calibrated) is in the JSON.\n";
  for (const GpuModel* m : order) ModelSection(md, *m, *prose);
  return md.str();
}

}  // namespace tierlint
