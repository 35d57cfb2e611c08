#include "findings/finding_set.h"

#include <algorithm>
#include <map>

#include "core/file_io.h"
#include "core/hash.h"
#include "findings/fingerprint.h"

namespace tierlint {
namespace {

// "variant GAMMA_MODE", "variants (no keyword), GAMMA_MODE".
std::string VariantList(const std::vector<std::string>& variants) {
  std::string list;
  for (const std::string& v : variants)
    list += (list.empty() ? "" : ", ") + (v.empty() ? std::string("(no keyword)") : v);
  return (variants.size() == 1 ? "variant " : "variants ") + list;
}

// What says which finding it is (rule, severity, place, message), from a
// finding's JSON as the cache keeps it or as a report prints it.
Finding FindingIdentityFromJson(const Json& j) {
  Finding f;
  f.rule = j.at("rule").get<std::string>();
  f.severity = ParseSeverity(j.at("severity").get<std::string>()).value_or(Severity::kWarning);
  f.location = {j.at("file").get<std::string>(), j.at("line").get<int>(),
                j.at("column").get<int>()};
  f.message = j.at("message").get<std::string>();
  return f;
}

}  // namespace

void FindingSet::Add(const Finding& finding, const std::string& input_file,
                     const std::string& variant) {
  Merged* m = Find(finding);
  if (!m) {
    merged_.emplace_back();
    m = &merged_.back();
    m->first = finding;
  }
  if (!finding.model.empty() &&
      std::find(m->models.begin(), m->models.end(), finding.model) == m->models.end())
    m->models.push_back(finding.model);
  // Each model keeps the note and numbers of the first (input, variant) in
  // sorted order, so the result does not depend on the order of processing.
  const std::string key = input_file + "\n" + variant;
  auto source = m->note_source.find(finding.model);
  if (source == m->note_source.end() || key < source->second.first + "\n" + source->second.second) {
    m->note_source[finding.model] = {input_file, variant};
    m->notes[finding.model] = finding.note;
    m->data[finding.model] = finding.data;
  }
  auto& by_variant = m->variant_notes[finding.model];
  auto seen = by_variant.find(variant);
  if (seen == by_variant.end() || input_file < seen->second.first)
    by_variant[variant] = {input_file, finding.note};
  AddLists(m, input_file, variant);
  m->first.severity = std::max(m->first.severity, finding.severity);
}

FindingSet::Merged* FindingSet::Find(const Finding& finding) {
  for (Merged& m : merged_) {
    const Finding& f = m.first;
    if (f.rule == finding.rule && f.location.file == finding.location.file &&
        f.location.line == finding.location.line && f.location.column == finding.location.column &&
        f.message == finding.message)
      return &m;
  }
  return nullptr;
}

void FindingSet::AddLists(Merged* m, const std::string& input_file, const std::string& variant) {
  if (std::find(m->variants.begin(), m->variants.end(), variant) == m->variants.end())
    m->variants.push_back(variant);
  if (std::find(m->inputs.begin(), m->inputs.end(), input_file) == m->inputs.end())
    m->inputs.push_back(input_file);
}

void FindingSet::ApplySuppressions(std::vector<Suppression>& suppressions) {
  std::vector<Merged> kept;
  for (Merged& m : merged_) {
    bool suppressed = false;
    for (Suppression& s : suppressions)
      if (s.Covers(m.first)) {
        s.used = true;
        suppressed = true;
      }
    if (!suppressed) kept.push_back(std::move(m));
  }
  merged_ = std::move(kept);
  for (const Suppression& s : suppressions) {
    // A name that is no rule can never match: say so at the name, whether or
    // not the comment's other names suppress something (a typo hides nothing
    // and would otherwise read as "this rule did not fire here").
    size_t unknown = 0;
    for (size_t i = 0; i < s.rules.size(); ++i) {
      if (FindRule(s.rules[i])) continue;
      ++unknown;
      Finding f;
      f.rule = "unused-suppression";
      f.severity = Severity::kWarning;
      const int column = i < s.rule_columns.size() ? s.rule_columns[i] : s.column;
      f.location = {s.file, s.line, column};
      f.message = "'" + s.rules[i] + "' is not a tierlint rule";
      const std::string nearest = NearestRuleId(s.rules[i]);
      if (!nearest.empty()) f.message += "; did you mean '" + nearest + "'?";
      f.note = "`tierlint rules` lists the rule ids";
      Add(f, s.file, "");
    }
    if (s.used || (unknown > 0 && unknown == s.rules.size())) continue;
    Finding f;
    f.rule = "unused-suppression";
    f.severity = Severity::kWarning;
    f.location = {s.file, s.line, s.column};
    f.message = "this tierlint suppression comment suppresses nothing";
    f.note = s.rules.empty() ? "it names no rule, so it covers all of them"
                             : "it names " + std::to_string(s.rules.size()) + " rule(s)";
    Add(f, s.file, "");
  }
}

void FindingSet::AddRendered(const Json& j) {
  Finding f = FindingIdentityFromJson(j);
  const Json& notes = j.at("model_notes");
  const Json& sources = j.at("note_sources");
  const Json& data = j.at("data");
  for (auto it = sources.begin(); it != sources.end(); ++it) {
    f.model = it.key();
    f.note = notes.value(f.model, "");
    f.data = f.model.empty() ? data : data.value(f.model, Json::object());
    Add(f, it.value().at(0).get<std::string>(), it.value().at(1).get<std::string>());
  }
  Merged* m = Find(f);
  if (!m) return;
  // The variants each model fires in, with the notes that differ from its
  // shown one (reports written before these keys existed have neither).
  const Json other_notes = j.value("other_notes", Json::object());
  const Json model_variants = j.value("model_variants", Json::object());
  for (const auto& [model, variants] : model_variants.items()) {
    auto source = sources.find(model);
    const std::string input =
        source == sources.end() ? std::string() : source->at(0).get<std::string>();
    auto& by_variant = m->variant_notes[model];
    for (const Json& v : variants) {
      const std::string variant = v.get<std::string>();
      std::string note = notes.value(model, "");
      if (other_notes.contains(model) && other_notes.at(model).contains(variant))
        note = other_notes.at(model).at(variant).get<std::string>();
      if (!by_variant.count(variant)) by_variant[variant] = {input, note};
    }
  }
  for (const Json& input : j.at("inputs"))
    for (const Json& variant : j.at("variants"))
      AddLists(m, input.get<std::string>(), variant.get<std::string>());
}

Json FindingToJson(const Finding& f) {
  return Json{{"rule", f.rule},
              {"severity", SeverityName(f.severity)},
              {"file", f.location.file},
              {"line", f.location.line},
              {"column", f.location.column},
              {"message", f.message},
              {"note", f.note},
              {"model", f.model},
              {"data", f.data}};
}

Finding FindingFromJson(const Json& j) {
  Finding f = FindingIdentityFromJson(j);
  f.note = j.at("note").get<std::string>();
  f.model = j.at("model").get<std::string>();
  f.data = j.at("data");
  return f;
}

Json FindingSet::ToJson(const std::vector<std::string>& model_order) const {
  auto model_rank = [&](const std::string& id) {
    auto it = std::find(model_order.begin(), model_order.end(), id);
    return it - model_order.begin();
  };
  std::vector<const Merged*> order;
  for (const Merged& m : merged_) order.push_back(&m);
  std::stable_sort(order.begin(), order.end(), [](const Merged* a, const Merged* b) {
    const Finding& x = a->first;
    const Finding& y = b->first;
    if (x.location.file != y.location.file) return x.location.file < y.location.file;
    if (x.location.line != y.location.line) return x.location.line < y.location.line;
    if (x.location.column != y.location.column) return x.location.column < y.location.column;
    if (x.rule != y.rule) return x.rule < y.rule;
    return x.message < y.message;
  });
  Json out = Json::array();
  // Identical code in two places (a loop body copied into two functions) gives
  // two findings with the same context; the later ones get their occurrence
  // number in the hash, like SARIF's primaryLocationLineHash "hash:N".
  std::map<std::string, int> fingerprint_uses;
  std::map<std::string, std::vector<std::string>> file_lines;  // each file read once
  auto lines_of = [&](const std::string& file) -> const std::vector<std::string>& {
    auto it = file_lines.find(file);
    if (it == file_lines.end()) it = file_lines.emplace(file, ReadLines(file)).first;
    return it->second;
  };
  for (const Merged* m : order) {
    const Finding& f = m->first;
    std::vector<std::string> models = m->models, variants = m->variants, inputs = m->inputs;
    std::sort(models.begin(), models.end(), [&](const std::string& a, const std::string& b) {
      return model_rank(a) < model_rank(b);
    });
    std::sort(variants.begin(), variants.end());
    std::sort(inputs.begin(), inputs.end());
    std::map<std::string, std::string> note_of;
    for (const auto& [model, note] : m->notes)
      if (!note.empty()) note_of[model] = note;
    Json j;
    j["rule"] = f.rule;
    j["severity"] = SeverityName(f.severity);
    j["file"] = f.location.file;
    j["line"] = f.location.line;
    j["column"] = f.location.column;
    j["message"] = f.message;
    j["models"] = models;
    j["variants"] = variants;
    j["inputs"] = inputs;
    // Per model: the variants it fires in, and those whose numbers are the
    // note shown (the others gave other numbers).
    Json model_variants = Json::object();
    Json other_notes = Json::object();
    std::map<std::string, std::string> attribution;  // model -> "; in variant ..." or ""
    const bool several_variants =
        variants.size() > 1 || (variants.size() == 1 && !variants[0].empty());
    for (const auto& [model, by_variant] : m->variant_notes) {
      auto shown = m->notes.find(model);
      const std::string note = shown == m->notes.end() ? std::string() : shown->second;
      std::vector<std::string> fires, same, other;
      for (const auto& [variant, source] : by_variant) {
        fires.push_back(variant);
        (source.second == note ? same : other).push_back(variant);
        if (source.second != note) other_notes[model][variant] = source.second;
      }
      model_variants[model] = fires;
      if (several_variants && same != variants && !same.empty())
        attribution[model] =
            "; in " + VariantList(same) +
            (other.empty() ? std::string() : "; " + VariantList(other) + " gave other numbers");
    }
    // Notes with the same numbers from the same variants on several models are
    // listed once.
    std::vector<std::pair<std::string, std::vector<std::string>>> grouped;
    std::vector<std::string> note_models = models;
    if (note_of.count("")) note_models.insert(note_models.begin(), "");
    for (const std::string& model : note_models) {
      auto n = note_of.find(model);
      if (n == note_of.end()) continue;
      const std::string text = n->second + attribution[model];
      auto it = std::find_if(grouped.begin(), grouped.end(),
                             [&](const auto& g) { return g.first == text; });
      if (it == grouped.end())
        grouped.push_back({text, {model}});
      else
        it->second.push_back(model);
    }
    Json notes = Json::array();
    for (const auto& [note, with] : grouped) {
      std::string prefix;
      for (const std::string& model : with)
        if (!model.empty()) prefix += (prefix.empty() ? "" : ", ") + model;
      notes.push_back(prefix.empty() ? note : "on " + prefix + ": " + note);
    }
    j["notes"] = notes;
    Json model_notes = Json::object();
    for (const auto& [model, note] : note_of) model_notes[model] = note;
    j["model_notes"] = model_notes;
    Json note_sources = Json::object();
    for (const auto& [model, where] : m->note_source)
      note_sources[model] = {where.first, where.second};
    j["note_sources"] = note_sources;
    j["model_variants"] = model_variants;
    if (!other_notes.empty()) j["other_notes"] = other_notes;
    Json data = Json::object();
    if (models.empty()) {
      data = m->data.count("") ? m->data.at("") : Json::object();
    } else {
      for (const std::string& model : models)
        if (m->data.count(model)) data[model] = m->data.at(model);
    }
    j["data"] = data;
    std::string fingerprint = FindingFingerprint(f.rule, f.location.file, lines_of(f.location.file),
                                                 f.location.line, f.message);
    if (const int earlier = fingerprint_uses[fingerprint]++; earlier > 0)
      fingerprint = HashHex(fingerprint + ":" + std::to_string(earlier + 1));
    j["fingerprint"] = fingerprint;
    out.push_back(j);
  }
  return out;
}

}  // namespace tierlint
