#include "lsp/jsonrpc_framing.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <optional>

namespace tierlint {
namespace {

constexpr char kHeaderEnd[] = "\r\n\r\n";
constexpr size_t kHeaderEndLength = 4;
constexpr char kContentLength[] = "content-length";

std::string Lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::string Trimmed(const std::string& text) {
  const size_t first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

// The Content-Length of a header block (without its final "\r\n\r\n"), or the
// reason there is none usable.
struct ParsedHeader {
  std::optional<size_t> content_length;
  std::string error;
};

ParsedHeader ParseHeader(const std::string& block) {
  ParsedHeader out;
  size_t start = 0;
  while (start <= block.size()) {
    size_t end = block.find("\r\n", start);
    if (end == std::string::npos) end = block.size();
    const std::string line = block.substr(start, end - start);
    start = end + 2;
    if (line.empty()) continue;
    const size_t colon = line.find(':');
    if (colon == std::string::npos) {
      out.error = "a header line without ':' (\"" + line.substr(0, 60) + "\")";
      return out;
    }
    if (Lower(Trimmed(line.substr(0, colon))) != "content-length") continue;
    const std::string value = Trimmed(line.substr(colon + 1));
    // Digits only: no sign, no hex, no trailing text; and no value so long
    // that it overflows before it is compared with the limit.
    bool digits = !value.empty() && value.size() <= 19;
    for (char c : value) digits &= std::isdigit(static_cast<unsigned char>(c)) != 0;
    if (!digits) {
      out.error = "Content-Length \"" + value.substr(0, 40) + "\" is not a byte count";
      return out;
    }
    out.content_length = std::stoull(value);
  }
  if (!out.content_length) out.error = "a header block without Content-Length";
  return out;
}

}  // namespace

MessageReader::MessageReader(int fd, FramingLimits limits) : fd_(fd), limits_(limits) {}

bool MessageReader::ReadMore() {
  char chunk[65536];
  for (;;) {
    const ssize_t n = read(fd_, chunk, sizeof chunk);
    if (n > 0) {
      buffer_.append(chunk, static_cast<size_t>(n));
      return true;
    }
    if (n < 0 && errno == EINTR) continue;
    return false;
  }
}

MessageReader::Outcome MessageReader::Next() {
  Outcome out;
  for (;;) {
    if (skipping_oversized_header_) {
      const size_t end = buffer_.find(kHeaderEnd);
      if (end == std::string::npos) {
        // Keep the last 3 bytes: "\r\n\r\n" may straddle two reads.
        if (buffer_.size() > 3) buffer_.erase(0, buffer_.size() - 3);
        if (!ReadMore()) return out;
        continue;
      }
      buffer_.erase(0, end + kHeaderEndLength);
      skipping_oversized_header_ = false;
      // What follows is that header's body, of unknown length.
      resynchronizing_ = true;
    }
    if (resynchronizing_) {
      // On to the next "Content-Length" header, keeping a tail that may be
      // the start of one split between two reads.
      const size_t next = Lower(buffer_).find(kContentLength);
      if (next == std::string::npos) {
        const size_t keep = std::min(buffer_.size(), sizeof kContentLength - 2);
        buffer_.erase(0, buffer_.size() - keep);
        if (!ReadMore()) return out;
        continue;
      }
      buffer_.erase(0, next);
      resynchronizing_ = false;
    }
    const size_t end = buffer_.find(kHeaderEnd);
    if (end == std::string::npos) {
      if (buffer_.size() > limits_.max_header_bytes) {
        skipping_oversized_header_ = true;
        out.status = Status::kFramingError;
        out.error = "a header block over " + std::to_string(limits_.max_header_bytes) +
                    " bytes without its blank line; skipped";
        return out;
      }
      if (!ReadMore()) {
        if (!buffer_.empty() && buffer_.find_first_not_of("\r\n \t") != std::string::npos) {
          out.status = Status::kFramingError;
          out.error = "the stream ended inside a header block";
          buffer_.clear();
        }
        return out;
      }
      continue;
    }
    if (end + kHeaderEndLength > limits_.max_header_bytes) {
      buffer_.erase(0, end + kHeaderEndLength);
      out.status = Status::kFramingError;
      out.error = "a header block over " + std::to_string(limits_.max_header_bytes) + " bytes";
      return out;
    }
    const ParsedHeader header = ParseHeader(buffer_.substr(0, end));
    buffer_.erase(0, end + kHeaderEndLength);
    if (!header.content_length) {
      // The body's length is unknown: drop bytes up to the next header.
      resynchronizing_ = true;
      out.status = Status::kFramingError;
      out.error = header.error;
      return out;
    }
    size_t length = *header.content_length;
    if (length > limits_.max_body_bytes) {
      // Skipped by its declared length, never held whole.
      size_t to_skip = length;
      for (;;) {
        const size_t dropped = std::min(to_skip, buffer_.size());
        buffer_.erase(0, dropped);
        to_skip -= dropped;
        if (to_skip == 0 || !ReadMore()) break;
      }
      out.status = Status::kFramingError;
      out.error = "a message body of " + std::to_string(length) + " bytes, over the " +
                  std::to_string(limits_.max_body_bytes) + "-byte limit; skipped";
      return out;
    }
    while (buffer_.size() < length) {
      if (!ReadMore()) {
        out.status = Status::kFramingError;
        out.error = "the stream ended " + std::to_string(length - buffer_.size()) +
                    " bytes before the end of a message body";
        buffer_.clear();
        return out;
      }
    }
    out.status = Status::kMessage;
    out.body = buffer_.substr(0, length);
    buffer_.erase(0, length);
    return out;
  }
}

std::string FrameMessage(const std::string& body) {
  return "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
}

bool WriteFramedMessage(int fd, const std::string& body) {
  const std::string bytes = FrameMessage(body);
  size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    written += static_cast<size_t>(n);
  }
  return true;
}

}  // namespace tierlint
