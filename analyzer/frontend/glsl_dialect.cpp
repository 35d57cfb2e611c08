#include "frontend/glsl_dialect.h"

#include <array>

namespace tierlint {
namespace {

// The character classes of ECMAScript regular expressions, which the rules
// below were first written in (\w and \s), so that they keep their meaning.
bool IsWordChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

bool IsSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
}

bool Contains(std::string_view source, std::string_view part) {
  return source.find(part) != std::string_view::npos;
}

// Calls `rest(end)` at each place `word` starts after a non-word character
// (or at the start), with `end` just past it; true as soon as one says true.
template <typename Rest>
bool AnyAtWordStart(std::string_view source, std::string_view word, Rest rest) {
  for (size_t at = source.find(word); at != std::string_view::npos;
       at = source.find(word, at + 1)) {
    if (at > 0 && IsWordChar(source[at - 1])) continue;
    if (rest(at + word.size())) return true;
  }
  return false;
}

size_t SkipSpaces(std::string_view source, size_t at) {
  while (at < source.size() && IsSpace(source[at])) ++at;
  return at;
}

size_t WordEnd(std::string_view source, size_t at) {
  while (at < source.size() && IsWordChar(source[at])) ++at;
  return at;
}

// bool, int, uint, float, double, [biud]?vec[234], d?mat[234](x[234])?
bool IsNonOpaqueType(std::string_view word) {
  static constexpr std::array<std::string_view, 5> kScalars = {"bool", "int", "uint", "float",
                                                               "double"};
  for (std::string_view scalar : kScalars)
    if (word == scalar) return true;
  const auto size_digit = [](char c) { return c >= '2' && c <= '4'; };
  std::string_view rest = word;
  if (rest.size() == 5 && (rest[0] == 'b' || rest[0] == 'i' || rest[0] == 'u' || rest[0] == 'd'))
    rest.remove_prefix(1);
  if (rest.size() == 4 && rest.substr(0, 3) == "vec" && size_digit(rest[3])) return true;
  rest = word;
  if (!rest.empty() && rest[0] == 'd') rest.remove_prefix(1);
  if (rest.size() < 4 || rest.substr(0, 3) != "mat" || !size_digit(rest[3])) return false;
  if (rest.size() == 4) return true;
  return rest.size() == 6 && rest[4] == 'x' && size_digit(rest[5]);
}

bool IsPrecisionOrPrecise(std::string_view word) {
  return word == "lowp" || word == "mediump" || word == "highp" || word == "precise";
}

// `uniform`, blanks, any precision qualifiers each followed by blanks, then a
// non-opaque type as a whole word: a uniform outside a block.
bool FreeUniformAt(std::string_view source, size_t end) {
  size_t at = end;
  for (;;) {
    const size_t word_start = SkipSpaces(source, at);
    if (word_start == at) return false;  // the blanks are required
    const size_t word_end = WordEnd(source, word_start);
    const std::string_view word = source.substr(word_start, word_end - word_start);
    if (IsNonOpaqueType(word)) return true;
    if (!IsPrecisionOrPrecise(word)) return false;
    at = word_end;
  }
}

}  // namespace

bool LooksLikeVulkanGlsl(std::string_view source) {
  static constexpr std::array<std::string_view, 9> kVulkanOnly = {"push_constant",
                                                                  "subpassInput",
                                                                  "gl_VertexIndex",
                                                                  "gl_InstanceIndex",
                                                                  "constant_id",
                                                                  "GL_KHR_vulkan_glsl",
                                                                  "GL_EXT_ray_",
                                                                  "GL_EXT_scalar_block_layout",
                                                                  "GL_EXT_buffer_reference"};
  for (std::string_view part : kVulkanOnly)
    if (Contains(source, part)) return true;
  // `set =` in a layout: a descriptor set.
  return AnyAtWordStart(source, "set", [&](size_t end) {
    const size_t at = SkipSpaces(source, end);
    return at < source.size() && source[at] == '=';
  });
}

bool PortableToVulkan(std::string_view source) {
  static constexpr std::array<std::string_view, 3> kOpenGlOnly = {"gl_VertexID", "gl_InstanceID",
                                                                  "atomic_uint"};
  for (std::string_view part : kOpenGlOnly)
    if (Contains(source, part)) return false;
  if (AnyAtWordStart(source, "subroutine",
                     [&](size_t end) { return end == source.size() || !IsWordChar(source[end]); }))
    return false;
  return !AnyAtWordStart(source, "uniform", [&](size_t end) { return FreeUniformAt(source, end); });
}

}  // namespace tierlint
