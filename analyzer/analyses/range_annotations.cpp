#include "analyses/range_annotations.h"

#include <cctype>
#include <cmath>
#include <cstdlib>

#include "frontend/source_directives.h"

namespace tierlint {
namespace {

// Parses the `range(NAME, LO, HI)` annotations in the text of one directive.
void ParseAnnotations(const std::string& text, UserRanges* out) {
  size_t p = 0;
  auto skip_space = [&] {
    while (p < text.size() && std::isspace(static_cast<unsigned char>(text[p]))) ++p;
  };
  auto expect = [&](char c) {
    skip_space();
    if (p >= text.size() || text[p] != c) return false;
    ++p;
    return true;
  };
  auto token = [&](bool identifier) {
    skip_space();
    const size_t begin = p;
    while (p < text.size()) {
      const char c = text[p];
      const bool ok =
          identifier
              ? (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || (c == '.' && p > begin))
              : !(std::isspace(static_cast<unsigned char>(c)) || c == ',' || c == '(' || c == ')');
      if (!ok) break;
      ++p;
    }
    return text.substr(begin, p - begin);
  };
  while ((p = text.find("range", p)) != std::string::npos) {
    p += 5;
    if (!expect('(')) continue;
    const std::string name = token(true);
    if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0])) || !expect(',')) continue;
    const std::string lo_text = token(false);
    if (!expect(',')) continue;
    const std::string hi_text = token(false);
    if (!expect(')') || lo_text.empty() || hi_text.empty()) continue;
    char* lo_end = nullptr;
    char* hi_end = nullptr;
    const double lo = std::strtod(lo_text.c_str(), &lo_end);
    const double hi = std::strtod(hi_text.c_str(), &hi_end);
    if (*lo_end != '\0' || *hi_end != '\0' || std::isnan(lo) || std::isnan(hi) || lo > hi) continue;
    (*out)[name] = {lo, hi};
  }
}

}  // namespace

UserRanges ParseRangeComments(const std::string& source) {
  UserRanges out;
  const SourceDirective* previous = nullptr;
  for (const SourceDirective& d : FindSourceDirectives(source)) {
    // The first directive's text runs to the end of its comment and holds any
    // later one's: each comment is read once.
    const bool same_comment = previous && previous->comment_line == d.comment_line &&
                              previous->comment_column == d.comment_column;
    previous = &d;
    if (!same_comment) ParseAnnotations(d.text, &out);
  }
  return out;
}

}  // namespace tierlint
