#include "findings/fingerprint.h"

#include <algorithm>
#include <vector>

#include "core/hash.h"

namespace tierlint {

std::string FindingFingerprint(const std::string& rule, const std::string& file,
                               const std::vector<std::string>& lines, int line,
                               const std::string& message) {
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
