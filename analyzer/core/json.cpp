#include "core/json.h"

#include <algorithm>

#include "core/allocator.h"

namespace tierlint {
namespace {

// Wider than this, an array of scalars is written one element per line.
constexpr size_t kInlineArrayWidth = 100;

// Scalars (and keys that need escaping) go through nlohmann's own serializer,
// writing into the same string: the numbers and the escaping are exactly
// dump()'s, without a temporary string per value.
class ReadableWriter {
 public:
  explicit ReadableWriter(std::string* out)
      : out_(*out),
        scalars_(nlohmann::detail::output_adapter<char, std::string>(*out), ' ',
                 Json::error_handler_t::replace) {}

  void Write(const Json& value, size_t indent) {
    if (value.is_object()) {
      WriteObject(value, indent);
    } else if (value.is_array()) {
      WriteArray(value, indent);
    } else {
      scalars_.dump(value, false, false, 0);
    }
  }

 private:
  void NewLine(size_t indent) {
    out_ += '\n';
    out_.append(indent, ' ');
  }

  void WriteKey(const std::string& key) {
    const bool plain = std::all_of(key.begin(), key.end(), [](char c) {
      return c >= 0x20 && c < 0x7f && c != '"' && c != '\\';
    });
    if (plain) {
      out_ += '"';
      out_ += key;
      out_ += '"';
    } else {
      scalars_.dump(Json(key), false, false, 0);
    }
    out_ += ": ";
  }

  void WriteObject(const Json& object, size_t indent) {
    if (object.empty()) {
      out_ += "{}";
      return;
    }
    out_ += '{';
    bool first = true;
    for (const auto& [key, member] : object.get_ref<const Json::object_t&>()) {
      if (!first) out_ += ',';
      first = false;
      NewLine(indent + 2);
      WriteKey(key);
      Write(member, indent + 2);
    }
    NewLine(indent);
    out_ += '}';
  }

  void WriteArray(const Json& array, size_t indent) {
    if (array.empty()) {
      out_ += "[]";
      return;
    }
    const bool scalars =
        std::none_of(array.begin(), array.end(), [](const Json& e) { return e.is_structured(); });
    if (scalars) {
      const size_t start = out_.size();
      out_ += '[';
      for (size_t i = 0; i < array.size(); ++i) {
        if (i) out_ += ", ";
        scalars_.dump(array[i], false, false, 0);
      }
      out_ += ']';
      if (out_.size() - start <= kInlineArrayWidth) return;
      out_.resize(start);
    }
    out_ += '[';
    for (size_t i = 0; i < array.size(); ++i) {
      if (i) out_ += ',';
      NewLine(indent + 2);
      Write(array[i], indent + 2);
    }
    NewLine(indent);
    out_ += ']';
  }

  std::string& out_;
  nlohmann::detail::serializer<Json> scalars_;
};

}  // namespace

std::string DumpReadable(const Json& json, size_t size_hint) {
  std::string out;
  out.reserve(size_hint);
  PreferHugePages(out.data(), out.capacity());
  ReadableWriter(&out).Write(json, 0);
  out += '\n';
  return out;
}

JsonSyntaxError SyntaxErrorAt(const std::string& text, size_t byte, const std::string& what) {
  JsonSyntaxError error;
  for (size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++error.line;
      error.column = 1;
    } else {
      ++error.column;
    }
  }
  const size_t message = what.find("parse error");
  error.message = message == std::string::npos ? what : what.substr(message);
  const size_t description = what.find("syntax error");
  if (description != std::string::npos) error.description = what.substr(description);
  return error;
}

JsonSyntaxError NumberOverflowError(const std::string& what) {
  JsonSyntaxError error;
  error.located = false;
  const size_t message = what.find("number overflow");
  error.message = message == std::string::npos ? what : what.substr(message);
  error.description = error.message;
  return error;
}

}  // namespace tierlint
