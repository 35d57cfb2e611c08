// The `tierlint:` directives written in a shader's comments: range annotations
// (`// tierlint: range(uRoughness, 0.03, 1.0)`, analyses/range_annotations.h)
// and suppressions (`// tierlint: disable-next-line RULE[,RULE]`,
// `/* tierlint: disable-line RULE */`, a file-level `disable`). One scanner
// finds them all, so every reader agrees on what a comment is.
//
// What a comment is: `//` to the end of its line, `/*` to the next `*/` (or the
// end of the source; `/*/` does not close itself). A `//` inside a block
// comment and a `/*` inside a line comment open nothing. GLSL has no string or
// character literals, so there is no other context to skip (an HLSL string
// holding `//` or `/*`, rare outside annotations, is read as a comment). A backslash at the
// end of a line comment does not continue it onto the next line.
#pragma once

#include <string>
#include <vector>

namespace tierlint {

// One `tierlint:` inside a comment. Lines and columns are 1-based; columns
// count bytes from the start of the line.
struct SourceDirective {
  int line = 0;    // where "tierlint:" is
  int column = 0;  // of its "t"
  // Where the comment holding it opens (its `//` or `/*`): an earlier line when
  // the directive is in a block comment that began there.
  int comment_line = 0;
  int comment_column = 0;
  bool block_comment = false;
  // The column of the `//` or `/*` that "tierlint:" directly follows on its
  // line, with only blanks (space, tab, \v, \f, \r) between: the comment's own
  // opener, or one written inside the comment (`/* see // tierlint: ... */`);
  // 0 when "tierlint:" follows anything else.
  int opener_column = 0;
  // Everything after "tierlint:" to the end of the comment: to the end of the
  // line for `//` (without the '\n'; a '\r' stays), to the `*/` (without it)
  // for `/*`, so it spans lines in a block comment. Several directives in one
  // comment each get the rest of the comment, later directives included.
  std::string text;
  // The column on `line` where `text` starts; text[k] is at column
  // text_column + k as long as no '\n' comes before it.
  int text_column = 0;
};

// Every `tierlint:` in the comments of `source`, in the order they appear.
// "tierlint:" outside comments (in code or in a preprocessor line) is no
// directive.
std::vector<SourceDirective> FindSourceDirectives(const std::string& source);

}  // namespace tierlint
