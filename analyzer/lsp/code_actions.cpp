#include <cctype>
#include <cstdlib>
#include <optional>
#include <regex>

#include "lsp/features.h"

namespace tierlint {
namespace {

constexpr char kDivisorRule[] = "fp16-divisor-underflow";
// The smallest guard the rule accepts (its docs: "max(x, 1e-4) is not
// reported"), as the quick fix writes it.
constexpr char kFloor[] = "1e-4";
constexpr double kFloorValue = 1e-4;

// A line or character the client sent: a whole number from 0.
bool IsIndex(const Json& j) { return j.is_number_integer() && j.get<int64_t>() >= 0; }

Json Position(size_t line, int character) { return {{"line", line}, {"character", character}}; }

Json Edit(const DocumentText& text, size_t line, size_t from_byte, size_t to_byte,
          const std::string& new_text) {
  return {{"range",
           {{"start", Position(line, text.Utf16Column(line, from_byte))},
            {"end", Position(line, text.Utf16Column(line, to_byte))}}},
          {"newText", new_text}};
}

Json QuickFix(const std::string& title, const Json& diagnostic, const std::string& uri,
              const Json& edit) {
  return {{"title", title},
          {"kind", "quickfix"},
          {"diagnostics", Json::array({diagnostic})},
          {"edit", {{"changes", {{uri, Json::array({edit})}}}}}};
}

bool IsOperandChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
}

// The operand right of the first '/' at or after `from` on `line`: a
// parenthesized group, or a name / number with its swizzles and call
// parentheses. [start, end) in bytes, or false when there is none.
bool DivisorAfter(const std::string& line, size_t from, size_t* start, size_t* end) {
  const size_t slash = line.find('/', from);
  if (slash == std::string::npos) return false;
  // "//" and "/*" open a comment: no division there; "/=" divides too.
  size_t after = slash + 1;
  if (after < line.size() && (line[after] == '/' || line[after] == '*')) return false;
  if (after < line.size() && line[after] == '=') ++after;
  size_t i = line.find_first_not_of(" \t", after);
  if (i == std::string::npos) return false;
  *start = i;
  const auto skip_group = [&](size_t open) -> size_t {
    int depth = 0;
    for (size_t k = open; k < line.size(); ++k) {
      if (line[k] == '(') ++depth;
      if (line[k] == ')' && --depth == 0) return k + 1;
    }
    return std::string::npos;
  };
  if (line[i] == '(') {
    i = skip_group(i);
  } else {
    while (i < line.size() && IsOperandChar(line[i])) ++i;
    if (i == *start) return false;
    if (i < line.size() && line[i] == '(') i = skip_group(i);
    while (i != std::string::npos && i < line.size() && line[i] == '.') {
      ++i;
      while (i < line.size() && IsOperandChar(line[i])) ++i;
    }
  }
  if (i == std::string::npos) return false;
  *end = i;
  return true;
}

// The floor edit for a divisor-underflow finding on `line`: the guard that
// FP16 flushes (a constant in (0, 1e-4)) raised to 1e-4, else the divisor
// wrapped in max(..., 1e-4).
std::optional<std::pair<std::string, Json>> FloorEdit(const DocumentText& text, size_t line,
                                                      size_t from_byte) {
  const std::string& s = text.Line(line);
  static const std::regex kNumber(R"((\d+\.?\d*|\.\d+)([eE][-+]?\d+)?)");
  for (auto it = std::sregex_iterator(s.begin(), s.end(), kNumber); it != std::sregex_iterator();
       ++it) {
    const size_t at = static_cast<size_t>(it->position());
    // Part of a name (`tex2D`, `v1e5`) or a comment's text: not a constant.
    if (at > 0 && (std::isalnum(static_cast<unsigned char>(s[at - 1])) || s[at - 1] == '_'))
      continue;
    if (s.rfind("//", at) != std::string::npos) break;
    const double value = std::strtod(it->str().c_str(), nullptr);
    if (value > 0 && value < kFloorValue)
      return std::make_pair("Raise the guard " + it->str() + " to " + kFloor + " (0 at fp16)",
                            Edit(text, line, at, at + it->length(), kFloor));
  }
  size_t start = 0, end = 0;
  if (!DivisorAfter(s, from_byte, &start, &end) && !DivisorAfter(s, 0, &start, &end))
    return std::nullopt;
  const std::string operand = s.substr(start, end - start);
  return std::make_pair(
      "Floor the divisor: max(" + operand + ", " + kFloor + ")",
      Edit(text, line, start, end, "max(" + operand + ", " + std::string(kFloor) + ")"));
}

}  // namespace

Json CodeActions(const DocumentText& text, const std::string& uri, const Json& diagnostics) {
  Json actions = Json::array();
  if (!diagnostics.is_array()) return actions;
  for (const Json& d : diagnostics) {
    if (!d.is_object() || d.value("source", "") != "tierlint" || !d.contains("code") ||
        !d["code"].is_string())
      continue;
    const std::string rule = d["code"].get<std::string>();
    // A compile error is fixed, not silenced; an unused suppression is removed.
    if (rule == "compile-error" || rule == "unused-suppression") continue;
    const Json& start = d.value("range", Json::object()).value("start", Json::object());
    if (!IsIndex(start.value("line", Json()))) continue;
    const size_t line = start["line"].get<size_t>();
    if (line >= text.line_count()) continue;
    const std::string& s = text.Line(line);
    const std::string indent = s.substr(0, std::min(s.find_first_not_of(" \t"), s.size()));
    actions.push_back(
        QuickFix("Suppress " + rule + " on this line", d, uri,
                 Edit(text, line, 0, 0, indent + "// tierlint: disable-next-line " + rule + "\n")));
    if (rule == kDivisorRule) {
      const int character =
          IsIndex(start.value("character", Json())) ? start["character"].get<int>() : 0;
      if (auto floor = FloorEdit(text, line, text.ByteColumn(line, character))) {
        Json fix = QuickFix(floor->first, d, uri, floor->second);
        fix["isPreferred"] = true;
        actions.push_back(fix);
      }
    }
  }
  return actions;
}

}  // namespace tierlint
