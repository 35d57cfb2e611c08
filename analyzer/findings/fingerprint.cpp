#include "findings/fingerprint.h"

#include <algorithm>
#include <fstream>
#include <vector>

#include "core/hash.h"

namespace tierlint {
namespace {

std::vector<std::string> FileLines(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

}  // namespace

std::string FindingFingerprint(const std::string& rule, const std::string& file, int line,
                               const std::string& message) {
  const std::vector<std::string> lines = FileLines(file);
  std::string context = rule + "\n" + file + "\n" + message + "\n";
  for (int l = line - 1; l <= line + 1; ++l) {
    if (l < 1 || l > static_cast<int>(lines.size())) continue;
    std::string text = lines[l - 1];
    // White space does not change what the code is.
    text.erase(std::remove_if(text.begin(), text.end(),
                              [](char c) { return c == ' ' || c == '\t' || c == '\r'; }),
               text.end());
    context += text + "\n";
  }
  return HashHex(context);
}

}  // namespace tierlint
