// An open document as the editor holds it, and the translation between the
// two ways of pointing into it: tierlint's 1-based lines and 1-based byte
// columns, and LSP's 0-based lines and 0-based UTF-16 code-unit columns (the
// protocol's default position encoding, the only one every client speaks).
#pragma once

#include <string>
#include <vector>

namespace tierlint {

class DocumentText {
 public:
  DocumentText() = default;
  explicit DocumentText(std::string text);

  const std::string& text() const { return text_; }
  size_t line_count() const { return lines_.size(); }
  // The 0-based `line` without its line break ("" past the end).
  const std::string& Line(size_t line) const;

  // The UTF-16 column of byte `byte_column` (0-based) of `line`, clamped to the
  // line's length. Invalid UTF-8 counts one code unit per byte.
  int Utf16Column(size_t line, size_t byte_column) const;
  // The byte offset in `line` of UTF-16 column `utf16_column`, clamped to the
  // line's length (a column inside a surrogate pair goes to the character's start).
  size_t ByteColumn(size_t line, int utf16_column) const;
  // The UTF-16 length of `line`.
  int Utf16Length(size_t line) const { return Utf16Column(line, Line(line).size()); }

 private:
  std::string text_;
  std::vector<std::string> lines_;
};

// "file:///a%20b/c.frag" -> "/a b/c.frag"; "" for a URI of another scheme.
std::string PathFromFileUri(const std::string& uri);
// "/a b/c.frag" -> "file:///a%20b/c.frag".
std::string FileUriFromPath(const std::string& path);

}  // namespace tierlint
