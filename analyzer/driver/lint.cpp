#include "driver/lint.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "core/hash.h"

namespace tierlint {
namespace {

// The comma-separated names, with each one's 0-based offset in `text`.
std::vector<std::pair<std::string, size_t>> SplitRules(const std::string& text) {
  std::vector<std::pair<std::string, size_t>> out;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find(',', start);
    if (end == std::string::npos) end = text.size();
    const size_t first = text.find_first_not_of(" \t", start);
    if (first != std::string::npos && first < end) {
      const size_t last = text.find_last_not_of(" \t\r", end - 1);
      if (last != std::string::npos && last >= first)
        out.push_back({text.substr(first, last - first + 1), first});
    }
    start = end + 1;
  }
  return out;
}

// Levenshtein distance, for "did you mean" on a misspelled rule id.
size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// The rule id nearest to a name that is none, when it is a plausible typo: at
// most a third of the name's characters (and at least 2) away.
std::string NearestRuleId(const std::string& name) {
  std::string best;
  size_t best_distance = std::max<size_t>(2, name.size() / 3) + 1;
  for (const Rule& rule : AllRules()) {
    const size_t d = EditDistance(name, rule.info.id);
    if (d < best_distance) {
      best_distance = d;
      best = rule.info.id;
    }
  }
  return best;
}

std::vector<std::string> FileLines(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

bool Covers(const Suppression& s, const Finding& f) {
  if (s.file != f.location.file) return false;
  if (!s.rules.empty() && std::find(s.rules.begin(), s.rules.end(), f.rule) == s.rules.end())
    return false;
  switch (s.scope) {
    case Suppression::Scope::kFile:
      return true;
    case Suppression::Scope::kLine:
      return f.location.line == s.line;
    case Suppression::Scope::kNextLine:
      return f.location.line == s.line + 1;
  }
  return false;
}

// "variant GAMMA_MODE", "variants (no keyword), GAMMA_MODE".
std::string VariantList(const std::vector<std::string>& variants) {
  std::string list;
  for (const std::string& v : variants)
    list += (list.empty() ? "" : ", ") + (v.empty() ? std::string("(no keyword)") : v);
  return (variants.size() == 1 ? "variant " : "variants ") + list;
}

}  // namespace

std::vector<Suppression> ParseSuppressions(const std::string& source, const std::string& file) {
  // `// tierlint: ...` to the end of the line, or `/* tierlint: ... */` (a block
  // comment in front of code on the same line, or in a macro body).
  static const std::regex kComment(
      R"((?://|/\*)\s*tierlint:\s*(disable-next-line|disable-line|disable)\b(.*?)(?:\*/|$))");
  std::vector<Suppression> out;
  std::istringstream in(source);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::smatch m;
    if (!std::regex_search(line, m, kComment)) continue;
    Suppression s;
    s.file = file;
    s.line = number;
    s.column = static_cast<int>(m.position(0)) + 1;
    s.scope = m[1] == "disable-next-line" ? Suppression::Scope::kNextLine
              : m[1] == "disable-line"    ? Suppression::Scope::kLine
                                          : Suppression::Scope::kFile;
    for (const auto& [name, offset] : SplitRules(m[2].str())) {
      s.rules.push_back(name);
      s.rule_columns.push_back(static_cast<int>(m.position(2) + offset) + 1);
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<Finding> RunRules(ShaderAnalysis& analysis, const AnalyzedInput& input,
                              const std::vector<const GpuModel*>& models,
                              const std::vector<GpuScore>& scores, const LintConfig& config) {
  std::vector<Finding> findings;
  static const std::map<std::string, double> kNoOptions;
  std::vector<const GpuModel*> runnable_models;
  std::vector<GpuScore> runnable_scores;
  for (size_t i = 0; i < models.size(); ++i) {
    if (i < scores.size() && !scores[i].unsupported.empty()) continue;
    runnable_models.push_back(models[i]);
    if (i < scores.size()) runnable_scores.push_back(scores[i]);
  }
  for (const Rule& rule : AllRules()) {
    if (!rule.check) continue;
    auto setting = config.rules.find(rule.info.id);
    if (setting != config.rules.end() && !setting->second.enabled) continue;
    const Severity severity = setting != config.rules.end() && setting->second.severity
                                  ? *setting->second.severity
                                  : rule.info.default_severity;
    const bool all = rule.info.sees_unsupported_models;
    RuleContext context(analysis, input, all ? models : runnable_models,
                        all ? scores : runnable_scores,
                        setting != config.rules.end() ? setting->second.options : kNoOptions,
                        severity, rule.info.id);
    rule.check(context);
    for (Finding& f : context.TakeFindings()) findings.push_back(std::move(f));
  }
  return findings;
}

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
      if (Covers(s, m.first)) {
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

std::string FindingFingerprint(const std::string& rule, const std::string& file, int line,
                               const std::string& message) {
  const std::vector<std::string> lines = FileLines(file);
  std::string context = rule + "\n" + file + "\n" + message + "\n";
  for (int l = line - 1; l <= line + 1; ++l) {
    if (l < 1 || l > static_cast<int>(lines.size())) continue;
    std::string text = lines[l - 1];
    // White space does not change what the code is.
    text.erase(std::remove_if(text.begin(), text.end(),
                              [](char c) { return c == ' ' || c == '\t' || c == '\r'; }),
               text.end());
    context += text + "\n";
  }
  return HashHex(context);
}

void FindingSet::AddRendered(const Json& j) {
  Finding f;
  f.rule = j.at("rule").get<std::string>();
  f.severity = ParseSeverity(j.at("severity").get<std::string>()).value_or(Severity::kWarning);
  f.location = {j.at("file").get<std::string>(), j.at("line").get<int>(),
                j.at("column").get<int>()};
  f.message = j.at("message").get<std::string>();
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
  Finding f;
  f.rule = j.at("rule").get<std::string>();
  f.severity = ParseSeverity(j.at("severity").get<std::string>()).value_or(Severity::kWarning);
  f.location = {j.at("file").get<std::string>(), j.at("line").get<int>(),
                j.at("column").get<int>()};
  f.message = j.at("message").get<std::string>();
  f.note = j.at("note").get<std::string>();
  f.model = j.at("model").get<std::string>();
  f.data = j.at("data");
  return f;
}

Json SuppressionToJson(const Suppression& s) {
  return Json{{"scope", static_cast<int>(s.scope)},
              {"rules", s.rules},
              {"file", s.file},
              {"line", s.line},
              {"column", s.column},
              {"rule_columns", s.rule_columns}};
}

Suppression SuppressionFromJson(const Json& j) {
  Suppression s;
  s.scope = static_cast<Suppression::Scope>(j.at("scope").get<int>());
  s.rules = j.at("rules").get<std::vector<std::string>>();
  s.file = j.at("file").get<std::string>();
  s.line = j.at("line").get<int>();
  s.column = j.value("column", 1);
  s.rule_columns = j.value("rule_columns", std::vector<int>());
  return s;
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
    std::string fingerprint =
        FindingFingerprint(f.rule, f.location.file, f.location.line, f.message);
    if (const int earlier = fingerprint_uses[fingerprint]++; earlier > 0)
      fingerprint = HashHex(fingerprint + ":" + std::to_string(earlier + 1));
    j["fingerprint"] = fingerprint;
    out.push_back(j);
  }
  return out;
}

}  // namespace tierlint
