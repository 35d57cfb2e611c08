// The JSON type every stage uses, and how numbers are printed: key order is
// insertion order and numbers are printed the same way everywhere, so the same
// input gives the same bytes.
#pragma once

#include <cmath>
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace tierlint {

using Json = nlohmann::ordered_json;

// Integral values print as integers, others rounded to three decimals.
inline Json Number(double value) {
  if (!std::isfinite(value)) return nullptr;
  double rounded = std::round(value);
  if (std::fabs(value - rounded) < 1e-9 && std::fabs(rounded) < 9e15)
    return static_cast<int64_t>(rounded);
  return std::round(value * 1000.0) / 1000.0;
}

// An empty object with room for `members`: ordered_json keeps members in a
// vector of pair<const string, Json>, whose growth copies every member deep
// (the const key makes the pair's move not noexcept). A report's score and
// profile objects hold subtrees; reserving keeps them from being copied.
inline Json ObjectWithRoom(size_t members) {
  Json object = Json::object();
  object.get_ref<Json::object_t&>().reserve(members);
  return object;
}

// `json` as tierlint writes its reports: indented by two spaces, one member or
// element per line, except that an array of scalars short enough to read at a
// glance ([line, instructions, alu, tex], a variant's defines) stays on one
// line. nlohmann's dump(2) gives every number of the per-line tables a line of
// its own: 40% of an all-models report's bytes and of its writing time. Strings
// are escaped as dump() escapes them, invalid UTF-8 replaced. Ends in "\n".
// `size_hint`: the bytes to reserve up front. Growing a report's string by
// doubling writes and copies about three times its size in fresh pages, and
// the page faults of that cost more than the writing; a generous hint costs
// only address space (pages are touched as they are written).
std::string DumpReadable(const Json& json, size_t size_hint = 0);

// `object[key]` when `object` has it, else an empty array: a reference, where
// `object.value(key, Json::array())` would copy the member (a report's
// "inputs" is megabytes).
inline const Json& ArrayMember(const Json& object, const char* key) {
  static const Json kEmpty = Json::array();
  if (!object.is_object()) return kEmpty;
  const auto it = object.find(key);
  return it == object.end() ? kEmpty : *it;
}

// Where a JSON text stopped parsing, in the terms an editor shows (nlohmann
// reports a byte offset), and what nlohmann said about it.
struct JsonSyntaxError {
  // False for a number no double holds (1e999): nlohmann says no position.
  bool located = true;
  int line = 1;
  int column = 1;
  // nlohmann's message from "parse error at ...", without its exception id.
  std::string message;
  // Only the description after nlohmann's own position ("syntax error while
  // parsing value - ..."), for messages that already start with line:column;
  // "" when nlohmann gave none.
  std::string description;

  // ":line:col" to put after the file name, "" when not located.
  std::string Position() const {
    return located ? ":" + std::to_string(line) + ":" + std::to_string(column) : "";
  }
};

JsonSyntaxError SyntaxErrorAt(const std::string& text, size_t byte, const std::string& what);
// A number too large for a double (nlohmann's out_of_range 406), which
// nlohmann reports without a position.
JsonSyntaxError NumberOverflowError(const std::string& what);

// Parses `text` into `*out` (Json or nlohmann::json); a syntax error is a value,
// never an exception across the caller.
template <typename JsonType>
bool ParseJsonText(const std::string& text, JsonType* out, JsonSyntaxError* error) {
  try {
    *out = JsonType::parse(text);
    return true;
  } catch (const nlohmann::json::parse_error& e) {
    *error = SyntaxErrorAt(text, e.byte, e.what());
    return false;
  } catch (const nlohmann::json::out_of_range& e) {
    *error = NumberOverflowError(e.what());
    return false;
  }
}

}  // namespace tierlint
