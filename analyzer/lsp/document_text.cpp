#include "lsp/document_text.h"

#include <cctype>

#include "core/paths.h"

namespace tierlint {
namespace {

// The bytes of the UTF-8 sequence that starts with `lead`, and how many UTF-16
// code units it is (a byte that starts no valid sequence counts as one of each).
struct Utf8Char {
  size_t bytes = 1;
  int utf16_units = 1;
};

Utf8Char CharAt(const std::string& s, size_t i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char lead = byte(i);
  size_t length = lead < 0x80           ? 1
                  : (lead >> 5) == 0x6  ? 2
                  : (lead >> 4) == 0xe  ? 3
                  : (lead >> 3) == 0x1e ? 4
                                        : 0;
  if (length == 0 || i + length > s.size()) return {};
  for (size_t k = 1; k < length; ++k)
    if ((byte(i + k) & 0xc0) != 0x80) return {};
  return {length, length == 4 ? 2 : 1};
}

}  // namespace

DocumentText::DocumentText(std::string text) : text_(std::move(text)) {
  size_t start = 0;
  for (;;) {
    const size_t end = text_.find('\n', start);
    std::string line = text_.substr(start, end == std::string::npos ? end : end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines_.push_back(std::move(line));
    if (end == std::string::npos) break;
    start = end + 1;
  }
}

const std::string& DocumentText::Line(size_t line) const {
  static const std::string kNone;
  return line < lines_.size() ? lines_[line] : kNone;
}

int DocumentText::Utf16Column(size_t line, size_t byte_column) const {
  const std::string& s = Line(line);
  int units = 0;
  for (size_t i = 0; i < s.size() && i < byte_column;) {
    const Utf8Char c = CharAt(s, i);
    units += c.utf16_units;
    i += c.bytes;
  }
  return units;
}

size_t DocumentText::ByteColumn(size_t line, int utf16_column) const {
  const std::string& s = Line(line);
  int units = 0;
  size_t i = 0;
  while (i < s.size()) {
    const Utf8Char c = CharAt(s, i);
    if (units + c.utf16_units > utf16_column) break;
    units += c.utf16_units;
    i += c.bytes;
  }
  return i;
}

std::string PathFromFileUri(const std::string& uri) {
  const std::string scheme = "file://";
  if (uri.compare(0, scheme.size(), scheme) != 0) return "";
  std::string rest = uri.substr(scheme.size());
  // "file://localhost/x" names the same file as "file:///x".
  if (rest.compare(0, 9, "localhost") == 0) rest.erase(0, 9);
  std::string path;
  for (size_t i = 0; i < rest.size(); ++i) {
    if (rest[i] == '%' && i + 2 < rest.size() &&
        std::isxdigit(static_cast<unsigned char>(rest[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(rest[i + 2]))) {
      path += static_cast<char>(std::stoi(rest.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      path += rest[i];
    }
  }
  return path;
}

std::string FileUriFromPath(const std::string& path) { return "file://" + PercentEncodePath(path); }

}  // namespace tierlint
