#include "frontend/macro_expansion.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <string_view>

namespace tierlint {
namespace {

// Saturating arithmetic: a bound past 2^62 tokens is only "far too many".
constexpr uint64_t kHuge = uint64_t{1} << 62;
uint64_t Add(uint64_t a, uint64_t b) { return a > kHuge - std::min(b, kHuge) ? kHuge : a + b; }
uint64_t Mul(uint64_t a, uint64_t b) {
  if (a == 0 || b == 0) return 0;
  return a > kHuge / b ? kHuge : a * b;
}

// The size of an expansion inside a function-like macro's body: c tokens plus
// k copies of the largest argument's expansion.
struct Linear {
  uint64_t c = 0;
  uint64_t k = 0;
};
Linear Sum(Linear a, Linear b) { return {Add(a.c, b.c), Add(a.k, b.k)}; }
Linear Max(Linear a, Linear b) { return {std::max(a.c, b.c), std::max(a.k, b.k)}; }
// `f` (in its argument's size) with an argument of size `arg`.
Linear Substitute(Linear f, Linear arg) { return {Add(f.c, Mul(f.k, arg.c)), Mul(f.k, arg.k)}; }

struct Token {
  std::string_view text;
  bool identifier = false;
  size_t offset = 0;  // in the text: adjacency of NAME and '(' in a #define
  int line = 0;
  int column = 0;
};

// A run of tokens: one directive, or the text between two directives (a
// function-like macro's arguments may span lines).
struct Segment {
  bool directive = false;
  std::vector<Token> tokens;
};

bool IdentStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool IdentChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Comments are whitespace; a backslash-newline joins lines; a directive ends at
// the first newline outside a comment (as in C's translation phases 1-4).
std::vector<Segment> Tokenize(const std::string& text) {
  std::vector<Segment> segments(1);
  int line = 1;
  size_t line_start = 0;
  bool at_line_start = true;
  const size_t n = text.size();
  auto close_directive = [&] {
    if (segments.back().directive) segments.emplace_back();
  };
  for (size_t i = 0; i < n;) {
    const char c = text[i];
    if (c == '\n') {
      close_directive();
      ++line;
      line_start = ++i;
      at_line_start = true;
      continue;
    }
    if (c == '\\' && i + 1 < n && (text[i + 1] == '\n' || text[i + 1] == '\r')) {
      i += text[i + 1] == '\r' && i + 2 < n && text[i + 2] == '\n' ? 3 : 2;
      ++line;
      line_start = i;
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    if (c == '/' && i + 1 < n && text[i + 1] == '/') {
      while (i < n && text[i] != '\n') {
        if (text[i] == '\\' && i + 1 < n && text[i + 1] == '\n') {
          ++line;
          line_start = i + 2;
          ++i;
        }
        ++i;
      }
      continue;
    }
    if (c == '/' && i + 1 < n && text[i + 1] == '*') {
      i += 2;
      while (i < n && !(text[i] == '*' && i + 1 < n && text[i + 1] == '/')) {
        if (text[i] == '\n') {
          ++line;
          line_start = i + 1;
        }
        ++i;
      }
      i = std::min(n, i + 2);
      continue;
    }
    Token token;
    token.offset = i;
    token.line = line;
    token.column = static_cast<int>(i - line_start) + 1;
    size_t end = i + 1;
    if (IdentStart(c)) {
      while (end < n && IdentChar(text[end])) ++end;
      token.identifier = true;
    } else if (std::isdigit(static_cast<unsigned char>(c)) ||
               (c == '.' && end < n && std::isdigit(static_cast<unsigned char>(text[end])))) {
      while (end < n && (IdentChar(text[end]) || text[end] == '.')) ++end;
    } else if (c == '#' && end < n && text[end] == '#') {
      ++end;
    }
    token.text = std::string_view(text).substr(i, end - i);
    if (c == '#' && at_line_start) {
      close_directive();
      if (!segments.back().tokens.empty()) segments.emplace_back();
      segments.back().directive = true;
    }
    at_line_start = false;
    segments.back().tokens.push_back(token);
    i = end;
  }
  return segments;
}

struct Definition {
  std::string name;
  bool function_like = false;
  std::vector<std::string_view> parameters;
  std::vector<Token> body;
};

class ExpansionBound {
 public:
  void Define(const std::vector<Token>& directive) {
    // # define NAME[(params)] body
    if (directive.size() < 3 || directive[1].text != "define" || !directive[2].identifier) return;
    Definition d;
    d.name = std::string(directive[2].text);
    size_t i = 3;
    if (i < directive.size() && directive[i].text == "(" &&
        directive[i].offset == directive[2].offset + directive[2].text.size()) {
      d.function_like = true;
      for (++i; i < directive.size() && directive[i].text != ")"; ++i)
        if (directive[i].identifier) d.parameters.push_back(directive[i].text);
      ++i;
    }
    for (; i < directive.size(); ++i) d.body.push_back(directive[i]);
    definitions_[d.name].push_back(std::move(d));
  }

  bool IsMacro(std::string_view name) const { return definitions_.count(std::string(name)) > 0; }

  // The expansion size of the token at `*i` (a macro use with its arguments, or
  // one token) inside `context`'s body (null: the shader's text); `*i` moves
  // past what was consumed.
  Linear SizeAt(const std::vector<Token>& tokens, size_t* i, const Definition* context) {
    const Token& token = tokens[*i];
    ++steps_;
    if (context && token.identifier &&
        std::find(context->parameters.begin(), context->parameters.end(), token.text) !=
            context->parameters.end()) {
      ++*i;
      return {0, 1};
    }
    auto it = token.identifier ? definitions_.find(std::string(token.text)) : definitions_.end();
    if (it == definitions_.end() || steps_ > kStepBudget) {
      ++*i;
      return {1, 0};
    }
    if (std::find(active_.begin(), active_.end(), &it->second) != active_.end()) {
      // A macro inside its own expansion is not expanded again.
      ++cycles_cut_;
      ++*i;
      return {1, 0};
    }
    const std::vector<Definition>& candidates = it->second;
    ++*i;
    Linear object{1, 0};  // as one token if only function-like forms exist
    bool has_object = false;
    for (const Definition& d : candidates)
      if (!d.function_like) {
        object = has_object ? Max(object, SizeOf(d, &it->second)) : SizeOf(d, &it->second);
        has_object = true;
      }
    if (*i >= tokens.size() || tokens[*i].text != "(") return object;
    // NAME ( args ): the largest argument stands for all of them.
    size_t close = *i;
    int depth = 0;
    Linear largest_argument{};
    Linear argument{};
    for (size_t j = *i + 1; j < tokens.size();) {
      const std::string_view t = tokens[j].text;
      if (t == "(") ++depth;
      if (t == ")" && depth-- == 0) {
        close = j;
        break;
      }
      if (t == "," && depth == 0) {
        largest_argument = Max(largest_argument, argument);
        argument = {};
        ++j;
        continue;
      }
      argument = Sum(argument, SizeAt(tokens, &j, context));
    }
    if (close == *i) return object;  // no closing parenthesis: not a call
    largest_argument = Max(largest_argument, argument);
    Linear call{};
    bool has_function = false;
    for (const Definition& d : candidates)
      if (d.function_like) {
        call = Max(call, Substitute(SizeOf(d, &it->second), largest_argument));
        has_function = true;
      }
    if (!has_function) return object;  // the parentheses are ordinary tokens
    *i = close + 1;
    return has_object ? Max(call, Sum(object, Sum(largest_argument, {2, 0}))) : call;
  }

  // The size of `d`'s expansion, in its argument's size.
  Linear SizeOf(const Definition& d, const std::vector<Definition>* family) {
    auto memo = memo_.find(&d);
    if (memo != memo_.end()) return memo->second;
    active_.push_back(family);
    const size_t cycles_before = cycles_cut_;
    Linear size{};
    for (size_t i = 0; i < d.body.size();) size = Sum(size, SizeAt(d.body, &i, &d));
    active_.pop_back();
    // A size cut short by a cycle depends on what was being expanded: not kept.
    if (cycles_cut_ == cycles_before && steps_ <= kStepBudget) memo_[&d] = size;
    return size;
  }

  // "'M30' uses 'M29' 2 times, ..." down the largest contributions.
  std::string Chain(std::string_view name) {
    std::string chain;
    std::vector<std::string> seen;
    std::string current(name);
    for (int depth = 0; depth < 64; ++depth) {
      auto it = definitions_.find(current);
      if (it == definitions_.end() || std::count(seen.begin(), seen.end(), current)) break;
      seen.push_back(current);
      std::map<std::string, std::pair<uint64_t, int>> children;  // name -> (size, uses)
      for (const Definition& d : it->second)
        for (size_t i = 0; i < d.body.size(); ++i) {
          const Token& t = d.body[i];
          if (!t.identifier || !IsMacro(t.text) || t.text == current) continue;
          size_t j = i;
          const uint64_t size = SizeAt(d.body, &j, &d).c;
          auto& child = children[std::string(t.text)];
          child.first = Add(child.first, size);
          ++child.second;
        }
      auto biggest = std::max_element(children.begin(), children.end(), [](auto& a, auto& b) {
        return a.second.first < b.second.first;
      });
      if (biggest == children.end()) break;
      if (depth < 4) {
        if (!chain.empty()) chain += ", ";
        chain += "'" + current + "' uses '" + biggest->first + "' " +
                 std::to_string(biggest->second.second) +
                 (biggest->second.second == 1 ? " time" : " times");
      } else if (depth == 4) {
        chain += ", ...";
      }
      current = biggest->first;
    }
    const size_t levels = seen.size();
    if (levels > 5) chain += " (" + std::to_string(levels) + " macros deep)";
    return chain;
  }

 private:
  // Enough for any real shader's macros; a bound that needs more gives up (the
  // compile is still stopped by --timeout).
  static constexpr uint64_t kStepBudget = 4'000'000;

  std::map<std::string, std::vector<Definition>> definitions_;
  std::map<const Definition*, Linear> memo_;
  std::vector<const std::vector<Definition>*> active_;
  size_t cycles_cut_ = 0;
  uint64_t steps_ = 0;
};

}  // namespace

std::optional<Diagnostic> FindOversizedMacroUse(const std::vector<MacroSourceText>& texts,
                                                uint64_t max_tokens) {
  if (max_tokens == 0) return std::nullopt;
  // Definitions first, from every text: which #if branch holds them is not
  // known here, so all count.
  std::vector<std::vector<Segment>> tokenized;
  tokenized.reserve(texts.size());
  ExpansionBound bound;
  bool any_macro = false;
  for (const MacroSourceText& source : texts) {
    tokenized.push_back(Tokenize(source.text));
    for (const Segment& s : tokenized.back())
      if (s.directive) {
        bound.Define(s.tokens);
        any_macro |= s.tokens.size() > 1 && s.tokens[1].text == "define";
      }
  }
  if (!any_macro) return std::nullopt;
  for (size_t t = 0; t < texts.size(); ++t) {
    if (texts[t].path.empty()) continue;
    for (const Segment& s : tokenized[t]) {
      size_t i = 0;
      if (s.directive) {
        // #if and #elif expressions are expanded; `defined X` is not.
        if (s.tokens.size() < 2 || (s.tokens[1].text != "if" && s.tokens[1].text != "elif"))
          continue;
        i = 2;
      }
      while (i < s.tokens.size()) {
        const Token& token = s.tokens[i];
        if (s.directive && token.text == "defined") {
          i += i + 1 < s.tokens.size() && s.tokens[i + 1].text == "(" ? 4 : 2;
          continue;
        }
        const bool macro = token.identifier && bound.IsMacro(token.text);
        const uint64_t size = bound.SizeAt(s.tokens, &i, nullptr).c;
        if (!macro || size <= max_tokens) continue;
        Diagnostic d(Severity::kError, {texts[t].path, token.line, token.column},
                     "macro '" + std::string(token.text) + "' expands to " +
                         (size >= kHuge ? "more than 2^62" : "up to " + std::to_string(size)) +
                         " tokens, more than the limit of " + std::to_string(max_tokens) +
                         " (--max-macro-expansion)");
        const std::string chain = bound.Chain(token.text);
        if (!chain.empty()) d.notes.push_back(chain);
        d.notes.push_back(
            "glslang expands every use in full before it compiles anything; raise "
            "--max-macro-expansion if the expansion is intended");
        return d;
      }
    }
  }
  return std::nullopt;
}

}  // namespace tierlint
