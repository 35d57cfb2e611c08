// The LSP's Content-Length framing (analyzer/lsp/jsonrpc_framing.h) on bytes a
// pipe delivers: whole, split, packed, and broken in the ways a peer can break
// them; after each broken frame the next good message still arrives.
#include "lsp/jsonrpc_framing.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <string>
#include <thread>
#include <vector>

namespace tierlint {
namespace {

// Everything `reader` gives until the end of the stream.
std::vector<MessageReader::Outcome> ReadAll(MessageReader* reader) {
  std::vector<MessageReader::Outcome> out;
  for (;;) {
    MessageReader::Outcome next = reader->Next();
    if (next.status == MessageReader::Status::kEndOfStream) return out;
    out.push_back(next);
  }
}

// The outcomes of reading `chunks`, written one write() each by another thread.
std::vector<MessageReader::Outcome> Read(const std::vector<std::string>& chunks,
                                         FramingLimits limits = {}) {
  int fds[2];
  EXPECT_EQ(pipe(fds), 0);
  std::thread writer([&] {
    for (const std::string& chunk : chunks) {
      EXPECT_EQ(write(fds[1], chunk.data(), chunk.size()), static_cast<ssize_t>(chunk.size()));
    }
    close(fds[1]);
  });
  MessageReader reader(fds[0], limits);
  std::vector<MessageReader::Outcome> out = ReadAll(&reader);
  writer.join();
  close(fds[0]);
  return out;
}

TEST(JsonRpcFraming, FramedMessageReadsBack) {
  const auto out = Read({FrameMessage(R"({"id":1})")});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].status, MessageReader::Status::kMessage);
  EXPECT_EQ(out[0].body, R"({"id":1})");
}

TEST(JsonRpcFraming, MessageSplitAcrossReads) {
  const std::string framed = FrameMessage(R"({"method":"initialize"})");
  std::vector<std::string> bytes;
  for (char c : framed) bytes.emplace_back(1, c);
  const auto out = Read(bytes);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].body, R"({"method":"initialize"})");
}

TEST(JsonRpcFraming, SeveralMessagesInOneRead) {
  const auto out = Read({FrameMessage("[1]") + FrameMessage("[2]") + FrameMessage("[3]")});
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].body, "[1]");
  EXPECT_EQ(out[2].body, "[3]");
}

TEST(JsonRpcFraming, HeaderNamesAnyCaseAndContentTypeIsIgnored) {
  const auto out = Read(
      {"content-length: 2\r\nContent-Type: application/vscode-jsonrpc; charset=utf-8\r\n\r\n{}"});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].body, "{}");
}

TEST(JsonRpcFraming, BadContentLengthIsAnErrorAndTheNextMessageArrives) {
  for (const std::string bad : {"Content-Length: twelve", "Content-Length: -3",
                                "Content-Length: 99999999999999999999999", "Content-Type: x"}) {
    const auto out = Read({bad + "\r\n\r\n{\"lost\":1}", FrameMessage("[7]")});
    ASSERT_EQ(out.size(), 2u) << bad;
    EXPECT_EQ(out[0].status, MessageReader::Status::kFramingError) << bad;
    EXPECT_FALSE(out[0].error.empty());
    EXPECT_EQ(out[1].status, MessageReader::Status::kMessage) << bad;
    EXPECT_EQ(out[1].body, "[7]") << bad;
  }
}

TEST(JsonRpcFraming, HugeHeaderIsSkippedWithoutKeepingIt) {
  FramingLimits limits;
  limits.max_header_bytes = 64;
  const auto out =
      Read({"X-Junk: " + std::string(100000, 'a'), "\r\n\r\n", FrameMessage("[8]")}, limits);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].status, MessageReader::Status::kFramingError);
  EXPECT_NE(out[0].error.find("64"), std::string::npos) << out[0].error;
  EXPECT_EQ(out[1].body, "[8]");
}

TEST(JsonRpcFraming, BodyOverTheLimitIsSkippedByItsLength) {
  FramingLimits limits;
  limits.max_body_bytes = 10;
  const std::string big(1000, 'x');
  const auto out = Read({FrameMessage(big), FrameMessage("[9]")}, limits);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].status, MessageReader::Status::kFramingError);
  EXPECT_NE(out[0].error.find("1000"), std::string::npos) << out[0].error;
  EXPECT_EQ(out[1].body, "[9]");
}

TEST(JsonRpcFraming, StreamEndingInsideABodyIsAnError) {
  const auto out = Read({"Content-Length: 50\r\n\r\n{\"short\":"});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].status, MessageReader::Status::kFramingError);
  EXPECT_NE(out[0].error.find("bytes before the end"), std::string::npos) << out[0].error;
}

TEST(JsonRpcFraming, WriteFramedMessageWritesTheWholeFrame) {
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  ASSERT_TRUE(WriteFramedMessage(fds[1], "{\"é\":1}"));
  close(fds[1]);
  MessageReader reader(fds[0]);
  const auto out = ReadAll(&reader);
  close(fds[0]);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].body, "{\"é\":1}");  // Content-Length counts bytes, not characters
}

}  // namespace
}  // namespace tierlint
