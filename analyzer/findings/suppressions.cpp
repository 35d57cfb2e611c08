#include "findings/suppressions.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <optional>

#include "core/nearest_name.h"
#include "frontend/source_directives.h"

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

// The suppression keywords, in the order they are tried: "disable" is a prefix
// of the others.
struct SuppressionKeyword {
  const char* word;
  Suppression::Scope scope;
};
constexpr SuppressionKeyword kSuppressionKeywords[] = {
    {"disable-next-line", Suppression::Scope::kNextLine},
    {"disable-line", Suppression::Scope::kLine},
    {"disable", Suppression::Scope::kFile}};

bool IsWordChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool IsLineBlank(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f' || c == '\r'; }

// The suppression a directive writes, if any: right after a comment opener
// (`// tierlint: disable-line a`, `/* tierlint: disable */`), a keyword that
// ends at a word boundary, then the rule list to the `*/` or the end of the
// directive's line. A '\r' in the list makes it none: a suppression on a CRLF
// line ends in '\r' and is not read (a known limitation; the fix changes what
// CRLF files report, so it is its own change).
std::optional<Suppression> SuppressionFrom(const SourceDirective& directive,
                                           const std::string& file) {
  if (directive.opener_column == 0) return std::nullopt;
  const std::string line = directive.text.substr(0, directive.text.find('\n'));
  size_t start = 0;
  while (start < line.size() && IsLineBlank(line[start])) ++start;
  for (const SuppressionKeyword& keyword : kSuppressionKeywords) {
    const size_t length = std::strlen(keyword.word);
    if (line.compare(start, length, keyword.word) != 0) continue;
    const size_t list_start = start + length;
    if (list_start < line.size() && IsWordChar(line[list_start])) continue;
    const std::string list = line.substr(list_start, line.find("*/", list_start) - list_start);
    if (list.find('\r') != std::string::npos) return std::nullopt;
    Suppression s;
    s.file = file;
    s.line = directive.line;
    s.column = directive.opener_column;
    s.scope = keyword.scope;
    for (const auto& [name, offset] : SplitRules(list)) {
      s.rules.push_back(name);
      s.rule_columns.push_back(directive.text_column + static_cast<int>(list_start + offset));
    }
    return s;
  }
  return std::nullopt;
}

}  // namespace

std::string NearestRuleId(const std::string& name) {
  std::vector<std::string> ids;
  for (const Rule& rule : AllRules()) ids.push_back(rule.info.id);
  return NearestName(name, ids);
}

bool Suppression::Covers(const Finding& f) const {
  if (file != f.location.file) return false;
  if (!rules.empty() && std::find(rules.begin(), rules.end(), f.rule) == rules.end()) return false;
  switch (scope) {
    case Suppression::Scope::kFile:
      return true;
    case Suppression::Scope::kLine:
      return f.location.line == line;
    case Suppression::Scope::kNextLine:
      return f.location.line == line + 1;
  }
  return false;
}

std::vector<Suppression> ParseSuppressions(const std::string& source, const std::string& file) {
  std::vector<Suppression> out;
  for (const SourceDirective& directive : FindSourceDirectives(source)) {
    if (!out.empty() && out.back().line == directive.line) continue;  // one per line
    if (std::optional<Suppression> s = SuppressionFrom(directive, file))
      out.push_back(std::move(*s));
  }
  return out;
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

}  // namespace tierlint
