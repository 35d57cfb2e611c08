#include "rules/rule.h"

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>

#include "core/file_io.h"
#include "frontend/shader_source.h"

namespace tierlint {

RuleContext::RuleContext(ShaderAnalysis& analysis, const AnalyzedInput& input,
                         const std::vector<const GpuModel*>& models,
                         const std::vector<GpuScore>& scores,
                         const std::map<std::string, double>& options, Severity severity,
                         const std::string& rule_id, bool severity_configured)
    : analysis_(analysis),
      input_(input),
      models_(models),
      scores_(scores),
      options_(options),
      severity_(severity),
      rule_id_(rule_id),
      severity_configured_(severity_configured) {}

double RuleContext::option(const std::string& name) const {
  auto it = options_.find(name);
  if (it != options_.end()) return it->second;
  if (const Rule* rule = FindRule(rule_id_))
    for (const RuleOption& o : rule->info.options)
      if (o.name == name) return o.default_value;
  return 0;
}

namespace {

std::string LineOf(const std::string& text, int line) {
  std::istringstream in(text);
  std::string l;
  for (int i = 1; std::getline(in, l); ++i)
    if (i == line) return l;
  return {};
}

}  // namespace

std::string RuleContext::FileText(const std::string& file) const {
  if (file.empty() || file == input_.file) return input_.source;
  return ReadFile(file).value_or("");
}

std::string RuleContext::CodeLineText(const std::string& file, int line) const {
  if (line <= 0) return {};
  // Blanked over the whole file: a block comment can open on an earlier line.
  return LineOf(BlankComments(FileText(file)), line);
}

SourceLocation RuleContext::Locate(const ir::SourceLine& line, const std::string& token) const {
  SourceLocation location;
  auto it = analysis_.module().strings.find(line.file);
  location.file = it == analysis_.module().strings.end() ? input_.file : it->second;
  location.line = static_cast<int>(line.line);
  if (line.column > 0) {
    location.column = static_cast<int>(line.column);
    return location;
  }
  const std::string text = CodeLineText(location.file, location.line);
  size_t column = token.empty() ? std::string::npos : FindCallColumn(text, token);
  if (column == std::string::npos) column = text.find_first_not_of(" \t");
  if (column != std::string::npos) location.column = static_cast<int>(column) + 1;
  return location;
}

SourceLocation RuleContext::EntryLocation() const {
  static const std::regex kMain(R"(\bvoid\s+main\s*\()");
  SourceLocation location{input_.file, 1, 1};
  // Not a `void main() {` in a comment (an old version kept above the new).
  std::istringstream in(BlankComments(input_.source));
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::smatch m;
    if (std::regex_search(line, m, kMain)) {
      location.line = number;
      location.column = static_cast<int>(m.position(0)) + 1;
      break;
    }
  }
  return location;
}

void RuleContext::Report(SourceLocation location, std::string message, const GpuModel* model,
                         std::string note, Json data, std::optional<Severity> severity) {
  Finding f;
  f.rule = rule_id_;
  f.severity = severity.value_or(severity_);
  f.location = std::move(location);
  f.message = std::move(message);
  f.note = std::move(note);
  f.model = model ? model->id : "";
  f.data = std::move(data);
  findings_.push_back(std::move(f));
}

const Rule* FindRule(const std::string& id) {
  for (const Rule& rule : AllRules())
    if (rule.info.id == id) return &rule;
  return nullptr;
}

const RuleInfo* FindInputErrorRule(const std::string& id) {
  for (const RuleInfo& info : InputErrorRules())
    if (info.id == id) return &info;
  return nullptr;
}

std::string RuleMarkdown(const RuleInfo& info) {
  std::ostringstream md;
  md << "# " << info.id << "\n\n"
     << info.summary << "\n\n"
     << "Default severity: " << SeverityName(info.default_severity) << "\n\n"
     << "## What it flags\n\n"
     << info.what_it_flags << "\n\n"
     << "## Why it costs on these GPUs\n\n"
     << info.why << "\n\n"
     << "## Example\n\n```glsl\n"
     << info.example << "\n```\n\n"
     << "## Instead\n\n"
     << info.instead << "\n\n"
     << "## Options\n\n";
  if (info.options.empty()) {
    md << "None.\n\n";
  } else {
    md << "| option | default | meaning |\n|---|---|---|\n";
    for (const RuleOption& o : info.options) {
      std::ostringstream value;
      value << o.default_value;
      md << "| `" << o.name << "` | " << value.str() << " | " << o.description << " |\n";
    }
    md << "\n";
  }
  md << "## Models affected\n\n" << info.models_affected << "\n";
  return md.str();
}

}  // namespace tierlint
