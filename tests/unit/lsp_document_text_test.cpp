// LSP positions (analyzer/lsp/document_text.h): tierlint's byte columns and
// the protocol's UTF-16 columns, on text with 1-, 2-, 3- and 4-byte UTF-8
// characters, CRLF line ends and invalid bytes; file URIs both ways.
#include "lsp/document_text.h"

#include <gtest/gtest.h>

namespace tierlint {
namespace {

TEST(LspDocumentText, SplitsLinesWithoutTheirBreaks) {
  const DocumentText text("a\r\nbc\n\nd");
  ASSERT_EQ(text.line_count(), 4u);
  EXPECT_EQ(text.Line(0), "a");
  EXPECT_EQ(text.Line(1), "bc");
  EXPECT_EQ(text.Line(2), "");
  EXPECT_EQ(text.Line(3), "d");
  EXPECT_EQ(text.Line(9), "");
}

TEST(LspDocumentText, Utf16ColumnsCountSurrogatePairsTwice) {
  // "x" (1 byte), "½" (2 bytes), "€" (3 bytes), "😀" (4 bytes, a surrogate pair), "y".
  const DocumentText text("x½€😀y");
  EXPECT_EQ(text.Utf16Column(0, 0), 0);
  EXPECT_EQ(text.Utf16Column(0, 1), 1);   // after x
  EXPECT_EQ(text.Utf16Column(0, 3), 2);   // after ½
  EXPECT_EQ(text.Utf16Column(0, 6), 3);   // after €
  EXPECT_EQ(text.Utf16Column(0, 10), 5);  // after 😀
  EXPECT_EQ(text.Utf16Length(0), 6);
  EXPECT_EQ(text.ByteColumn(0, 5), 10u);
  EXPECT_EQ(text.ByteColumn(0, 4), 6u);  // inside the pair: the character's start
  EXPECT_EQ(text.ByteColumn(0, 99), 11u);
}

TEST(LspDocumentText, InvalidUtf8CountsOneUnitPerByte) {
  const DocumentText text(std::string("a\xff\xc3") + "b");
  EXPECT_EQ(text.Utf16Length(0), 4);
  EXPECT_EQ(text.ByteColumn(0, 2), 2u);
}

TEST(LspDocumentText, FileUrisRoundTrip) {
  EXPECT_EQ(PathFromFileUri("file:///a%20b/c%2B%2b.frag"), "/a b/c++.frag");
  EXPECT_EQ(PathFromFileUri("file://localhost/x.frag"), "/x.frag");
  EXPECT_EQ(PathFromFileUri("untitled:Untitled-1"), "");
  EXPECT_EQ(FileUriFromPath("/a b/é.frag"), "file:///a%20b/%C3%A9.frag");
  EXPECT_EQ(PathFromFileUri(FileUriFromPath("/a b/é#1.frag")), "/a b/é#1.frag");
}

}  // namespace
}  // namespace tierlint
