// JSON-RPC messages as the Language Server Protocol frames them on a stream:
// a header block ("Content-Length: N\r\n", optionally "Content-Type: ...\r\n",
// then "\r\n") followed by N bytes of JSON. Only the framing lives here; the
// JSON inside is lsp_server's business.
//
// The reader never trusts the peer: a header block larger than
// FramingLimits::max_header_bytes, a missing or malformed Content-Length, or a
// body over max_body_bytes is a framing error with a message, after which the
// reader resynchronizes on the next header block (a too-large body is skipped
// by its declared length without being kept in memory), so one bad message
// never stops the stream.
#pragma once

#include <cstddef>
#include <string>

namespace tierlint {

struct FramingLimits {
  size_t max_header_bytes = 8192;     // one header block, "\r\n\r\n" included
  size_t max_body_bytes = 64u << 20;  // one JSON body
};

class MessageReader {
 public:
  // Reads from `fd` (not owned; blocking reads).
  explicit MessageReader(int fd, FramingLimits limits = {});

  enum class Status {
    kMessage,       // `body` holds one message's JSON text
    kFramingError,  // `error` says what was wrong; the next Next() reads on
    kEndOfStream,   // the peer closed the stream (or a read failed)
  };
  struct Outcome {
    Status status = Status::kEndOfStream;
    std::string body;
    std::string error;
  };

  // The next message, framing error or the end of the stream.
  Outcome Next();

 private:
  // Appends what one read() gives to buffer_; false at the end of the stream.
  bool ReadMore();

  int fd_;
  FramingLimits limits_;
  std::string buffer_;
  bool skipping_oversized_header_ = false;  // dropping bytes until the next "\r\n\r\n"
  bool resynchronizing_ = false;            // dropping bytes until the next Content-Length
};

// `body` with its header block: what goes on the wire.
std::string FrameMessage(const std::string& body);

// Writes FrameMessage(body) to `fd` whole (retrying short writes and EINTR);
// false when the peer is gone.
bool WriteFramedMessage(int fd, const std::string& body);

}  // namespace tierlint
