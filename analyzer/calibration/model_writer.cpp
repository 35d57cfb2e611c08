#include "calibration/model_writer.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/file_io.h"
#include "core/json.h"
#include "models/embedded.h"

namespace tierlint {
namespace fs = std::filesystem;

namespace {

const char* StageKey(Stage stage) { return stage == Stage::kVertex ? "vertex" : "fragment"; }

// The model file's text: the embedded copy, or the file --models loaded.
Result<std::string> ModelText(const GpuModel& model) {
  const std::string prefix = "gpu_models/";
  if (model.file.rfind(prefix, 0) == 0) {
    const std::string name = model.file.substr(prefix.size());
    for (size_t i = 0; i < kEmbeddedModelFileCount; ++i)
      if (name == kEmbeddedModelFiles[i].name) return std::string(kEmbeddedModelFiles[i].text);
  }
  const std::optional<std::string> text = ReadFile(model.file);
  if (!text) return Error{model.file + ": error: cannot read the model file"};
  return *text;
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

// The sourced-number text of one fitted value.
std::string FitSource(const CalibrationReport& report, const GroupReport& group, bool registers) {
  const Agreement& tb = registers ? group.before_train.registers : group.before_train.cycles;
  const Agreement& ta = registers ? group.after_train.registers : group.after_train.cycles;
  const Agreement& ha = registers ? group.after_held_out.registers : group.after_held_out.cycles;
  std::ostringstream s;
  s << "calibrated against " << report.label << " on " << ShortReferenceName(report.reference_file)
    << " (" << group.target << ", " << StageName(group.stage) << ", "
    << (registers ? "registers" : "cycles") << "), rho=" << FormatFixedOrNa(ta.spearman, 2)
    << ", median rel. error " << FormatPercent(ta.median_rel_error) << " on " << ta.count
    << " training shaders; held out: rho=" << FormatFixedOrNa(ha.spearman, 2) << ", "
    << FormatPercent(ha.median_rel_error) << " on " << ha.count
    << " (before: rho=" << FormatFixedOrNa(tb.spearman, 2) << ", "
    << FormatPercent(tb.median_rel_error) << ")";
  return s.str();
}

// The numbers a model file may leave out (0 slots); the fit writes them in.
bool IsSlotsKey(const std::string& key) {
  return key == "alu.per_shader_slots" || key == "alu.indexed_uniform_slots" ||
         key == "alu.complex_issue_slots" || key == "texture.alu_slots_per_fetch";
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
  else if (IsSlotsKey(v.key))
    s << "grid search (0 to 4 slots in halves, then whole slots up to 64) with the other numbers "
         "(coordinate descent) for the lowest";
  else if (registers)
    s << "tried 1, 2 and 4 for the lowest";
  else
    s << "coordinate-descent grid search (factors 2^(k/4) of the current value, within 4x of the "
         "documented one, rounded to two significant digits) for the lowest";
  s << " mean |ln(model/reference)| of ";
  if (registers)
    s << "the register estimate against the reference's registers";
  else if (group.profile.units == CycleUnits::kPerThread)
    s << "tierlint's instructions per thread against " << group.profile.cycles;
  else
    s << "tierlint's " << CyclesMeasureName(group.profile.measure) << " cycles (per "
      << CycleUnitsName(group.profile.units) << ") against " << group.profile.cycles;
  s << " over " << (registers ? fit.register_samples : fit.cycle_samples) << " training shaders";
  if (!registers && fit.cycle_samples_spilled)
    s << " (" << fit.cycle_samples_spilled << " more that the compiler spilled left out)";
  s << "; " << v.exercising << " of them move by 2% or more with it; held out: " << report.holdout
    << "; objective "
    << FormatFixedOrNa(registers ? fit.registers_objective_before : fit.cycles_objective_before, 3)
    << " -> "
    << FormatFixedOrNa(registers ? fit.registers_objective_after : fit.cycles_objective_after, 3);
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
    s << ". Was " << FormatShort(v.before) << " (" << previous.confidence << ": "
      << previous.source;
  if (!previous.note.empty()) s << "; " << previous.note;
  s << ").";
  return s.str();
}

}  // namespace

Result<std::string> FittedModelDocument(const CalibrationReport& report, const GpuModel& original) {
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
        // The issue-slot numbers are optional in a model file: the fit adds them.
        if (!doc.contains(at) && !IsSlotsKey(v.key))
          return Error{"internal error: the model has no " + at.to_string()};
        if (!doc.contains(at))
          doc[at] = {{"source", "not in the model file: none charged"},
                     {"confidence", "estimated"}};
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
           << FormatShort(v.before) << " (" << doc[at].value("confidence", "") << ": "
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

}  // namespace tierlint
